// SPDX-License-Identifier: MIT
/// @file
/// Artificial viscosity of Monaghan (1992).
#pragma once

#include <silt/core/family.hpp>
#include <silt/core/pair.hpp>
#include <silt/core/validate.hpp>

namespace silt::viscosity {

/// Artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30):
/// a_i += -m_j Pi_ij grad_i W_ij, with Pi_ij = -alpha c_0 mu_ij / rho_mean for approaching
/// pairs (v_ij . r_ij < 0) and 0 otherwise, mu_ij = h v_ij . r_ij / (r_ij^2 + 0.01 h^2).
/// A numerical dissipation that stabilises WCSPH; alpha = 0.01 is the usual choice for water.
struct Artificial {
  using family = silt::family::viscosity;

  double alpha = 0.01;  ///< dimensionless

  template <int Dim, class Scalar>
  [[nodiscard]] Vec<Dim, Scalar> acceleration(const Pair<Dim, Scalar>& pair) const {
    const Scalar v_dot_r = pair.v_ij.dot(pair.r_ij);
    if (v_dot_r >= Scalar(0)) return Vec<Dim, Scalar>::Zero();
    const auto& k = pair.constants;
    const Scalar mu = k.smoothing_length * v_dot_r * pair.inverse_distance_sq();
    const Scalar rho_mean = Scalar(0.5) * (pair.rho_i + pair.rho_j);
    const Scalar pi_ij = -static_cast<Scalar>(alpha) * k.sound_speed * mu / rho_mean;
    return (-pair.m_j * pi_ij) * pair.grad_w;
  }

  [[nodiscard]] double max_kinematic_viscosity(double /*rest_density*/) const { return 0.0; }

  void validate() const { require_in_range("Artificial.alpha", alpha, 0.0, 10.0); }
};

}  // namespace silt::viscosity
