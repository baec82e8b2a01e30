// SPDX-License-Identifier: MIT
/// @file
/// Repulsive wall particles of Monaghan & Kos (1999) in the SPHysics form of Rogers et al. (2009).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/pair.hpp>
#include <silt/core/validate.hpp>

namespace silt::boundary {

/// Repulsive boundary (Monaghan & Kos 1999, J. Waterw. Port Coast. Ocean Eng. 125; the form of
/// Rogers et al. 2009 and the SPHysics guide, Gomez-Gesteira et al. 2012). A wall particle j with
/// unit normal n_j (into the fluid) pushes fluid particle i with the acceleration
///   f = n_j R(psi) P(xi) eps(z, u_n),
/// psi = r_ij . n_j the normal and xi = |r_ij - psi n_j| the tangential distance, q = psi / 2h,
///   R(psi) = A (1 - q) / sqrt(q) for q < 1, A = 0.01 c_0^2 / h,
///   P(xi)  = (1 + cos(pi xi / db)) / 2 for xi < db (db the wall-particle spacing),
///   eps    = eps(z) + eps(u_n): eps(z) = 0.02 above the still-water level, |z / h_0| + 0.02 down
///   to
///            depth h_0 and 1 below it; eps(u_n) = min(20 |u_n| / c_0, 1) for an approaching
///            particle (u_n = v_ij . n_j < 0), else 0.
/// We write P with pi rather than 2 pi so that the contributions of the two nearest wall
/// particles add to exactly 1 anywhere along a straight wall (the property Monaghan & Kos ask
/// for: the same force on a particle sliding parallel to the wall). Wall particles take no part
/// in the SPH sums; the wall is free-slip. The vertical axis is the last coordinate.
struct Repulsive {
  using family = silt::family::boundary;
  using fields = detail::TypeList<field::WallNormal>;
  static constexpr bool in_sph_sums = false;

  double wall_spacing = 0.0;       ///< db, spacing of the wall particles, m
  double still_water_level = 0.0;  ///< elevation of the still free surface, m
  double water_depth = 0.0;        ///< h_0, still-water depth, m

  /// The force of wall particle pair.j on fluid particle pair.i, from j's normal and i's
  /// elevation in `particles`.
  template <int Dim, class Scalar, class Particles>
  [[nodiscard]] Vec<Dim, Scalar> wall_force(const Pair<Dim, Scalar>& pair,
                                            const Particles& particles) const {
    return acceleration(pair, particles.template get<field::WallNormal>()[pair.j],
                        particles.template get<field::Position>()[pair.i][Dim - 1]);
  }

  /// Wall particles take no part in the viscous terms; a particle shows its own velocity.
  template <class Particles>
  [[nodiscard]] const auto& viscous_velocity(Index j, bool /*fluid_j*/,
                                             const Particles& particles) const {
    return particles.template get<field::Velocity>()[j];
  }

  template <int Dim, class Scalar>
  [[nodiscard]] Vec<Dim, Scalar> acceleration(const Pair<Dim, Scalar>& pair,
                                              const Vec<Dim, Scalar>& normal_j,
                                              Scalar elevation_i) const {
    const auto& k = pair.constants;
    const Scalar h = k.smoothing_length;
    const Scalar psi = pair.r_ij.dot(normal_j);
    // A particle pushed onto (or, after a violent impact, past) the wall line feels the
    // strongest finite force rather than an infinite or reversed one.
    const Scalar q = std::max(psi / (Scalar(2) * h), Scalar(0.02));
    if (q >= Scalar(1)) return Vec<Dim, Scalar>::Zero();
    const auto db = static_cast<Scalar>(wall_spacing);
    const Scalar xi = (pair.r_ij - psi * normal_j).norm();
    if (xi >= db) return Vec<Dim, Scalar>::Zero();

    const Scalar strength = Scalar(0.01) * k.sound_speed * k.sound_speed / h;
    const Scalar r_factor = strength * (Scalar(1) - q) / std::sqrt(q);
    const Scalar p_factor =
        Scalar(0.5) * (Scalar(1) + std::cos(std::numbers::pi_v<Scalar> * xi / db));
    const Scalar u_n = pair.v_ij.dot(normal_j);
    const Scalar approach =
        u_n < Scalar(0) ? std::min(Scalar(20) * -u_n / k.sound_speed, Scalar(1)) : Scalar(0);
    return (r_factor * p_factor * (depth_factor(elevation_i) + approach)) * normal_j;
  }

  void validate() const {
    require_positive("Repulsive.wall_spacing", wall_spacing);
    require_finite("Repulsive.still_water_level", still_water_level);
    require_positive("Repulsive.water_depth", water_depth);
  }

 private:
  template <class Scalar>
  [[nodiscard]] Scalar depth_factor(Scalar elevation) const {
    const Scalar z = elevation - static_cast<Scalar>(still_water_level);
    if (z >= Scalar(0)) return Scalar(0.02);
    const Scalar relative_depth = -z / static_cast<Scalar>(water_depth);
    return relative_depth >= Scalar(1) ? Scalar(1) : relative_depth + Scalar(0.02);
  }
};

}  // namespace silt::boundary
