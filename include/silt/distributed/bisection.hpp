// SPDX-License-Identifier: MIT
/// @file
/// Recursive coordinate bisection of a cell grid on particle counts (Berger & Bokhari 1987,
/// IEEE Trans. Computers C-36, 570), one box of whole cells per process.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <silt/core/types.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace silt::distributed {

/// A box of whole cells: cells [lower[d], upper[d]) along each of the first Dim axes.
template <int Dim>
struct CellBox {
  std::array<Index, Dim> lower{};
  std::array<Index, Dim> upper{};

  [[nodiscard]] bool contains(const std::array<Index, Dim>& cell) const {
    for (int d = 0; d < Dim; ++d)
      if (cell[d] < lower[d] || cell[d] >= upper[d]) return false;
    return true;
  }
  /// Whether `cell` lies in this box widened by one cell on every side (across the period
  /// where `periodic`; `counts` are the grid's cells per axis): the cells whose particles
  /// can be neighbours of the box's particles, the cells being a support radius wide.
  [[nodiscard]] bool touches(const std::array<Index, Dim>& cell,
                             const std::array<Index, Dim>& counts,
                             const std::array<bool, Dim>& periodic) const {
    for (int d = 0; d < Dim; ++d) {
      const std::int64_t c = cell[d];
      const std::int64_t lo = std::int64_t{lower[d]} - 1;
      const std::int64_t hi = upper[d];  // inclusive: one past the last cell
      bool near = c >= lo && c <= hi;
      if (!near && periodic[d]) {
        const std::int64_t n = counts[d];
        near = (c + n >= lo && c + n <= hi) || (c - n >= lo && c - n <= hi);
      }
      if (!near) return false;
    }
    return true;
  }
  [[nodiscard]] std::int64_t extent(int d) const {
    return std::int64_t{upper[d]} - std::int64_t{lower[d]};
  }
};

/// Splits `grid` into `parts` boxes, box k for process k: each cut halves the box's processes
/// (the lower half gets parts / 2) along the box's longest axis in cells, at the plane of cells
/// whose weight of particles below it is nearest that share. `plane_counts(box, axis)` returns
/// the particles' weight in each plane of cells of `box` across `axis` (box.extent(axis)
/// entries); every
/// process must get the same answers, so the boxes agree. Throws std::invalid_argument when a
/// box of more than one process is a single cell.
template <int Dim, class PlaneCounts>
[[nodiscard]] std::vector<CellBox<Dim>> bisect(const CellBox<Dim>& grid, int parts,
                                               PlaneCounts&& plane_counts) {
  if (parts < 1)
    throw std::invalid_argument("silt::distributed::bisect: parts = " + std::to_string(parts) +
                                " must be >= 1");
  std::vector<CellBox<Dim>> boxes(static_cast<std::size_t>(parts));
  const auto split = [&](const auto& self, const CellBox<Dim>& box, int first, int count) -> void {
    if (count == 1) {
      boxes[static_cast<std::size_t>(first)] = box;
      return;
    }
    int axis = 0;
    for (int d = 1; d < Dim; ++d)
      if (box.extent(d) > box.extent(axis)) axis = d;
    if (box.extent(axis) < 2)
      throw std::invalid_argument(
          "silt::distributed::bisect: more processes than cells of the neighbour grid (" +
          std::to_string(count) + " processes for one cell); use fewer processes or a finer grid");
    const int lower_count = count / 2;
    const std::vector<double> planes = plane_counts(box, axis);
    double total = 0;
    for (const double n : planes) total += n;
    // Planes below the cut: 1 .. extent - 1; the cut whose lower count is nearest the share.
    const double share = total * lower_count / count;
    std::int64_t best = 1;
    double best_gap = -1;
    double below = 0;
    for (std::int64_t k = 1; k < box.extent(axis); ++k) {
      below += planes[static_cast<std::size_t>(k - 1)];
      const double gap = std::abs(below - share);
      if (best_gap < 0 || gap < best_gap) {
        best = k;
        best_gap = gap;
      }
    }
    CellBox<Dim> low = box;
    CellBox<Dim> high = box;
    low.upper[axis] = static_cast<Index>(box.lower[axis] + best);
    high.lower[axis] = low.upper[axis];
    self(self, low, first, lower_count);
    self(self, high, first + lower_count, count - lower_count);
  };
  split(split, grid, 0, parts);
  return boxes;
}

/// The summed weights in each plane of cells of `box` across `axis` of the particles whose
/// cells `cells` lists, particle k weighing weight(k): what bisect asks of one process.
template <int Dim, class Weight>
[[nodiscard]] std::vector<double> plane_counts(const std::vector<std::array<Index, Dim>>& cells,
                                               const CellBox<Dim>& box, int axis, Weight&& weight) {
  std::vector<double> planes(static_cast<std::size_t>(box.extent(axis)), 0.0);
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (box.contains(cells[k])) planes[cells[k][axis] - box.lower[axis]] += weight(k);
  return planes;
}
/// ... every particle weighing 1.
template <int Dim>
[[nodiscard]] std::vector<double> plane_counts(const std::vector<std::array<Index, Dim>>& cells,
                                               const CellBox<Dim>& box, int axis) {
  return plane_counts<Dim>(cells, box, axis, [](std::size_t) { return 1.0; });
}

}  // namespace silt::distributed
