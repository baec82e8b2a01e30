// SPDX-License-Identifier: MIT
// CellList against the brute-force oracle on seeded random point sets, plus its edge cases.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <silt/core/parallel.hpp>
#include <silt/neighbour/brute_force.hpp>
#include <silt/neighbour/cell_list.hpp>
#include <silt/neighbour/permutation.hpp>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using silt::Box;
using silt::Index;
using silt::Vec;
using silt::neighbour::apply_permutation;
using silt::neighbour::brute_force_pairs;
using silt::neighbour::CellList;
using Pair = std::pair<Index, Index>;

template <int D, class S>
struct Case {
  static constexpr int dim = D;
  using Scalar = S;
};
using Case2f = Case<2, float>;
using Case2d = Case<2, double>;
using Case3f = Case<3, float>;
using Case3d = Case<3, double>;

/// A box with unequal sides so that the axes are told apart.
template <int Dim, class Scalar>
Box<Dim, Scalar> test_domain() {
  const double lower[3] = {-1.0, 2.0, 0.5};
  const double extent[3] = {7.3, 5.1, 4.4};
  Box<Dim, Scalar> box;
  for (int d = 0; d < Dim; ++d) {
    box.lower[d] = Scalar(lower[d]);
    box.upper[d] = Scalar(lower[d] + extent[d]);
  }
  return box;
}

/// n points uniform in the domain grown by `margin` on every side.
template <int Dim, class Scalar>
std::vector<Vec<Dim, Scalar>> random_points(std::size_t n, const Box<Dim, Scalar>& box,
                                            Scalar margin, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Vec<Dim, Scalar>> x(n);
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d)
      p[d] =
          std::uniform_real_distribution<Scalar>(box.lower[d] - margin, box.upper[d] + margin)(rng);
  return x;
}

/// Minimum-image a - b computed independently in double: the nearest of the images k = -2..2.
template <int Dim, class Scalar>
Vec<Dim, double> reference_displacement(const Vec<Dim, Scalar>& a, const Vec<Dim, Scalar>& b,
                                        const Box<Dim, Scalar>& box,
                                        std::type_identity_t<std::array<bool, Dim>> periodic) {
  Vec<Dim, double> r = a.template cast<double>() - b.template cast<double>();
  for (int d = 0; d < Dim; ++d) {
    if (!periodic[d]) continue;
    const double period = double(box.upper[d]) - double(box.lower[d]);
    double best = r[d];
    for (int k = -2; k <= 2; ++k)
      if (std::abs(r[d] + k * period) < std::abs(best)) best = r[d] + k * period;
    r[d] = best;
  }
  return r;
}

/// Checks for_each_pair and for_each_neighbour against brute_force_pairs: the same pairs exactly,
/// and r_ij within tolerance of the reference. Tolerance: positions are O(10), so rounding in
/// x_i - x_j (plus one period subtraction) stays below 64 ulp of 10 in Scalar.
template <int Dim, class Scalar>
void check_against_brute_force(CellList<Dim, Scalar>& cells,
                               const std::vector<Vec<Dim, Scalar>>& x) {
  const auto& config = cells.config();
  const auto expected = brute_force_pairs(x, config.support_radius, config.domain, config.periodic);
  std::vector<Index> order;
  cells.build(x, order);
  REQUIRE(order.size() == x.size());
  REQUIRE(!expected.empty());  // the comparison below must not be vacuous
  std::vector<Vec<Dim, Scalar>> sorted = x;
  silt::neighbour::PermutationBuffer buffer;
  apply_permutation(sorted, order, buffer);

  const double tolerance = 64 * 10 * double(std::numeric_limits<Scalar>::epsilon());
  double max_error = 0;
  auto record = [&](Index i, Index j, const Vec<Dim, Scalar>& r, Scalar r_sq) {
    const auto ref =
        reference_displacement(x[order[i]], x[order[j]], config.domain, config.periodic);
    max_error = std::max(max_error, (r.template cast<double>() - ref).norm());
    max_error = std::max(max_error, std::abs(double(r_sq) - double(r.squaredNorm())));
  };

  std::vector<Pair> from_pairs;
  bool ordered = true;
  cells.for_each_pair(sorted, [&](Index i, Index j, const Vec<Dim, Scalar>& r, Scalar r_sq) {
    ordered = ordered && i < j;
    record(i, j, r, r_sq);
    from_pairs.emplace_back(std::min(order[i], order[j]), std::max(order[i], order[j]));
  });
  CHECK(ordered);
  std::sort(from_pairs.begin(), from_pairs.end());
  CHECK(from_pairs == expected);

  // Every pair from both sides, once each.
  std::vector<Pair> directed, expected_directed;
  for (Index i = 0; i < sorted.size(); ++i)
    cells.for_each_neighbour(i, sorted, [&](Index j, const Vec<Dim, Scalar>& r, Scalar r_sq) {
      record(i, j, r, r_sq);
      directed.emplace_back(order[i], order[j]);
    });
  for (const auto& [i, j] : expected) {
    expected_directed.emplace_back(i, j);
    expected_directed.emplace_back(j, i);
  }
  std::sort(directed.begin(), directed.end());
  std::sort(expected_directed.begin(), expected_directed.end());
  CHECK(directed == expected_directed);
  CHECK(max_error <= tolerance);
}

template <int Dim>
std::vector<std::array<bool, Dim>> periodicities() {
  if constexpr (Dim == 2)
    return {{false, false}, {true, false}, {false, true}, {true, true}};
  else
    return {{false, false, false}, {true, false, false}, {true, false, true}, {true, true, true}};
}

}  // namespace

TEMPLATE_TEST_CASE("CellList finds exactly the brute-force pairs", "[neighbour]", Case2f, Case2d,
                   Case3f, Case3d) {
  constexpr int dim = TestType::dim;
  using Scalar = typename TestType::Scalar;
  const auto box = test_domain<dim, Scalar>();
  const std::size_t n = dim == 2 ? 800 : 1500;
  std::uint32_t seed = 7;
  for (const auto& periodic : periodicities<dim>()) {
    for (const Scalar margin : {Scalar(0), Scalar(1.1)}) {  // inside; outside on every axis
      CAPTURE(periodic, margin);
      CellList<dim, Scalar> cells({box, Scalar(0.7), periodic});
      check_against_brute_force(cells, random_points(n, box, margin, ++seed));
    }
  }
}

TEMPLATE_TEST_CASE("CellList on periodic axes with fewer than 3 cells", "[neighbour]", Case2f,
                   Case2d, Case3f, Case3d) {
  constexpr int dim = TestType::dim;
  using Scalar = typename TestType::Scalar;
  const Scalar radius = 1;
  // Periods of 0.6, 1.5, 2.5 and 3.2 radii: 1, 1, 2 and 3 cells.
  const std::array<std::pair<Scalar, Index>, 4> periods{
      {{Scalar(0.6), 1}, {Scalar(1.5), 1}, {Scalar(2.5), 2}, {Scalar(3.2), 3}}};
  std::uint32_t seed = 100;
  for (const auto& [period, count] : periods) {
    for (const Scalar margin : {Scalar(0), Scalar(0.3)}) {
      CAPTURE(period, margin);
      Box<dim, Scalar> box;
      box.lower.setConstant(Scalar(-0.5));
      box.upper.setConstant(Scalar(-0.5) + period);
      box.upper[0] = Scalar(5.5);  // x: several cells, so runs mix with the short axes
      std::array<bool, dim> periodic;
      periodic.fill(true);
      CellList<dim, Scalar> cells({box, radius, periodic});
      for (int d = 1; d < dim; ++d) CHECK(cells.cell_count(d) == count);
      check_against_brute_force(cells, random_points(dim == 2 ? 200 : 300, box, margin, ++seed));
      box.upper[0] = Scalar(-0.5) + period;  // short on every axis
      CellList<dim, Scalar> tiny({box, radius, periodic});
      CHECK(tiny.cell_count() == std::size_t(std::pow(count, dim)));
      check_against_brute_force(tiny, random_points(60, box, margin, ++seed));
    }
  }
}

TEST_CASE("CellList clamps particles outside the domain and NaN safely", "[neighbour]") {
  const Box<2, double> box{{0, 0}, {4, 3}};
  CellList<2, double> cells({box, 1.0, {false, false}});
  auto x = random_points(300, box, 0.0, 11);
  x.push_back({-50, 1});  // far outside on non-periodic axes: edge cells
  x.push_back({-50, 1.5});
  x.push_back({1e30, -1e30});
  x.push_back({std::numeric_limits<double>::infinity(), 1});
  check_against_brute_force(cells, x);
  x.push_back({std::nan(""), 1});
  x.push_back({1, std::nan("")});
  std::vector<Index> order;
  cells.build(x, order);
  std::vector<Vec<2, double>> sorted = x;
  silt::neighbour::PermutationBuffer buffer;
  apply_permutation(sorted, order, buffer);
  std::size_t nan_neighbours = 0, total = 0;
  for (Index i = 0; i < sorted.size(); ++i)
    cells.for_each_neighbour(i, sorted, [&](Index j, const Vec<2, double>&, double) {
      ++total;
      nan_neighbours += sorted[i].hasNaN() || sorted[j].hasNaN();
    });
  CHECK(nan_neighbours == 0);
  CHECK(total == 2 * brute_force_pairs(x, 1.0, box, {false, false}).size());
}

TEST_CASE("CellList handles empty input and rebuilds without growing", "[neighbour]") {
  const auto box = test_domain<3, double>();
  CellList<3, double> cells({box, 0.7, {true, false, true}});
  std::vector<Index> order{1, 2, 3};
  cells.build(std::span<const Vec<3, double>>{}, order);
  CHECK(order.empty());
  std::size_t calls = 0;
  cells.for_each_pair(std::span<const Vec<3, double>>{},
                      [&](Index, Index, const Vec<3, double>&, double) { ++calls; });
  CHECK(calls == 0);

  check_against_brute_force(cells, random_points(1200, box, 0.2, 21));
  const std::size_t bytes = cells.memory_bytes();
  check_against_brute_force(cells, random_points(500, box, 0.0, 22));   // smaller N
  check_against_brute_force(cells, random_points(1200, box, 0.0, 23));  // back to the first N
  CHECK(cells.memory_bytes() == bytes);
  CHECK(bytes >= sizeof(Index) * (cells.cell_count() + 1 + 2 * 1200));
}

TEST_CASE("CellList neighbour visits agree between serial and OpenMP loops", "[neighbour]") {
  const auto box = test_domain<2, float>();
  CellList<2, float> cells({box, 0.5f, {true, true}});
  auto x = random_points(4000, box, 0.0f, 31);
  std::vector<Index> order;
  cells.build(x, order);
  silt::neighbour::PermutationBuffer buffer;
  apply_permutation(x, order, buffer);
  const auto n = static_cast<std::int64_t>(x.size());
  std::vector<Index> serial(x.size()), parallel(x.size());
  for (std::int64_t i = 0; i < n; ++i)
    cells.for_each_neighbour(Index(i), x, [&](Index, const Vec<2, float>&, float) { ++serial[i]; });
  const int previous = silt::parallel::thread_count();
  silt::parallel::set_thread_count(2);
  silt::parallel::set_benching(false);
  silt::parallel::for_each(n, [&](std::int64_t i) {
    cells.for_each_neighbour(Index(i), x,
                             [&](Index, const Vec<2, float>&, float) { ++parallel[i]; });
  });
  silt::parallel::set_benching(true);
  silt::parallel::set_thread_count(previous);
  CHECK(serial == parallel);
}

TEST_CASE("CellList wrap and displacement use the period", "[neighbour]") {
  const Box<2, double> box{{-1, 0}, {3, 2}};
  CellList<2, double> cells({box, 0.5, {true, false}});
  CHECK(cells.cell_count(0) == 8);
  CHECK(cells.cell_count(1) == 4);
  const Vec<2, double> w = cells.wrap({7.5, -3});
  CHECK(w[0] == Approx(-0.5).margin(1e-12));  // 7.5 - 2 * 4
  CHECK(w[1] == -3);                          // non-periodic: unchanged
  CHECK(cells.wrap({3, 1})[0] == -1);         // upper maps to lower
  const Vec<2, double> r = cells.displacement({2.9, 1}, {-0.9, 0.5});
  CHECK(r[0] == Approx(-0.2).margin(1e-12));
  CHECK(r[1] == Approx(0.5).margin(1e-12));
}

TEST_CASE("apply_permutation gathers and reuses its buffer", "[neighbour]") {
  std::vector<int> field{10, 11, 12, 13, 14};
  std::vector<double> other{0.5, 1.5, 2.5, 3.5, 4.5};
  const std::vector<Index> order{3, 0, 4, 1, 2};
  silt::neighbour::PermutationBuffer buffer;
  apply_permutation(field, order, buffer);
  CHECK(field == std::vector<int>{13, 10, 14, 11, 12});
  const int* data = field.data();
  apply_permutation(other, order, buffer);  // one buffer for fields of every type
  const std::size_t capacity = buffer.capacity_bytes();
  apply_permutation(field, order, buffer);
  CHECK(field == std::vector<int>{11, 13, 12, 10, 14});
  CHECK(other == std::vector<double>{3.5, 0.5, 4.5, 1.5, 2.5});
  CHECK(field.data() == data);                 // in place
  CHECK(buffer.capacity_bytes() == capacity);  // no allocation
  const std::vector<Index> short_order{0, 1};
  CHECK_THROWS_AS(apply_permutation(field, short_order, buffer), std::invalid_argument);
}

TEST_CASE("CellList validates its configuration", "[neighbour]") {
  using Config = CellList<2, double>::Config;
  const Box<2, double> box{{0, 0}, {1, 1}};
  auto message = [](const Config& config) -> std::string {
    try {
      CellList<2, double> cells(config);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double radius : {0.0, -1.0, nan, inf}) {
    CAPTURE(radius);
    CHECK_THAT(message({box, radius, {}}), Catch::Contains("support_radius"));
  }
  CHECK_THAT(message({box, 0.0, {}}), Catch::Contains("> 0"));
  CHECK_THAT(message({{{0, 0}, {1, 0}}, 0.1, {}}), Catch::Contains("domain.upper[1]"));
  CHECK_THAT(message({{{2, 0}, {1, 1}}, 0.1, {}}), Catch::Contains("= -1"));
  CHECK_THAT(message({{{0, nan}, {1, 1}}, 0.1, {}}), Catch::Contains("domain"));
  CHECK_THAT(message({{{0, 0}, {inf, 1}}, 0.1, {}}), Catch::Contains("domain"));
  CHECK_THAT(message({box, 1e-6, {}}), Catch::Contains("too small"));
  CHECK(message({box, 0.1, {true, false}}).empty());
  CHECK(message({box, 5.0, {true, true}}).empty());  // wider than the period: one cell
}
