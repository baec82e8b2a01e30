// SPDX-License-Identifier: MIT
/// @file
/// Artificial viscosity of Monaghan (1992).
#pragma once

#include <silt/core/detail/always_inline.hpp>
#include <silt/core/family.hpp>
#include <silt/core/lanes.hpp>
#include <silt/core/pair.hpp>
#include <silt/core/validate.hpp>
#include <type_traits>

namespace silt::viscosity {

/// Artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30):
/// a_i += -m_j Pi_ij grad_i W_ij, with Pi_ij = -alpha c_0 mu_ij / rho_mean for approaching
/// pairs (v_ij . r_ij < 0) and 0 otherwise, mu_ij = h v_ij . r_ij / (r_ij^2 + 0.01 h^2).
/// A numerical dissipation that stabilises WCSPH; alpha = 0.01 is the usual choice for water.
struct Artificial {
  using family = silt::family::viscosity;

  double alpha = 0.01;  ///< dimensionless

  /// The term for one Pair, or for the lanes of a LanePair (written without a branch on the
  /// pair's values: a receding pair's mu is min(v_ij . r_ij, 0) = 0).
  template <class PairT>
  [[nodiscard]] SILT_ALWAYS_INLINE typename PairT::vector_type acceleration(
      const PairT& pair) const {
    const auto v_dot_r = lanes::dot(pair.v_ij, pair.r_ij);
    using T = std::remove_const_t<decltype(v_dot_r)>;
    if constexpr (std::is_arithmetic_v<T>) {  // a scalar pair skips the divisions
      if (v_dot_r >= T(0)) return PairT::vector_type::Zero();
    }
    const auto& k = pair.constants;
    using Scalar = decltype(k.sound_speed);
    const T mu = k.smoothing_length * lanes::min(v_dot_r, T(0)) * pair.inverse_distance_sq();
    const T rho_mean = Scalar(0.5) * (pair.rho_i + pair.rho_j);
    const T pi_ij = -static_cast<Scalar>(alpha) * k.sound_speed * mu / rho_mean;
    return T(-pair.m_j * pi_ij) * pair.grad_w;
  }

  [[nodiscard]] double max_kinematic_viscosity(double /*rest_density*/) const { return 0.0; }

  void validate() const { require_in_range("Artificial.alpha", alpha, 0.0, 10.0); }
};

}  // namespace silt::viscosity
