// SPDX-License-Identifier: MIT
/// @file
/// The stable time step of weakly compressible SPH (Monaghan & Kos 1999, as in SPHysics).
#pragma once

#include <algorithm>
#include <cmath>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/lanes.hpp>
#include <silt/core/types.hpp>

namespace silt::time_step {

/// The force bound sqrt(h / |a_i|) of a particle of acceleration |a_i| > 0 (Monaghan & Kos 1999,
/// J. Waterw. Port Coast. Ocean Eng. 125; NOTES.md).
template <class Scalar>
[[nodiscard]] Scalar force_bound(Scalar h, Scalar acceleration_norm) {
  return std::sqrt(h / acceleration_norm);
}

/// |mu_ij| = h |v_ij . r_ij| / (r_ij^2 + eta^2) of one pair, from 1 / (r^2 + eta^2): the
/// viscous-acoustic bound below takes its largest value over i's neighbours.
/// For one pair, or for lanes of pairs (T a vector of lanes, VecT a lanes::Vector).
template <class Scalar, class VecT, class T>
[[nodiscard]] SILT_ALWAYS_INLINE T pair_mu(Scalar h, const VecT& v_ij, const VecT& r_ij,
                                           T inverse_distance_sq) {
  return lanes::abs(T(h * lanes::dot(v_ij, r_ij) * inverse_distance_sq));
}

/// The viscous-acoustic bound h / (c_0 + max_j |mu_ij|) (Monaghan & Kos 1999). It falls with
/// max_j |mu_ij|, so its minimum over the particles is the bound of the largest |mu_ij| of all.
template <class Scalar>
[[nodiscard]] Scalar acoustic_bound(Scalar h, Scalar sound_speed, Scalar max_mu) {
  return h / (sound_speed + max_mu);
}

/// The explicit viscous bound 0.125 h^2 / nu_max (NOTES.md), nu_max > 0 the largest kinematic
/// viscosity, m^2/s.
template <class Scalar>
[[nodiscard]] Scalar viscous_bound(Scalar h, double nu_max) {
  return static_cast<Scalar>(0.125 * static_cast<double>(h * h) / nu_max);
}

}  // namespace silt::time_step
