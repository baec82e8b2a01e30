// SPDX-License-Identifier: MIT
/// @file
/// Boundary particles whose pressure and velocity are extrapolated from the fluid.
#pragma once

#include <algorithm>
#include <silt/boundary/dynamic_no_slip.hpp>
#include <silt/boundary/wall_sums.hpp>

namespace silt::boundary {

/// The generalised wall boundary of Adami, Hu & Adams (2012, J. Comput. Phys. 231, 7057):
/// boundary particles take part in the SPH sums like Dynamic ones, but before every force
/// evaluation each takes the pressure of its fluid neighbours, extrapolated through the wall
/// with the hydrostatic term (their Eq. 27 for a wall at rest or at constant velocity),
///   p_w = sum_f (p_f + rho_f g . r_wf) W_wf / sum_f W_wf,   r_wf = x_w - x_f,
/// kept at or above the rest pressure, and the density of that pressure from its equation of
/// state. Its viscous terms see the no-slip velocity of DynamicNoSlip.
///
/// Dynamic boundary particles instead integrate their density by continuity, and where a fast
/// flow has passed over them their density stays high: the repulsion then holds the fluid up to
/// a few spacings off the wall, where the kernel gradient and with it the wall friction are
/// nearly zero (docs/validation.md, the granular collapse). Here the wall pressure follows the
/// fluid it carries, so the fluid rests half a spacing off the wall face. A boundary particle
/// with no fluid neighbour takes the rest pressure. Use it with diffusion::DeltaSph: without
/// density diffusion a layered (odd-even) pressure mode stays under a free surface
/// (tests/solver/hydrostatic.test.cpp).
struct Extrapolated : DynamicNoSlip {
  template <int Dim, class Scalar>
  using WallSums = boundary::WallSums<Dim, Scalar, true>;

  /// The wall pass: no-slip velocity as DynamicNoSlip, and the extrapolated pressure with its
  /// density (Materials::set_pressure, through the equation of state of j's material).
  template <class Sums, class Particles, class Materials>
  void finish_wall(Index j, const Sums& sums, Particles& particles,
                   const Materials& materials) const {
    DynamicNoSlip::finish_wall(j, sums, particles, materials);
    using Scalar = std::decay_t<decltype(sums.weight)>;
    const std::uint8_t phase = materials.phase_of(j, particles);
    const Scalar rest = materials.template rest_pressure<Scalar>(phase);
    const Scalar extrapolated =
        sums.weight > 0 ? static_cast<Scalar>(sums.pressure / static_cast<double>(sums.weight))
                        : rest;
    materials.set_pressure(j, std::max(extrapolated, rest), particles);
  }
};

}  // namespace silt::boundary
