// SPDX-License-Identifier: MIT
/// @file
/// Internals of CellList: the distance test over the candidate ranges of one particle.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/types.hpp>

namespace silt::neighbour::detail {

/// Candidate slots [begin, end); `min_image`: their displacements need the periodic minimum image.
struct CandidateRange {
  Index begin = 0;
  Index end = 0;
  bool min_image = false;
};

/// Calls g(j, r_ij, r_sq) for every candidate j of ranges[0, range_count), in order, with
/// r_sq = |r_ij|^2 < radius_sq, where r_ij = min_image_offset(xi, x[j]) in ranges that ask for
/// it and xi - x[j] elsewhere. A branch-free pass writes each candidate's j and r_ij into a
/// buffer and keeps them only if it is a hit (a branch on r_sq < radius_sq is mispredicted for a
/// good part of the candidates, about two thirds of which miss in a 2D stencil); g then runs over
/// the buffer, r_sq recomputed by the same expression. The buffer spans all the ranges, so that
/// g is inlined at one place only and the caller's sums stay in registers (with one call of g
/// per range they were kept in memory; docs/throughput.md, "Why the code is shaped so").
template <std::size_t MaxRanges, class VecT, class Scalar, class Offset, class G>
SILT_ALWAYS_INLINE void scan_ranges(const VecT& xi, const VecT* x,
                                    const std::array<CandidateRange, MaxRanges>& ranges,
                                    int range_count, Scalar radius_sq,
                                    const Offset& min_image_offset, G& g) {
  constexpr Index capacity = 128;
  std::array<Index, capacity> hit_j;
  std::array<VecT, capacity> hit_r;
  int r = 0;
  Index next = range_count > 0 ? ranges[0].begin : 0;
  while (r < range_count) {
    Index count = 0;
    // Fill the buffer from the ranges left, up to its capacity.
    while (r < range_count && count < capacity) {
      const CandidateRange& range = ranges[r];
      const Index stop = std::min<Index>(range.end, next + (capacity - count));
      auto collect = [&](const auto& offset) {
        for (Index j = next; j < stop; ++j) {
          const VecT d = offset(xi, x[j]);
          const Scalar d_sq = d.squaredNorm();
          hit_j[count] = j;
          hit_r[count] = d;
          count += static_cast<Index>(d_sq < radius_sq);
        }
      };
      if (range.min_image)
        collect(min_image_offset);
      else
        collect([](const VecT& a, const VecT& b) -> VecT { return a - b; });
      next = stop;
      if (next == range.end) {
        ++r;
        if (r < range_count) next = ranges[r].begin;
      }
    }
    for (Index k = 0; k < count; ++k) g(hit_j[k], hit_r[k], hit_r[k].squaredNorm());
  }
}

/// Calls g(j, r_ij, r_sq) for every entry e of entries[0, count), in order, with j = e & mask,
/// j >= j_first, r_ij = offset(xi, x[j], e) and r_sq = |r_ij|^2 < radius_sq: the scan of a
/// neighbour list, buffered as in scan_ranges.
template <class VecT, class Scalar, class Offset, class G>
SILT_ALWAYS_INLINE void scan_list(const VecT& xi, const VecT* x, const Index* entries, Index count,
                                  Scalar radius_sq, Index mask, Index j_first, const Offset& offset,
                                  G& g) {
  constexpr Index capacity = 128;
  std::array<Index, capacity> hit_j;
  std::array<VecT, capacity> hit_r;
  for (Index begin = 0; begin < count; begin += capacity) {
    const Index stop = std::min<Index>(count, begin + capacity);
    Index hits = 0;
    for (Index k = begin; k < stop; ++k) {
      const Index j = entries[k] & mask;
      const VecT d = offset(xi, x[j], entries[k]);
      hit_j[hits] = j;
      hit_r[hits] = d;
      hits += static_cast<Index>(d.squaredNorm() < radius_sq && j >= j_first);
    }
    for (Index k = 0; k < hits; ++k) g(hit_j[k], hit_r[k], hit_r[k].squaredNorm());
  }
}

}  // namespace silt::neighbour::detail
