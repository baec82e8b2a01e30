// SPDX-License-Identifier: MIT
/// @file
/// A wave gauge: the height of the water surface on a vertical line, from the particles.
#pragma once

#include <cmath>
#include <cstddef>
#include <ranges>
#include <silt/analysis/profiles.hpp>
#include <silt/core/validate.hpp>
#include <vector>

namespace silt::analysis {

/// The kernel sum of the selected particles' volumes, C(z) = sum_j (m_j / rho_j) W(|x - x_j|),
/// on the vertical line through `station` (its last coordinate is ignored) at z = top, top - dz,
/// top - 2 dz, ... down to 0: the samples water_height reads. Sums of particles held apart
/// (a distributed run's processes) add up to the sums of them all.
template <VectorArray Positions, ScalarArray Masses, ScalarArray Densities, class Kernel,
          class Select>
[[nodiscard]] std::vector<double> water_column_sums(
    const Positions& x, const Masses& m, const Densities& rho, Select select, const Kernel& kernel,
    const std::ranges::range_value_t<Positions>& station, double top, double dz) {
  constexpr int dim = dimension_of<Positions>;
  require_positive("dz", dz);
  require_non_negative("top", top);
  const double support = static_cast<double>(kernel.support_radius());
  // The particles within the support of some point of the line.
  std::vector<std::size_t> near;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (!select(j)) continue;
    double horizontal_sq = 0;
    for (int d = 0; d + 1 < dim; ++d) {
      const double offset = static_cast<double>(x[j][d]) - static_cast<double>(station[d]);
      horizontal_sq += offset * offset;
    }
    if (horizontal_sq < support * support) near.push_back(j);
  }
  const auto kernel_sum = [&](double z) {
    double sum = 0;
    for (const std::size_t j : near) {
      double r_sq = 0;
      for (int d = 0; d < dim; ++d) {
        const double point = d + 1 < dim ? static_cast<double>(station[d]) : z;
        const double offset = point - static_cast<double>(x[j][d]);
        r_sq += offset * offset;
      }
      if (r_sq < support * support)
        sum += static_cast<double>(m[j]) / static_cast<double>(rho[j]) *
               static_cast<double>(
                   kernel.value(static_cast<decltype(kernel.support_radius())>(std::sqrt(r_sq))));
    }
    return sum;
  };
  std::vector<double> sums{kernel_sum(top)};
  for (double z = top - dz; z >= 0; z -= dz) sums.push_back(kernel_sum(z));
  return sums;
}

/// The highest z of water_column_sums' samples `sums` (from `top` down by `dz`) at which C is
/// 1/2, interpolated linearly where C first reaches 1/2; 0 where it stays below.
[[nodiscard]] inline double water_height_from(const std::vector<double>& sums, double top,
                                              double dz) {
  if (sums.empty() || sums[0] >= 0.5) return top;
  double above = sums[0];
  double z = top - dz;
  for (std::size_t k = 1; k < sums.size(); ++k, z -= dz) {
    if (sums[k] >= 0.5) return z + dz * (sums[k] - 0.5) / (sums[k] - above);  // C = 1/2
    above = sums[k];
  }
  return 0;
}

/// The water height on the vertical line through `station` (its last coordinate is ignored):
/// the highest z in [0, top] at which the kernel sum of the selected particles' volumes,
/// C(z) = sum_j (m_j / rho_j) W(|x - x_j|), is 1/2, or 0 where C stays below 1/2. C is about 1
/// inside the water and falls to 1/2 at its free surface, where half the kernel's support is
/// empty; a single drop above the surface stays below 1/2 and is not counted. C is sampled on a
/// grid of step dz counted down from `top` and interpolated linearly where it first reaches 1/2.
/// Heights are on the last axis, from z = 0. `kernel` is the solver's (value(r) and
/// support_radius()); dz > 0 and top >= 0.
template <VectorArray Positions, ScalarArray Masses, ScalarArray Densities, class Kernel,
          class Select>
[[nodiscard]] double water_height(const Positions& x, const Masses& m, const Densities& rho,
                                  Select select, const Kernel& kernel,
                                  const std::ranges::range_value_t<Positions>& station, double top,
                                  double dz) {
  return water_height_from(water_column_sums(x, m, rho, select, kernel, station, top, dz), top, dz);
}

}  // namespace silt::analysis
