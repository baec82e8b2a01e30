// SPDX-License-Identifier: MIT
// neighbour::Neighbours with a list kept between steps: the particles are sorted into cells again
// only once one has moved more than a quarter of the skin (sort_if_moved), and between sorts
// every traversal must still visit exactly the pairs within the support, found here by brute
// force, at the start of a step and after the particles have moved within it.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <silt/core/fields.hpp>
#include <silt/core/particle_set.hpp>
#include <silt/neighbour/neighbours.hpp>
#include <span>
#include <utility>
#include <vector>

namespace {

using silt::Index;
using silt::Vec;
namespace field = silt::field;

template <int Dim>
using Particles =
    silt::ParticleSet<Dim, double,
                      silt::detail::TypeList<field::Id, field::Position, field::SortPosition>>;
using Pairs = std::vector<std::pair<Index, Index>>;

/// The pairs i < j closer than `radius` (minimum image on periodic axes).
template <int Dim>
Pairs brute_force(const std::vector<Vec<Dim, double>>& x, double radius,
                  const silt::neighbour::CellList<Dim, double>& grid) {
  Pairs pairs;
  for (Index i = 0; i < x.size(); ++i)
    for (Index j = i + 1; j < x.size(); ++j)
      if (grid.displacement(x[i], x[j]).squaredNorm() < radius * radius) pairs.emplace_back(i, j);
  return pairs;
}

/// The pairs i < j that for_each_neighbour (both sides) and for_each_pair (once) visit; each
/// list must equal `expected`.
template <int Dim>
void check_traversals(const silt::neighbour::Neighbours<Dim, double, true>& neighbours,
                      const std::vector<Vec<Dim, double>>& x, const Pairs& expected) {
  const std::span<const Vec<Dim, double>> positions(x.data(), x.size());
  Pairs gathered;
  for (Index i = 0; i < x.size(); ++i)
    neighbours.for_each_neighbour(i, positions, [&](Index j, const auto&, double) {
      if (i < j) gathered.emplace_back(i, j);
    });
  // Threads visit slabs at once: each collects its own pairs.
  Pairs once = neighbours.template for_each_pair<Pairs>(
      positions,
      [](Pairs& local, Index i, auto later) {
        later([&](Index j, const auto&, double) {
          local.emplace_back(std::min(i, j), std::max(i, j));
        });
      },
      [](Pairs a, const Pairs& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
      });
  std::sort(gathered.begin(), gathered.end());
  std::sort(once.begin(), once.end());
  CHECK(gathered == expected);
  CHECK(once == expected);
}

/// A jittered lattice of spacing 1 random-walking in a box of side `side`, support radius 2.6,
/// skin 0.2 of it: every step each particle moves by up to a quarter of the skin, in a random
/// direction that persists for a while, so that it drifts away from where it was sorted.
template <int Dim>
void random_walk(std::array<bool, Dim> periodic) {
  constexpr double support = 2.6;
  constexpr double skin = 0.2;
  const int per_axis = Dim == 2 ? 14 : 7;
  const double side = per_axis;
  typename silt::neighbour::CellList<Dim, double>::Config grid;
  grid.domain.lower.setZero();
  grid.domain.upper.setConstant(side);
  grid.support_radius = support;
  grid.periodic = periodic;
  silt::neighbour::Neighbours<Dim, double, true> neighbours(grid, skin);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Particles<Dim> particles;
  int count = 1;
  for (int d = 0; d < Dim; ++d) count *= per_axis;
  particles.resize(static_cast<std::size_t>(count));
  auto& x = particles.template get<field::Position>();
  for (int k = 0; k < count; ++k) {
    int rest = k;
    for (int d = 0; d < Dim; ++d, rest /= per_axis)
      x[k][d] = rest % per_axis + 0.5 + 0.3 * uniform(rng);
    particles.template get<field::Id>()[k] = static_cast<std::uint32_t>(k);
  }
  neighbours.sort_particles(particles);

  // Heading of each particle, by Id (the sort reorders the particles).
  std::vector<Vec<Dim, double>> heading(static_cast<std::size_t>(count));
  const double largest_move = 0.25 * skin * support;
  int sorts = 0;
  constexpr int steps = 120;
  for (int step = 0; step < steps; ++step) {
    if (step % 20 == 0)
      for (auto& h : heading)
        for (int d = 0; d < Dim; ++d) h[d] = uniform(rng) / std::sqrt(double(Dim));
    sorts += neighbours.sort_if_moved(particles) ? 1 : 0;
    check_traversals(neighbours, x, brute_force(x, support, neighbours.cells()));
    // Within the step: every particle moves, up to a quarter of the skin.
    const auto& id = particles.template get<field::Id>();
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] += largest_move * heading[id[i]];
      // Walls on the closed axes: turn back before leaving the box.
      for (int d = 0; d < Dim; ++d)
        if (!periodic[d] && (x[i][d] < 0.2 || x[i][d] > side - 0.2)) {
          x[i][d] = std::clamp(x[i][d], 0.2, side - 0.2);
          heading[id[i]][d] = -heading[id[i]][d];
        }
    }
    neighbours.refresh(std::span<const Vec<Dim, double>>(x.data(), x.size()));
    check_traversals(neighbours, x, brute_force(x, support, neighbours.cells()));
    for (auto& p : x) p = neighbours.wrap(p);  // as at the end of a stage
  }
  INFO("sorts: " << sorts << " in " << steps << " steps");
  // Each sort lets the fastest particle move a quarter of the skin, i.e. one step here: some
  // steps must do without one, or nothing is kept between steps.
  CHECK(sorts < steps);
  CHECK(sorts > steps / 4);
}

}  // namespace

TEST_CASE("Neighbours keeps its list between steps and misses no pair", "[neighbour]") {
  SECTION("2D, closed") { random_walk<2>({false, false}); }
  SECTION("2D, periodic in x") { random_walk<2>({true, false}); }
  SECTION("3D, closed") { random_walk<3>({false, false, false}); }
  SECTION("3D, periodic in x and z") { random_walk<3>({true, false, true}); }
}

TEST_CASE("Neighbours sorts again when a particle has moved a quarter of the skin", "[neighbour]") {
  typename silt::neighbour::CellList<2, double>::Config grid;
  grid.domain.lower.setZero();
  grid.domain.upper.setConstant(10.0);
  grid.support_radius = 2.0;
  silt::neighbour::Neighbours<2, double, true> neighbours(grid, 0.2);  // skin 0.4, quarter 0.1
  Particles<2> particles;
  particles.resize(4);
  auto& x = particles.get<field::Position>();
  x = {{1, 1}, {2, 1}, {5, 5}, {8, 8}};
  neighbours.sort_particles(particles);
  CHECK_FALSE(neighbours.sort_if_moved(particles));  // nothing moved
  x[0][0] += 0.099;
  CHECK_FALSE(neighbours.sort_if_moved(particles));
  x[0][0] += 0.002;  // 0.101 from where it was sorted
  CHECK(neighbours.sort_if_moved(particles));
  CHECK(particles.get<field::SortPosition>() == x);
  CHECK_FALSE(neighbours.sort_if_moved(particles));
  particles.resize(3);  // a particle removed: the cells no longer match
  CHECK(neighbours.sort_if_moved(particles));
}
