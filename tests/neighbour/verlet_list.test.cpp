// SPDX-License-Identifier: MIT
// VerletList against CellList: while valid() it must hand every pass exactly what a scan of
// the cells gives (the same neighbours, in the same order, with the same bits of r_ij and
// r_sq), for all neighbours and for the later ones (j > i) of the symmetric passes, also after
// the particles have moved within half the skin; beyond that valid() must say so. Exactness is the
// contract: the solver's results must not depend on the list.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <silt/neighbour/cell_list.hpp>
#include <silt/neighbour/permutation.hpp>
#include <silt/neighbour/verlet_list.hpp>
#include <span>
#include <utility>
#include <vector>

namespace {

using silt::Index;
using silt::Vec;
using silt::neighbour::CellList;
using silt::neighbour::VerletList;

template <int D, class S>
struct Case {
  static constexpr int dim = D;
  using Scalar = S;
};

/// Every visit of a pass over all particles, as raw bytes: i, j, r_ij, r_sq.
template <int Dim, class Scalar, class Visit>
std::vector<unsigned char> record(std::size_t n, Visit&& for_each_neighbour) {
  std::vector<unsigned char> bytes;
  auto append = [&](const auto& value) {
    const auto* p = reinterpret_cast<const unsigned char*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(value));
  };
  for (Index i = 0; i < n; ++i)
    for_each_neighbour(i, [&](Index j, const Vec<Dim, Scalar>& r, Scalar r_sq) {
      append(i);
      append(j);
      append(r);
      append(r_sq);
    });
  return bytes;
}

/// A jittered lattice of spacing 1 filling a box of `cells` cells of width 2.6 (support 2.6 =
/// 2 x 1.3 dx), sorted by the cell list; `periodic` axes wrap.
template <int Dim, class Scalar>
struct Setup {
  CellList<Dim, Scalar> cells;
  std::vector<Vec<Dim, Scalar>> x;

  Setup(std::array<bool, Dim> periodic, std::uint32_t seed)
      : cells(typename CellList<Dim, Scalar>::Config{domain(), Scalar(2.6), periodic}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Scalar> jitter(Scalar(-0.3), Scalar(0.3));
    const int per_axis = Dim == 2 ? 16 : 8;
    const int count = Dim == 2 ? per_axis * per_axis : per_axis * per_axis * per_axis;
    for (int k = 0; k < count; ++k) {
      Vec<Dim, Scalar> p;
      int rest = k;
      for (int d = 0; d < Dim; ++d, rest /= per_axis)
        p[d] = Scalar(rest % per_axis) + Scalar(0.5) + jitter(rng);
      x.push_back(p);
    }
    std::vector<Index> order;
    cells.build(x, order);
    silt::neighbour::PermutationBuffer buffer;
    silt::neighbour::apply_permutation(x, order, buffer);
  }

  static silt::Box<Dim, Scalar> domain() {
    silt::Box<Dim, Scalar> box;
    box.lower.setZero();
    box.upper.setConstant(Dim == 2 ? Scalar(16) : Scalar(8));
    return box;
  }

  std::vector<unsigned char> from_cells() const {
    return record<Dim, Scalar>(x.size(), [&](Index i, auto&& f) {
      cells.for_each_neighbour(i, std::span<const Vec<Dim, Scalar>>(x), f);
    });
  }
  /// The (i, j) a scan of the cells visits.
  std::vector<std::pair<Index, Index>> pairs() const {
    std::vector<std::pair<Index, Index>> visited;
    for (Index i = 0; i < x.size(); ++i)
      cells.for_each_neighbour(i, std::span<const Vec<Dim, Scalar>>(x),
                               [&](Index j, const auto&, Scalar) { visited.emplace_back(i, j); });
    return visited;
  }
  std::vector<unsigned char> from_list(const VerletList<Dim, Scalar>& list) const {
    return record<Dim, Scalar>(x.size(), [&](Index i, auto&& f) {
      list.for_each_neighbour(i, std::span<const Vec<Dim, Scalar>>(x), f);
    });
  }
  /// The same for the neighbours j > i only (the traversal of the symmetric passes).
  std::vector<unsigned char> later_from_cells() const {
    return record<Dim, Scalar>(x.size(), [&](Index i, auto&& f) {
      cells.for_each_later_neighbour(i, std::span<const Vec<Dim, Scalar>>(x), f);
    });
  }
  std::vector<unsigned char> later_from_list(const VerletList<Dim, Scalar>& list) const {
    return record<Dim, Scalar>(x.size(), [&](Index i, auto&& f) {
      list.for_each_later_neighbour(i, std::span<const Vec<Dim, Scalar>>(x), f);
    });
  }
};

/// Whether two recordings agree; if not, says at which byte (a vector of bytes would flood
/// the report).
bool same_visits(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  if (a == b) return true;
  std::size_t k = 0;
  while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
  UNSCOPED_INFO("recordings of " << a.size() << " and " << b.size() << " bytes differ from byte "
                                 << k);
  return false;
}

template <int Dim>
std::vector<std::array<bool, Dim>> periodicities() {
  if constexpr (Dim == 2)
    return {{false, false}, {true, false}, {true, true}};
  else
    return {{false, false, false}, {true, false, true}, {true, true, true}};
}

}  // namespace

TEMPLATE_TEST_CASE("VerletList visits exactly what CellList visits, also after small moves",
                   "[neighbour]", (Case<2, float>), (Case<2, double>), (Case<3, float>),
                   (Case<3, double>)) {
  constexpr int Dim = TestType::dim;
  using Scalar = typename TestType::Scalar;
  for (const auto& periodic : periodicities<Dim>()) {
    for (const Scalar skin : {Scalar(0), Scalar(0.26), Scalar(1.3)}) {
      Setup<Dim, Scalar> setup(periodic, 7);
      VerletList<Dim, Scalar> list;
      list.fill(setup.cells, setup.x, skin);
      INFO("periodic[0] = " << periodic[0] << ", skin = " << skin);
      const auto expected = setup.from_cells();
      REQUIRE(expected.size() > 0);
      CHECK(list.valid(std::span<const Vec<Dim, Scalar>>(setup.x)));
      CHECK(same_visits(setup.from_list(list), expected));
      const auto expected_later = setup.later_from_cells();
      CHECK(expected_later.size() * 2 == expected.size());  // each pair once
      CHECK(same_visits(setup.later_from_list(list), expected_later));
      if (skin == Scalar(0)) continue;
      // Every particle moves by just under skin / 2: pairs enter and leave the support, the
      // list stays valid and still agrees with a scan of the same cells.
      const auto original = setup.x;
      const auto pairs_before = setup.pairs();
      std::mt19937 rng(11);
      std::normal_distribution<Scalar> normal;
      for (auto& p : setup.x) {
        Vec<Dim, Scalar> step;
        for (int d = 0; d < Dim; ++d) step[d] = normal(rng);
        p += (Scalar(0.49) * skin / step.norm()) * step;
      }
      const auto moved = setup.from_cells();
      const bool pairs_changed = setup.pairs() != pairs_before;
      CHECK(pairs_changed);  // pairs came and went: the check below has teeth
      REQUIRE(list.valid(std::span<const Vec<Dim, Scalar>>(setup.x)));
      CHECK(same_visits(setup.from_list(list), moved));
      CHECK(same_visits(setup.later_from_list(list), setup.later_from_cells()));
      // One particle beyond skin / 2: the list no longer vouches for itself.
      setup.x[3] = original[3];
      setup.x[3][0] += Scalar(0.51) * skin;
      CHECK_FALSE(list.valid(std::span<const Vec<Dim, Scalar>>(setup.x)));
    }
  }
}

TEST_CASE("VerletList holds the candidates within the support plus the skin", "[neighbour]") {
  Setup<2, double> setup({false, false}, 3);
  VerletList<2, double> list;
  const auto within = [&](double radius) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < setup.x.size(); ++i)
      for (std::size_t j = 0; j < setup.x.size(); ++j)
        count += i != j && (setup.x[i] - setup.x[j]).squaredNorm() < radius * radius;
    return count;
  };
  list.fill(setup.cells, setup.x, 0.0);
  CHECK(list.entry_count() == within(2.6));
  // With a skin, the candidates of the adjacent cells (2.67 wide) within 2.6 + skin: more than
  // those within the support, at most all within 2.6 + skin.
  list.fill(setup.cells, setup.x, 0.5);
  CHECK(list.entry_count() > within(2.6));
  CHECK(list.entry_count() <= within(3.1));
  // A refill with fewer particles, and one with none.
  setup.x.resize(10);
  CHECK_FALSE(list.valid(std::span<const silt::Vec<2, double>>(setup.x)));
  std::vector<silt::Index> order;
  setup.cells.build(setup.x, order);
  list.fill(setup.cells, setup.x, 0.5);
  CHECK(same_visits(setup.from_list(list), setup.from_cells()));
  setup.x.clear();
  setup.cells.build(setup.x, order);
  list.fill(setup.cells, setup.x, 0.5);
  CHECK(list.entry_count() == 0);
  CHECK(list.valid(std::span<const silt::Vec<2, double>>(setup.x)));
}

TEST_CASE("A copy of a VerletList reads its own entries", "[neighbour]") {
  Setup<2, double> setup({true, false}, 5);
  VerletList<2, double> list;
  list.fill(setup.cells, setup.x, 0.3);
  const auto expected = setup.from_cells();
  VerletList<2, double> copy(list);
  VerletList<2, double> assigned;
  assigned = list;
  // Refill the original from other positions, then destroy it: the copies must not notice.
  Setup<2, double> other({true, false}, 6);
  list.fill(other.cells, other.x, 0.3);
  list = VerletList<2, double>();
  CHECK(same_visits(setup.from_list(copy), expected));
  CHECK(same_visits(setup.from_list(assigned), expected));
}

TEST_CASE("VerletList rejects a negative skin", "[neighbour]") {
  Setup<2, double> setup({false, false}, 3);
  VerletList<2, double> list;
  CHECK_THROWS_WITH(list.fill(setup.cells, setup.x, -0.1), Catch::Contains("skin"));
}
