// SPDX-License-Identifier: MIT
/// @file
/// Sub-particle-scale (SPS) turbulence with a Smagorinsky eddy viscosity.
#pragma once

#include <cmath>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/pair.hpp>
#include <silt/core/strain_rate.hpp>
#include <silt/core/validate.hpp>

namespace silt::turbulence {

/// SPS stress of Lo & Shao (2002) and Gomez-Gesteira et al. (2012), the paper's Eq. 7 in the
/// form of NOTES.md. With S = (grad u + grad u^T) / 2 and |S| = sqrt(2 S:S),
///   tau / rho = 2 nu_t S - (2/3) nu_t tr(S) I - (2/3) C_I dl^2 |S|^2 I,  nu_t = (C_s dl)^2 |S|,
/// dl the particle spacing. It enters the momentum equation as the last term of Eq. 6:
///   a_i += m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij.
/// The stress comes from the gradient pass before the force pass, so it is not lagged.
struct Sps {
  using family = silt::family::turbulence;
  using fields = detail::TypeList<field::SpsStress>;
  static constexpr bool enabled = true;

  double smagorinsky_constant = 0.12;  ///< C_s
  double blin_constant = 0.0066;       ///< C_I

  /// tau / rho from the velocity gradient (grad_u(a, b) = d u_a / d x_b), m^2/s^2.
  template <int Dim, class Scalar>
  [[nodiscard]] Mat<Dim, Scalar> stress_over_density(const Mat<Dim, Scalar>& grad_u,
                                                     Scalar spacing) const {
    const Mat<Dim, Scalar> strain = Scalar(0.5) * strain_rate_tensor(grad_u);
    const Scalar magnitude = strain_rate_magnitude(grad_u);  // |S| = sqrt(2 S:S)
    const Scalar strain_sq = magnitude * magnitude;
    const Scalar cs_dl = static_cast<Scalar>(smagorinsky_constant) * spacing;
    const Scalar nu_t = cs_dl * cs_dl * magnitude;
    const Scalar isotropic =
        Scalar(2.0 / 3.0) * (nu_t * strain.trace() +
                             static_cast<Scalar>(blin_constant) * spacing * spacing * strain_sq);
    return Scalar(2) * nu_t * strain - isotropic * Mat<Dim, Scalar>::Identity();
  }

  /// The gradient pass: particle i's tau / rho from its velocity gradient.
  template <class MatType, class Particles>
  void finish_gradient(Index i, const MatType& grad_u, typename MatType::Scalar spacing,
                       Particles& particles) const {
    particles.template get<field::SpsStress>()[i] = stress_over_density(grad_u, spacing);
  }

  /// The force pass: the pair term with both particles' stored tau / rho.
  template <int Dim, class Scalar, class Particles>
  [[nodiscard]] Vec<Dim, Scalar> pair_acceleration(const Pair<Dim, Scalar>& pair,
                                                   const Particles& particles) const {
    const auto& tau = particles.template get<field::SpsStress>();
    return acceleration(pair, tau[pair.i], tau[pair.j]);
  }

  /// The stress-divergence pair term; tau_over_rho_* are the stored tau / rho.
  template <int Dim, class Scalar>
  [[nodiscard]] Vec<Dim, Scalar> acceleration(const Pair<Dim, Scalar>& pair,
                                              const Mat<Dim, Scalar>& tau_over_rho_i,
                                              const Mat<Dim, Scalar>& tau_over_rho_j) const {
    return pair.m_j * (tau_over_rho_i / pair.rho_i + tau_over_rho_j / pair.rho_j) * pair.grad_w;
  }

  void validate() const {
    require_in_range("Sps.smagorinsky_constant", smagorinsky_constant, 0.0, 1.0);
    require_in_range("Sps.blin_constant", blin_constant, 0.0, 1.0);
  }
};

}  // namespace silt::turbulence
