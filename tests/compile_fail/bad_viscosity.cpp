// SPDX-License-Identifier: MIT
// Must NOT compile: a viscosity policy without the time-step bound max_kinematic_viscosity().
// Expected diagnostic: "the viscosity policy does not satisfy silt::ViscosityPolicy".
#include <silt/silt.hpp>

struct NoBound {
  using family = silt::family::viscosity;
  template <int Dim, class Scalar>
  silt::Vec<Dim, Scalar> acceleration(const silt::Pair<Dim, Scalar>&) const {
    return silt::Vec<Dim, Scalar>::Zero();
  }
  void validate() const {}
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, NoBound>::field_bytes_per_particle();
