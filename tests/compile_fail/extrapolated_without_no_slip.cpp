// SPDX-License-Identifier: MIT
// Must NOT compile: a boundary policy that extrapolates the wall pressure but is not no-slip.
// The solver extrapolates in the wall update, which runs only for no-slip walls, so such a
// policy would silently keep the walls' integrated pressure.
// Expected diagnostic: "a boundary policy with extrapolated_pressure must also be no_slip".
#include <silt/silt.hpp>

struct ExtrapolatedFreeSlip : silt::boundary::Dynamic {
  static constexpr bool extrapolated_pressure = true;
};

[[maybe_unused]] constexpr auto bytes =
    silt::Solver<2, ExtrapolatedFreeSlip>::field_bytes_per_particle();
