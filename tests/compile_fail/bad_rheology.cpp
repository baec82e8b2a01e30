// SPDX-License-Identifier: MIT
// Must NOT compile: a rheology without the cap max_viscosity() that bounds the time step.
// Expected diagnostic: "the rheology does not satisfy silt::RheologyPolicy".
#include <silt/silt.hpp>

struct Uncapped {
  using family = silt::family::rheology;
  template <class Scalar>
  Scalar viscosity(const silt::rheology::State<Scalar>&) const {
    return Scalar(1);
  }
  void validate() const {}
};
[[maybe_unused]] constexpr auto bytes =
    silt::Solver<2, silt::viscosity::Rheological<Uncapped>>::field_bytes_per_particle();
