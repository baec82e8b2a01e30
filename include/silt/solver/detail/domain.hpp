// SPDX-License-Identifier: MIT
/// @file
/// The solver's domain: the neighbour grid it spans, and the removal of fluid leaving it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <silt/core/fields.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <silt/neighbour/cell_list.hpp>
#include <silt/scene/scene.hpp>
#include <silt/solver/config.hpp>
#include <vector>

namespace silt::detail {

/// The neighbour grid over SolverConfig::domain or, where it is empty, over the scene's bounds
/// widened by two support radii.
template <class Scalar, int Dim>
[[nodiscard]] typename neighbour::CellList<Dim, Scalar>::Config solver_grid(
    const SolverConfig<Dim>& config, const Scene<Dim>& scene, double support_in_h) {
  const double support = support_in_h * config.smoothing_ratio * config.particle_spacing;
  Box<Dim, double> domain = config.domain;
  if (!((domain.upper - domain.lower).array() > 0).all()) {
    domain = scene.bounds();
    domain.lower.array() -= 2 * support;
    domain.upper.array() += 2 * support;
  }
  typename neighbour::CellList<Dim, Scalar>::Config grid;
  grid.domain = {domain.lower.template cast<Scalar>(), domain.upper.template cast<Scalar>()};
  grid.support_radius = static_cast<Scalar>(support);
  grid.periodic = config.periodic;
  return grid;
}

/// The end of every integrator stage: positions wrapped into the domain on periodic axes, and
/// the boundary policy's density correction (where it has one) of every boundary particle.
template <class Particles, class Neighbours, class Boundary, int Dim, class Scalar>
void end_stage(Particles& particles, const Neighbours& neighbours, const Boundary& boundary,
               const SolverConfig<Dim>& config, Scalar rest_density) {
  auto& x = particles.template get<field::Position>();
  auto& rho = particles.template get<field::Density>();
  const auto& kind = particles.template get<field::ParticleKind>();
  const auto n = static_cast<std::int64_t>(particles.size());
  const bool any_periodic =
      std::any_of(config.periodic.begin(), config.periodic.end(), [](bool p) { return p; });
  parallel::for_each(n, [&](std::int64_t i) {
    if (any_periodic) x[i] = neighbours.wrap(x[i]);
    if constexpr (requires { boundary.correct_density(rest_density, rest_density); }) {
      if (kind[i] == field::Kind::boundary) rho[i] = boundary.correct_density(rho[i], rest_density);
    }
  });
}

/// Removes the fluid particles beyond an open face of `domain` (SolverConfig::open_lower,
/// open_upper); returns how many.
template <class Particles, int Dim, class Scalar>
std::size_t remove_outflow(Particles& particles, const Box<Dim, Scalar>& domain,
                           const SolverConfig<Dim>& config) {
  const auto& x = particles.template get<field::Position>();
  const auto& kind = particles.template get<field::ParticleKind>();
  std::vector<unsigned char> keep(particles.size(), 1);
  bool any = false;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (kind[i] != field::Kind::fluid) continue;
    for (int d = 0; d < Dim; ++d) {
      if ((config.open_lower[d] && x[i][d] < domain.lower[d]) ||
          (config.open_upper[d] && x[i][d] > domain.upper[d])) {
        keep[i] = 0;
        any = true;
      }
    }
  }
  return any ? particles.keep_only(keep) : 0;
}

}  // namespace silt::detail
