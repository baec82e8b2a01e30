// SPDX-License-Identifier: MIT
// Must NOT compile: a viscous stage without the Workspace the solver holds for its solve.
// Expected diagnostic: "the viscous-stage policy does not satisfy silt::ViscousStagePolicy".
#include <silt/silt.hpp>

struct NoWorkspace {
  using family = silt::family::viscous_stage;
  static constexpr bool implicit = false;
  void validate() const {}
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, NoWorkspace>::field_bytes_per_particle();
