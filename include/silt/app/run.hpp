// SPDX-License-Identifier: MIT
/// @file
/// The examples' run loop: step to the end time, write frames, report progress and summary.json.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <silt/app/command_line.hpp>
#include <silt/app/progress.hpp>
#include <silt/core/number_text.hpp>
#include <silt/io/atomic_file.hpp>
#include <silt/io/checkpoint.hpp>
#include <silt/io/json.hpp>
#include <silt/io/particle_frame.hpp>
#include <silt/io/vtk.hpp>
#include <silt/solver/health.hpp>
#include <silt/version.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace silt::app {

/// What a finished run measured.
struct RunReport {
  std::size_t steps = 0;           ///< the solver's steps from t = 0 (a resumed run's included)
  std::size_t steps_this_run = 0;  ///< the steps this invocation took
  double simulated_seconds = 0;
  double wall_seconds = 0;
  double particle_steps_per_second = 0;  ///< of this invocation's steps
  std::size_t frames_written = 0;
  std::size_t checkpoints_written = 0;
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

/// "<p> processes, " for a run on several processes, else nothing.
template <class Solver>
[[nodiscard]] std::string processes(const Solver& solver) {
  const int size = solver.decomposition().size();
  return size > 1 ? std::to_string(size) + " processes, " : std::string();
}

/// The banner run() prints on stdout: "<program>: <n> particles (<m> fluid), dx = <dx> m,
/// <k> threads, to t = <t_end> s, output in <out>" (with "<p> processes, " before dx for a
/// distributed run), after "resuming <file> at t = ..." for a restart. Every process must
/// call it: it sums the counts over them.
template <class Solver>
[[nodiscard]] std::string banner(const Solver& solver, const RunOptions& options) {
  std::string text = options.program.empty() ? "run" : options.program;
  text += ": ";
  if (!options.restart.empty()) {
    text += "resuming " + options.restart.string() +
            " at t = " + silt::number_text(solver.time(), 6) + " s (step " +
            std::to_string(solver.steps()) + "), ";
  }
  text += std::to_string(solver.decomposition().sum(solver.size())) + " particles (" +
          std::to_string(solver.decomposition().sum(solver.fluid_count())) + " fluid), " +
          processes(solver) + "dx = " + silt::number_text(options.dx) + " m, " +
          std::to_string(options.threads) + (options.threads == 1 ? " thread" : " threads") +
          ", to t = " + silt::number_text(options.t_end) + " s, output in " + options.out.string();
  return text;
}

/// Runs `solver` to options.t_end, first restoring options.restart if given. Prints banner() on
/// stdout, writes a frame at the start and every options.frames_every (none if 0) to
/// <out>/frames.pvd and <out>/frames/, a checkpoint every options.checkpoint_every, calls
/// `after_step(solver)` at the start and after every step (for the example's own measurements)
/// and shows progress on stderr; quiet prints neither banner nor progress.
///
/// The rates of the initial (or restored) state are evaluated first, so that frame 0 and the
/// first measurement show its pressure, effective pressure, viscosity, strain and density
/// rates rather than the zeros of fields no step has computed yet (a checkpoint of a
/// composition whose integrator carries the rates restores them instead). That rewrites
/// transient fields only (with boundary::Extrapolated also the walls' density, from the fluid,
/// which the first step does again), so the run stays bit-identical: the same state_hash. With a
/// distributed solver there is no halo outside a step, so frame 0's rates near the boxes'
/// faces miss the other processes' neighbours; every process must call run().
template <class Solver, class AfterStep>
RunReport run(Solver& solver, const RunOptions& options, AfterStep&& after_step) {
  if (!options.restart.empty()) io::read_checkpoint(solver, options.restart);
  if (!solver.rates_current()) solver.evaluate_rates();
  const auto& group = solver.decomposition();
  const std::string banner_text = banner(solver, options);  // on every process: it sums counts
  if (!options.quiet) {
    std::printf("%s\n", banner_text.c_str());
    std::fflush(stdout);
  }
  std::filesystem::create_directories(options.out);
  io::VtkSeries frames(options.out, options.frame_encoding, group.rank(), group.size());
  Cadence frame_cadence{options.frames_every, solver.time()};
  auto maybe_frame = [&] {
    if (frame_cadence.due(solver.time())) frames.write(solver.time(), io::particle_frame(solver));
  };
  Cadence checkpoint_cadence{options.checkpoint_every, solver.time() + options.checkpoint_every};
  std::size_t checkpoints = 0;
  auto maybe_checkpoint = [&] {
    if (!checkpoint_cadence.due(solver.time())) return;
    std::filesystem::create_directories(options.out / "checkpoints");
    io::write_checkpoint(solver, checkpoint_path(options, solver.steps()));
    ++checkpoints;
  };
  const std::size_t first_step = solver.steps();
  Progress progress(options.t_end, group.sum(solver.size()), options.quiet);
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
    progress.update(solver.time(), solver.steps() - first_step);
  }
  progress.finish(solver.time(), solver.steps() - first_step);
  RunReport report;
  report.steps = solver.steps();
  report.steps_this_run = solver.steps() - first_step;
  report.simulated_seconds = solver.time();
  report.frames_written = frames.frames_written();
  report.checkpoints_written = checkpoints;
  report.state_hash = io::state_hash(solver);
  report.wall_seconds = progress.wall_seconds();
  report.particle_steps_per_second = static_cast<double>(report.steps_this_run) *
                                     static_cast<double>(group.sum(solver.size())) /
                                     report.wall_seconds;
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
      .set("silt_version", SILT_VERSION_STRING)
      .set("particles", solver.decomposition().sum(solver.size()))
      .set("fluid_particles", solver.decomposition().sum(solver.fluid_count()))
      .set("processes", solver.decomposition().size())
      .set("steps", report.steps)
      .set("steps_this_run", report.steps_this_run)
      .set("force_evaluations", solver.evaluations())
      .set("neighbour_sorts", solver.neighbour_sorts())
      .set("dx", options.dx)
      .set("threads", options.threads)
      .set("simulated_seconds", report.simulated_seconds)
      .set("wall_seconds", report.wall_seconds)
      .set("particle_steps_per_second", report.particle_steps_per_second)
      .set("bytes_per_particle", solver.bytes_per_particle())
      .set("precision", sizeof(typename Solver::scalar_type) == 4 ? "float" : "double")
      .set("smoothing_ratio", solver.config().smoothing_ratio)
      .set("cfl", solver.config().cfl)
      .set("state_hash", hex(report.state_hash))
      .set("removed_particles", solver.decomposition().sum(solver.removed_count()));
  if constexpr (Solver::implicit_viscosity) {
    const auto& solves = solver.viscous_solves();
    json.set("viscous_stage", "implicit")
        .set("viscous_tolerance", solver.viscous_stage().tolerance)
        .set("viscous_explicit_below_pa_s", solver.viscous_stage().explicit_below)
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

/// The line an example prints on stdout once every output is written: "<program>: wrote
/// summary.json, <files>, <n> frames (frames.pvd) and <k> checkpoints (checkpoints/) in <out>".
[[nodiscard]] inline std::string outputs_line(const RunOptions& options, const RunReport& report,
                                              std::initializer_list<std::string_view> files) {
  std::vector<std::string> items = {"summary.json"};
  for (const std::string_view file : files) items.emplace_back(file);
  const auto counted = [](std::size_t n, const char* one, const char* many, const char* where) {
    return std::to_string(n) + (n == 1 ? one : many) + where;
  };
  if (report.frames_written > 0)
    items.push_back(counted(report.frames_written, " frame", " frames", " (frames.pvd)"));
  if (report.checkpoints_written > 0) {
    items.push_back(
        counted(report.checkpoints_written, " checkpoint", " checkpoints", " (checkpoints/)"));
  }
  std::string text = (options.program.empty() ? "run" : options.program) + ": wrote ";
  for (std::size_t k = 0; k < items.size(); ++k) {
    text += (k == 0 ? "" : k + 1 == items.size() ? " and " : ", ") + items[k];
  }
  return text + " in " + options.out.string();
}

/// Prints outputs_line() on stdout unless options.quiet.
inline void print_outputs(const RunOptions& options, const RunReport& report,
                          std::initializer_list<std::string_view> files) {
  if (options.quiet) return;
  std::printf("%s\n", outputs_line(options, report, files).c_str());
  std::fflush(stdout);
}

}  // namespace silt::app
