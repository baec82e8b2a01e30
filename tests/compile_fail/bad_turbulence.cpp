// SPDX-License-Identifier: MIT
// Must NOT compile: a turbulence policy that does not say whether it runs (`enabled`).
// Expected diagnostic: "the turbulence policy does not satisfy silt::TurbulencePolicy".
#include <silt/silt.hpp>

struct Silent {
  using family = silt::family::turbulence;
  void validate() const {}
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, Silent>::field_bytes_per_particle();
