// SPDX-License-Identifier: MIT
/// @file
/// Neighbour list with a skin (Verlet 1967), filled from a cell list.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <silt/neighbour/cell_list.hpp>
#include <silt/neighbour/detail/scan.hpp>
#include <span>
#include <stdexcept>
#include <vector>

namespace silt::neighbour {

namespace detail {
/// The largest |displacement(x_i, anchor_i)|^2 over the particles: how far the furthest has
/// moved from where it was at a fill or sort.
template <class VecT, class Displacement>
[[nodiscard]] typename VecT::Scalar largest_move_sq(std::span<const VecT> x,
                                                    std::span<const VecT> anchor,
                                                    const Displacement& displacement) {
  using Scalar = typename VecT::Scalar;
  return parallel::reduce(
      static_cast<std::int64_t>(x.size()), Scalar(0),
      [&](std::int64_t i, Scalar& max) {
        max = std::max(max, VecT(displacement(x[i], anchor[i])).squaredNorm());
      },
      [](Scalar left, Scalar right) { return std::max(left, right); });
}
}  // namespace detail

/// Each particle's candidates within support_radius + skin, found once by a CellList and then
/// scanned by every pass until a particle has moved more than skin / 2 (Verlet 1967, Phys. Rev.
/// 159, 98; Allen & Tildesley 1987, Computer Simulation of Liquids, sec. 5.3.1). Use:
/// ```cpp
/// list.fill(cells, x, skin);                      // after cells.build(x, order)
/// if (!list.valid(x)) list.fill(cells, x, skin);  // before each pass over moved particles
/// list.for_each_neighbour(i, x, [&](Index j, const Vec<2, double>& r_ij, double r_sq) {});
/// ```
/// While valid(), for_each_neighbour visits exactly the neighbours, in exactly the order, with
/// exactly the r_ij that CellList::for_each_neighbour gives on the cells the list was filled
/// from: the list only spares the passes the candidates of the adjacent cells that lie far
/// outside the support (most of them). The skin changes no result, only how often the list is
/// refilled.
template <int Dim, class Scalar>
requires SupportedDim<Dim> && SupportedScalar<Scalar>
class VerletList {
 public:
  using VecT = Vec<Dim, Scalar>;

  /// Fills the list from `cells`, last built on particles in the order of `positions`: the
  /// candidates of each particle within cells.support_radius() + skin (skin >= 0). Each thread
  /// fills the entries of one contiguous slice of particles into a buffer of its own, kept from
  /// fill to fill. Throws std::invalid_argument for 2^31 particles or more.
  void fill(const CellList<Dim, Scalar>& cells, std::span<const VecT> positions, Scalar skin) {
    if (positions.size() >= std::size_t{min_image_bit})
      throw std::invalid_argument("silt::neighbour::VerletList::fill: 2^31 particles or more");
    if (!(skin >= 0)) throw std::invalid_argument("silt::neighbour::VerletList::fill: skin < 0");
    const auto n = static_cast<Index>(positions.size());
    const Scalar radius = cells.support_radius();
    radius_sq_ = radius * radius;
    half_skin_sq_ = Scalar(0.25) * skin * skin;
    const Scalar list_radius_sq = (radius + skin) * (radius + skin);
    periodic_ = cells.config().periodic;
    for (int d = 0; d < Dim; ++d)
      period_[d] = cells.config().domain.upper[d] - cells.config().domain.lower[d];
    anchor_.assign(positions.begin(), positions.end());
    first_.resize(n);
    count_.resize(n);
    later_.resize(n);
    flags_.resize(n);
    const int threads = parallel::thread_count();
    if (chunks_.size() < static_cast<std::size_t>(threads)) chunks_.resize(threads);
    const VecT* x = positions.data();
    parallel::for_each_share(static_cast<std::int64_t>(n), [&](std::int64_t first_i,
                                                               std::int64_t last_i, int member) {
      const auto t = static_cast<std::uint64_t>(member);
      const auto first = static_cast<Index>(first_i);
      const auto last = static_cast<Index>(last_i);
      std::vector<Index>& chunk = chunks_[t];
      std::size_t used = 0;
      for (Index i = first; i < last; ++i) {
        const std::size_t start = used;
        const auto c = cells.candidate_ranges(i);
        const VecT xi = x[i];
        bool wraps = false;
        // Whether the ranges come in ascending slots, and where the slots above i begin.
        bool ascending = true;
        Index previous_end = 0;
        std::size_t later = std::numeric_limits<std::size_t>::max();
        for (int r = 0; r < c.count; ++r) {
          const detail::CandidateRange& range = c.ranges[r];
          ascending = ascending && range.begin >= previous_end;
          previous_end = range.end;
          if (range.begin > i && later == std::numeric_limits<std::size_t>::max())
            later = used - start;
          const std::size_t needed = used + (range.end - range.begin);
          if (chunk.size() < needed) {  // grow by a quarter: the buffer is kept
            if (chunk.capacity() < needed) chunk.reserve(needed + needed / 4);
            chunk.resize(chunk.capacity());
          }
          const Index flag = range.min_image ? min_image_bit : 0;
          // Branch-free, as in detail::scan_ranges: written always, kept if inside.
          for (Index j = range.begin; j < range.end; ++j) {
            const VecT d = range.min_image ? offset_min_image(xi, x[j]) : VecT(xi - x[j]);
            chunk[used] = j | flag;
            used += static_cast<std::size_t>(d.squaredNorm() < list_radius_sq);
          }
          wraps = wraps || range.min_image;
        }
        first_[i] = (t << offset_bits) | start;
        count_[i] = static_cast<Index>(used - start);
        later_[i] = static_cast<Index>(std::min(later, used - start));
        flags_[i] =
            static_cast<unsigned char>((wraps ? wraps_flag : 0) | (ascending ? 0 : unordered_flag));
      }
    });
  }

  /// Whether every particle still lies within skin / 2 of where it was at the last fill (and
  /// their count is unchanged), so that for_each_neighbour misses no pair within the support.
  [[nodiscard]] bool valid(std::span<const VecT> positions) const {
    if (positions.size() != anchor_.size() || first_.size() != anchor_.size()) return false;
    return detail::largest_move_sq(positions, std::span<const VecT>(anchor_),
                                   [this](const VecT& a, const VecT& b) {
                                     return offset_min_image(a, b);
                                   }) <= half_skin_sq_;
  }

  /// Calls f(j, r_ij, r_sq) for every j != i with r_sq = |r_ij|^2 < support_radius^2, r_ij =
  /// x_i - x_j (minimum image where the cell list used it), in the cell list's order. Const and
  /// thread-safe.
  template <class F>
  SILT_ALWAYS_INLINE void for_each_neighbour(Index i, std::span<const VecT> positions,
                                             F&& f) const {
    scan(i, positions, 0, 0, f);
  }

  /// Calls f(j, r_ij, r_sq) as for_each_neighbour, for the neighbours j > i only: while valid(),
  /// exactly what CellList::for_each_later_neighbour gives on the cells the list was filled from
  /// (the same neighbours in the same order; they lie in i's slab and the next, see
  /// CellList::slab_colour). Const and thread-safe.
  template <class F>
  SILT_ALWAYS_INLINE void for_each_later_neighbour(Index i, std::span<const VecT> positions,
                                                   F&& f) const {
    // Where the entries are in ascending slots, the later ones are those from later_[i] on;
    // otherwise (3D, where the cells' rows are not in slot order, or a periodic image) every
    // entry is tested for j > i.
    if (flags_[i] & unordered_flag)
      scan(i, positions, 0, i + 1, f);
    else
      scan(i, positions, later_[i], 0, f);
  }

  /// Entries of the list: the candidate pairs within support_radius + skin, each counted from
  /// both sides.
  [[nodiscard]] std::size_t entry_count() const {
    std::size_t total = 0;
    for (const Index count : count_) total += count;
    return total;
  }

  /// Bytes held by this object, buffers included.
  [[nodiscard]] std::size_t memory_bytes() const {
    std::size_t bytes = sizeof(*this) + chunks_.capacity() * sizeof(chunks_[0]);
    for (const auto& chunk : chunks_) bytes += chunk.capacity() * sizeof(Index);
    return bytes + first_.capacity() * sizeof(std::uint64_t) +
           (count_.capacity() + later_.capacity()) * sizeof(Index) + flags_.capacity() +
           anchor_.capacity() * sizeof(VecT);
  }

 private:
  static constexpr Index min_image_bit = Index{1} << 31;
  static constexpr unsigned char wraps_flag = 1, unordered_flag = 2;
  static constexpr Index index_mask = min_image_bit - 1;
  static constexpr int offset_bits = 40;  // up to 2^40 entries per thread, 2^24 threads
  static constexpr std::uint64_t offset_mask = (std::uint64_t{1} << offset_bits) - 1;

  [[nodiscard]] VecT offset_min_image(const VecT& a, const VecT& b) const {
    return detail::periodic_displacement(a, b, periodic_, period_);
  }

  /// f(j, r_ij, r_sq) for particle i's entries from `skip` on whose j >= j_first.
  template <class F>
  SILT_ALWAYS_INLINE void scan(Index i, std::span<const VecT> positions, Index skip, Index j_first,
                               F& f) const {
    const Index* entries =
        chunks_[first_[i] >> offset_bits].data() + (first_[i] & offset_mask) + skip;
    const Index count = count_[i] - skip;
    if (flags_[i] & wraps_flag)
      detail::scan_list(
          positions[i], positions.data(), entries, count, radius_sq_, index_mask, j_first,
          [this](const VecT& xi, const VecT& xj, Index entry) -> VecT {
            if (entry & min_image_bit) return offset_min_image(xi, xj);
            return xi - xj;
          },
          f);
    else
      detail::scan_list(
          positions[i], positions.data(), entries, count, radius_sq_, index_mask, j_first,
          [](const VecT& xi, const VecT& xj, Index) -> VecT { return xi - xj; }, f);
  }

  Scalar radius_sq_ = 0;
  Scalar half_skin_sq_ = 0;
  std::array<bool, Dim> periodic_{};
  VecT period_ = VecT::Zero();
  /// where particle i's entries begin: chunk first_[i] >> offset_bits, at first_[i] & offset_mask
  std::vector<std::uint64_t> first_;
  std::vector<Index> count_;  ///< particle i's entries: count_[i] from there
  /// the first of particle i's entries with j > i, where its unordered_flag is not set
  std::vector<Index> later_;
  /// wraps_flag: particle i has an entry with min_image_bit; unordered_flag: its entries are
  /// not in ascending slots
  std::vector<unsigned char> flags_;
  std::vector<VecT> anchor_;  ///< positions at the last fill
  /// the entries, candidate slots with min_image_bit set where they need the image: one
  /// buffer per thread, kept from fill to fill
  std::vector<std::vector<Index>> chunks_;
};

}  // namespace silt::neighbour
