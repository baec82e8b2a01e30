// SPDX-License-Identifier: MIT
// app::run keeps a run's work when the health guard stops it: the last good state is written
// as a checkpoint and as the last frame, and the checkpoint restores that state exactly. Frame 0
// of a run, fresh or resumed, shows the rates of its first state.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <silt/app/run.hpp>
#include <silt/silt.hpp>
#include <string>

#include "io/vtu_reader.hpp"
#include "support/small_dam_break.hpp"
#include "support/temp_folder.hpp"

using silt::test::small_dam_break;

namespace {

/// The small dam break at hydrostatic rest: pressure and acceleration are non-zero from t = 0.
silt::Solver<2> hydrostatic_dam_break() {
  auto solver = small_dam_break();
  solver.initialise_hydrostatic(0.5);
  return solver;
}

/// Run options for a quiet run into folder with a frame at the start.
silt::app::RunOptions frame_options(const std::filesystem::path& folder, double t_end) {
  silt::app::RunOptions options;
  options.dx = 0.05;
  options.t_end = t_end;
  options.out = folder;
  options.frames_every = 1.0;
  options.quiet = true;
  return options;
}

/// Frame 0 under folder holds exactly the arrays of `evaluated`'s frame, and its fluid pressure
/// and acceleration are not zero.
void check_frame_zero(const std::filesystem::path& folder, const silt::Solver<2>& evaluated) {
  const auto frame =
      silt::test::read_vtu(silt::test::read_all(folder / silt::io::VtkSeries::frame_path(0)));
  const auto expected = silt::test::read_vtu(silt::io::particle_frame(evaluated).xml());
  REQUIRE(frame.size() == expected.size());
  for (const auto& [name, array] : expected) {
    INFO("array " << name);
    REQUIRE(frame.count(name) == 1);
    CHECK(frame.at(name).bytes == array.bytes);
  }
  const auto pressure = frame.at("pressure").values<double>();
  const auto acceleration = frame.at("acceleration").values<double>();
  const auto largest = [](const std::vector<double>& v) {
    double m = 0;
    for (const double x : v) m = std::max(m, std::abs(x));
    return m;
  };
  CHECK(largest(pressure) > 1000.0);  // rho_0 g h = 4905 Pa at the bottom of the column
  CHECK(largest(acceleration) > 1.0);
}

}  // namespace

TEST_CASE("Frame 0 shows the rates of the initial state, not zeros", "[app]") {
  const silt::test::TempFolder folder("run_frame_zero");
  auto solver = hydrostatic_dam_break();
  silt::app::run(solver, frame_options(folder.path, 1e-6), [](const auto&) {});
  auto evaluated = hydrostatic_dam_break();
  evaluated.evaluate_rates();
  check_frame_zero(folder.path, evaluated);
}

TEST_CASE("Frame 0 of a resumed run shows the rates of the restored state", "[app]") {
  const silt::test::TempFolder folder("run_frame_zero_restart");
  auto first = hydrostatic_dam_break();
  for (int k = 0; k < 5; ++k) first.step();
  const auto checkpoint = folder.path / "five.silt";
  silt::io::write_checkpoint(first, checkpoint);
  auto resumed = hydrostatic_dam_break();
  auto options = frame_options(folder.path / "resumed", first.time() + 1e-6);
  options.restart = checkpoint;
  silt::app::run(resumed, options, [](const auto&) {});
  auto evaluated = hydrostatic_dam_break();
  silt::io::read_checkpoint(evaluated, checkpoint);
  evaluated.evaluate_rates();
  check_frame_zero(folder.path / "resumed", evaluated);
}

TEST_CASE("A run stopped by the guard writes its last good state", "[app][health]") {
  const double first_step = small_dam_break(1e-12).step();
  auto solver = small_dam_break(0.999 * first_step);
  const silt::test::TempFolder folder("run_guard");
  silt::app::RunOptions options;
  options.dx = 0.05;
  options.t_end = 1.0;
  options.out = folder.path;
  options.quiet = true;
  std::string message;
  try {
    silt::app::run(solver, options, [](const auto&) {});
  } catch (const silt::SimulationError& e) {
    message = e.what();
  }
  INFO(message);
  REQUIRE(!message.empty());
  const auto checkpoint = silt::app::checkpoint_path(options, solver.steps());
  CHECK(message.find(checkpoint.string()) != std::string::npos);
  REQUIRE(std::filesystem::exists(checkpoint));
  CHECK(std::filesystem::exists(folder.path / "frames.pvd"));
  // No frames were asked for (frames_every = 0): the one frame is the last good state.
  CHECK(std::filesystem::exists(folder.path / "frames" / "frame_000000.vtu"));

  auto restored = small_dam_break(1e-12);
  silt::io::read_checkpoint(restored, checkpoint);
  CHECK(restored.steps() == solver.steps());
  CHECK(restored.time() == solver.time());
  CHECK(silt::io::state_hash(restored) == silt::io::state_hash(solver));
}
