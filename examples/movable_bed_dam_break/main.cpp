// SPDX-License-Identifier: MIT
// Dam break on a movable bed (Spinewine 2005; Spinewine & Zech 2007): 0.35 m of water behind
// x = 3 m over a saturated sand bed 0.1 m thick in a flume 6 m long, released at t = 0.
// --effective-pressure picks the pore-pressure model of the sand's mu(I) rheology: the
// paper's Terzaghi water column (default) or Fourtakas & Rogers (2016). Writes ParaView frames,
// profiles.csv (t, x, free_surface, bed), front.csv (t, front_m) and summary.json under --out.
//
// Profiles are written at 0, 0.25, 0.5, 0.75 and 1.0 s (the paper's times, those up to
// t-end) and at --profile-times, each at the first step at or after the time and labelled
// with it; bed = top of the sand, free_surface = top of the water, m above the flume floor,
// empty where the phase is absent. front.csv holds the water front every 0.005 s.
// Score a profile with score_profiles (examples/score_profiles).
// Built with SILT_WITH_MPI it runs under `mpirun -np N movable_bed_dam_break ...`
// (distributed::Mpi); the profiles, the front and the masses are combined over the processes.
//
// Measured results (steps, wall times, R_x between the models, the resolutions and the knobs):
// docs/validation.md, the movable-bed table, and docs/accuracy-vs-time.md.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <silt/app/command_line.hpp>
#include <silt/app/profile_output.hpp>
#include <silt/app/run.hpp>
#include <string>
#include <vector>

#include "movable_bed_dam_break.hpp"

namespace {

using silt::examples::MovableBedDamBreak;

/// The profile times: 0 and the paper's, s (Spinewine 2005 measured at these; Table 1).
constexpr double case_profile_times[] = {0.0, 0.25, 0.5, 0.75, 1.0};

/// Runs the dam break with effective-pressure model EffectivePressure and viscous stage Stage;
/// writes every output.
template <class EffectivePressure, class Stage>
int simulate(const MovableBedDamBreak& setup, silt::app::RunOptions options,
             const std::string& model, silt::app::ProfileRecorder& profiles) {
  using Solver =
      silt::examples::on_processes_t<MovableBedDamBreak::SolverWith<EffectivePressure, Stage>>;
  auto solver = setup.make_solver<EffectivePressure, Stage, Solver>();
  solver.adopt();  // each process keeps its box's particles before anything is summed
  const bool first_process = silt::examples::reporting_process(solver, options);
  const double initial_mass = setup.fluid_mass(solver);
  const double initial_sediment = setup.sediment_mass(solver);
  silt::app::SeriesRecorder front_csv("front.csv", {"front_m"}, silt::app::front_interval);
  const auto report = silt::app::run(solver, options, [&](const auto& s) {
    const double t = s.time();
    if (front_csv.due(t)) front_csv.add(t, {setup.front(s)});
    profiles.sample(t, s.last_time_step(), [&](double label) {
      profiles.add(label, setup.free_surface_profile(s), setup.bed_profile(s));
    });
  });
  const double front = setup.front(solver);

  if (first_process) {
    front_csv.write(options.out);
    profiles.write(options.out);
  }
  const auto bed = setup.bed_profile(solver);
  double lowest_bed = setup.bed_thickness;
  for (std::size_t k = 0; k < bed.stations.count; ++k)
    lowest_bed = std::min(lowest_bed, bed.has(k) ? bed.height[k] : 0.0);
  auto json = silt::app::summary("movable_bed_dam_break", solver, options, report);
  json.set("effective_pressure", model)
      .set("mass_error", setup.fluid_mass(solver) / initial_mass - 1)
      .set("sediment_mass_error", setup.sediment_mass(solver) / initial_sediment - 1)
      .set("eta_max_pa_s", setup.eta_max)
      .set("sound_speed_m_per_s", setup.sound_speed())
      .set("saturated_density_kg_per_m3", setup.saturated_density())
      .set("flume_length_m", setup.flume_length)
      .set("bed_thickness_m", setup.bed_thickness)
      .set("water_depth_m", setup.water_depth)
      .set("gate_position_m", setup.reservoir_length)
      .set("final_front_m", front)
      .set("ritter_front_m", setup.ritter_front(solver.time()))
      .set("lowest_bed_m", lowest_bed);
  if (first_process) silt::app::write_summary(options, json);
  silt::app::print_outputs(options, report, {"front.csv", "profiles.csv"});
  if (front > setup.flume_length - 2 * setup.dx)
    std::cerr << "movable_bed_dam_break: warning: the water reached the end of the flume\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const silt::examples::Processes processes(argc, argv);
  return silt::app::guarded_main("movable_bed_dam_break", [&] {
    MovableBedDamBreak setup;
    silt::app::RunOptions defaults;
    defaults.dx = setup.dx;
    defaults.t_end = 1.0;
    defaults.out = "out/movable_bed_dam_break";
    defaults.frames_every = 0.05;
    silt::app::CommandLine cli(
        "movable_bed_dam_break",
        "Dam break on a movable bed (Spinewine 2005): 0.35 m of water behind x = 3 m over a "
        "saturated sand bed 0.1 m thick in a flume 6 m long; water and mu(I) sand.",
        defaults);
    std::string model(silt::examples::terzaghi_name);
    cli.add_choice("--effective-pressure", model,
                   "pore-pressure model of the sand: the paper's Terzaghi water column or "
                   "Fourtakas & Rogers (2016)",
                   {std::string(silt::examples::terzaghi_name),
                    std::string(silt::examples::fourtakas_rogers_name)});
    cli.add_option("--eta-max", setup.eta_max,
                   "cap on the mu(I) viscosity [Pa s]: larger holds the bed below yield better "
                   "(with --viscous-stage explicit the time step is proportional to 1 / eta_max)",
                   silt::app::Range::above(0));
    cli.add_option("--sound-speed-factor", setup.sound_speed_factor,
                   "c_0 of both phases as a multiple of sqrt(g H), H = 0.45 m the total depth", 1.0,
                   100.0);
    cli.add_option("--smoothing-ratio", setup.smoothing_ratio,
                   "h / dx (the walls get ceil(2 h / dx) layers)", 1.0, 4.0);
    cli.add_option("--cfl", setup.cfl,
                   "Courant number of the time step: dt = cfl min(h / (c_0 + max |mu_ij|), "
                   "sqrt(h / |a|))",
                   silt::app::Range{0.0, 1.0, true, false});
    std::string stage = "implicit";
    silt::app::add_viscous_stage_options(cli, stage, setup.implicit);
    std::vector<double> extra_times;
    cli.add_list("--profile-times", extra_times,
                 "extra times for profiles.csv [s], comma-separated, in [0, t-end] (besides "
                 "0, 0.25, 0.5, 0.75 and 1 s)");
    cli.append_help("--dx", setup.dx_rule());
    if (!cli.parse(argc, argv)) {
      std::cout << cli.exit_text();
      return 0;
    }
    const silt::app::RunOptions& options = cli.run();
    silt::app::ProfileRecorder profiles(case_profile_times, extra_times, options.t_end);
    setup.dx = options.dx;
    setup.validate();  // before any output folder exists
    silt::app::set_thread_count(options.threads);

    using silt::effective_pressure::FourtakasRogers;
    using silt::effective_pressure::TerzaghiColumn;
    const bool terzaghi = model == silt::examples::terzaghi_name;
    return silt::app::with_viscous_stage(stage, [&]<class Stage>(Stage) {
      return terzaghi ? simulate<TerzaghiColumn, Stage>(setup, options, model, profiles)
                      : simulate<FourtakasRogers, Stage>(setup, options, model, profiles);
    });
  });
}
