// SPDX-License-Identifier: MIT
// Scene building: lattice fluid and boundary blocks, tanks, walls, bounds and validation.
// Counts are worked out by hand from the box sizes; positions are compared with the lattice
// lower + (k + 1/2) dx to 1e-12 m (a few roundings of numbers of order 0.1 m).
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <set>
#include <silt/scene/scene.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/errors.hpp"

namespace {

constexpr double dx = 0.01;
constexpr double position_tolerance = 1e-12;  // m

template <int Dim>
using Point = silt::Vec<Dim, double>;

// Lattice index of coordinate x along an axis whose lattice starts at lower + dx/2, or -1
// when x is not (to 1e-12 m) on the lattice.
long lattice_index(double x, double lower) {
  const double s = (x - lower) / dx - 0.5;
  const long k = std::lround(s);
  return std::abs(s - static_cast<double>(k)) * dx < position_tolerance ? k : -1;
}

using silt::test::invalid_argument_message;

// Every particle of `scene` satisfies pred.
template <int Dim, class Pred>
bool all_of(const silt::Scene<Dim>& scene, Pred pred) {
  return std::all_of(scene.particles().begin(), scene.particles().end(), pred);
}

}  // namespace

TEST_CASE("add_fluid_block fills a 2D box on the dx/2-offset lattice", "[scene]") {
  silt::Scene<2> scene(dx);
  const silt::Box<2, double> box{Point<2>(0.2, -0.1), Point<2>(0.3, -0.05)};
  const Point<2> velocity(0.5, -0.25);
  // 0.1 / 0.01 = 10 columns, 0.05 / 0.01 = 5 rows.
  REQUIRE(scene.add_fluid_block(box, velocity) == 50);
  REQUIRE(scene.particles().size() == 50);
  CHECK(scene.count(silt::field::Kind::fluid) == 50);
  CHECK(scene.count(silt::field::Kind::boundary) == 0);
  std::set<std::pair<long, long>> seen;
  for (const auto& p : scene.particles()) {
    const long i = lattice_index(p.position.x(), box.lower.x());
    const long j = lattice_index(p.position.y(), box.lower.y());
    CHECK(i >= 0);
    CHECK(i < 10);
    CHECK(j >= 0);
    CHECK(j < 5);
    seen.insert({i, j});
    CHECK(p.kind == silt::field::Kind::fluid);
    CHECK((p.velocity - velocity).norm() == Approx(0.0).margin(1e-15));
    CHECK(p.normal.norm() == Approx(0.0).margin(1e-300));
  }
  CHECK(seen.size() == 50);  // every lattice site once
  // The outermost particles sit dx/2 inside each face.
  const auto bounds = scene.bounds();
  CHECK(bounds.lower.x() == Approx(0.205).margin(position_tolerance));
  CHECK(bounds.lower.y() == Approx(-0.095).margin(position_tolerance));
  CHECK(bounds.upper.x() == Approx(0.295).margin(position_tolerance));
  CHECK(bounds.upper.y() == Approx(-0.055).margin(position_tolerance));
}

TEST_CASE("add_fluid_block fills a 3D box on the dx/2-offset lattice", "[scene][3d]") {
  silt::Scene<3> scene(dx);
  const silt::Box<3, double> box{Point<3>(0.0, 0.0, 0.0), Point<3>(0.03, 0.04, 0.02)};
  // 3 x 4 x 2 = 24.
  REQUIRE(scene.add_fluid_block(box) == 24);
  std::set<std::array<long, 3>> seen;
  for (const auto& p : scene.particles()) {
    std::array<long, 3> k{};
    for (int d = 0; d < 3; ++d) k[d] = lattice_index(p.position[d], box.lower[d]);
    CHECK(k[0] >= 0);
    CHECK(k[0] < 3);
    CHECK(k[1] >= 0);
    CHECK(k[1] < 4);
    CHECK(k[2] >= 0);
    CHECK(k[2] < 2);
    seen.insert(k);
    CHECK(p.velocity.norm() == Approx(0.0).margin(1e-300));
  }
  CHECK(seen.size() == 24);
  const auto bounds = scene.bounds();
  for (int d = 0; d < 3; ++d) {
    CHECK(bounds.lower[d] == Approx(0.005).margin(position_tolerance));
    CHECK(bounds.upper[d] == Approx(box.upper[d] - 0.005).margin(position_tolerance));
  }
  // Boxes that are not whole multiples of dx: n = round(L / dx) points per axis, never outside.
  for (double length : {0.0349, 0.035, 0.0351, 0.036}) {
    silt::Scene<3> odd(dx);
    const silt::Box<3, double> odd_box{Point<3>::Zero(), Point<3>(length, 0.01, 0.01)};
    const auto expected = static_cast<std::size_t>(std::lround(length / dx));
    CHECK(odd.add_fluid_block(odd_box) == expected);
    CHECK(all_of(odd, [&](const auto& p) { return odd_box.contains(p.position); }));
  }
  // A box thinner than dx/2 along an axis holds no lattice point.
  CHECK(scene.add_fluid_block({Point<3>::Zero(), Point<3>(0.1, 0.1, 0.004)}) == 0);
}

TEST_CASE("add_tank builds a shell with an open top", "[scene]") {
  silt::Scene<2> scene(dx);
  const silt::Box<2, double> inner{Point<2>(0.0, 0.0), Point<2>(0.1, 0.05)};
  // Outer box [-0.03, 0.13] x [-0.03, 0.05]: 16 x 8 = 128 sites, minus the 10 x 5 = 50 of the
  // inner box = 78 (a floor 16 wide and 3 deep, 48, plus two walls 3 wide and 5 high, 30).
  REQUIRE(scene.add_tank(inner, 3) == 78);
  CHECK(scene.count(silt::field::Kind::boundary) == 78);
  CHECK(all_of(scene, [&](const auto& p) { return !inner.contains(p.position); }));
  CHECK(all_of(scene, [](const auto& p) { return p.kind == silt::field::Kind::boundary; }));
  // Open top: nothing above the inner box's top face.
  CHECK(all_of(scene, [&](const auto& p) { return p.position.y() < inner.upper.y(); }));
  // Layers: the particle centres below the floor are at -dx/2, -3dx/2, -5dx/2 and nothing deeper;
  // beside the walls at -dx/2..-5dx/2 and 0.1 + dx/2..0.1 + 5dx/2.
  std::set<long> floor_rows, left_columns, right_columns;
  for (const auto& p : scene.particles()) {
    if (p.position.y() < 0) floor_rows.insert(std::lround(-p.position.y() / dx - 0.5));
    if (p.position.x() < 0) left_columns.insert(std::lround(-p.position.x() / dx - 0.5));
    if (p.position.x() > 0.1) right_columns.insert(std::lround((p.position.x() - 0.1) / dx - 0.5));
    CHECK(p.position.y() >= -0.03);
    CHECK(p.position.x() >= -0.03);
    CHECK(p.position.x() <= 0.13);
  }
  CHECK(floor_rows == std::set<long>{0, 1, 2});
  CHECK(left_columns == std::set<long>{0, 1, 2});
  CHECK(right_columns == std::set<long>{0, 1, 2});
  // A fluid block filling the inner box does not overlap the tank: closest pair is dx apart.
  scene.add_fluid_block(inner);
  double closest = 1.0;
  for (const auto& a : scene.particles())
    for (const auto& b : scene.particles())
      if (&a != &b) closest = std::min(closest, (a.position - b.position).norm());
  CHECK(closest == Approx(dx).margin(position_tolerance));
}

TEST_CASE("add_tank in 3D", "[scene][3d]") {
  silt::Scene<3> scene(dx);
  const silt::Box<3, double> inner{Point<3>::Zero(), Point<3>(0.05, 0.05, 0.03)};
  // Outer [-0.02, 0.07]^2 x [-0.02, 0.03]: 9 x 9 x 5 = 405 minus 5 x 5 x 3 = 75: 330
  // (floor 9 x 9 x 2 = 162, side ring (81 - 25) x 3 = 168).
  REQUIRE(scene.add_tank(inner, 2) == 330);
  CHECK(all_of(scene, [&](const auto& p) { return !inner.contains(p.position); }));
  CHECK(all_of(scene, [&](const auto& p) { return p.position.z() < inner.upper.z(); }));
}

TEST_CASE("add_wall in 2D: spacing endpoints normals layers velocity", "[scene]") {
  silt::Scene<2> scene(dx);
  const Point<2> origin(0.1, 0.2), edge(0.1, 0.0), velocity(0.0, 0.8);
  // 0.1 / 0.005 = 20 intervals, 21 points per layer, endpoints included; 2 layers.
  // The normal (0, 2) is stored normalised; layer 1 is dx (the scene spacing) behind layer 0.
  REQUIRE(scene.add_wall(origin, {edge}, Point<2>(0.0, 2.0), 0.005, 2, velocity) == 42);
  const auto& particles = scene.particles();
  std::vector<double> layer0, layer1;
  for (const auto& p : particles) {
    CHECK(p.kind == silt::field::Kind::boundary);
    CHECK((p.normal - Point<2>(0.0, 1.0)).norm() == Approx(0.0).margin(1e-15));
    CHECK((p.velocity - velocity).norm() == Approx(0.0).margin(1e-15));
    if (std::abs(p.position.y() - 0.2) < position_tolerance)
      layer0.push_back(p.position.x());
    else if (std::abs(p.position.y() - 0.19) < position_tolerance)
      layer1.push_back(p.position.x());
    else
      FAIL("particle off both layers at y = " << p.position.y());
  }
  REQUIRE(layer0.size() == 21);
  REQUIRE(layer1.size() == 21);
  for (auto* layer : {&layer0, &layer1}) {
    std::sort(layer->begin(), layer->end());
    CHECK(layer->front() == Approx(0.1).margin(position_tolerance));
    CHECK(layer->back() == Approx(0.2).margin(position_tolerance));
    for (std::size_t k = 1; k < layer->size(); ++k)
      CHECK((*layer)[k] - (*layer)[k - 1] == Approx(0.005).margin(position_tolerance));
  }
  // A tilted wall: the layer steps against the unit normal.
  silt::Scene<2> tilted(dx);
  const Point<2> n = Point<2>(1.0, 1.0).normalized();
  REQUIRE(tilted.add_wall(Point<2>::Zero(), {Point<2>(0.03, -0.03)}, Point<2>(1.0, 1.0), 0.01, 2) ==
          2 * 5);  // |edge| = 0.0424 m, lround(4.24) = 4 intervals, 5 points
  for (const auto& p : tilted.particles()) {
    const double behind = -p.position.dot(n);
    CHECK((std::abs(behind) < position_tolerance || std::abs(behind - dx) < position_tolerance));
    CHECK((p.normal - n).norm() == Approx(0.0).margin(1e-15));
  }
}

TEST_CASE("add_wall in 3D covers both edges", "[scene][3d]") {
  silt::Scene<3> scene(dx);
  // Edges 0.02 and 0.03 at spacing 0.01: 3 x 4 = 12 points per layer; one layer.
  REQUIRE(scene.add_wall(Point<3>::Zero(), {Point<3>(0.02, 0, 0), Point<3>(0, 0.03, 0)},
                         Point<3>(0, 0, 1), 0.01) == 12);
  std::set<std::pair<long, long>> seen;
  for (const auto& p : scene.particles()) {
    CHECK(p.position.z() == Approx(0.0).margin(position_tolerance));
    seen.insert({std::lround(p.position.x() / 0.01), std::lround(p.position.y() / 0.01)});
  }
  CHECK(seen.size() == 12);
  CHECK(*seen.begin() == std::pair<long, long>{0, 0});
  CHECK(*seen.rbegin() == std::pair<long, long>{2, 3});
}

TEST_CASE("add_boundary_block uses the fluid lattice with boundary kind", "[scene]") {
  silt::Scene<2> scene(dx);
  const Point<2> velocity(-0.1, 0.0);
  REQUIRE(scene.add_boundary_block({Point<2>(0.0, 0.0), Point<2>(0.02, 0.03)}, velocity) == 6);
  CHECK(scene.count(silt::field::Kind::boundary) == 6);
  CHECK(scene.count(silt::field::Kind::fluid) == 0);
  for (const auto& p : scene.particles()) {
    CHECK(lattice_index(p.position.x(), 0.0) >= 0);
    CHECK(lattice_index(p.position.y(), 0.0) >= 0);
    CHECK((p.velocity - velocity).norm() == Approx(0.0).margin(1e-15));
    CHECK(p.normal.norm() == Approx(0.0).margin(1e-300));
  }
}

TEST_CASE("bounds covers every particle", "[scene]") {
  silt::Scene<2> scene(dx);
  CHECK_THROWS_AS(scene.bounds(), std::invalid_argument);
  scene.add_fluid_block({Point<2>(0.0, 0.0), Point<2>(0.02, 0.02)});
  scene.add_wall(Point<2>(-0.5, 0.3), {Point<2>(0.1, 0.0)}, Point<2>(0.0, -1.0), 0.01);
  const auto box = scene.bounds();
  CHECK(box.lower.x() == Approx(-0.5).margin(position_tolerance));
  CHECK(box.lower.y() == Approx(0.005).margin(position_tolerance));
  CHECK(box.upper.x() == Approx(0.015).margin(position_tolerance));
  CHECK(box.upper.y() == Approx(0.3).margin(position_tolerance));
}

TEST_CASE("Scene validation errors name the parameter", "[scene][validate]") {
  CHECK_THAT(invalid_argument_message([] { silt::Scene<2> s(0.0); }), Catch::Contains("spacing"));
  CHECK_THAT(invalid_argument_message([] { silt::Scene<3> s(-0.01); }), Catch::Contains("spacing"));
  silt::Scene<2> scene(dx);
  const silt::Box<2, double> inner{Point<2>::Zero(), Point<2>(0.1, 0.1)};
  CHECK_THAT(invalid_argument_message([&] { scene.add_tank(inner, 0); }),
             Catch::Contains("layers"));
  const std::array<Point<2>, 1> edge{Point<2>(0.1, 0.0)};
  CHECK_THAT(invalid_argument_message(
                 [&] { scene.add_wall(Point<2>::Zero(), edge, Point<2>(0, 1), 0.0); }),
             Catch::Contains("wall_spacing"));
  CHECK_THAT(invalid_argument_message(
                 [&] { scene.add_wall(Point<2>::Zero(), edge, Point<2>(0, 1), -1.0); }),
             Catch::Contains("wall_spacing"));
  CHECK_THAT(invalid_argument_message(
                 [&] { scene.add_wall(Point<2>::Zero(), edge, Point<2>(0, 1), 0.01, 0); }),
             Catch::Contains("layers"));
  CHECK_THAT(invalid_argument_message(
                 [&] { scene.add_wall(Point<2>::Zero(), edge, Point<2>::Zero(), 0.01); }),
             Catch::Contains("normal"));
  CHECK_THROWS_AS(scene.add_fluid_block({Point<2>(0.1, 0.0), Point<2>(0.0, 0.1)}),
                  std::invalid_argument);
  // Nothing was added by the failed calls.
  CHECK(scene.particles().empty());
}

TEST_CASE("A spacing too fine for the machine is refused before anything is allocated",
          "[scene][validate]") {
  // 1 m x 2 m at 1e-9 m is 2e18 particles: without the count-first check this test would fill
  // the memory instead of failing.
  silt::Scene<2> scene(1e-9);
  REQUIRE(scene.max_particles() == silt::Scene<2>::default_max_particles());
  const std::string block = invalid_argument_message([&] {
    scene.add_fluid_block({Point<2>::Zero(), Point<2>(1.0, 2.0)});
  });
  CHECK_THAT(block, Catch::Contains("add_fluid_block") && Catch::Contains("1e-09 m") &&
                        Catch::Contains("2e+18 particles") && Catch::Contains("GB"));
  const std::string tank = invalid_argument_message([&] {
    scene.add_tank({Point<2>::Zero(), Point<2>(4.0, 3.0)}, 4);
  });
  CHECK_THAT(tank, Catch::Contains("add_tank") && Catch::Contains("particles"));
  silt::Scene<3> cube(1e-6);
  CHECK_THAT(invalid_argument_message([&] {
               cube.add_boundary_block({Point<3>::Zero(), Point<3>(1.0, 1.0, 1.0)});
             }),
             Catch::Contains("1e+18 particles"));
  CHECK(scene.particles().capacity() == 0);
  CHECK(cube.particles().capacity() == 0);
}

TEST_CASE("set_max_particles caps a scene at an exact count", "[scene][validate]") {
  // A tank around 1 m x 1 m at dx = 0.05 with 4 layers: 28 x 24 outer lattice points less the
  // 20 x 20 of the inner box = 272 particles.
  const silt::Box<2, double> inner{Point<2>::Zero(), Point<2>(1.0, 1.0)};
  silt::Scene<2> exact(0.05, 272);
  CHECK(exact.add_tank(inner, 4) == 272);
  CHECK_THAT(invalid_argument_message([&] {
               exact.add_fluid_block({Point<2>::Zero(), Point<2>(0.05, 0.05)});
             }),
             Catch::Contains("273 particles") && Catch::Contains("the limit is 272 particles"));
  CHECK(exact.particles().size() == 272);  // the refused block added nothing
  silt::Scene<2> short_of_one(0.05);
  short_of_one.set_max_particles(271);
  CHECK(short_of_one.max_particles() == 271);
  CHECK_THROWS_AS(short_of_one.add_tank(inner, 4), std::invalid_argument);
  CHECK(short_of_one.particles().empty());
  // A wall of 2 layers of 11 points.
  silt::Scene<2> walls(0.01, 21);
  const std::array<Point<2>, 1> edge{Point<2>(0.1, 0.0)};
  CHECK_THROWS_AS(walls.add_wall(Point<2>::Zero(), edge, Point<2>(0, 1), 0.01, 2),
                  std::invalid_argument);
  walls.set_max_particles(22);
  CHECK(walls.add_wall(Point<2>::Zero(), edge, Point<2>(0, 1), 0.01, 2) == 22);
}
