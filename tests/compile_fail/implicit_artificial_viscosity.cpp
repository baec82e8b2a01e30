// SPDX-License-Identifier: MIT
// Must NOT compile: an implicit viscous stage with Monaghan's artificial viscosity (the default
// viscosity policy), whose pair term is not linear in the relative velocity.
// Expected diagnostic: "an implicit viscous stage needs a viscosity linear".
#include <silt/silt.hpp>

[[maybe_unused]] constexpr auto bytes =
    silt::Solver<2, silt::viscous_stage::Implicit>::field_bytes_per_particle();
