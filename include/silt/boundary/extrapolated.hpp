// SPDX-License-Identifier: MIT
/// @file
/// Boundary particles whose pressure and velocity are extrapolated from the fluid.
#pragma once

#include <silt/boundary/dynamic_no_slip.hpp>

namespace silt::boundary {

/// The generalised wall boundary of Adami, Hu & Adams (2012, J. Comput. Phys. 231, 7057):
/// boundary particles take part in the SPH sums like Dynamic ones, but before every force
/// evaluation each takes the pressure of its fluid neighbours, extrapolated through the wall
/// with the hydrostatic term (their Eq. 27 for a wall at rest or at constant velocity),
///   p_w = sum_f (p_f + rho_f g . r_wf) W_wf / sum_f W_wf,   r_wf = x_w - x_f,
/// kept at or above the rest pressure, and the density of that pressure from its equation of
/// state. Its viscous terms see the no-slip velocity of DynamicNoSlip.
///
/// Dynamic boundary particles instead integrate their density by continuity. Where a fast flow
/// has passed over them their density stays high, and the repulsion then holds the fluid up to
/// three spacings off the wall, where the kernel gradient and with it the wall friction are
/// nearly zero (measured in the granular collapse: a sliding sheet riding 2.4 dx above the bed
/// over wall pressures of 1500-1800 Pa where the weight of the sheet is 20 Pa). Here the wall
/// pressure follows the fluid it carries, so the fluid rests half a spacing off the wall face.
/// A boundary particle with no fluid neighbour takes the rest pressure. Costs the same extra
/// pass over the boundary particles as DynamicNoSlip. Use it with diffusion::DeltaSph: without
/// density diffusion a layered (odd-even) pressure mode stays under a free surface, 3% of the
/// local pressure in the tank of tests/solver/hydrostatic.test.cpp.
struct Extrapolated : DynamicNoSlip {
  static constexpr bool extrapolated_pressure = true;
};

}  // namespace silt::boundary
