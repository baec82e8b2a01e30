// SPDX-License-Identifier: MIT
// The health guard: a state gone bad (non-finite values, a collapsing time step) stops the run
// at the step where it happens, with a message naming step, time, particle and field.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <silt/silt.hpp>
#include <string>
#include <utility>
#include <vector>

#include "support/small_dam_break.hpp"

namespace {

using silt::test::small_dam_break;

template <class S>
std::string error_of(S& solver) {
  try {
    solver.step();
  } catch (const silt::SimulationError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A non-finite velocity stops the run at that step", "[solver][health]") {
  auto solver = small_dam_break();
  solver.step();
  auto& v = solver.particles().get<silt::field::Velocity>();
  const auto& kind = solver.particles().get<silt::field::ParticleKind>();
  for (std::size_t i = 0; i < solver.size(); ++i) {
    if (kind[i] == silt::field::Kind::fluid) {
      v[i][0] = std::numeric_limits<double>::quiet_NaN();
      break;
    }
  }
  const std::string message = error_of(solver);
  INFO(message);
  CHECK(message.find("non-finite") != std::string::npos);
  CHECK(message.find("at step 2") != std::string::npos);
  CHECK(message.find("particle id") != std::string::npos);
  CHECK((message.find("position") != std::string::npos ||
         message.find("velocity") != std::string::npos ||
         message.find("density") != std::string::npos));
}

TEST_CASE("A non-finite density of a wall particle is reported as such", "[solver][health]") {
  auto solver = small_dam_break();
  auto& rho = solver.particles().get<silt::field::Density>();
  const auto& kind = solver.particles().get<silt::field::ParticleKind>();
  const auto& id = solver.particles().get<silt::field::Id>();
  std::size_t wall = 0;
  while (kind[wall] != silt::field::Kind::boundary) ++wall;
  // A wall particle far from the water (the top of a side wall) keeps its NaN to itself.
  const auto& x = solver.particles().get<silt::field::Position>();
  for (std::size_t i = 0; i < solver.size(); ++i)
    if (kind[i] == silt::field::Kind::boundary && x[i][1] > x[wall][1]) wall = i;
  rho[wall] = std::numeric_limits<double>::infinity();
  const std::string message = error_of(solver);
  INFO(message);
  CHECK(message.find("non-finite density") != std::string::npos);
  CHECK(message.find("particle id " + std::to_string(id[wall]) + " (boundary)") !=
        std::string::npos);
}

TEST_CASE("A time step below the floor stops the run", "[solver][health]") {
  auto solver = small_dam_break(/*min_time_step=*/1.0);  // any real step is shorter than 1 s
  const std::string message = error_of(solver);
  INFO(message);
  CHECK(message.find("min_time_step") != std::string::npos);
  CHECK(message.find("at step 1") != std::string::npos);
}

TEST_CASE("A healthy run passes the guard", "[solver][health]") {
  auto solver = small_dam_break();
  for (int k = 0; k < 20; ++k) REQUIRE_NOTHROW(solver.step());
}

TEMPLATE_TEST_CASE("A failed step leaves the solver at its last good state", "[solver][health]",
                   silt::Solver<2>, (silt::Solver<2, silt::integrator::Leapfrog>)) {
  // The small tank is a dam break: its step shrinks as the flow speeds up, so a floor just
  // below the first step is crossed after a few healthy steps.
  const double first_step = small_dam_break<TestType>().step();
  auto solver = small_dam_break<TestType>(/*min_time_step=*/0.999 * first_step);
  STATIC_REQUIRE(TestType::restores_last_good_state);
  std::vector<silt::Vec<2, double>> last_x;
  std::vector<double> last_rho;
  double last_time = 0;
  std::size_t last_steps = 0;
  std::string message;
  for (int k = 0; k < 2000 && message.empty(); ++k) {
    last_x = std::as_const(solver).particles().template get<silt::field::Position>();
    last_rho = std::as_const(solver).particles().template get<silt::field::Density>();
    last_time = solver.time();
    last_steps = solver.steps();
    message = error_of(solver);
  }
  INFO(message);
  REQUIRE(!message.empty());
  CHECK(last_steps > 1);
  CHECK(message.find("the solver is back at step " + std::to_string(last_steps)) !=
        std::string::npos);
  CHECK(solver.time() == last_time);
  CHECK(solver.steps() == last_steps);
  // The start-of-step copies are taken after the neighbour sort: compare as sets by id.
  const auto& x = std::as_const(solver).particles().template get<silt::field::Position>();
  const auto& rho = std::as_const(solver).particles().template get<silt::field::Density>();
  std::vector<double> x_sorted, last_sorted;
  for (std::size_t i = 0; i < x.size(); ++i) {
    REQUIRE(x[i].allFinite());
    REQUIRE(std::isfinite(rho[i]));
    x_sorted.push_back(x[i][0] + 10 * x[i][1] + 100 * rho[i]);
    last_sorted.push_back(last_x[i][0] + 10 * last_x[i][1] + 100 * last_rho[i]);
  }
  std::sort(x_sorted.begin(), x_sorted.end());
  std::sort(last_sorted.begin(), last_sorted.end());
  CHECK(x_sorted == last_sorted);
}

TEST_CASE("The guard names the phase of a two-phase particle", "[solver][health]") {
  const double dx = 0.05;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {0.5, 0.2}}, silt::phase::sediment);
  scene.add_fluid_block({{0, 0.2}, {0.5, 0.5}}, silt::phase::water);
  scene.add_tank({{0, 0}, {0.5, 0.5}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  using Phases = silt::phase::WaterSediment<silt::rheology::Newtonian>;
  silt::Solver<2, Phases> solver(config, scene);
  auto& v = solver.particles().get<silt::field::Velocity>();
  const auto& phase = solver.particles().get<silt::field::Phase>();
  const auto& kind = solver.particles().get<silt::field::ParticleKind>();
  for (std::size_t i = 0; i < solver.size(); ++i) {
    if (kind[i] == silt::field::Kind::fluid && phase[i] == silt::phase::sediment) {
      v[i][1] = std::numeric_limits<double>::quiet_NaN();
      break;
    }
  }
  std::string message;
  try {
    solver.step();
  } catch (const silt::SimulationError& e) {
    message = e.what();
  }
  INFO(message);
  CHECK(message.find("(fluid, phase 1)") != std::string::npos);
}
