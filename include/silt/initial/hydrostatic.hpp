// SPDX-License-Identifier: MIT
/// @file
/// Initial densities of a fluid at rest: hydrostatic pressure through the equation of state.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <silt/boundary/wall_sums.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/types.hpp>
#include <vector>

namespace silt::initial {

/// Sets every particle's density to hydrostatic equilibrium under a free surface at
/// `surface_elevation` (pressure rho_0 |g| (z_s - z), zero above it), through the equation of
/// state of a single-material system.
template <class System>
void hydrostatic(System& system, double surface_elevation) {
  using Scalar = typename System::scalar_type;
  constexpr int dim = System::dimension;
  auto& particles = system.particles();
  const auto& x = particles.template get<field::Position>();
  auto& rho = particles.template get<field::Density>();
  const auto& eos = system.materials().eos(0);
  const double g = system.config().gravity.norm();
  const Scalar rest_pressure = system.materials().template rest_pressure<Scalar>(0);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double depth = std::max(0.0, surface_elevation - static_cast<double>(x[i][dim - 1]));
    const double p = eos.rest_density() * g * depth;
    rho[i] = eos.template density<Scalar>(static_cast<Scalar>(p) + rest_pressure);
  }
}

/// Sets every fluid particle's density so that its pressure carries the weight of the fluid
/// above it in its vertical column (columns dx wide; each particle stands for dx of height at
/// its material's rest density, the top one for dx/2), and every boundary particle's from its
/// fluid neighbours extrapolated hydrostatically (Adami et al. 2012, boundary::WallSums). For
/// layered fluids at rest, such as a sediment bed under water; the particles must sit on the
/// scene lattice.
template <class System>
void at_rest(System& system) {
  using Scalar = typename System::scalar_type;
  constexpr int dim = System::dimension;
  auto& particles = system.particles();
  const auto& x = particles.template get<field::Position>();
  const auto& kind = particles.template get<field::ParticleKind>();
  auto& rho = particles.template get<field::Density>();
  const auto& materials = system.materials();
  const double dx = system.config().particle_spacing;
  const double g = system.config().gravity.norm();
  const auto rest_density = [&](Index i) {
    return static_cast<double>(
        static_cast<Scalar>(materials.eos(materials.phase_of(i, particles)).rest_density()));
  };
  const auto column = [&](Index i) {
    std::array<long, dim - 1> key{};
    for (int d = 0; d + 1 < dim; ++d) key[d] = std::lround(std::floor(x[i][d] / dx));
    return key;
  };
  std::vector<Index> fluid;
  for (Index i = 0; i < static_cast<Index>(particles.size()); ++i)
    if (kind[i] == field::Kind::fluid) fluid.push_back(i);
  std::sort(fluid.begin(), fluid.end(), [&](Index a, Index b) {
    const auto ka = column(a), kb = column(b);
    return ka != kb ? ka < kb : x[a][dim - 1] > x[b][dim - 1];  // top first in each column
  });
  std::vector<double> gauge(particles.size(), 0.0);  // pressure above the rest pressure, Pa
  double weight = 0;                                 // of the column above, Pa
  for (std::size_t k = 0; k < fluid.size(); ++k) {
    const Index i = fluid[k];
    if (k == 0 || column(fluid[k - 1]) != column(i)) weight = 0;
    const double layer = rest_density(i) * g * dx;
    gauge[i] = weight + 0.5 * layer;
    weight += layer;
  }
  // Boundary particles: the fluid's pressure extrapolated through the wall.
  for (Index j = 0; j < static_cast<Index>(particles.size()); ++j) {
    if (kind[j] == field::Kind::fluid) continue;
    const auto sums = boundary::fluid_neighbour_sums<boundary::WallSums<dim, Scalar, true>>(
        system, j, [&](Index f) { return gauge[f]; }, rest_density);
    gauge[j] = sums.weight > 0 ? std::max(0.0, sums.pressure / sums.weight) : 0.0;
  }
  for (Index i = 0; i < static_cast<Index>(particles.size()); ++i) {
    const std::uint8_t phase = materials.phase_of(i, particles);
    const auto& state = materials.eos(phase);
    const Scalar rest_pressure = materials.template rest_pressure<Scalar>(phase);
    rho[i] = state.template density<Scalar>(static_cast<Scalar>(gauge[i]) + rest_pressure);
  }
}

}  // namespace silt::initial
