// SPDX-License-Identifier: MIT
// Neighbour search cost per particle: CellList build + reordering the positions + one parallel
// traversal. Jittered lattice, dx = 1, h = 1.3 dx, support 2h. Threads: OMP_NUM_THREADS.
//   BM_NeighbourSearch<D>D: every pair once, as the symmetric force pass visits them (each
//     particle's later neighbours, slabs of cells colour after colour, CellList::slab_colour);
//   BM_NeighbourGather<D>D: every particle's neighbours (each pair twice), as a pass that
//     gathers visits them (the neighbour list's fill, the passes without a list).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <silt/neighbour/cell_list.hpp>
#include <silt/neighbour/permutation.hpp>
#include <vector>

namespace {

using silt::Index;
using Scalar = double;

constexpr Scalar dx = 1.0;
constexpr Scalar smoothing_length = 1.3 * dx;
constexpr Scalar support_radius = 2 * smoothing_length;

/// n particles on a cubic lattice of spacing dx, each moved by up to 0.1 dx per axis (seeded),
/// filled row by row; the domain is the lattice's bounding box, not periodic.
template <int Dim>
silt::neighbour::CellList<Dim, Scalar> make_lattice(std::int64_t n,
                                                    std::vector<silt::Vec<Dim, Scalar>>& x) {
  const auto side = static_cast<std::int64_t>(std::ceil(std::pow(double(n), 1.0 / Dim) - 1e-9));
  std::mt19937 rng(12345);
  std::uniform_real_distribution<Scalar> jitter(-0.1 * dx, 0.1 * dx);
  x.resize(static_cast<std::size_t>(n));
  std::int64_t extent_last = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    std::int64_t rest = k;
    for (int d = 0; d < Dim; ++d) {
      const std::int64_t c = d + 1 < Dim ? rest % side : rest;
      rest /= side;
      x[k][d] = (Scalar(c) + 0.5) * dx + jitter(rng);
      if (d + 1 == Dim) extent_last = c + 1;
    }
  }
  silt::Box<Dim, Scalar> domain;
  domain.upper.setConstant(Scalar(side) * dx);
  domain.upper[Dim - 1] = Scalar(extent_last) * dx;
  return silt::neighbour::CellList<Dim, Scalar>({domain, support_radius, {}});
}

/// Counts the pairs each particle's neighbours make with it: every pair once (`pairs`) or
/// from both sides.
template <int Dim>
std::int64_t count_pairs(const silt::neighbour::CellList<Dim, Scalar>& cells,
                         const std::vector<silt::Vec<Dim, Scalar>>& x, bool pairs) {
  const auto plus = [](std::int64_t a, std::int64_t b) { return a + b; };
  if (!pairs)
    return silt::parallel::reduce(
        static_cast<std::int64_t>(x.size()), std::int64_t{0},
        [&](std::int64_t i, std::int64_t& count) {
          cells.for_each_neighbour(
              static_cast<Index>(i), x,
              [&count](Index, const silt::Vec<Dim, Scalar>&, Scalar) { ++count; });
        },
        plus);
  const auto slabs = static_cast<std::int64_t>(cells.slab_count());
  std::vector<std::int64_t> counts(static_cast<std::size_t>(silt::parallel::thread_count()), 0);
  for (int colour = 0; colour < cells.slab_colours; ++colour)
    silt::parallel::for_each_dynamic(slabs, [&](std::int64_t s, int member) {
      if (cells.slab_colour(static_cast<Index>(s)) != colour) return;
      std::int64_t& count = counts[static_cast<std::size_t>(member)];
      for (Index i = cells.slab_begin(static_cast<Index>(s));
           i < cells.slab_begin(static_cast<Index>(s + 1)); ++i)
        cells.for_each_later_neighbour(
            i, x, [&count](Index, const silt::Vec<Dim, Scalar>&, Scalar) { ++count; });
    });
  std::int64_t count = 0;
  for (const std::int64_t c : counts) count += c;
  return count;
}

template <int Dim>
void neighbour_search(benchmark::State& state, bool pairs) {
  const std::int64_t n = state.range(0);
  std::vector<silt::Vec<Dim, Scalar>> x;
  silt::neighbour::PermutationBuffer buffer;
  auto cells = make_lattice<Dim>(n, x);
  std::vector<Index> order;
  // One iteration: build, reorder, count the pairs in parallel.
  auto step = [&] {
    cells.build(x, order);
    silt::neighbour::apply_permutation(x, order, buffer);
    return count_pairs(cells, x, pairs);
  };
  // Untimed warm-up: buffers allocated and touched, threads started, particles in cell order as
  // they are from the second step of a simulation on.
  std::int64_t count = step();
  for (auto _ : state) {
    count = step();
    benchmark::DoNotOptimize(count);
  }
  state.SetItemsProcessed(state.iterations() * n);
  // Seconds per particle (printed with an SI prefix, e.g. "35ns").
  state.counters["time_per_particle"] = benchmark::Counter(
      double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["visits_per_particle"] = double(count) / double(n);
  state.counters["bytes_per_particle"] = double(cells.memory_bytes()) / double(n);
}

void BM_NeighbourSearch2D(benchmark::State& state) { neighbour_search<2>(state, true); }
void BM_NeighbourSearch3D(benchmark::State& state) { neighbour_search<3>(state, true); }
void BM_NeighbourGather2D(benchmark::State& state) { neighbour_search<2>(state, false); }
void BM_NeighbourGather3D(benchmark::State& state) { neighbour_search<3>(state, false); }

}  // namespace

BENCHMARK(BM_NeighbourSearch2D)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourSearch3D)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourGather2D)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourGather3D)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
