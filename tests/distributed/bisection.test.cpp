// SPDX-License-Identifier: MIT
// The parts of distributed::Mpi that need no MPI: recursive coordinate bisection of a cell grid,
// the halo's reach (CellBox::touches), particles packed as bytes and back, and the cell list's
// order within cells.
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <silt/distributed/bisection.hpp>
#include <silt/distributed/records.hpp>
#include <silt/silt.hpp>
#include <span>
#include <vector>

namespace {

using silt::Index;
using silt::distributed::bisect;
using silt::distributed::CellBox;
using silt::distributed::plane_counts;

/// One particle per cell of an nx x ny grid, plus `extra` more in cell (0, 0).
std::vector<std::array<Index, 2>> uniform_cells(Index nx, Index ny, int extra = 0) {
  std::vector<std::array<Index, 2>> cells;
  for (Index y = 0; y < ny; ++y)
    for (Index x = 0; x < nx; ++x) cells.push_back({x, y});
  for (int k = 0; k < extra; ++k) cells.push_back({0, 0});
  return cells;
}

std::vector<CellBox<2>> split(const std::vector<std::array<Index, 2>>& cells, Index nx, Index ny,
                              int parts) {
  CellBox<2> grid;
  grid.upper = {nx, ny};
  return bisect<2>(grid, parts, [&](const CellBox<2>& box, int axis) {
    return plane_counts<2>(cells, box, axis);
  });
}

}  // namespace

TEST_CASE("bisect: a uniform grid is cut across its longest axis into shares of the particles",
          "[distributed]") {
  // 10 x 4 cells, one particle each, 3 parts: the first cut leaves 1/3 of 40 (13.3) below it,
  // nearest at 3 planes of 4 (12); the other 7 x 4 are halved at 3 or 4 planes (12 or 16: the
  // first nearest, 3).
  const auto boxes = split(uniform_cells(10, 4), 10, 4, 3);
  REQUIRE(boxes.size() == 3);
  CHECK(boxes[0].lower == std::array<Index, 2>{0, 0});
  CHECK(boxes[0].upper == std::array<Index, 2>{3, 4});
  CHECK(boxes[1].lower == std::array<Index, 2>{3, 0});
  CHECK(boxes[1].upper == std::array<Index, 2>{6, 4});
  CHECK(boxes[2].lower == std::array<Index, 2>{6, 0});
  CHECK(boxes[2].upper == std::array<Index, 2>{10, 4});
}

TEST_CASE("bisect: every cell in exactly one box, and the counts follow the particles",
          "[distributed]") {
  // 20 extra particles in cell (0, 0): the box holding it shrinks to keep the counts near the
  // mean (84 / 4 = 21).
  const auto cells = uniform_cells(8, 8, 20);
  for (const int parts : {1, 2, 3, 4, 7}) {
    const auto boxes = split(cells, 8, 8, parts);
    std::vector<int> owners(64, 0);
    for (const auto& box : boxes)
      for (Index y = box.lower[1]; y < box.upper[1]; ++y)
        for (Index x = box.lower[0]; x < box.upper[0]; ++x) ++owners[y * 8 + x];
    for (const int n : owners) CHECK(n == 1);
  }
  const auto boxes = split(cells, 8, 8, 4);
  std::vector<int> count(4, 0);
  for (const auto& cell : cells)
    for (std::size_t r = 0; r < 4; ++r) count[r] += boxes[r].contains(cell) ? 1 : 0;
  // One plane of the grid holds 4-8 particles here: each share within one plane of 21.
  for (const int n : count) CHECK(std::abs(n - 21) <= 8);
  CHECK(boxes[0].contains({0, 0}));
  CHECK(boxes[0].extent(0) * boxes[0].extent(1) < 16);  // smaller than a quarter of the grid
}

TEST_CASE("bisect: more processes than cells is refused, naming what to change", "[distributed]") {
  CHECK_THROWS_WITH(split(uniform_cells(2, 1), 2, 1, 3),
                    Catch::Contains("more processes than cells"));
  CHECK_THROWS_WITH(split(uniform_cells(2, 1), 2, 1, 0), Catch::Contains("parts = 0"));
}

TEST_CASE("CellBox::touches: the box and one cell around it, across periodic axes",
          "[distributed]") {
  CellBox<2> box;
  box.lower = {0, 2};
  box.upper = {3, 4};
  const std::array<Index, 2> counts{10, 6};
  const std::array<bool, 2> closed{false, false};
  const std::array<bool, 2> periodic_x{true, false};
  CHECK(box.touches({3, 4}, counts, closed));  // diagonal neighbour of corner (2, 3)
  CHECK_FALSE(box.touches({4, 3}, counts, closed));
  CHECK_FALSE(box.touches({1, 0}, counts, closed));
  CHECK_FALSE(box.touches({9, 2}, counts, closed));  // beyond the lower face, closed
  CHECK(box.touches({9, 2}, counts, periodic_x));    // ... next to it across the period
  CHECK_FALSE(box.touches({9, 0}, counts, periodic_x));
}

TEST_CASE("pack and unpack: every field of the chosen particles, and nothing else",
          "[distributed]") {
  using Solver = silt::Solver<2>;
  silt::Scene<2> scene(0.1);
  scene.add_fluid_block({{0, 0}, {0.5, 0.4}}, silt::Vec<2, double>(1.0, -2.0));
  silt::SolverConfig<2> config;
  config.particle_spacing = 0.1;
  Solver solver(config, scene);
  auto source = solver.particles();
  source.get<silt::field::Pressure>()[3] = 1234.5;  // a transient field travels too
  const std::vector<Index> which{3, 0, 7};
  std::vector<std::byte> bytes;
  silt::distributed::pack(source, std::span<const Index>(which), bytes);
  REQUIRE(bytes.size() == 3 * Solver::Particles::bytes_per_particle());

  auto target = solver.particles();
  target.resize(source.size() + 3);
  const std::vector<Index> slots{static_cast<Index>(source.size()), 5,
                                 static_cast<Index>(source.size() + 2)};
  const auto untouched = target.get<silt::field::Position>()[6];
  silt::distributed::unpack(target, std::span<const std::byte>(bytes),
                            std::span<const Index>(slots));
  for (std::size_t k = 0; k < which.size(); ++k) {
    CHECK(target.get<silt::field::Id>()[slots[k]] == source.get<silt::field::Id>()[which[k]]);
    CHECK(target.get<silt::field::Position>()[slots[k]] ==
          source.get<silt::field::Position>()[which[k]]);
    CHECK(target.get<silt::field::Velocity>()[slots[k]] ==
          source.get<silt::field::Velocity>()[which[k]]);
    CHECK(target.get<silt::field::Mass>()[slots[k]] == source.get<silt::field::Mass>()[which[k]]);
  }
  CHECK(target.get<silt::field::Pressure>()[slots[0]] == 1234.5);
  CHECK(target.get<silt::field::Position>()[6] == untouched);
}

TEST_CASE("CellList::order_within_cells: each cell's particles in key order, cells unchanged",
          "[distributed][neighbour]") {
  using Grid = silt::neighbour::CellList<2, double>;
  Grid::Config config;
  config.domain = {{0, 0}, {1, 1}};
  config.support_radius = 0.25;
  Grid grid(config);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0, 1);
  std::vector<silt::Vec<2, double>> x(300);
  for (auto& p : x) p = {coordinate(random), coordinate(random)};
  std::vector<Index> key(x.size());
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<Index>((i * 7919) % 1009);
  std::vector<Index> order;
  grid.build(std::span<const silt::Vec<2, double>>(x), order);
  const std::vector<Index> stable = order;
  grid.order_within_cells(order, [&](Index p) { return key[p]; });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto cell_before = grid.cell_of(x[order[k - 1]]);
    const auto cell = grid.cell_of(x[order[k]]);
    CHECK(grid.cell_of(x[stable[k]]) == cell);  // the same cells in the same slots
    if (cell == cell_before) CHECK(key[order[k - 1]] < key[order[k]]);
  }
  CHECK(std::is_permutation(order.begin(), order.end(), stable.begin()));
}
