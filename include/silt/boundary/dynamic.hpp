// SPDX-License-Identifier: MIT
/// @file
/// Dynamic boundary particles of Crespo, Gomez-Gesteira & Dalrymple (2007).
#pragma once

#include <algorithm>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/types.hpp>

namespace silt::boundary {

/// Dynamic boundary condition (Crespo et al. 2007, CMC 5(3)): boundary particles take part in
/// the SPH sums like fluid particles (continuity, pressure, viscosity) but move with their
/// prescribed velocity. Their density evolves by the continuity equation with fluid neighbours;
/// it is kept at or above the rest density, as in DualSPHysics, so that a wall never attracts
/// fluid. Use at least ceil(support radius / dx) layers.
struct Dynamic {
  using family = silt::family::boundary;
  static constexpr bool in_sph_sums = true;

  /// A wall particle shows its prescribed velocity.
  template <class Particles>
  [[nodiscard]] const auto& viscous_velocity(Index j, bool /*fluid_j*/,
                                             const Particles& particles) const {
    return particles.template get<field::Velocity>()[j];
  }

  template <class Scalar>
  [[nodiscard]] Scalar correct_density(Scalar density, Scalar rest_density) const {
    return std::max(density, rest_density);
  }

  void validate() const {}
};

}  // namespace silt::boundary
