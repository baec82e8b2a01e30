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
  double above = kernel_sum(top);
  if (above >= 0.5) return top;
  for (double z = top - dz; z >= 0; z -= dz) {
    const double sum = kernel_sum(z);
    if (sum >= 0.5) return z + dz * (sum - 0.5) / (sum - above);  // C = 1/2, linearly
    above = sum;
  }
  return 0;
}

}  // namespace silt::analysis
