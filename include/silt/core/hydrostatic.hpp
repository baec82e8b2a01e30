// SPDX-License-Identifier: MIT
/// @file
/// A pressure carried hydrostatically from one particle to another (Adami et al. 2012).
#pragma once

#include <silt/core/types.hpp>

namespace silt {

/// The pressure p_j + rho_j g . r_ij of particle j carried hydrostatically to x_i, r_ij =
/// x_i - x_j (Adami, Hu & Adams 2012, J. Comput. Phys. 231, Eq. 27 for a wall at rest): what the
/// wall extrapolation (boundary::Extrapolated), the initial state at rest and the averaged
/// rheology pressure (viscosity::Rheological) sum.
template <int Dim, class T>
[[nodiscard]] T carried_pressure(T p_j, T rho_j, const Vec<Dim, T>& gravity,
                                 const Vec<Dim, T>& r_ij) {
  return p_j + rho_j * gravity.dot(r_ij);
}

}  // namespace silt
