// SPDX-License-Identifier: MIT
/// @file
/// The examples' run loop: step to the end time, write frames, report progress and summary.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <silt/app/command_line.hpp>
#include <silt/app/progress.hpp>
#include <silt/io/atomic_file.hpp>
#include <silt/io/checkpoint.hpp>
#include <silt/io/json.hpp>
#include <silt/io/particle_frame.hpp>
#include <silt/io/vtk.hpp>
#include <silt/solver/health.hpp>
#include <string>

namespace silt::app {

/// What a finished run measured.
struct RunReport {
  std::size_t steps = 0;
  double simulated_seconds = 0;
  double wall_seconds = 0;
  double particle_steps_per_second = 0;
  std::uint64_t state_hash = 0;  ///< io::state_hash of the final state
};

/// Something done every `interval` of simulated time (never if interval <= 0), first at `next`.
struct Cadence {
  double interval;
  double next;
  /// Whether it is due at time t; if so, moves `next` past t.
  bool due(double t) {
    if (interval <= 0 || t < next) return false;
    while (next <= t) next += interval;
    return true;
  }
};

/// The checkpoint file of step `steps` under <out>/checkpoints/: zero-padded, so that the
/// names sort by time.
[[nodiscard]] inline std::filesystem::path checkpoint_path(const RunOptions& options,
                                                           std::size_t steps) {
  std::string name = std::to_string(steps);
  name.insert(0, name.size() < 12 ? 12 - name.size() : 0, '0');
  return options.out / "checkpoints" / ("checkpoint_" + name + ".silt");
}

/// Runs `solver` to options.t_end, first restoring options.restart if given. Writes a frame
/// at the start and every options.frames_every (none if 0) to <out>/frames.pvd and
/// <out>/frames/, a checkpoint every options.checkpoint_every, calls `after_step(solver)` after
/// every step (for the example's own measurements) and shows progress on stderr unless quiet.
template <class Solver, class AfterStep>
RunReport run(Solver& solver, const RunOptions& options, AfterStep&& after_step) {
  if (!options.restart.empty()) io::read_checkpoint(solver, options.restart);
  std::filesystem::create_directories(options.out);
  io::VtkSeries frames(options.out);
  Cadence frame_cadence{options.frames_every, solver.time()};
  auto maybe_frame = [&] {
    if (frame_cadence.due(solver.time())) frames.write(solver.time(), io::particle_frame(solver));
  };
  Cadence checkpoint_cadence{options.checkpoint_every, solver.time() + options.checkpoint_every};
  auto maybe_checkpoint = [&] {
    if (!checkpoint_cadence.due(solver.time())) return;
    std::filesystem::create_directories(options.out / "checkpoints");
    io::write_checkpoint(solver, checkpoint_path(options, solver.steps()));
  };
  const std::size_t first_step = solver.steps();
  Progress progress(options.t_end, solver.size(), options.quiet);
  maybe_frame();
  after_step(solver);
  while (solver.time() < options.t_end) {
    try {
      solver.step();
    } catch (const SimulationError& error) {
      if constexpr (Solver::restores_last_good_state) {
        // The solver is back at the last good state: keep it as a frame and a checkpoint.
        frames.write(solver.time(), io::particle_frame(solver));
        std::filesystem::create_directories(options.out / "checkpoints");
        const auto checkpoint = checkpoint_path(options, solver.steps());
        io::write_checkpoint(solver, checkpoint);
        throw SimulationError(std::string(error.what()) + "; that state is written to " +
                              checkpoint.string() + " and as the last frame of " +
                              (options.out / "frames.pvd").string());
      } else {
        throw;
      }
    }
    after_step(solver);
    maybe_frame();
    maybe_checkpoint();
    progress.update(solver.time(), solver.steps());
  }
  progress.finish(solver.time(), solver.steps());
  RunReport report;
  report.steps = solver.steps() - first_step;
  report.simulated_seconds = solver.time();
  report.state_hash = io::state_hash(solver);
  report.wall_seconds = progress.wall_seconds();
  report.particle_steps_per_second =
      static_cast<double>(report.steps) * static_cast<double>(solver.size()) / report.wall_seconds;
  return report;
}

/// 16 hexadecimal digits.
[[nodiscard]] inline std::string hex(std::uint64_t value) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int k = 15; k >= 0; --k, value >>= 4) text[static_cast<std::size_t>(k)] = digits[value & 15];
  return text;
}

/// The summary.json keys every example writes; the example adds its own before saving.
template <class Solver>
[[nodiscard]] io::JsonObject summary(std::string case_name, const Solver& solver,
                                     const RunOptions& options, const RunReport& report) {
  io::JsonObject json;
  json.set("case", case_name)
      .set("particles", solver.size())
      .set("fluid_particles", solver.fluid_count())
      .set("steps", report.steps)
      .set("dx", options.dx)
      .set("threads", options.threads)
      .set("simulated_seconds", report.simulated_seconds)
      .set("wall_seconds", report.wall_seconds)
      .set("particle_steps_per_second", report.particle_steps_per_second)
      .set("bytes_per_particle", solver.bytes_per_particle())
      .set("smoothing_ratio", solver.config().smoothing_ratio)
      .set("state_hash", hex(report.state_hash))
      .set("removed_particles", solver.removed_count());
  if constexpr (Solver::implicit_viscosity) {
    const auto& solves = solver.viscous_solves();
    json.set("viscous_stage", "implicit")
        .set("viscous_tolerance", solver.viscous_stage().tolerance)
        .set("viscous_solves", solves.solves)
        .set("viscous_iterations_mean", solves.solves > 0 ? static_cast<double>(solves.iterations) /
                                                                static_cast<double>(solves.solves)
                                                          : 0.0)
        .set("viscous_iterations_max", solves.max_iterations);
  } else {
    json.set("viscous_stage", "explicit");
  }
  return json;
}

/// Writes <out>/summary.json atomically.
inline void write_summary(const RunOptions& options, const io::JsonObject& json) {
  io::write_file_atomically(options.out / "summary.json", json.dump());
}

}  // namespace silt::app
