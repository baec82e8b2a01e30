// SPDX-License-Identifier: MIT
/// @file
/// The particles shared among MPI processes: one box of cells each, with a halo of the
/// neighbours' particles (domain decomposition with ghost particles, as in GPUSPH and
/// DualSPHysics' multi-node versions; Dominguez et al. 2013, Comput. Phys. Commun. 184, 1848).
#pragma once

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/simulation_error.hpp>
#include <silt/core/types.hpp>
#include <silt/distributed/bisection.hpp>
#include <silt/distributed/communicator.hpp>
#include <silt/distributed/records.hpp>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace silt::distributed {

/// A decomposition policy (decomposition/concept.hpp): `Solver<2, ..., distributed::Mpi>`.
/// Each process of the communicator owns the particles in one box of whole cells of the
/// solver's neighbour grid, from recursive coordinate bisection on particle counts (bisect);
/// every `rebalance_interval` steps the boxes are bisected again if the most loaded process
/// carries more than max_imbalance times the mean load (its measured compute time; rebalance). At
/// every step's start the particles that left a box go to its new owner and each process gathers,
/// as its halo, the particles of the cells next to its box (cells are a support radius wide, so
/// these are all its particles' neighbours); before each pass over the neighbours the halo's copies
/// of every field are refreshed from their owners; after the step the halo is dropped. Each cell's
/// particles are sorted by id, so every particle's sums run in the same order on any number of
/// processes: the state does not depend on it, to the bit. The time step is the least over the
/// processes; the health guard runs on each and its error, the lowest rank's, is thrown on all.
///
/// The implicit viscous stage's conjugate gradient runs on CellRows (sums per cell, the halo's
/// entries of its vectors refreshed), so it is the same to the bit on any number of processes.
///
/// Every process loads the whole scene and keeps it until the solver's first step
/// (Solver::adopt), then only its box: memory for the whole scene once per process at the
/// start. Every process holds the whole cell grid. MPI calls come from the thread that runs
/// the solver (Session: MPI_THREAD_FUNNELED).
class Mpi {
 public:
  using family = silt::family::decomposition;
  static constexpr bool distributed = true;

  /// `max_imbalance` >= 1: the most load a process may carry, as a multiple of the mean,
  /// before the boxes are bisected again; `rebalance_interval` >= 1: steps between the checks.
  explicit Mpi(MPI_Comm communicator = MPI_COMM_WORLD, double max_imbalance = 1.1,
               int rebalance_interval = 20)
      : comm_(communicator),
        max_imbalance_(max_imbalance),
        rebalance_interval_(rebalance_interval) {}

  void validate() const {
    std::ostringstream message;
    if (!(max_imbalance_ >= 1))
      message << "silt::distributed::Mpi: max_imbalance = " << max_imbalance_ << " must be >= 1";
    else if (rebalance_interval_ < 1)
      message << "silt::distributed::Mpi: rebalance_interval = " << rebalance_interval_
              << " must be >= 1";
    else
      return;
    throw std::invalid_argument(message.str());
  }

  [[nodiscard]] MPI_Comm communicator() const { return comm_; }
  [[nodiscard]] int rank() const { return rank_of(comm_); }
  [[nodiscard]] int size() const { return size_of(comm_); }
  /// Process r's box of cells, [lower, upper) along each axis (the first Dim entries).
  [[nodiscard]] const CellBox<3>& box(int r) const { return boxes_[static_cast<std::size_t>(r)]; }
  /// The halo's particles in the last step (this process's copies of the others').
  [[nodiscard]] std::size_t halo_size() const { return halo_size_; }
  /// Bisections after the first.
  [[nodiscard]] std::size_t rebalances() const { return rebalances_; }

  /// `value` summed over the processes.
  template <class T>
  [[nodiscard]] T sum(T value) const {
    return all_reduce(comm_, value, MPI_SUM);
  }
  template <class T>
  [[nodiscard]] T min(T value) const {
    const Stopwatch wait(waiting_);  // the solver's step: time spent waiting for the others
    return all_reduce(comm_, value, MPI_MIN);
  }
  template <class T>
  [[nodiscard]] T max(T value) const {
    return all_reduce(comm_, value, MPI_MAX);
  }
  template <class T>
  void sum_each(std::vector<T>& values) const {
    all_reduce_in_place(comm_, values, MPI_SUM);
  }
  template <class T>
  void max_each(std::vector<T>& values) const {
    all_reduce_in_place(comm_, values, MPI_MAX);
  }

  template <class Particles, class Neighbours>
  void adopt(Particles& particles, Neighbours& neighbours) {
    constexpr int Dim = Neighbours::VecT::RowsAtCompileTime;
    const auto& cells = cells_of<Dim>(particles, neighbours);
    set_boxes(  // the whole scene is on every process: its counts are local
        bisect<Dim>(whole_grid<Dim>(neighbours), size(), [&](const CellBox<Dim>& b, int axis) {
          return plane_counts<Dim>(cells, b, axis);
        }));
    const CellBox<Dim> mine = box_of<Dim>(rank());
    std::vector<unsigned char> keep(particles.size());
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = mine.contains(cells[i]) ? 1 : 0;
    particles.keep_only(keep);
    neighbours.sort_particles(particles, true);
  }

  /// After restore_state, each process holding any part of the particles (a checkpoint's
  /// pieces): the boxes bisected on them, every particle sent to its box's process.
  template <class Particles, class Neighbours>
  void readopt(Particles& particles, Neighbours& neighbours) {
    constexpr int Dim = Neighbours::VecT::RowsAtCompileTime;
    drop_halo(particles);
    steps_since_check_ = rebalance_interval_;
    rebalance<Dim>(particles, neighbours, true);
    migrate<Dim>(particles, neighbours);
    neighbours.sort_particles(particles, true);
  }

  template <class Particles, class Neighbours>
  void distribute(Particles& particles, Neighbours& neighbours) {
    constexpr int Dim = Neighbours::VecT::RowsAtCompileTime;
    drop_halo(particles);
    if (size() > 1) {
      rebalance<Dim>(particles, neighbours);
      migrate<Dim>(particles, neighbours);
      gather_halo<Dim>(particles, neighbours);
      step_start_ = Clock::now();
      waiting_ = 0;
    } else {
      neighbours.sort_particles(particles, true);
    }
    list_owned_cells<Dim>(neighbours);
  }

  /// The halo's entries of one particle vector `values` (indexed as the particles, e.g. a
  /// conjugate gradient's direction) refreshed from their owners. Nothing outside a step.
  template <class T>
  void update_vector(std::span<T> values) const {
    if (!halo_built_) return;
    vector_send_.clear();
    std::vector<int> send_bytes(send_lists_.size()), recv_bytes(ghost_counts_.size());
    for (std::size_t r = 0; r < send_lists_.size(); ++r) {
      append_values(values, std::span<const Index>(send_lists_[r]), vector_send_);
      send_bytes[r] = static_cast<int>(send_lists_[r].size() * sizeof(T));
      recv_bytes[r] = static_cast<int>(ghost_counts_[r] * sizeof(T));
    }
    std::vector<std::byte> received;
    {
      const Stopwatch wait(waiting_);
      received = exchange(comm_, vector_send_, send_bytes, recv_bytes);
    }
    read_values(values, std::span<const std::byte>(received), std::span<const Index>(ghost_slots_));
  }

  /// The rows of a conjugate gradient (linear::conjugate_gradient's `rows`) over this process's
  /// cells of `grid` (the solver's CellList): each sum is formed per cell and the cells' sums
  /// are added in the grid's order after adding them over the processes (each cell is one
  /// process's, the others add zeros), so the solve is the same to the bit on any number of
  /// processes; exchange(v) is update_vector(v).
  template <class Grid>
  class CellRows {
   public:
    CellRows(const Mpi& mpi, const Grid& grid) : mpi_(mpi), grid_(grid) {}
    template <class Sums, class Body>
    [[nodiscard]] Sums sum(std::int64_t /*n*/, std::vector<Sums>& partial, const Body& body) const {
      const auto& cells = mpi_.owned_cells_;
      const auto& runs = mpi_.cell_runs_;
      // A sum per cell of the grid, added over the processes; alone, only its cells.
      const bool alone = mpi_.size() == 1;
      partial.assign(alone ? cells.size() : grid_.cell_count(), Sums::Zero());
      // Threads take runs of cells of about equal particle counts (a cell's sum does not depend
      // on which thread forms it).
      parallel::for_each(static_cast<std::int64_t>(runs.size()) - 1, [&](std::int64_t k) {
        for (std::size_t m = runs[static_cast<std::size_t>(k)];
             m < runs[static_cast<std::size_t>(k) + 1]; ++m) {
          const auto [first, last] = grid_.cell_slots(cells[m]);
          Sums sums = Sums::Zero();
          body(std::int64_t{first}, std::int64_t{last}, sums);
          partial[alone ? m : cells[m]] = sums;
        }
      });
      if (!alone) {
        const Stopwatch wait(mpi_.waiting_);
        MPI_Allreduce(MPI_IN_PLACE, partial.data()->data(),
                      static_cast<int>(partial.size() * Sums::SizeAtCompileTime), MPI_DOUBLE,
                      MPI_SUM, mpi_.comm_);
      }
      Sums total = Sums::Zero();
      for (const Sums& sums : partial) total += sums;
      return total;
    }
    /// body(i) for every row i in [0, n), the halo's included (exchange refreshes them).
    template <class Body>
    void for_each(std::int64_t n, const Body& body) const {
      parallel::for_each(n, body);
    }
    template <class T>
    void exchange(std::span<T> values) const {
      mpi_.update_vector(values);
    }

   private:
    const Mpi& mpi_;
    const Grid& grid_;
  };
  template <class Grid>
  [[nodiscard]] CellRows<Grid> linear_rows(const Grid& grid) const {
    return CellRows<Grid>(*this, grid);
  }

  template <class Particles>
  void update_halo(Particles& particles) {
    // Outside a step (no halo: evaluate_rates called alone) there is nothing to refresh.
    if (fresh_ || !halo_built_) {
      fresh_ = false;
      return;
    }
    send_.clear();
    for (const auto& list : send_lists_) pack(particles, std::span<const Index>(list), send_);
    std::vector<std::byte> received;
    {
      const Stopwatch wait(waiting_);
      received = exchange(comm_, send_, send_bytes_, recv_bytes_);
    }
    unpack_by_rank(particles, received, recv_bytes_, std::span<const Index>(ghost_slots_));
  }

  template <class Particles>
  void drop_halo(Particles& particles) {
    fresh_ = false;
    if (!halo_built_) return;
    halo_built_ = false;
    busy_ += std::chrono::duration<double>(Clock::now() - step_start_).count() - waiting_;
    std::vector<unsigned char> keep(ghost_.size());
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = ghost_[i] ? 0 : 1;
    particles.keep_only(keep);
    ghost_.clear();
    ghost_slots_.clear();
    send_lists_.clear();
  }

  [[nodiscard]] bool owns(Index i) const { return ghost_.empty() || ghost_[i] == 0; }

  template <class F>
  void agree(F&& check) {
    std::string message;
    int first = size();
    try {
      check();
    } catch (const SimulationError& error) {
      message = error.what();
      first = rank();
    }
    first = all_reduce(comm_, first, MPI_MIN);
    if (first == size()) return;
    message = broadcast(comm_, message, first);
    if (size() > 1) message += " (on rank " + std::to_string(first) + ")";
    throw SimulationError(message);
  }

 private:
  /// This process's cells of the grid that hold particles, in the grid's order (row-major, x
  /// fastest), and their runs for CellRows.
  template <int Dim, class Neighbours>
  void list_owned_cells(const Neighbours& neighbours) {
    const CellBox<Dim> mine = box_of<Dim>(rank());
    owned_cells_.clear();
    cell_runs_.assign(1, 0);
    const auto& grid = neighbours.cells();
    Index in_run = 0;
    for (std::size_t c = 0; c < grid.cell_count(); ++c) {
      std::array<Index, Dim> cell{};
      std::size_t rest = c;
      for (int d = 0; d < Dim; ++d) {
        cell[d] = static_cast<Index>(rest % grid.cell_count(d));
        rest /= grid.cell_count(d);
      }
      const auto [first, last] = grid.cell_slots(c);
      if (first == last || !mine.contains(cell)) continue;
      owned_cells_.push_back(static_cast<Index>(c));
      in_run += last - first;
      if (in_run >= run_particles) {
        cell_runs_.push_back(owned_cells_.size());
        in_run = 0;
      }
    }
    if (cell_runs_.back() != owned_cells_.size()) cell_runs_.push_back(owned_cells_.size());
  }

  template <int Dim>
  [[nodiscard]] CellBox<Dim> box_of(int r) const {
    CellBox<Dim> b;
    for (int d = 0; d < Dim; ++d) {
      b.lower[d] = boxes_[static_cast<std::size_t>(r)].lower[d];
      b.upper[d] = boxes_[static_cast<std::size_t>(r)].upper[d];
    }
    return b;
  }
  template <int Dim>
  void set_boxes(const std::vector<CellBox<Dim>>& boxes) {
    boxes_.assign(boxes.size(), CellBox<3>{});
    for (std::size_t r = 0; r < boxes.size(); ++r)
      for (int d = 0; d < Dim; ++d) {
        boxes_[r].lower[d] = boxes[r].lower[d];
        boxes_[r].upper[d] = boxes[r].upper[d];
      }
  }
  template <int Dim, class Neighbours>
  [[nodiscard]] static CellBox<Dim> whole_grid(const Neighbours& neighbours) {
    CellBox<Dim> grid;
    for (int d = 0; d < Dim; ++d) grid.upper[d] = neighbours.cells().cell_count(d);
    return grid;
  }
  /// Each particle's cell, in a buffer kept for the next call.
  template <int Dim, class Particles, class Neighbours>
  const std::vector<std::array<Index, Dim>>& cells_of(const Particles& particles,
                                                      const Neighbours& neighbours) {
    auto& cells = cell_buffer<Dim>();
    const auto& x = particles.template get<field::Position>();
    cells.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) cells[i] = neighbours.cells().cell_of(x[i]);
    return cells;
  }
  template <int Dim>
  std::vector<std::array<Index, Dim>>& cell_buffer() {
    if constexpr (Dim == 2)
      return cells_2_;
    else
      return cells_3_;
  }

  /// The boxes bisected again when one process carries too much of the load: the time its
  /// steps computed since the last check (waits for the others left out), or before any step
  /// its particle count. Each particle weighs its process's load per particle, so the new
  /// boxes share the measured work (a fluid particle costs more than a wall's). The state does
  /// not depend on the boxes, so the timings' noise moves none of it.
  template <int Dim, class Particles, class Neighbours>
  void rebalance(Particles& particles, const Neighbours& neighbours, bool always = false) {
    if (++steps_since_check_ < rebalance_interval_) return;
    steps_since_check_ = 0;
    const auto count = static_cast<double>(particles.size());
    const bool timed = min(busy_) > 0;
    const double load = timed ? busy_ : count;
    busy_ = 0;
    if (!always && !(max(load) > max_imbalance_ * sum(load) / size())) return;
    const double weight = timed && count > 0 ? load / count : 1.0;
    const auto& cells = cells_of<Dim>(particles, neighbours);
    set_boxes(
        bisect<Dim>(whole_grid<Dim>(neighbours), size(), [&](const CellBox<Dim>& b, int axis) {
          std::vector<double> planes =
              plane_counts<Dim>(cells, b, axis, [&](std::size_t) { return weight; });
          all_reduce_in_place(comm_, planes, MPI_SUM);
          return planes;
        }));
    ++rebalances_;
  }

  using Clock = std::chrono::steady_clock;
  /// Adds the seconds of its life to `total`.
  struct Stopwatch {
    explicit Stopwatch(double& total) : total_(total), start_(Clock::now()) {}
    Stopwatch(const Stopwatch&) = delete;
    Stopwatch& operator=(const Stopwatch&) = delete;
    ~Stopwatch() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
    double& total_;
    Clock::time_point start_;
  };

  /// Every particle outside this process's box sent to the process whose box holds it.
  template <int Dim, class Particles, class Neighbours>
  void migrate(Particles& particles, const Neighbours& neighbours) {
    const auto& cells = cells_of<Dim>(particles, neighbours);
    const CellBox<Dim> mine = box_of<Dim>(rank());
    std::vector<std::vector<Index>> leaving(static_cast<std::size_t>(size()));
    std::vector<unsigned char> keep(particles.size(), 1);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (mine.contains(cells[i])) continue;
      for (int r = 0; r < size(); ++r)
        if (box_of<Dim>(r).contains(cells[i])) {
          leaving[static_cast<std::size_t>(r)].push_back(static_cast<Index>(i));
          break;
        }
      keep[i] = 0;
    }
    std::vector<int> send_bytes;
    pack_for_ranks(particles, leaving, send_bytes);
    std::vector<int> recv_bytes;
    const std::vector<std::byte> received = exchange(comm_, send_, send_bytes, recv_bytes);
    particles.keep_only(keep);
    append(particles, received, recv_bytes);
  }

  /// The halo: the particles of the cells next to other processes' boxes sent to them, theirs
  /// appended here; then every particle sorted into cells, by id within each.
  template <int Dim, class Particles, class Neighbours>
  void gather_halo(Particles& particles, Neighbours& neighbours) {
    const auto& cells = cells_of<Dim>(particles, neighbours);
    const CellBox<Dim> mine = box_of<Dim>(rank());
    std::array<Index, Dim> counts{};
    std::array<bool, Dim> periodic{};
    for (int d = 0; d < Dim; ++d) {
      counts[d] = neighbours.cells().cell_count(d);
      periodic[d] = neighbours.cells().config().periodic[d];
    }
    send_lists_.assign(static_cast<std::size_t>(size()), {});
    for (std::size_t i = 0; i < cells.size(); ++i) {
      bool inner = true;  // its neighbour cells all in this box: no other process needs it
      for (int d = 0; d < Dim; ++d)
        inner = inner && cells[i][d] > mine.lower[d] && cells[i][d] + 1 < mine.upper[d];
      if (inner) continue;
      for (int r = 0; r < size(); ++r)
        if (r != rank() && box_of<Dim>(r).touches(cells[i], counts, periodic))
          send_lists_[static_cast<std::size_t>(r)].push_back(static_cast<Index>(i));
    }
    pack_for_ranks(particles, send_lists_, send_bytes_);
    recv_bytes_.clear();
    const std::vector<std::byte> received = exchange(comm_, send_, send_bytes_, recv_bytes_);
    ghost_counts_ = per_rank<Particles>(recv_bytes_);
    const auto owned = static_cast<Index>(particles.size());
    append(particles, received, recv_bytes_);
    neighbours.sort_particles(particles, true);
    // Where the sort put each particle: the send lists, the halo's slots and ghost_ follow.
    const std::vector<Index>& order = neighbours.order();
    std::vector<Index> slot_of(order.size());
    ghost_.assign(order.size(), 0);
    for (std::size_t k = 0; k < order.size(); ++k) {
      slot_of[order[k]] = static_cast<Index>(k);
      ghost_[k] = order[k] >= owned ? 1 : 0;
    }
    for (auto& list : send_lists_)
      for (Index& i : list) i = slot_of[i];
    ghost_slots_.resize(order.size() - owned);
    halo_size_ = ghost_slots_.size();
    halo_built_ = true;
    for (std::size_t g = 0; g < ghost_slots_.size(); ++g) ghost_slots_[g] = slot_of[owned + g];
    fresh_ = true;
  }

  /// send_ the particles of lists[r] for each rank r, in rank order; send_bytes[r] their bytes.
  template <class Particles>
  void pack_for_ranks(const Particles& particles, const std::vector<std::vector<Index>>& lists,
                      std::vector<int>& send_bytes) {
    send_.clear();
    send_bytes.assign(lists.size(), 0);
    for (std::size_t r = 0; r < lists.size(); ++r) {
      pack(particles, std::span<const Index>(lists[r]), send_);
      send_bytes[r] = byte_count<Particles>(lists[r].size());
    }
  }

  template <class Particles>
  [[nodiscard]] static int byte_count(std::size_t particles) {
    return static_cast<int>(particles * Particles::bytes_per_particle());
  }

  /// Particles from each rank, of an exchange that brought `bytes[r]` bytes from rank r.
  template <class Particles>
  [[nodiscard]] static std::vector<std::size_t> per_rank(const std::vector<int>& bytes) {
    std::vector<std::size_t> counts(bytes.size());
    for (std::size_t r = 0; r < counts.size(); ++r)
      counts[r] = static_cast<std::size_t>(bytes[r]) / Particles::bytes_per_particle();
    return counts;
  }
  /// Writes the particles `bytes` holds, packed rank after rank (`recv_bytes` from each), into
  /// slots[0], slots[1], ... .
  template <class Particles>
  static void unpack_by_rank(Particles& particles, const std::vector<std::byte>& bytes,
                             const std::vector<int>& recv_bytes, std::span<const Index> slots) {
    constexpr std::size_t record = Particles::bytes_per_particle();
    std::size_t at = 0;
    for (const std::size_t count : per_rank<Particles>(recv_bytes)) {
      unpack(particles, std::span<const std::byte>(bytes).subspan(at * record, count * record),
             slots.subspan(at, count));
      at += count;
    }
  }
  /// The particles of an exchange appended to `particles`.
  template <class Particles>
  static void append(Particles& particles, const std::vector<std::byte>& bytes,
                     const std::vector<int>& recv_bytes) {
    const std::size_t first = particles.size();
    std::vector<Index> slots(bytes.size() / Particles::bytes_per_particle());
    for (std::size_t k = 0; k < slots.size(); ++k) slots[k] = static_cast<Index>(first + k);
    particles.resize(first + slots.size());
    unpack_by_rank(particles, bytes, recv_bytes, std::span<const Index>(slots));
  }

  MPI_Comm comm_;
  double max_imbalance_;
  int rebalance_interval_;
  int steps_since_check_ = 0;
  std::vector<CellBox<3>> boxes_;
  std::vector<std::vector<Index>> send_lists_;  ///< per rank: own particles in its halo
  std::vector<int> send_bytes_;                 ///< per rank: bytes of a halo update
  std::vector<int> recv_bytes_;                 ///< per rank: bytes of its update of the halo
  std::vector<Index> ghost_slots_;              ///< the halo's slots, rank after rank
  std::vector<unsigned char> ghost_;            ///< per particle during a step: a halo copy
  std::vector<std::byte> send_;
  mutable std::vector<std::byte> vector_send_;
  std::vector<std::size_t> ghost_counts_;  ///< per rank: its particles in this halo
  std::vector<Index> owned_cells_;  ///< this process's cells that hold particles, in grid order
  /// Runs [cell_runs_[k], cell_runs_[k + 1]) of owned_cells_ of about run_particles particles
  /// each, shared among the threads by CellRows.
  std::vector<std::size_t> cell_runs_{0};
  static constexpr Index run_particles = 256;
  std::vector<std::array<Index, 2>> cells_2_;
  std::vector<std::array<Index, 3>> cells_3_;
  bool halo_built_ = false;  ///< during a step of several processes
  bool fresh_ = false;       ///< the halo was gathered and nothing has moved since
  std::size_t rebalances_ = 0;
  Clock::time_point step_start_{};
  mutable double waiting_ = 0;  ///< this step's seconds in MPI calls that wait for the others
  double busy_ = 0;             ///< seconds the steps since the last check computed
  std::size_t halo_size_ = 0;
};

}  // namespace silt::distributed
