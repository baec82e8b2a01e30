// SPDX-License-Identifier: MIT
/// @file
/// The wall pass: each boundary particle's sums over its fluid neighbours, to its boundary policy.
#pragma once

#include <cmath>
#include <cstdint>
#include <silt/core/fields.hpp>
#include <silt/core/types.hpp>
#include <span>

namespace silt::detail {

/// For every boundary particle w: Boundary::WallSums over its fluid neighbours f (W_wf, v_f,
/// p_f, rho_f, g, r_wf), then boundary.finish_wall(w, sums, particles, materials). The policy
/// reads only fluid particles' state and writes only boundary particles', so the particles run
/// in parallel.
template <class System>
void wall_pass(System& system) {
  using Scalar = typename System::scalar_type;
  using VecType = typename System::VecType;
  using Sums = typename System::Boundary::template WallSums<System::dimension, Scalar>;
  auto& particles = system.particles();
  const auto& x = particles.template get<field::Position>();
  const auto& v = particles.template get<field::Velocity>();
  const auto& rho = particles.template get<field::Density>();
  const auto& p = particles.template get<field::Pressure>();
  const auto& kind = particles.template get<field::ParticleKind>();
  const auto& kernel = system.kernel();
  const auto& neighbours = system.neighbours();
  const auto& boundary = system.boundary();
  const auto& materials = system.materials();
  const Vec<System::dimension, double> gravity = system.config().gravity;
  const std::span<const VecType> positions(x.data(), x.size());
  const auto n = static_cast<std::int64_t>(particles.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t jj = 0; jj < n; ++jj) {
    const auto j = static_cast<Index>(jj);
    if (kind[j] == field::Kind::fluid) continue;
    Sums sums;
    neighbours.for_each_neighbour(j, positions, [&](Index f, const VecType& r_jf, Scalar r_sq) {
      if (kind[f] != field::Kind::fluid) return;
      sums.add(kernel.value(std::sqrt(r_sq)), v[f], static_cast<double>(p[f]),
               static_cast<double>(rho[f]), gravity, r_jf);
    });
    boundary.finish_wall(j, sums, particles, materials);
  }
}

}  // namespace silt::detail
