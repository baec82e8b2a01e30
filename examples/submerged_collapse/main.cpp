// SPDX-License-Identifier: MIT
// Submerged granular collapse (Rondon, Pouliquen & Aussillous 2011, Phys. Fluids 23, 073301): a
// saturated column of glass beads 6 cm long, loose (phi_0 = 0.55, 4.8 cm high, the default) or
// dense (phi_0 = 0.60, 4.2 cm: --packing dense), released at t = 0 in a tank of viscous fluid
// 10 cm deep. The default model (--pore-pressure hydrostatic) is the paper's drained one (mu(I),
// Terzaghi or Fourtakas-Rogers); --pore-pressure darcy is mu(J) with the critical-state
// dilatancy and the excess pore pressure p_e of Darcy flow through the grains (rheology::MuJ,
// effective_pressure::ExcessPorePressure on the drained model), not yet the default: it does
// not meet its validation (docs/validation.md). Writes ParaView frames, profiles.csv (t, x,
// free_surface, bed), front.csv (t, front_m, tip_m), pore_pressure.csv (t, excess_pa, total_pa,
// lithostatic_pa, grains, darcy_excess_pa, solid_fraction at the base under the column:
// SubmergedCollapse::BasePressure) and summary.json, with the comparison against the loose-case
// data (R_x of the paper's Eq. 35 at each profile time, the relative front error at the data times,
// the excess pore pressure at the base: p_e for the Darcy model, P_lith - P_t for the drained one),
// under --out. Measured results, resolutions and run times: docs/validation.md. Built with
// SILT_WITH_MPI it runs under `mpirun -np N submerged_collapse ...` (distributed::Mpi).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <silt/app/command_line.hpp>
#include <silt/app/profile_output.hpp>
#include <silt/app/run.hpp>
#include <string>
#include <vector>

#include "../common/processes.hpp"
#include "submerged_collapse.hpp"

namespace {

using silt::examples::RondonData;
using silt::examples::SubmergedCollapse;
using silt::examples::TimeSeries;

/// A summary key with a time in it: "rx_t0.66".
std::string timed_key(const std::string& prefix, double t) {
  return prefix + "_t" + silt::number_text(t);
}

/// Base-pressure samples every this much simulated time, s.
constexpr double pressure_interval = 0.01;

template <class Rheology, class EffectivePressure, class Stage>
int simulate(const SubmergedCollapse& setup, silt::app::RunOptions options,
             silt::app::ProfileRecorder& profiles, const std::string& model_name,
             const std::string& pore_model, const std::string& packing,
             const std::optional<RondonData>& data) {
  using Solver = silt::examples::on_processes_t<
      SubmergedCollapse::SolverWith<Rheology, EffectivePressure, Stage>>;
  auto solver = setup.template make_solver<Rheology, EffectivePressure, Stage, Solver>();
  solver.adopt();  // each process keeps its box's particles before anything is summed
  const bool first_process = silt::examples::reporting_process(solver, options);
  const double initial_grain_mass = setup.grain_mass(solver);
  const double initial_fluid_mass = setup.fluid_mass(solver);
  const double initial_grain_volume = setup.grain_volume(solver);
  const double initial_front = setup.deposit_front(setup.bed_profile(solver));
  const double initial_height = setup.bed_profile(solver).max().value_or(0.0);

  // The bed profile at each requested time, by time: those at the data's times give R_x.
  std::vector<std::pair<double, silt::analysis::Profile>> kept;
  silt::app::SeriesRecorder front_csv("front.csv", {"front_m", "tip_m"}, silt::app::front_interval);
  silt::app::SeriesRecorder pressure_csv(
      "pore_pressure.csv",
      {"excess_pa", "total_pa", "lithostatic_pa", "grains", "darcy_excess_pa", "solid_fraction"},
      pressure_interval);
  TimeSeries front, excess;
  silt::analysis::RestDetector rest(0.01);
  const auto report = silt::app::run(solver, options, [&](auto& s) {
    const double t = s.time();
    rest.update(t, setup.kinetic_energy(s));
    if (!front_csv.due(t) && !pressure_csv.due(t) && !profiles.due(t)) return;
    const auto bed = setup.bed_profile(s);
    const auto surface = setup.free_surface_profile(s);
    if (front_csv.due(t)) {
      const double f = setup.deposit_front(bed);
      front.add(t, f);
      front_csv.add(t, {f, setup.tip(s)});
    }
    if (pressure_csv.due(t)) {
      const auto base = setup.base_pressure(s, bed, surface);
      // The measured excess pore pressure: p_e where the Darcy model is on, else the drained
      // model's counterpart P_lith - P_t (SubmergedCollapse::BasePressure).
      excess.add(t, std::isnan(base.darcy_excess) ? base.excess() : base.darcy_excess);
      pressure_csv.add(
          t, {base.excess(), base.total, base.lithostatic, static_cast<double>(base.count),
              base.darcy_excess, base.solid_fraction});
    }
    profiles.sample(t, s.last_time_step(), [&](double label) {
      profiles.add(label, surface, bed);
      kept.emplace_back(label, bed);
    });
  });
  const auto final_bed = setup.bed_profile(solver);
  // The final state, unless the last profile was taken in the last step.
  const auto last_profile = profiles.last_time();
  if (!last_profile || solver.time() - *last_profile > static_cast<double>(solver.last_time_step()))
    profiles.add(solver.time(), setup.free_surface_profile(solver), final_bed);
  if (first_process) {
    front_csv.write(options.out);
    profiles.write(options.out);
    pressure_csv.write(options.out);
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto json = silt::app::summary("submerged_collapse", solver, options, report);
  const auto stop = rest.stop_time();
  json.set("effective_pressure", model_name)
      .set("pore_pressure", pore_model)
      .set("packing", packing)
      .set("initial_solid_fraction", setup.solid_fraction)
      .set("eta_max_pa_s", setup.eta_max)
      .set("sound_speed_m_per_s", setup.sound_speed())
      .set("initial_length_m", setup.column_length)
      .set("initial_height_m", setup.column_height)
      .set("initial_front_m", initial_front)
      .set("initial_deposit_height_m", initial_height)
      .set("front_m", setup.deposit_front(final_bed))
      .set("tip_m", setup.tip(solver))
      .set("final_height_m", final_bed.max().value_or(0.0))
      .set("stop_time_s", stop ? *stop : nan)
      .set("peak_kinetic_energy_j_per_m", rest.peak())
      .set("grain_mass_change", setup.grain_mass(solver) / initial_grain_mass - 1)
      .set("fluid_mass_change", setup.fluid_mass(solver) / initial_fluid_mass - 1)
      .set("grain_volume_change", setup.grain_volume(solver) / initial_grain_volume - 1)
      .set("buoyant_weight_pa", setup.buoyant_weight())
      .set("data_found", data.has_value());
  if constexpr (requires { solver.effective_pressure().solve_record(); }) {
    const auto& darcy = solver.effective_pressure().solve_record();
    json.set("darcy_solves", darcy.solves)
        .set("darcy_unconverged_solves", darcy.unconverged)
        .set("darcy_largest_unconverged_change_pa", darcy.largest_unconverged_change)
        .set("darcy_most_newton_iterations", darcy.most_newton_iterations)
        .set("darcy_newton_iterations_mean", darcy.newton_iterations_mean())
        .set("darcy_cg_iterations_mean", darcy.cg_iterations_mean())
        .set("minimum_confinement_pa", solver.effective_pressure().minimum_confinement);
  }

  // Comparison with the measurements: R_x (Eq. 35) per profile time, the relative front error
  // |model - data| / data at each measured time within the run, and the base pressure there.
  for (const auto& [t, label] : RondonData::profile_times) {
    double rx = nan;
    const auto model = std::find_if(kept.begin(), kept.end(),
                                    [t = t](const auto& entry) { return entry.first == t; });
    if (data && model != kept.end()) {
      const auto measured = std::find_if(data->profiles.begin(), data->profiles.end(),
                                         [t = t](const auto& p) { return p.t == t; });
      const auto points = SubmergedCollapse::points(model->second);
      rx = silt::analysis::profile_error(measured->points, points);
    }
    json.set(std::string("rx_t") + label, rx);
  }
  double worst_front = nan, sum_front = 0;
  int front_count = 0;
  if (data) {
    for (const auto& [t, measured] : data->front) {
      const double model = front.at(t);
      if (std::isnan(model)) continue;
      const double error = std::abs(model - measured) / measured;
      json.set(timed_key("front_error", t), error);
      json.set(timed_key("front_m", t), model);
      worst_front = std::isnan(worst_front) ? error : std::max(worst_front, error);
      sum_front += error;
      ++front_count;
    }
  }
  json.set("front_error_max", worst_front)
      .set("front_error_mean", front_count > 0 ? sum_front / front_count : nan);
  double sum_model = 0, sum_data = 0;
  int pressure_count = 0;
  if (data) {
    for (const auto& [t, measured] : data->excess_pore_pressure) {
      const double model = excess.at(t);
      if (std::isnan(model)) continue;
      json.set(timed_key("excess_pressure_pa", t), model);
      json.set(timed_key("excess_pressure_data_pa", t), measured);
      sum_model += model;
      sum_data += measured;
      ++pressure_count;
    }
  }
  json.set("excess_pressure_mean_pa", pressure_count > 0 ? sum_model / pressure_count : nan)
      .set("excess_pressure_data_mean_pa", pressure_count > 0 ? sum_data / pressure_count : nan)
      .set("excess_pressure_min_pa",
           excess.value.empty() ? nan : *std::min_element(excess.value.begin(), excess.value.end()))
      .set(
          "excess_pressure_max_pa",
          excess.value.empty() ? nan : *std::max_element(excess.value.begin(), excess.value.end()));
  if (first_process) silt::app::write_summary(options, json);
  silt::app::print_outputs(options, report, {"front.csv", "profiles.csv", "pore_pressure.csv"});
  if (first_process && !data && packing == "loose")
    std::cerr << "submerged_collapse: warning: no data under " << SILT_DATA_DIR
              << "/rondon2011: no comparison in summary.json\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const silt::examples::Processes processes(argc, argv);
  return silt::app::guarded_main("submerged_collapse", [&] {
    SubmergedCollapse setup;
    silt::app::RunOptions defaults;
    defaults.dx = setup.dx;
    defaults.t_end = 4.0;  // the last measured profile
    defaults.out = "out/submerged_collapse";
    defaults.frames_every = 0.1;
    silt::app::CommandLine cli(
        "submerged_collapse",
        "Loose submerged granular column (Rondon et al. 2011) released at t = 0 in a tank of "
        "viscous fluid; mu(I) sediment with Terzaghi (or Fourtakas-Rogers) effective pressure.",
        defaults);
    cli.add_option("--eta-max", setup.eta_max,
                   "cap on the mu(I) viscosity [Pa s]: larger is closer to a yield stress "
                   "(with --viscous-stage explicit the time step is proportional to 1 / eta_max); "
                   "1e4 with --pore-pressure darcy",
                   silt::app::Range::above(0));
    cli.add_option("--sound-speed-factor", setup.sound_speed_factor,
                   "c_0 of both phases as a multiple of sqrt(g h_f), h_f the fluid depth", 1.0,
                   100.0);
    std::string model = "terzaghi";
    cli.add_choice("--effective-pressure", model,
                   "drained pore-pressure model of the sediment's effective pressure",
                   {"terzaghi", "fourtakas-rogers"});
    std::string pore = "hydrostatic";
    cli.add_choice("--pore-pressure", pore,
                   "darcy: mu(J) with dilatancy and the excess pore pressure of Darcy flow through "
                   "the grains, on the implicit viscous stage with --eta-max 1e4 unless those are "
                   "given; hydrostatic: mu(I) on the drained model alone (the paper's)",
                   {"darcy", "hydrostatic"});
    std::string packing = "loose";
    cli.add_choice("--packing", packing,
                   "initial packing: loose (phi_0 = 0.55, h0 = 4.8 cm) or dense (phi_0 = 0.60, "
                   "h0 = 4.2 cm), l0 = 6 cm",
                   {"loose", "dense"});
    cli.add_option(
        "--confinement-floor", setup.confinement_floor,
        "darcy: lower bound of the grains' drained effective pressure, in units of the buoyant "
        "weight of half a particle layer, (rho_sat - rho_f) g dx / 2",
        0.0, 10.0);
    cli.add_option("--dilatancy-coefficient", setup.dilatancy_coefficient,
                   "darcy: K of the dilatancy law tan(psi) = K (phi - phi_eq)",
                   silt::app::Range::at_least(0));
    std::string stage = "explicit";  // see SubmergedCollapse::eta_max
    silt::app::add_viscous_stage_options(cli, stage, setup.implicit);
    std::vector<double> extra_times;
    cli.add_list("--profile-times", extra_times,
                 "extra times for profiles.csv [s], comma-separated, in [0, t-end] (besides 0, "
                 "the measured 0.66, 1.32, 2, 4 s and the final time)");
    cli.append_help("--dx", setup.dx_rule());
    if (!cli.parse(argc, argv)) {
      std::cout << cli.exit_text();
      return 0;
    }
    const silt::app::RunOptions options = cli.run();
    // 0, the data's profile times (their profiles give R_x) and the requested ones.
    std::vector<double> case_times = {0.0};
    for (const auto& [t, label] : RondonData::profile_times) case_times.push_back(t);
    silt::app::ProfileRecorder profiles(case_times, extra_times, options.t_end);
    setup.dx = options.dx;
    setup.set_packing(packing);
    const bool darcy = pore == "darcy";
    if (darcy) {  // unless the flags say otherwise: SubmergedCollapse::dilatant_eta_max
      if (!cli.given("--viscous-stage")) stage = "implicit";
      if (!cli.given("--eta-max")) setup.eta_max = SubmergedCollapse::dilatant_eta_max;
    }
    setup.validate();  // before any output folder exists
    silt::app::set_thread_count(options.threads);
    // The loose-case data compare only with the loose column.
    const auto data = packing == "loose" ? RondonData::load(SILT_DATA_DIR) : std::nullopt;
    using silt::effective_pressure::ExcessPorePressure;
    using silt::effective_pressure::FourtakasRogers;
    using silt::effective_pressure::TerzaghiColumn;
    using silt::rheology::MuI;
    using silt::rheology::MuJ;
    const bool terzaghi = model != "fourtakas-rogers";
    return silt::app::with_viscous_stage(stage, [&]<class Stage>(Stage) {
      const auto run = [&]<class Rheology, class Model>() {
        return simulate<Rheology, Model, Stage>(setup, options, profiles, model, pore, packing,
                                                data);
      };
      if (darcy)
        return terzaghi ? run.template operator()<MuJ, ExcessPorePressure<TerzaghiColumn>>()
                        : run.template operator()<MuJ, ExcessPorePressure<FourtakasRogers>>();
      return terzaghi ? run.template operator()<MuI, TerzaghiColumn>()
                      : run.template operator()<MuI, FourtakasRogers>();
    });
  });
}
