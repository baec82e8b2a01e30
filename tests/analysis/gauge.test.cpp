// SPDX-License-Identifier: MIT
// The water-height gauge on hand-made lattices of known height: a block of water reads its top
// face (the kernel sum falls to 1/2 there), a drop above it does not count, a second layer of
// water above does, and a layer thinner than the kernel's support reads its depth on a floor.
#include <catch2/catch.hpp>
#include <cstddef>
#include <silt/analysis/gauge.hpp>
#include <silt/core/types.hpp>
#include <silt/kernel/wendland_c2.hpp>
#include <stdexcept>
#include <vector>

namespace {

using V3 = silt::Vec<3, double>;
using V2 = silt::Vec<2, double>;
constexpr double dx = 0.01, rho0 = 1000;

/// Particles on the lattice of Scene::add_fluid_block, each of mass rho0 dx^Dim and density
/// rho0 (so each carries the volume dx^Dim).
template <int Dim>
struct Water {
  std::vector<silt::Vec<Dim, double>> x;
  std::vector<double> m, rho;
  /// A block of `across` particles on each horizontal axis (from 0) and `layers` from z_lower.
  void add_block(int across, double z_lower, int layers) {
    const int second = Dim == 3 ? across : 1;
    for (int a = 0; a < across; ++a)
      for (int b = 0; b < second; ++b)
        for (int c = 0; c < layers; ++c) {
          silt::Vec<Dim, double> p;
          p[0] = (a + 0.5) * dx;
          if constexpr (Dim == 3) p[1] = (b + 0.5) * dx;
          p[Dim - 1] = z_lower + (c + 0.5) * dx;
          add(p);
        }
  }
  void add(const silt::Vec<Dim, double>& p) {
    x.push_back(p);
    m.push_back(rho0 * (Dim == 3 ? dx * dx * dx : dx * dx));
    rho.push_back(rho0);
  }
};

}  // namespace

TEST_CASE("The gauge reads the top face of a block of water", "[analysis]") {
  // Tolerance 0.05 dx: on the lattice at h = 1.5 dx and 2 dx the kernel sum passes 1/2 within
  // a few hundredths of dx of the face; counting the surface at the last particle row (dx / 2
  // lower) or at C = 1/4 (0.5-0.7 dx higher) fails it.
  const auto all = [](std::size_t) { return true; };
  for (const double ratio : {1.5, 2.0}) {
    const silt::kernel::WendlandC2::Bound<3, double> kernel(ratio * dx);
    Water<3> water;
    water.add_block(20, 0.0, 30);  // 0.2 x 0.2 x 0.3 m
    const V3 centre(0.1, 0.1, 0);
    const double h = silt::analysis::water_height(water.x, water.m, water.rho, all, kernel, centre,
                                                  0.5, 0.25 * dx);
    CHECK(h == Approx(0.3).margin(0.05 * dx));

    SECTION("a drop above the surface is not water") {
      water.add(V3(0.1, 0.1, 0.3 + 3 * dx));
      CHECK(silt::analysis::water_height(water.x, water.m, water.rho, all, kernel, centre, 0.5,
                                         0.25 * dx) == Approx(h).margin(1e-12));
    }
    SECTION("a layer of water above it is") {
      water.add_block(20, 0.35, 5);  // 0.35-0.4 m
      CHECK(silt::analysis::water_height(water.x, water.m, water.rho, all, kernel, centre, 0.5,
                                         0.25 * dx) == Approx(0.4).margin(0.05 * dx));
    }
    SECTION("particles the selection leaves out are not water") {
      const auto lower_half = [&](std::size_t j) { return water.x[j][2] < 0.15; };
      CHECK(silt::analysis::water_height(water.x, water.m, water.rho, lower_half, kernel, centre,
                                         0.5, 0.25 * dx) == Approx(0.15).margin(0.05 * dx));
    }
  }
}

TEST_CASE("A thin layer on a floor reads its depth where the floor counts", "[analysis]") {
  // One row of water (0.01 m) on four rows of floor particles below z = 0, h = 1.5 dx (support
  // 3 dx, deeper than the layer). With the floor the sum passes 1/2 at the water's top face
  // within 0.05 dx; without it the sum stays below 1/2 everywhere and the layer reads 0.
  const silt::kernel::WendlandC2::Bound<3, double> kernel(1.5 * dx);
  Water<3> water;
  water.add_block(20, 0.0, 1);
  const std::size_t water_count = water.x.size();
  water.add_block(20, -4 * dx, 4);  // the floor
  const V3 centre(0.1, 0.1, 0);
  const auto every = [](std::size_t) { return true; };
  const auto water_only = [&](std::size_t j) { return j < water_count; };
  CHECK(silt::analysis::water_height(water.x, water.m, water.rho, every, kernel, centre, 0.5,
                                     0.25 * dx) == Approx(dx).margin(0.05 * dx));
  CHECK(silt::analysis::water_height(water.x, water.m, water.rho, water_only, kernel, centre, 0.5,
                                     0.25 * dx) == 0.0);
}

TEST_CASE("The gauge works in 2D, reads 0 where there is no water, and checks its grid",
          "[analysis]") {
  const auto all = [](std::size_t) { return true; };
  const silt::kernel::WendlandC2::Bound<2, double> kernel(2 * dx);
  Water<2> water;
  water.add_block(20, 0.0, 12);  // 0.2 m long, 0.12 m deep
  CHECK(silt::analysis::water_height(water.x, water.m, water.rho, all, kernel, V2(0.1, 0), 0.3,
                                     0.25 * dx) == Approx(0.12).margin(0.05 * dx));
  // Beyond the block by more than the support: dry.
  CHECK(silt::analysis::water_height(water.x, water.m, water.rho, all, kernel, V2(0.3, 0), 0.3,
                                     0.25 * dx) == 0.0);
  CHECK_THROWS_AS(
      silt::analysis::water_height(water.x, water.m, water.rho, all, kernel, V2(0.1, 0), 0.3, 0.0),
      std::invalid_argument);
  CHECK_THROWS_AS(silt::analysis::water_height(water.x, water.m, water.rho, all, kernel, V2(0.1, 0),
                                               -1.0, 0.25 * dx),
                  std::invalid_argument);
}
