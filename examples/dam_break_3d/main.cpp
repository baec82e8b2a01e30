// SPDX-License-Identifier: MIT
// The 3D dam break against a box of MARIN (Kleefsman et al. 2005; SPHERIC benchmark 2). Writes
// ParaView frames, gauges.csv (t, H1_m ... H4_m, every 0.01 s) and summary.json under --out; with
// the measured heights (SILT_DATA_DIR/kleefsman2005) the summary holds each gauge's error.
// summary.json also gives when each gauge first read more than 2 cm (arrival_H1_s ...).
// Built with SILT_WITH_MPI it runs under `mpirun -np N dam_break_3d ...` (distributed::Mpi):
// frames as .pvtu over the processes' pieces, checkpoints in pieces, one summary.
#include <array>
#include <cmath>
#include <iostream>
#include <silt/app/command_line.hpp>
#include <silt/app/run.hpp>
#include <silt/io/atomic_file.hpp>
#include <sstream>
#include <string>

#include "../common/processes.hpp"
#include "../common/water_options.hpp"
#include "dam_break_3d.hpp"

namespace {

/// Runs the case in solver S and writes its outputs.
template <class S>
void run_case(const silt::examples::MarinDamBreak& setup, silt::app::RunOptions options) {
  auto solver = setup.make_solver<S>();
  const bool first_process = silt::examples::reporting_process(solver, options);
  const auto data = silt::examples::MarinData::load(SILT_DATA_DIR);
  if (!data && !options.quiet)
    std::cerr << "dam_break_3d: warning: no data under " << SILT_DATA_DIR
              << "/kleefsman2005: the summary has no gauge errors\n";
  std::ostringstream csv;
  csv << "t,H1_m,H2_m,H3_m,H4_m\n";
  csv.precision(6);
  // Each gauge's mean |h - h_measured| over the samples, and the samples counted; the first
  // sample at which each gauge reads more than 2 cm (the surge's arrival; -1 while dry).
  std::array<double, 4> abs_error{};
  std::size_t compared = 0;
  std::array<double, 4> arrival{-1, -1, -1, -1};
  double next_sample = 0;
  const auto report = silt::app::run(solver, options, [&](const auto& s) {
    if (s.time() < next_sample) return;
    while (next_sample <= s.time()) next_sample += 0.01;  // also after a restart
    const bool compare = data && s.time() <= data->end_time();
    csv << s.time();
    for (int k = 0; k < 4; ++k) {
      const double h = setup.gauge_height(s, k);
      csv << ',' << h;
      if (h > 0.02 && arrival[static_cast<std::size_t>(k)] < 0)
        arrival[static_cast<std::size_t>(k)] = s.time();
      if (compare) abs_error[static_cast<std::size_t>(k)] += std::abs(h - data->at(k, s.time()));
    }
    csv << '\n';
    if (compare) ++compared;
  });

  if (first_process) silt::io::write_file_atomically(options.out / "gauges.csv", csv.str());
  auto json = silt::app::summary("dam_break_3d", solver, options, report);
  const auto l = setup.lengths();
  json.set("tank_length_m", l.tank_length)
      .set("column_length_m", l.column_length)
      .set("column_height_m", l.column_height);
  for (int k = 0; k < 4; ++k)
    json.set("arrival_H" + std::to_string(k + 1) + "_s", arrival[static_cast<std::size_t>(k)]);
  if (data && compared > 0) {
    for (int k = 0; k < 4; ++k)
      json.set("mean_abs_error_H" + std::to_string(k + 1) + "_m",
               abs_error[static_cast<std::size_t>(k)] / static_cast<double>(compared));
  }
  if (first_process) silt::app::write_summary(options, json);
  silt::app::print_outputs(options, report, {"gauges.csv"});
}

}  // namespace

int main(int argc, char** argv) {
  const silt::examples::Processes processes(argc, argv);
  return silt::app::guarded_main("dam_break_3d", [&] {
    silt::examples::MarinDamBreak setup;
    silt::app::RunOptions defaults;
    defaults.dx = setup.dx;
    defaults.t_end = 6.0;
    defaults.out = "out/dam_break_3d";
    defaults.frames_every = 0.1;
    silt::app::CommandLine cli("dam_break_3d",
                               "Water column 0.55 m high released against a box in a 3.22 m tank "
                               "(MARIN, Kleefsman et al. 2005).",
                               defaults);
    silt::examples::add_water_options(cli, setup);
    std::string precision = "double";
    silt::examples::add_precision_option(cli, precision);
    cli.append_help("--dx", setup.dx_rule() + "; lengths are rounded to whole spacings");
    if (!cli.parse(argc, argv)) {
      std::cout << cli.exit_text();
      return 0;
    }
    silt::app::RunOptions options = cli.run();
    setup.dx = options.dx;
    setup.validate();  // before any output folder exists
    silt::app::set_thread_count(options.threads);
    using silt::examples::on_processes_t;
    if (precision == "float")
      run_case<on_processes_t<silt::examples::MarinDamBreak::FloatSolver>>(setup, options);
    else
      run_case<on_processes_t<silt::examples::MarinDamBreak::Solver>>(setup, options);
    return 0;
  });
}
