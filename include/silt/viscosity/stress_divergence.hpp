// SPDX-License-Identifier: MIT
/// @file
/// Viscosity from a rheology in the stress-divergence form (the last term of the paper's Eq. 6).
#pragma once

#include <Eigen/LU>
#include <cmath>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/pair.hpp>
#include <silt/core/strain_rate.hpp>
#include <silt/viscosity/rheological.hpp>

namespace silt::viscosity {

/// The alternative to Rheological<R>, whose per-particle viscosity it takes over: each particle's
/// viscous stress tau_i = eta_i gamma_dot_i (gamma_dot = grad u + grad u^T, Eq. 8) enters the
/// momentum equation through the symmetric divergence of the paper's last term of Eq. 6,
///   a_i += sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij,
/// as the SPS stress does. The velocity gradient is a first-order SPH estimate, so this form is
/// less accurate than the pair form at coarse resolution, but it carries any tensorial stress.
/// Where boundary particles are in the SPH sums, a wall particle shows its own stress, from the
/// velocity gradient of its fluid neighbours renormalised for its half-empty kernel,
/// grad u L^-1 with L = -sum_j V_j r_ij (x) grad_i W_ij (the gradient pass runs for boundary
/// particles too: wall_gradient).
template <class Rheology>
struct StressDivergence : Rheological<Rheology> {
  using fields = detail::TypeList<field::StrainRate, field::DynamicViscosity, field::ViscousStress>;
  static constexpr bool stress_form = true;
  /// The gradient pass also visits boundary particles (their stress, above).
  static constexpr bool wall_gradient = true;

  /// Rheological's sums, and a wall particle's moment L.
  template <int Dim, class Scalar>
  struct GradientSums : Rheological<Rheology>::template GradientSums<Dim, Scalar> {
    Mat<Dim, Scalar> moment = Mat<Dim, Scalar>::Zero();
  };
  template <int Dim, class Scalar, class Particles, class Kernel>
  [[nodiscard]] GradientSums<Dim, Scalar> start_gradient(Index i, const Particles& particles,
                                                         const Kernel& kernel) const {
    return {Rheological<Rheology>::template start_gradient<Dim, Scalar>(i, particles, kernel),
            Mat<Dim, Scalar>::Zero()};
  }
  template <class Sums, class Term, class Particles>
  void add_gradient(Sums& sums, const Term& term, const Particles& particles) const {
    if (term.fluid_i) return Rheological<Rheology>::add_gradient(sums, term, particles);
    sums.moment.noalias() -= term.volume_j * term.r_ij * term.grad_w.transpose();
  }
  /// A wall particle's gradient renormalised, grad u L^-1, where L is not near singular.
  template <class MatType, class Sums>
  void correct_gradient(bool fluid_i, MatType& grad_u, const Sums& sums) const {
    if (fluid_i) return;
    const auto& moment = sums.moment;
    if (std::abs(moment.determinant()) > typename MatType::Scalar(1e-3))
      grad_u = grad_u * moment.inverse();
  }
  /// eta_i as Rheological, and tau_i; a wall particle's from its own (renormalised) gradient.
  template <class MatType, class Sums, class Particles>
  void finish_gradient(Index i, bool fluid_i, const MatType& grad_u, const Sums& sums,
                       Particles& particles) const {
    using Scalar = typename MatType::Scalar;
    Rheological<Rheology>::finish_gradient(i, fluid_i, grad_u, sums, particles);
    Scalar wall_rate = 0;
    const Scalar eta_stress =
        fluid_i ? particles.template get<field::DynamicViscosity>()[i]
                : this->particle_viscosity(grad_u, particles.template get<field::Pressure>()[i],
                                           particles.template get<field::Density>()[i], wall_rate);
    particles.template get<field::ViscousStress>()[i] = stress(grad_u, eta_stress);
  }

  /// tau_i = eta_i (grad u + grad u^T), Pa.
  template <int Dim, class Scalar>
  [[nodiscard]] Mat<Dim, Scalar> stress(const Mat<Dim, Scalar>& grad_u, Scalar eta) const {
    return eta * strain_rate_tensor(grad_u);
  }

  /// The stress-divergence pair term (hides Rheological's pair form).
  template <int Dim, class Scalar>
  [[nodiscard]] Vec<Dim, Scalar> acceleration(const Pair<Dim, Scalar>& pair,
                                              const Mat<Dim, Scalar>& tau_i,
                                              const Mat<Dim, Scalar>& tau_j) const {
    return pair.m_j * (tau_i / (pair.rho_i * pair.rho_i) + tau_j / (pair.rho_j * pair.rho_j)) *
           pair.grad_w;
  }
};

}  // namespace silt::viscosity
