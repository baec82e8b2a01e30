// SPDX-License-Identifier: MIT
/// @file
/// The solver's neighbour traversal: every pair once, or every particle's neighbours.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <silt/neighbour/cell_list.hpp>
#include <silt/neighbour/permutation.hpp>
#include <silt/neighbour/verlet_list.hpp>
#include <span>
#include <type_traits>
#include <vector>

namespace silt::neighbour {

/// The one seam through which the solver's passes find neighbours. A CellList sorts the
/// particles into cells (sort_particles), at every step without a list. Where WithList, a
/// VerletList filled from the cells at the sort serves every pass until a particle has moved
/// more than half its skin (VerletList), and the cells are at least the support radius plus
/// the skin wide, so that the list holds every pair within that distance. Where the particles
/// also keep field::SortPosition (on one process: detail::Composition::list_kept_between_steps),
/// the solver sorts them again only once one has moved more than a quarter of the skin
/// (sort_if_moved), which leaves a step a quarter of the skin to move in. A pass sees the
/// candidates of the cells as the last sort or fill left them: if within a step a particle
/// moves so far that the list must be refilled (refresh), it is refilled from those cells, and
/// a pair that has come within the support from cells two apart is found from the next sort
/// on (docs/throughput.md counted no such pair in the examples). Two traversals:
/// - for_each_neighbour(i, ...): particle i's neighbours, for passes that gather a sum per
///   particle (thread-safe: call it from a parallel loop over i);
/// - for_each_pair(...): every unordered pair once, threaded here in slab colours so that a
///   pass may add to both particles of a pair (CellList::slab_colour), with each particle's
///   sums in the same order whatever the thread count; from the list where WithList (the same
///   pairs as from the cells, fewer candidates to test).
template <int Dim, class Scalar, bool WithList>
class Neighbours {
 public:
  using VecT = Vec<Dim, Scalar>;
  using Grid = CellList<Dim, Scalar>;

  /// `skin`: the list's skin as a fraction of the support radius (unused without a list);
  /// `rates_carried`: the integrator carries the rates of one step into the next
  /// (integrator::Leapfrog), so that the sort reorders them too (field::kept_between_steps).
  Neighbours(const typename Grid::Config& grid, Scalar skin, bool rates_carried = false)
      : cells_(laid_out(grid, skin)), skin_(skin), rates_carried_(rates_carried) {}

  /// Sorts the particles into cells by their positions: every field kept between steps
  /// (field::kept_between_steps) is reordered, the others resized; then fills the list (where
  /// WithList). Within a cell the particles keep the order they came in, or
  /// with `by_id` go in field::Id order, so that the order depends only on which particles a
  /// cell holds (distributed::Mpi needs this).
  template <class Particles>
  void sort_particles(Particles& particles, bool by_id = false) {
    const auto& x = particles.template get<silt::field::Position>();
    cells_.build(std::span<const VecT>(x.data(), x.size()), order_);
    if (by_id) {
      const auto& id = particles.template get<silt::field::Id>();
      cells_.order_within_cells(order_, [&](Index p) { return id[p]; });
    }
    particles.for_each_field([&](auto tag, auto& column) {
      using Tag = decltype(tag);
      if (std::is_same_v<Tag, silt::field::SortPosition> ||
          !silt::field::kept_between_steps<Tag>(rates_carried_))
        column.resize(order_.size());
      else
        apply_permutation(column, std::span<const Index>(order_), buffer_);
    });
    if constexpr (Particles::template has<silt::field::SortPosition>)
      particles.template get<silt::field::SortPosition>() = x;
    sorted_count_ = x.size();
    ++sorts_;
    fill(std::span<const VecT>(x.data(), x.size()));
  }

  /// sort_particles() calls so far.
  [[nodiscard]] std::size_t sorts() const { return sorts_; }

  /// The sort at the start of a step: sort_particles, unless the particles keep
  /// field::SortPosition (with a list) and every one of them still lies within a quarter of
  /// the skin of where the last sort found it, by plain difference (so that one carried
  /// across a periodic face is sorted again), with their count unchanged. The list is then
  /// still the last sort's, valid while no particle moves more than another quarter of the
  /// skin in the step. Returns whether it sorted.
  template <class Particles>
  bool sort_if_moved(Particles& particles) {
    if constexpr (WithList && Particles::template has<silt::field::SortPosition>) {
      const auto& x = particles.template get<silt::field::Position>();
      const auto& sorted = particles.template get<silt::field::SortPosition>();
      if (x.size() == sorted_count_) {
        const Scalar quarter = Scalar(0.25) * skin_ * cells_.support_radius();
        const Scalar moved_sq =
            detail::largest_move_sq(std::span<const VecT>(x.data(), x.size()),
                                    std::span<const VecT>(sorted.data(), sorted.size()),
                                    [](const VecT& a, const VecT& b) { return VecT(a - b); });
        if (moved_sq <= quarter * quarter) return false;
      }
    }
    sort_particles(particles);
    return true;
  }

  /// After the particles were replaced by a restored state (io::read_checkpoint): where they
  /// keep field::SortPosition and it is in the order a sort leaves, the cells and list of that
  /// sort are rebuilt from it, so that the run goes on as it would have without the restart;
  /// otherwise the particles are sorted.
  template <class Particles>
  void resume(Particles& particles) {
    if constexpr (WithList && Particles::template has<silt::field::SortPosition>) {
      const auto& sorted = particles.template get<silt::field::SortPosition>();
      const std::span<const VecT> at_sort(sorted.data(), sorted.size());
      cells_.build(at_sort, order_);
      bool in_order = true;
      for (std::size_t k = 0; k < order_.size(); ++k) in_order = in_order && order_[k] == k;
      if (in_order) {
        sorted_count_ = sorted.size();
        fill(at_sort);
        return;
      }
    }
    sort_particles(particles);
  }

  /// The last sort's permutation: slot k holds the particle that was at order()[k] before it.
  [[nodiscard]] const std::vector<Index>& order() const { return order_; }

  /// Refills the list if a particle has moved more than half its skin since it was filled:
  /// afterwards every traversal sees exactly the neighbours a scan of the cells would give.
  void refresh(std::span<const VecT> positions) {
    if constexpr (WithList) {
      if (!list_.valid(positions)) fill(positions);
    }
  }

  /// Calls f(j, r_ij, r_sq) for each neighbour j of particle i (see CellList::for_each_neighbour).
  template <class F>
  SILT_ALWAYS_INLINE void for_each_neighbour(Index i, std::span<const VecT> positions,
                                             F&& f) const {
    if constexpr (WithList)
      list_.for_each_neighbour(i, positions, f);
    else
      cells_.for_each_neighbour(i, positions, f);
  }

  /// Calls visit(local, i, later) for every particle i, where later(f) calls f(j, r_ij, r_sq)
  /// for i's neighbours j > i: over all i, each pair once. `local` is the calling thread's Local
  /// (value-initialised); the threads' Locals are merged with combine(a, b) and returned.
  template <class Local, class Visit, class Combine>
  Local for_each_pair(std::span<const VecT> positions, Visit&& visit, Combine&& combine) const {
    const auto slabs = static_cast<std::int64_t>(cells_.slab_count());
    std::vector<Local> locals(static_cast<std::size_t>(parallel::thread_count()), Local{});
    for (int colour = 0; colour < Grid::slab_colours; ++colour)
      parallel::for_each_dynamic(slabs, [&](std::int64_t s, int member) {
        if (cells_.slab_colour(static_cast<Index>(s)) != colour) return;
        // A copy on this member's stack: the pair loop may keep it in registers.
        Local local = locals[static_cast<std::size_t>(member)];
        const Index last = cells_.slab_begin(static_cast<Index>(s + 1));
        for (Index i = cells_.slab_begin(static_cast<Index>(s)); i < last; ++i)
          visit(local, i, [&](auto&& f) SILT_ALWAYS_INLINE_LAMBDA {
            if constexpr (WithList)
              list_.for_each_later_neighbour(i, positions, f);
            else
              cells_.for_each_later_neighbour(i, positions, f);
          });
        locals[static_cast<std::size_t>(member)] = local;
      });
    Local total{};
    for (const Local& local : locals) total = combine(total, local);
    return total;
  }

  /// x mapped into the domain on periodic axes.
  [[nodiscard]] VecT wrap(const VecT& x) const { return cells_.wrap(x); }
  /// The cell grid.
  [[nodiscard]] const Grid& cells() const { return cells_; }
  /// Bytes held by the grid, the list (where WithList) and the sort's buffers.
  [[nodiscard]] std::size_t memory_bytes() const {
    std::size_t bytes = cells_.memory_bytes() + order_.capacity() * sizeof(Index);
    if constexpr (WithList) bytes += list_.memory_bytes();
    return bytes;
  }
  /// Bytes held by the neighbour list (0 without one).
  [[nodiscard]] std::size_t list_bytes() const {
    if constexpr (WithList)
      return list_.memory_bytes();
    else
      return 0;
  }

 private:
  void fill(std::span<const VecT> positions) {
    if constexpr (WithList) list_.fill(cells_, positions, skin_ * cells_.support_radius());
  }

  /// With a list, cells at least the support radius plus the skin wide.
  static typename Grid::Config laid_out(typename Grid::Config grid, Scalar skin) {
    if constexpr (WithList)
      grid.min_cell_width = std::max(grid.min_cell_width, grid.support_radius * (1 + skin));
    return grid;
  }

  struct NoList {};
  Grid cells_;
  Scalar skin_;
  bool rates_carried_;
  [[no_unique_address]] std::conditional_t<WithList, VerletList<Dim, Scalar>, NoList> list_;
  std::vector<Index> order_;
  std::size_t sorted_count_ = 0;  ///< particles at the last sort
  std::size_t sorts_ = 0;
  PermutationBuffer buffer_;
};

}  // namespace silt::neighbour
