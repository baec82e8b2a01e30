// SPDX-License-Identifier: MIT
/// @file
/// Internals of CellList: periodic images and the per-axis stencil of adjacent cells.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <silt/core/types.hpp>

namespace silt::neighbour::detail {

/// d reduced to its nearest periodic image, |result| <= period / 2 (Allen & Tildesley 1987,
/// Computer Simulation of Liquids, sec. 1.5.2). The one formula CellList and the oracle share.
template <class Scalar>
[[nodiscard]] inline Scalar minimum_image(Scalar d, Scalar period) {
  return d - period * std::round(d / period);
}

/// a - b with each component along a periodic axis reduced to its minimum image.
template <class VecT, std::size_t Dim>
[[nodiscard]] inline VecT periodic_displacement(const VecT& a, const VecT& b,
                                                const std::array<bool, Dim>& periodic,
                                                const VecT& period) {
  VecT r = a - b;
  for (std::size_t d = 0; d < Dim; ++d)
    if (periodic[d]) r[d] = minimum_image(r[d], period[d]);
  return r;
}

/// x mapped into [lower, lower + period).
template <class Scalar>
[[nodiscard]] inline Scalar wrap_coordinate(Scalar x, Scalar lower, Scalar period) {
  const Scalar t = x - lower;
  const Scalar y = lower + (t - period * std::floor(t / period));
  if (y < lower || y >= lower + period) return lower;  // rounding at the ends of the period
  return y;
}

/// A run of cells [first, last] along one axis; `wraps` when reaching it crosses the period (or
/// the period holds fewer than 3 cells), so that displacements need the minimum image.
struct AxisRun {
  Index first = 0;
  Index last = 0;
  bool wraps = false;
};

/// The distinct cells among cell-1, cell, cell+1 along one axis, as at most two contiguous runs.
/// Each cell appears once, also when a periodic axis has only 1 or 2 cells.
struct AxisStencil {
  std::array<AxisRun, 2> runs{};
  int run_count = 0;
};

/// Stencil of cell `cell` on an axis of `count` cells.
[[nodiscard]] inline AxisStencil axis_stencil(Index cell, Index count, bool periodic) {
  AxisStencil s;
  if (!periodic) {
    s.runs[0] = {cell == 0 ? 0 : cell - 1, std::min<Index>(cell + 1, count - 1), false};
    s.run_count = 1;
  } else if (count < 3) {  // the cells left and right are the same cell, or this one
    s.runs[0] = {0, count - 1, true};
    s.run_count = 1;
  } else if (cell == 0) {
    s.runs[0] = {0, 1, false};
    s.runs[1] = {count - 1, count - 1, true};
    s.run_count = 2;
  } else if (cell == count - 1) {
    s.runs[0] = {count - 2, count - 1, false};
    s.runs[1] = {0, 0, true};
    s.run_count = 2;
  } else {
    s.runs[0] = {cell - 1, cell + 1, false};
    s.run_count = 1;
  }
  return s;
}

}  // namespace silt::neighbour::detail
