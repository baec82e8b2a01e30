// SPDX-License-Identifier: MIT
/// @file
/// Internals of CellList: the distance test over one contiguous range of candidates.
#pragma once

#include <array>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/types.hpp>

namespace silt::neighbour::detail {

/// Calls g(j, r_ij, r_sq) for every j in [begin, end) with r_sq = |r_ij|^2 < radius_sq, where
/// r_ij = offset(xi, x[j]), in increasing j. Works in chunks: a branch-free pass collects the
/// hits (a branch on r_sq < radius_sq is mispredicted for a good part of the candidates, about a
/// third in a 2D stencil), then g runs on each hit with r_ij recomputed by the same expression.
template <class VecT, class Scalar, class Offset, class G>
SILT_ALWAYS_INLINE void scan_range(const VecT& xi, const VecT* x, Index begin, Index end,
                                   Scalar radius_sq, const Offset& offset, G& g) {
  constexpr Index chunk = 64;
  std::array<Index, chunk> hits;
  while (begin < end) {
    const Index stop = end - begin > chunk ? begin + chunk : end;
    Index count = 0;
    for (Index j = begin; j < stop; ++j) {
      hits[count] = j;
      count += static_cast<Index>(offset(xi, x[j]).squaredNorm() < radius_sq);
    }
    for (Index k = 0; k < count; ++k) {
      const VecT r = offset(xi, x[hits[k]]);
      g(hits[k], r, r.squaredNorm());
    }
    begin = stop;
  }
}

}  // namespace silt::neighbour::detail
