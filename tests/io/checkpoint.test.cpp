// SPDX-License-Identifier: MIT
// Checkpoint and restart: a run resumed from a checkpoint ends bit-identical to the
// uninterrupted run (same thread count), and a damaged file is refused with a clear error.
#include <catch2/catch.hpp>
#include <fstream>
#include <silt/io/checkpoint.hpp>
#include <silt/silt.hpp>
#include <string>
#include <utility>

#include "support/temp_folder.hpp"

namespace {

using Solver = silt::Solver<2, silt::diffusion::DeltaSph>;

constexpr double spacing = 0.04;

silt::Scene<2> small_scene() {
  silt::Scene<2> scene(spacing);
  scene.add_fluid_block({{0, 0}, {0.4, 0.8}});
  scene.add_tank({{0, 0}, {1.6, 1.2}}, 4);
  return scene;
}

silt::SolverConfig<2> small_config() {
  silt::SolverConfig<2> config;
  config.particle_spacing = spacing;
  return config;
}

Solver small_dam_break() {
  silt::eos::Tait water;
  water.speed_of_sound = 40;
  Solver solver(small_config(), small_scene(), water);
  solver.initialise_hydrostatic(0.8);
  return solver;
}

template <class S>
void run_steps(S& solver, int steps) {
  for (int k = 0; k < steps; ++k) solver.step();
}

std::string error_reading(const std::filesystem::path& path) {
  auto solver = small_dam_break();
  try {
    silt::io::read_checkpoint(solver, path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A resumed run ends bit-identical to the uninterrupted one", "[io][checkpoint]") {
  const silt::test::TempFolder folder("io_checkpoint_resume");
  const auto path = folder.path / "checkpoint_000000030.silt";

  auto uninterrupted = small_dam_break();
  run_steps(uninterrupted, 60);

  auto first = small_dam_break();
  run_steps(first, 30);
  silt::io::write_checkpoint(first, path);
  auto resumed = small_dam_break();
  silt::io::read_checkpoint(resumed, path);
  CHECK(resumed.time() == first.time());  // restored bit for bit, not computed
  CHECK(resumed.steps() == 30);
  run_steps(resumed, 30);

  CHECK(resumed.time() == uninterrupted.time());
  CHECK(silt::io::state_hash(resumed) == silt::io::state_hash(uninterrupted));
  // The hash sees the state: one step more and it differs.
  run_steps(resumed, 1);
  CHECK(silt::io::state_hash(resumed) != silt::io::state_hash(uninterrupted));
}

// A composition with a neighbour list kept between steps (the main job's policies): the
// particles are sorted again only once one has moved a quarter of the skin, so the state a
// checkpoint holds is in general not freshly sorted, and the resumed run must rebuild the
// cells and list of the last sort (field::SortPosition), not sort again.
TEST_CASE("A resumed run that keeps its neighbour list ends bit-identical", "[io][checkpoint]") {
  using Sediment = silt::Solver<2, silt::phase::WaterSediment<silt::rheology::MuI>,
                                silt::effective_pressure::TerzaghiColumn,
                                silt::boundary::DynamicNoSlip, silt::diffusion::DeltaSph,
                                silt::viscous_stage::Implicit, silt::integrator::Leapfrog>;
  static_assert(Sediment::has_field<silt::field::SortPosition>);
  auto make = [] {
    silt::Scene<2> scene(spacing / 2);
    scene.add_fluid_block({{0, 0}, {1.6, 0.2}}, silt::phase::sediment);
    scene.add_fluid_block({{0, 0.2}, {0.4, 0.8}}, silt::phase::water);
    scene.add_tank({{0, 0}, {1.6, 1.2}}, 4);
    auto config = small_config();
    config.particle_spacing = spacing / 2;
    Sediment::Phases phases;
    phases.sediment_rheology = silt::rheology::materials::spinewine_sand(50);
    Sediment solver(config, scene, phases);
    solver.initialise_at_rest();
    return solver;
  };
  const silt::test::TempFolder folder("io_checkpoint_list");
  const auto path = folder.path / "checkpoint.silt";
  auto uninterrupted = make();
  run_steps(uninterrupted, 60);
  auto first = make();
  run_steps(first, 30);
  // The state is between two sorts there: its positions differ from those of the last sort.
  // (Read through a const solver: non-const access would drop the carried rates.)
  const auto& particles = std::as_const(first).particles();
  REQUIRE(particles.get<silt::field::Position>() != particles.get<silt::field::SortPosition>());
  silt::io::write_checkpoint(first, path);
  auto resumed = make();
  silt::io::read_checkpoint(resumed, path);
  run_steps(resumed, 30);
  CHECK(silt::io::state_hash(resumed) == silt::io::state_hash(uninterrupted));
}

TEST_CASE("A truncated or corrupted checkpoint is refused", "[io][checkpoint]") {
  const silt::test::TempFolder folder("io_checkpoint_damaged");
  const auto path = folder.path / "good.silt";
  auto solver = small_dam_break();
  run_steps(solver, 3);
  silt::io::write_checkpoint(solver, path);
  const std::string good = silt::test::read_all(path);
  REQUIRE(error_reading(path).empty());

  auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(folder.path / name, std::ios::binary) << bytes;
    return folder.path / name;
  };
  CHECK(error_reading(write("truncated.silt", good.substr(0, good.size() / 2)))
            .find("checksum mismatch") != std::string::npos);
  CHECK(error_reading(write("tiny.silt", good.substr(0, 5))).find("not a silt checkpoint") !=
        std::string::npos);
  std::string flipped = good;
  flipped[flipped.size() / 3] ^= 0x01;
  CHECK(error_reading(write("flipped.silt", flipped)).find("checksum mismatch") !=
        std::string::npos);
  CHECK(error_reading(folder.path / "missing.silt").find("cannot open") != std::string::npos);
}

TEST_CASE("A checkpoint of another composition is refused", "[io][checkpoint]") {
  const silt::test::TempFolder folder("io_checkpoint_other");
  silt::Solver<2, silt::Precision<float>> single(small_config(), small_scene());
  silt::io::write_checkpoint(single, folder.path / "float.silt");
  CHECK(error_reading(folder.path / "float.silt").find("another dimension or precision") !=
        std::string::npos);
}
