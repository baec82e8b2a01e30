// SPDX-License-Identifier: MIT
/// @file
/// The kernel-weighted sums over a boundary particle's fluid neighbours (Adami et al. 2012).
#pragma once

#include <cmath>
#include <silt/core/fields.hpp>
#include <silt/core/hydrostatic.hpp>
#include <silt/core/types.hpp>
#include <span>

namespace silt::boundary {

/// Sums over the fluid neighbours f of boundary particle w (Adami, Hu & Adams 2012, J. Comput.
/// Phys. 231, Eqs. 22 and 27): weight = sum_f W_wf, velocity = sum_f v_f W_wf and, if
/// WithPressure, pressure = sum_f (p_f + rho_f g . r_wf) W_wf (accumulated in double), so that
/// velocity / weight is the fluid's velocity seen by the wall and pressure / weight the fluid's
/// pressure extrapolated to it.
template <int Dim, class Scalar, bool WithPressure>
struct WallSums {
  Scalar weight = 0;
  Vec<Dim, Scalar> velocity = Vec<Dim, Scalar>::Zero();
  double pressure = 0;

  /// Adds fluid neighbour f: w = W_wf, r_wf = x_w - x_f.
  void add(Scalar w, const Vec<Dim, Scalar>& v_f, double p_f, double rho_f,
           const Vec<Dim, double>& gravity, const Vec<Dim, Scalar>& r_wf) {
    weight += w;
    velocity += w * v_f;
    if constexpr (WithPressure)
      pressure +=
          static_cast<double>(w) *
          carried_pressure(p_f, rho_f, gravity, Vec<Dim, double>(r_wf.template cast<double>()));
  }
};

/// Sums (WallSums) over the fluid neighbours f of boundary particle w of `system`, with the
/// pressure pressure_of(f) and the density density_of(f) of each (double).
template <class Sums, class System, class PressureOf, class DensityOf>
[[nodiscard]] Sums fluid_neighbour_sums(const System& system, Index w, PressureOf&& pressure_of,
                                        DensityOf&& density_of) {
  using VecType = typename System::VecType;
  using Scalar = typename System::scalar_type;
  const auto& particles = system.particles();
  const auto& x = particles.template get<field::Position>();
  const auto& v = particles.template get<field::Velocity>();
  const auto& kind = particles.template get<field::ParticleKind>();
  const auto& kernel = system.kernel();
  const Vec<System::dimension, double> gravity = system.config().gravity;
  Sums sums;
  system.neighbours().for_each_neighbour(w, std::span<const VecType>(x.data(), x.size()),
                                         [&](Index f, const VecType& r_wf, Scalar r_sq) {
                                           if (kind[f] != field::Kind::fluid) return;
                                           sums.add(kernel.value(std::sqrt(r_sq)), v[f],
                                                    pressure_of(f), density_of(f), gravity, r_wf);
                                         });
  return sums;
}

}  // namespace silt::boundary
