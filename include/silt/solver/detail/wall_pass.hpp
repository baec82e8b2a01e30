// SPDX-License-Identifier: MIT
/// @file
/// The wall pass: each boundary particle's sums over its fluid neighbours, to its boundary policy.
#pragma once

#include <cstdint>
#include <silt/boundary/wall_sums.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>

namespace silt::detail {

/// For every boundary particle w: Boundary::WallSums over its fluid neighbours f (W_wf, v_f,
/// p_f, rho_f, g, r_wf), then boundary.finish_wall(w, sums, particles, materials). The policy
/// reads only fluid particles' state and writes only boundary particles', so the particles run
/// in parallel.
template <class System>
void wall_pass(System& system) {
  using Sums =
      typename System::Boundary::template WallSums<System::dimension, typename System::scalar_type>;
  auto& particles = system.particles();
  const auto& rho = particles.template get<field::Density>();
  const auto& p = particles.template get<field::Pressure>();
  const auto& kind = particles.template get<field::ParticleKind>();
  const auto& boundary = system.boundary();
  const auto& materials = system.materials();
  const auto n = static_cast<std::int64_t>(particles.size());
  parallel::for_each(n, [&](std::int64_t jj) {
    const auto j = static_cast<Index>(jj);
    if (kind[j] == field::Kind::fluid) return;
    const auto sums = boundary::fluid_neighbour_sums<Sums>(
        system, j, [&](Index f) { return static_cast<double>(p[f]); },
        [&](Index f) { return static_cast<double>(rho[f]); });
    boundary.finish_wall(j, sums, particles, materials);
  });
}

}  // namespace silt::detail
