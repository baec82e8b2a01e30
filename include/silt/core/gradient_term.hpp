// SPDX-License-Identifier: MIT
/// @file
/// What a policy's gradient-pass hook sees of one neighbour j of particle i.
#pragma once

#include <silt/core/types.hpp>

namespace silt {

/// Neighbour j of particle i in the gradient pass (the pass that sums the velocity gradient
/// grad u_i = -sum_j V_j (v_i - v_j) (x) grad_i W_ij before the force pass), as handed to the
/// policies that add sums of their own there (the Owen mixture concentration, the averaged
/// rheology pressure, a wall particle's gradient moment). r_ij = x_i - x_j.
template <int Dim, class Scalar, class Kernel>
struct GradientTerm {
  Index i;
  Index j;
  bool fluid_i;
  bool fluid_j;
  const Vec<Dim, Scalar>& r_ij;
  Scalar r;                         ///< |r_ij|, m
  Scalar volume_j;                  ///< V_j = m_j / rho_j, m^Dim
  const Vec<Dim, Scalar>& grad_w;   ///< grad_i W_ij
  const Kernel& kernel;             ///< the bound kernel
  const Vec<Dim, Scalar>& gravity;  ///< m/s^2

  /// W_ij.
  [[nodiscard]] Scalar w() const { return kernel.value(r); }
};

}  // namespace silt
