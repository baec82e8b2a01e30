// SPDX-License-Identifier: MIT
/// @file
/// delta-SPH density diffusion.
#pragma once

#include <silt/core/detail/always_inline.hpp>
#include <silt/core/family.hpp>
#include <silt/core/lanes.hpp>
#include <silt/core/pair.hpp>
#include <silt/core/validate.hpp>

namespace silt::diffusion {

/// Density diffusion of Molteni & Colagrossi (2009, Comput. Phys. Commun. 180), with the
/// hydrostatic correction of Fourtakas et al. (2019, Comput. Fluids 190) when
/// `hydrostatic_correction` is set:
///   D_i += delta h c_0 sum_j 2 (rho_ji - rho^H_ji) (r_ji . grad_i W_ij) / (r^2 + 0.01 h^2) m_j /
///   rho_j,
/// with rho_ji = rho_j - rho_i. Fourtakas et al. write rho^H_ji = rho_0((1 + p^H_ji / B)^(1/gamma)
/// - 1), p^H_ji = -rho_0 g . r_ij; we use its first-order form p^H_ji / c_0^2, which saves a pow
/// per pair. It is exact for the linear equation of state; for Tait the two differ by about (gamma
/// - 1)/2 g |r_ij| / c_0^2 relative (9% at |r_ij| = 3h with c_0 = 10 sqrt(g h)), a second-order
/// remainder of a term that is itself small. Applied within one fluid only.
struct DeltaSph {
  using family = silt::family::density_diffusion;
  static constexpr bool enabled = true;

  double coefficient = 0.1;            ///< delta, dimensionless
  bool hydrostatic_correction = true;  ///< Fourtakas et al. (2019) correction

  /// The pair's D rho_i / Dt share (above), for one Pair or the lanes of a LanePair. Always
  /// inlined into the pair loops (docs/throughput.md, "Why the code is shaped so").
  template <class PairT>
  [[nodiscard]] SILT_ALWAYS_INLINE auto density_rate(const PairT& pair) const {
    const auto& k = pair.constants;
    using Scalar = decltype(k.sound_speed);
    using T = decltype(pair.rho_i);
    const Scalar c_sq = k.sound_speed * k.sound_speed;
    // c_0^2 (rho_ji - rho^H_ji): written with c_0^2 multiplied through, and m_j / rho_j as
    // m_j rho_i / (rho_i rho_j), so that the term needs no division of its own.
    T difference = (pair.rho_j - pair.rho_i) * c_sq;
    if (hydrostatic_correction) {
      const T p_hydro = -k.rest_density * lanes::dot(k.gravity, pair.r_ij);
      difference -= p_hydro;
    }
    // r_ji . grad_i W_ij = -r_ij . grad_i W_ij.
    return static_cast<Scalar>(coefficient) * k.smoothing_length * Scalar(2) * difference *
           (-pair.r_dot_grad()) * pair.inverse_distance_sq() * pair.m_j * pair.rho_i *
           pair.inverse_density_product() * k.inverse_sound_speed;
  }

  void validate() const { require_in_range("DeltaSph.coefficient", coefficient, 0.0, 1.0); }
};

}  // namespace silt::diffusion
