// SPDX-License-Identifier: MIT
/// @file
/// Uniform-grid cell list for fixed-radius neighbour search (Hockney & Eastwood 1988, Computer
/// Simulation Using Particles, sec. 8-4; for SPH: Monaghan 2005, Rep. Prog. Phys. 68, 1703).
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/types.hpp>
#include <silt/neighbour/detail/axis_stencil.hpp>
#include <silt/neighbour/detail/scan.hpp>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace silt::neighbour {

/// Cell list over a box, cells at least one support radius wide. Use:
/// ```cpp
/// CellList<2, double> cells({domain, support_radius, {true, false}});
/// cells.build(x, order);                    // counting sort into cells
/// apply_permutation(x, order, buffer);      // ... and to every other particle field
/// parallel::for_each(n, [&](std::int64_t i) {  // silt/core/parallel.hpp
///   cells.for_each_neighbour(i, x, [&](Index j, const Vec<2, double>& r_ij, double r_sq) {});
/// });
/// ```
template <int Dim, class Scalar>
requires SupportedDim<Dim> && SupportedScalar<Scalar>
class CellList {
 public:
  using VecT = Vec<Dim, Scalar>;

  /// Grid parameters.
  struct Config {
    Box<Dim, Scalar> domain;           ///< grid extent; on periodic axes exactly the period
    Scalar support_radius{};           ///< kernel support radius (cells are at least this wide)
    std::array<bool, Dim> periodic{};  ///< periodic along each axis
    /// Cells are at least this wide too (0: the support radius alone). A neighbour list with a
    /// skin asks for support_radius + skin, so that every pair it holds is in adjacent cells.
    Scalar min_cell_width{};
  };

  /// Most cells a grid may have (the cell starts take 4 bytes each).
  static constexpr std::size_t max_cell_count = std::size_t{1} << 30;

  /// Validates `config` (throws std::invalid_argument) and lays out the grid: per axis
  /// n = max(1, floor(L / w)) cells of width L / n, w = max(support_radius, min_cell_width).
  explicit CellList(const Config& config) : config_(config) {
    const Scalar r = config.support_radius;
    if (!(std::isfinite(r) && r > 0)) fail("support_radius", r, "must be finite and > 0");
    if (!(std::isfinite(config.min_cell_width) && config.min_cell_width >= 0))
      fail("min_cell_width", config.min_cell_width, "must be finite and >= 0");
    radius_sq_ = r * r;
    const Scalar width = std::max(r, config.min_cell_width);
    std::size_t total = 1;
    for (int d = 0; d < Dim; ++d) {
      const Scalar lo = config.domain.lower[d];
      const Scalar hi = config.domain.upper[d];
      if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo))
        fail("domain.upper[" + std::to_string(d) + "] - domain.lower[" + std::to_string(d) + "]",
             hi - lo, "must be finite and > 0");
      period_[d] = hi - lo;
      const Scalar ratio = std::floor(period_[d] / width);
      if (!(ratio <= Scalar(max_cell_count) / Scalar(total)))
        fail("support_radius", width, "is too small for the domain: more than 2^30 cells");
      counts_[d] = ratio < 1 ? Index{1} : static_cast<Index>(ratio);
      total *= counts_[d];
      inv_cell_width_[d] = Scalar(counts_[d]) / period_[d];
    }
    cell_start_.assign(total + 1, 0);
  }

  /// Bins `positions` into cells by a counting sort (O(N + cells); Knuth 1998, TAOCP vol. 3,
  /// 5.2). order[k] = index in `positions` of the particle for slot k: cells contiguous, in
  /// row-major order (x fastest), stable within a cell. No allocation when N does not grow.
  void build(std::span<const VecT> positions, std::vector<Index>& order) {
    if (positions.size() >= std::numeric_limits<Index>::max())
      throw std::invalid_argument("silt::neighbour::CellList::build: more than 2^32-2 particles");
    const auto n = static_cast<Index>(positions.size());
    const std::size_t ncells = cell_count();
    keys_.resize(n);
    sorted_cell_.resize(n);
    order.resize(n);
    std::fill(cell_start_.begin(), cell_start_.end(), Index{0});
    bool outside = false;
    for (Index p = 0; p < n; ++p) {
      Index key = 0;
      for (int d = Dim - 1; d >= 0; --d)
        key = key * counts_[d] + binned_coordinate(d, positions[p][d], outside);
      keys_[p] = key;
      ++cell_start_[key];
    }
    any_outside_ = outside;
    // Inclusive prefix sum: cell_start_[c] = end of cell c. Scattering from the back turns it
    // into the start of cell c and keeps equal keys in input order.
    for (std::size_t c = 1; c < ncells; ++c) cell_start_[c] += cell_start_[c - 1];
    cell_start_[ncells] = n;
    for (Index p = n; p-- > 0;) {
      const Index slot = --cell_start_[keys_[p]];
      order[slot] = p;
      sorted_cell_[slot] = keys_[p];
    }
  }

  /// Reorders each cell's slots of the last build's `order` by key(order[k]) ascending (keys
  /// distinct): the order within a cell then depends only on the cell's particles, not on the
  /// order they came in. An insertion sort: linear where the slots are nearly sorted already.
  template <class Key>
  void order_within_cells(std::vector<Index>& order, Key&& key) const {
    for (std::size_t c = 0; c < cell_count(); ++c) {
      for (Index k = cell_start_[c] + 1; k < cell_start_[c + 1]; ++k) {
        const Index moving = order[k];
        const auto moving_key = key(moving);
        Index slot = k;
        for (; slot > cell_start_[c] && key(order[slot - 1]) > moving_key; --slot)
          order[slot] = order[slot - 1];
        order[slot] = moving;
      }
    }
  }

  /// The cell coordinates of x, as build() bins it.
  [[nodiscard]] std::array<Index, Dim> cell_of(const VecT& x) const {
    std::array<Index, Dim> cell{};
    bool outside = false;
    for (int d = 0; d < Dim; ++d) cell[d] = binned_coordinate(d, x[d], outside);
    return cell;
  }

  /// Calls f(j, r_ij, r_sq) for every j != i with r_sq = |r_ij|^2 < support_radius^2, where
  /// r_ij = x_i - x_j (minimum image on periodic axes). `positions` are the sorted positions the
  /// last build saw. Const and thread-safe; visits neighbours in a fixed order.
  template <class F>
  SILT_ALWAYS_INLINE void for_each_neighbour(Index i, std::span<const VecT> positions,
                                             F&& f) const {
    visit(i, positions, 0, f);
  }

  /// Calls f(j, r_ij, r_sq) as for_each_neighbour, for the neighbours j > i only: over all i,
  /// each unordered pair once. They lie in i's slab and the next (see slab_colour).
  template <class F>
  SILT_ALWAYS_INLINE void for_each_later_neighbour(Index i, std::span<const VecT> positions,
                                                   F&& f) const {
    visit(i, positions, i + 1, f);
  }

  /// Calls f(i, j, r_ij, r_sq) once for every unordered pair i < j within the support radius.
  template <class F>
  void for_each_pair(std::span<const VecT> positions, F&& f) const {
    const auto n = static_cast<Index>(positions.size());
    for (Index i = 0; i < n; ++i) {
      auto g = [&](Index j, const VecT& r, Scalar r_sq) { f(i, j, r, r_sq); };
      for_each_later_neighbour(i, positions, g);
    }
  }

  /// Slabs: the cells that share their coordinate along the last axis (rows of cells in 2D,
  /// planes in 3D). Slab s holds the sorted slots [slab_begin(s), slab_begin(s + 1)).
  [[nodiscard]] Index slab_count() const { return counts_[Dim - 1]; }
  [[nodiscard]] Index slab_begin(Index s) const {
    assert(s <= slab_count());
    return cell_start_[s * (static_cast<Index>(cell_count()) / slab_count())];
  }
  /// Colours of slab_colour.
  static constexpr int slab_colours = 3;
  /// Colour 0, 1 or 2 of slab s. for_each_later_neighbour reaches from a particle of slab s
  /// only slabs s and s + 1, and from slab 0 of a periodic last axis also the last slab; that
  /// slab 0 has colour 2 to itself, the others alternate 0, 1. So the particles reached from two
  /// slabs of one colour are disjoint: a pass that adds to both particles of each pair may run
  /// one colour's slabs in parallel, colour after colour, and its sums do not depend on which
  /// thread ran which slab.
  [[nodiscard]] int slab_colour(Index s) const {
    if (s == 0 && config_.periodic[Dim - 1]) return 2;
    return static_cast<int>(s % 2);
  }

  /// a - b, each periodic component reduced to its minimum image.
  [[nodiscard]] VecT displacement(const VecT& a, const VecT& b) const {
    return detail::periodic_displacement(a, b, config_.periodic, period_);
  }

  /// Most candidate ranges one particle has: per row of cells two runs, one of them split
  /// around the particle itself.
  static constexpr int max_candidate_ranges = 4 * (Dim == 2 ? 3 : 9);
  /// The candidate slots of one particle (see candidate_ranges).
  struct CandidateRanges {
    std::array<detail::CandidateRange, max_candidate_ranges> ranges;
    int count = 0;
  };

  /// The slots j >= j_first, j != i, in the cells around sorted particle i's cell (its own and
  /// the adjacent ones, as the last build placed them), in a fixed order: cells by y, then z
  /// (3D), then x, each ascending (wrapped cells after the others along their axis), slots
  /// ascending within each range; so in 2D, where no cell wraps, ascending slots. A range's
  /// `min_image` says its displacements need the periodic minimum image.
  [[nodiscard]] SILT_ALWAYS_INLINE CandidateRanges candidate_ranges(Index i,
                                                                    Index j_first = 0) const {
    assert(i < sorted_cell_.size());
    return ranges_around(sorted_cell_[i], i, j_first);
  }

  /// The slots of the cells around cell c (row-major, x fastest) and of c itself, as
  /// candidate_ranges gives them for a particle of c but with no slot left out: one range per
  /// run of adjacent cells along x, so that a pass gathering for every particle of c (the
  /// particle's own slot contributing nothing) reads the same candidates.
  [[nodiscard]] SILT_ALWAYS_INLINE CandidateRanges cell_ranges(std::size_t c) const {
    assert(c < cell_count());
    return ranges_around(static_cast<Index>(c), no_slot, 0);
  }

  /// x mapped into [lower, upper) on periodic axes; other axes unchanged.
  [[nodiscard]] VecT wrap(const VecT& x) const {
    VecT y = x;
    for (int d = 0; d < Dim; ++d)
      if (config_.periodic[d])
        y[d] = detail::wrap_coordinate(x[d], config_.domain.lower[d], period_[d]);
    return y;
  }

  /// The sorted slots [first, second) of cell c (row-major, x fastest), as the last build
  /// placed them.
  [[nodiscard]] std::pair<Index, Index> cell_slots(std::size_t c) const {
    return {cell_start_[c], cell_start_[c + 1]};
  }
  /// Cells in the grid.
  [[nodiscard]] std::size_t cell_count() const { return cell_start_.size() - 1; }
  /// Cells along axis d.
  [[nodiscard]] Index cell_count(int d) const { return counts_[d]; }
  /// The support radius the grid was laid out for.
  [[nodiscard]] Scalar support_radius() const { return config_.support_radius; }
  /// The configuration as given.
  [[nodiscard]] const Config& config() const { return config_; }
  /// Bytes held by this object, buffers included (not `order`, which the caller owns).
  [[nodiscard]] std::size_t memory_bytes() const {
    return sizeof(*this) +
           sizeof(Index) * (cell_start_.capacity() + keys_.capacity() + sorted_cell_.capacity());
  }

 private:
  [[noreturn]] static void fail(const std::string& name, Scalar value, const char* range) {
    std::ostringstream s;
    s.precision(std::numeric_limits<Scalar>::max_digits10);
    s << "silt::neighbour::CellList: " << name << " = " << value << " " << range;
    throw std::invalid_argument(s.str());
  }

  /// The cell coordinate along d of x as build() bins it; sets `outside` where x lies off the
  /// period on a periodic axis (it is wrapped), leaves it otherwise.
  [[nodiscard]] Index binned_coordinate(int d, Scalar x, bool& outside) const {
    const bool out =
        config_.periodic[d] && !(x >= config_.domain.lower[d] && x < config_.domain.upper[d]);
    outside = outside || out;
    return cell_coordinate(d, x, out);
  }

  /// Cell coordinate along d. `outside`: x lies off the period on a periodic axis, so it is
  /// wrapped. Everything else is clamped to the edge cells; NaN goes to cell 0.
  [[nodiscard]] Index cell_coordinate(int d, Scalar x, bool outside) const {
    const Scalar count = Scalar(counts_[d]);
    Scalar s = (x - config_.domain.lower[d]) * inv_cell_width_[d];
    if (outside) s -= count * std::floor(s / count);
    if (!(s >= 0)) s = 0;
    if (s > count - 1) s = count - 1;
    return static_cast<Index>(s);
  }

  /// No slot: nothing left out of ranges_around.
  static constexpr Index no_slot = std::numeric_limits<Index>::max();

  /// The candidate ranges of the cells around `cell`, slots j >= j_first, slot i left out.
  [[nodiscard]] SILT_ALWAYS_INLINE CandidateRanges ranges_around(Index cell, Index i,
                                                                 Index j_first) const {
    std::array<detail::AxisStencil, Dim> stencil;
    for (int d = 0; d < Dim; ++d) {
      stencil[d] = detail::axis_stencil(cell % counts_[d], counts_[d], config_.periodic[d]);
      cell /= counts_[d];
    }
    CandidateRanges c;
    auto add = [&](Index begin, Index end, bool min_image) {
      if (begin < end) c.ranges[c.count++] = {begin, end, min_image};
    };
    // One row of the grid: along x the stencil is one or two contiguous ranges of cells. The
    // full minimum image only where a periodic wrap is involved; the common interior case is a
    // plain subtraction.
    auto add_row = [&](Index row_start, bool row_wraps) {
      for (int k = 0; k < stencil[0].run_count; ++k) {
        const detail::AxisRun& run = stencil[0].runs[k];
        const Index begin = std::max(cell_start_[row_start + run.first], j_first);
        const Index end = cell_start_[row_start + run.last + 1];
        const bool min_image = row_wraps || run.wraps || any_outside_;
        if (begin <= i && i < end) {  // i's own cell: leave i out (no_slot is past every slot)
          add(begin, i, min_image);
          add(i + 1, end, min_image);
        } else {
          add(begin, end, min_image);
        }
      }
    };
    for (int ky = 0; ky < stencil[1].run_count; ++ky) {
      const detail::AxisRun& ry = stencil[1].runs[ky];
      for (Index cy = ry.first; cy <= ry.last; ++cy) {
        if constexpr (Dim == 2) {
          add_row(cy * counts_[0], ry.wraps);
        } else {
          for (int kz = 0; kz < stencil[2].run_count; ++kz) {
            const detail::AxisRun& rz = stencil[2].runs[kz];
            for (Index cz = rz.first; cz <= rz.last; ++cz)
              add_row((cz * counts_[1] + cy) * counts_[0], ry.wraps || rz.wraps);
          }
        }
      }
    }
    return c;
  }

  /// Neighbours j >= j_first of sorted particle i, in the order of candidate_ranges.
  template <class G>
  SILT_ALWAYS_INLINE void visit(Index i, std::span<const VecT> positions, Index j_first,
                                G& g) const {
    assert(positions.size() == sorted_cell_.size() && i < positions.size());
    const CandidateRanges c = candidate_ranges(i, j_first);
    detail::scan_ranges(
        positions[i], positions.data(), c.ranges, c.count, radius_sq_,
        [this](const VecT& a, const VecT& b) { return displacement(a, b); }, g);
  }

  Config config_;
  Scalar radius_sq_{};
  VecT period_ = VecT::Zero();
  VecT inv_cell_width_ = VecT::Zero();
  std::array<Index, Dim> counts_{};
  bool any_outside_ = false;        ///< some periodic coordinate lay off the period at build
  std::vector<Index> cell_start_;   ///< size cells + 1; cell c holds slots [start[c], start[c+1])
  std::vector<Index> keys_;         ///< build scratch: cell of each unsorted particle
  std::vector<Index> sorted_cell_;  ///< cell of each sorted slot
};

}  // namespace silt::neighbour
