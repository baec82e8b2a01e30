// SPDX-License-Identifier: MIT
// Must NOT compile: a boundary policy that does not give the velocity its particles show to the
// viscous terms (viscous_velocity).
// Expected diagnostic: "the boundary policy does not satisfy silt::BoundaryPolicy".
#include <silt/silt.hpp>

struct Mute {
  using family = silt::family::boundary;
  static constexpr bool in_sph_sums = true;
  void validate() const {}
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, Mute>::field_bytes_per_particle();
