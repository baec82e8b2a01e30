// SPDX-License-Identifier: MIT
// Open faces of the domain (outflow) and the domain guard (issue 6): a water layer 0.1 m deep
// and 0.2 m long slides at 2 m/s along a floor towards the face x = 0.5 m of an explicit
// domain. With that face open, every fluid particle that crosses it is removed at the end of
// its step and counted, no fluid particle is ever left beyond it, the particle masses add up
// (those left plus those removed: the scene's mass, to rounding) and a restart from a
// checkpoint written after removals ends bit-identical to the uninterrupted run. With the face
// closed the first crossing stops the run with SimulationError naming the particle and the
// face, back at the step before. Reference: kinematics only (the front moves at 2 m/s: by
// t = 0.2 s, 0.2 m of the layer has crossed, about half of its particles).
#include <catch2/catch.hpp>
#include <silt/io/checkpoint.hpp>
#include <silt/silt.hpp>

#include "support/temp_folder.hpp"

namespace {

constexpr double dx = 0.01, face = 0.5, speed = 2.0;
using Solver = silt::Solver<2>;

silt::SolverConfig<2> outflow_config(bool open) {
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  config.domain = {{0.0, -0.05}, {face, 0.3}};
  config.open_upper[0] = open;
  return config;
}

silt::Scene<2> sliding_layer() {
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0.0, 0.0}, {0.2, 0.1}}, 0, {speed, 0.0});
  scene.add_boundary_block({{0.0, -0.04}, {face, 0.0}});
  return scene;
}

silt::eos::Tait water() {
  silt::eos::Tait tait;
  tait.speed_of_sound = 20;
  return tait;
}

double fluid_mass(const Solver& solver) {
  const auto& p = solver.particles();
  double mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.get<silt::field::ParticleKind>()[i] == silt::field::Kind::fluid)
      mass += p.get<silt::field::Mass>()[i];
  return mass;
}

double max_fluid_x(const Solver& solver) {
  const auto& p = solver.particles();
  double x_max = -1e9;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.get<silt::field::ParticleKind>()[i] == silt::field::Kind::fluid)
      x_max = std::max(x_max, static_cast<double>(p.get<silt::field::Position>()[i][0]));
  return x_max;
}

}  // namespace

TEST_CASE("Fluid leaving through an open face is removed and counted", "[solver][health]") {
  Solver solver(outflow_config(true), sliding_layer(), water());
  const std::size_t scene_fluid = solver.fluid_count(), boundary = solver.size() - scene_fluid;
  const double particle_mass = fluid_mass(solver) / static_cast<double>(scene_fluid);
  while (solver.time() < 0.2) {
    solver.step();
    REQUIRE(max_fluid_x(solver) <= face);
  }
  INFO("removed " << solver.removed_count() << " of " << scene_fluid << " fluid particles");
  CHECK(solver.removed_count() > scene_fluid / 3);
  CHECK(solver.removed_count() < 2 * scene_fluid / 3);
  CHECK(solver.fluid_count() + solver.removed_count() == scene_fluid);
  CHECK(solver.size() == boundary + solver.fluid_count());  // no wall particle removed
  CHECK(fluid_mass(solver) + particle_mass * static_cast<double>(solver.removed_count()) ==
        Approx(particle_mass * static_cast<double>(scene_fluid)).epsilon(1e-12));
  const auto& v = solver.particles().get<silt::field::Velocity>();
  for (std::size_t i = 0; i < solver.size(); ++i) REQUIRE(v[i].allFinite());
}

TEST_CASE("A restart after removals through an open face is bit-identical", "[solver][io]") {
  const silt::test::TempFolder folder("open_boundary_restart");
  const auto checkpoint = folder.path / "after_removals.silt";
  Solver run(outflow_config(true), sliding_layer(), water());
  while (run.time() < 0.15) run.step();
  REQUIRE(run.removed_count() > 0);
  silt::io::write_checkpoint(run, checkpoint);
  while (run.time() < 0.2) run.step();

  Solver resumed(outflow_config(true), sliding_layer(), water());
  silt::io::read_checkpoint(resumed, checkpoint);
  CHECK(resumed.removed_count() > 0);
  while (resumed.time() < 0.2) resumed.step();
  CHECK(resumed.steps() == run.steps());
  CHECK(resumed.removed_count() == run.removed_count());
  CHECK(silt::io::state_hash(resumed) == silt::io::state_hash(run));

  // Without open faces a checkpoint with fewer particles than the scene is refused.
  silt::SolverConfig<2> closed = outflow_config(false);
  closed.domain.upper[0] = 1.0;
  Solver other(closed, sliding_layer(), water());
  CHECK_THROWS_WITH(silt::io::read_checkpoint(other, checkpoint),
                    Catch::Contains("another number of particles"));
}

TEST_CASE("Fluid crossing a closed face of the domain stops the run", "[solver][health]") {
  Solver solver(outflow_config(false), sliding_layer(), water());
  std::string message;
  std::size_t steps_before = 0;
  try {
    while (solver.time() < 0.2) {
      steps_before = solver.steps();
      solver.step();
    }
  } catch (const silt::SimulationError& error) {
    message = error.what();
  }
  INFO(message);
  CHECK_THAT(message, Catch::Contains("left the domain through its upper face on axis 0") &&
                          Catch::Contains("fluid particle id") &&
                          Catch::Contains("SolverConfig::open_upper"));
  CHECK(solver.steps() == steps_before);  // back at the last good state
  CHECK(max_fluid_x(solver) <= face);
  CHECK(solver.removed_count() == 0);
}

TEST_CASE("Open faces need an explicit domain and a non-periodic axis", "[solver][validate]") {
  silt::SolverConfig<2> config = outflow_config(true);
  config.domain = {};
  CHECK_THROWS_WITH(Solver(config, sliding_layer(), water()),
                    Catch::Contains("open_upper[0] needs an explicit SolverConfig::domain"));
  config = outflow_config(true);
  config.periodic[0] = true;
  CHECK_THROWS_WITH(Solver(config, sliding_layer(), water()),
                    Catch::Contains("open_upper[0] is on a periodic axis"));
}
