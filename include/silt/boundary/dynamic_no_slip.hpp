// SPDX-License-Identifier: MIT
/// @file
/// Dynamic boundary particles with a no-slip wall velocity for the viscous terms.
#pragma once

#include <silt/boundary/dynamic.hpp>
#include <silt/boundary/wall_sums.hpp>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/fields.hpp>

namespace silt::boundary {

/// Dynamic boundary particles (Crespo et al. 2007) whose viscous terms see the velocity
/// extrapolated through the wall, after Adami, Hu & Adams (2012, J. Comput. Phys. 231):
///   v_wall_j = 2 v_j - v~_j,  v~_j = sum_i v_i W_ij / sum_i W_ij over fluid neighbours i,
/// so that the velocity vanishes (relative to the wall) on the wall face, half a spacing
/// outside the fluid, rather than somewhere inside the boundary layers. Continuity and pressure
/// use the prescribed velocity as in Dynamic. Costs one extra pass over the boundary particles
/// (the wall pass).
struct DynamicNoSlip : Dynamic {
  using fields = detail::TypeList<field::WallVelocity>;
  template <int Dim, class Scalar>
  using WallSums = boundary::WallSums<Dim, Scalar, false>;

  /// A wall particle shows its no-slip velocity of the last wall pass; a fluid one its own.
  template <class Particles>
  [[nodiscard]] const auto& viscous_velocity(Index j, bool fluid_j,
                                             const Particles& particles) const {
    if (!fluid_j) return particles.template get<field::WallVelocity>()[j];
    return particles.template get<field::Velocity>()[j];
  }

  /// The wall pass: the no-slip velocity of boundary particle j from its fluid neighbours' sums
  /// (its prescribed velocity where it has none).
  template <class Sums, class Particles, class Materials>
  void finish_wall(Index j, const Sums& sums, Particles& particles, const Materials&) const {
    const auto& v = particles.template get<field::Velocity>();
    using VecType = std::decay_t<decltype(v[j])>;
    particles.template get<field::WallVelocity>()[j] =
        sums.weight > 0 ? wall_velocity(v[j], VecType(sums.velocity / sums.weight)) : v[j];
  }

  template <class VecType>
  [[nodiscard]] VecType wall_velocity(const VecType& prescribed,
                                      const VecType& fluid_average) const {
    return 2 * prescribed - fluid_average;
  }
};

}  // namespace silt::boundary
