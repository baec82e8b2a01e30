// SPDX-License-Identifier: MIT
/// @file
/// What a pair policy sees of one interacting pair (i, j): geometry, kernel gradient, state.
#pragma once

#include <silt/core/lanes.hpp>
#include <silt/core/types.hpp>

namespace silt {

/// eta^2 / h^2 of the pair terms' 1 / (r^2 + eta^2), which keeps them finite as r -> 0
/// (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30: eta^2 = 0.01 h^2).
inline constexpr double pair_regulariser = 0.01;

/// Constants shared by every pair of one force evaluation, seen from a particle of one material.
template <int Dim, class Scalar>
struct PairConstants {
  Scalar smoothing_length;   ///< h, m
  Scalar eta_sq;             ///< pair_regulariser h^2, keeps 1/(r^2 + eta^2) finite
  Scalar sound_speed;        ///< c_0, m/s
  Scalar rest_density;       ///< rho_0, kg/m^3
  Scalar particle_spacing;   ///< dx, m
  Vec<Dim, Scalar> gravity;  ///< m/s^2
  /// 1 / c_0, s/m (set from sound_speed when left out of the braces)
  Scalar inverse_sound_speed = Scalar(1) / sound_speed;
};

/// The PairConstants of a material of sound speed c_0 and rest density rho_0.
template <int Dim, class Scalar>
[[nodiscard]] PairConstants<Dim, Scalar> make_pair_constants(Scalar h, Scalar sound_speed,
                                                             Scalar rest_density, Scalar spacing,
                                                             const Vec<Dim, Scalar>& gravity) {
  return {h, Scalar(pair_regulariser) * h * h, sound_speed, rest_density, spacing, gravity};
}

/// One pair seen from particle i. r_ij = x_i - x_j, v_ij = v_i - v_j, grad_w = grad_i W_ij.
template <int Dim, class Scalar>
struct Pair {
  using vector_type = Vec<Dim, Scalar>;
  Index i;
  Index j;
  Vec<Dim, Scalar> r_ij;
  Scalar r_sq;
  Vec<Dim, Scalar> grad_w;
  Vec<Dim, Scalar> v_ij;
  Scalar rho_i;
  Scalar rho_j;
  Scalar p_i;
  Scalar p_j;
  Scalar m_j;
  const PairConstants<Dim, Scalar>& constants;
  /// 1 / (r_ij^2 + eta^2), computed once for all the pair terms that divide by it.
  Scalar inverse_distance_sq_ = Scalar(1) / (r_sq + constants.eta_sq);
  /// 1 / (rho_i rho_j), likewise shared (the pressure term with phases, the viscous term).
  Scalar inverse_density_product_ = Scalar(1) / (rho_i * rho_j);

  /// r_ij . grad_i W_ij (negative inside the support).
  [[nodiscard]] Scalar r_dot_grad() const { return lanes::dot(r_ij, grad_w); }
  /// (r_ij . grad_i W_ij) / r_ij^2, the kernel's gradient factor F(r_ij) (grad_w = F r_ij): the
  /// Brookshaw Laplacian's weight without a regulariser, finite for every kernel here; 0 for
  /// coincident particles, whose grad_w is 0.
  [[nodiscard]] Scalar gradient_factor() const {
    return r_sq > Scalar(0) ? r_dot_grad() / r_sq : Scalar(0);
  }
  [[nodiscard]] Scalar inverse_distance_sq() const { return inverse_distance_sq_; }
  [[nodiscard]] Scalar inverse_density_product() const { return inverse_density_product_; }
};

/// Lanes of pairs seen from one particle i, for the pair terms that have a lane form: T is a
/// vector of lanes (lanes::Native), one pair per lane, with the members of Pair that those
/// terms read. A pair term written on `PairT` with lanes::dot and lanes::select (no branch on a
/// pair's values) serves both (viscosity::Artificial, diffusion::DeltaSph).
template <int Dim, class Scalar, class T>
struct LanePair {
  using vector_type = lanes::Vector<Dim, T>;
  vector_type r_ij;
  T r_sq;
  vector_type grad_w;
  vector_type v_ij;
  T rho_i;
  T rho_j;
  T m_j;
  const PairConstants<Dim, Scalar>& constants;
  T inverse_distance_sq_ = T(1) / (r_sq + constants.eta_sq);
  T inverse_density_product_ = T(1) / (rho_i * rho_j);

  [[nodiscard]] T r_dot_grad() const { return lanes::dot(r_ij, grad_w); }
  [[nodiscard]] T inverse_distance_sq() const { return inverse_distance_sq_; }
  [[nodiscard]] T inverse_density_product() const { return inverse_density_product_; }
};

}  // namespace silt
