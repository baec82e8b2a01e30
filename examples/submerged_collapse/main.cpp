// SPDX-License-Identifier: MIT
// Submerged granular collapse, loose case (Rondon, Pouliquen & Aussillous 2011, Phys. Fluids 23,
// 073301): a saturated column of glass beads 6 cm long and 4.8 cm high released at t = 0 in a
// tank of viscous fluid 10 cm deep. Writes ParaView frames, profiles.csv (t, x, free_surface,
// bed), front.csv (t, front_m, tip_m), pore_pressure.csv (t, excess_pa, total_pa,
// lithostatic_pa, grains; the definition is SubmergedCollapse::BasePressure's) and
// summary.json, with the comparison against the measured data (R_x of the paper's Eq. 35 at
// each profile time, the relative front error at the data times, the base pressure), under
// --out.
//
// Measured (one thread, shared 2-core machine under load, so wall times are 2.5-3 x the CPU
// times given; default flags except --dx, t_end = 4 s, `--threads 1 --frames-every 0`):
//   --dx 0.002 (default): 6992 particles, 50241 steps, 848 s CPU (2100 s wall)
//   --dx 0.003:           3312 particles, 33569 steps, 259 s CPU
//   --dx 0.004:           2012 particles, 25172 steps, 108 s CPU
// R_x (the paper's Eq. 35) at 0.66, 1.32, 2, 4 s:
//   dx 2 mm: 0.024, 0.023, 0.023, 0.046;  3 mm: 0.030, 0.022, 0.014, 0.031;
//   4 mm: 0.021, 0.017, 0.026, 0.045 (all below the 0.05).
// Front, relative error at the measured 0.085, 0.636, 1.314, 1.907, 2.585, 3.22, 3.941 s:
//   dx 2 mm: 0.05, 0.13, 0.21, 0.19, 0.12, 0.08, 0.09 (max 0.21, mean 0.12; 19.2 cm at 4 s
//   against 21.2 cm); 3 mm: max 0.19, mean 0.10; 4 mm: max 0.33, mean 0.26 (14.4 cm at 4 s).
//   The model's front is short of the data by 2-4 cm between 0.6 and 2 s at every dx, and the
//   runout is not converged in dx: beyond about 14 cm the deposit is a sheet one or two
//   particles thick (the measured tail is 1-5 mm thick) that creeps on under the viscosity cap
//   (the grains' kinetic energy is below 1% of its peak from 1.2 s at 2 mm, yet the front moves
//   3.6 cm more). The paper's dx = 1 mm (about 26000 particles, about 1e5 steps) would cost about
//   8 x the 2 mm run, some 2 h of CPU, hence the 2 mm default.
// Base pressure (SubmergedCollapse::BasePressure: P_lith - P_t, the model's counterpart of the
// excess pore pressure): -16 to +3 Pa at the measured 1.13, 1.97, 3.38 s at every dx (mean
// -9 Pa at 2 mm) against +133, +144, +126 Pa measured: the wrong sign and 10 x too small. The
// Terzaghi pore pressure is hydrostatic by construction, so the loose column's liquefaction
// (its excess pore pressure carries a third of the grains' buoyant weight, 388 Pa, for
// seconds) is absent; the mu(I) friction therefore acts on the full buoyant weight, which is
// the likely reason the front lags. The case is in the viscous regime (Rondon et al. 2011), where
// the friction depends on the viscous number J = eta_f |gamma_dot| / P_eff (Boyer, Guazzelli &
// Pouliquen 2011, Phys. Rev. Lett. 107, 188301) rather than on I; at |gamma_dot| ~ 5 1/s and
// P_eff ~ 200 Pa their law gives mu - mu_s ~ 0.04 against 0.004 from mu(I), so a viscous-regime
// rheology alone would slow the front further: the missing physics is the dilatancy - pore
// pressure coupling (Pailha & Pouliquen 2009, J. Fluid Mech. 633).
// eta_max: see SubmergedCollapse::eta_max.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <silt/app/command_line.hpp>
#include <silt/app/profile_output.hpp>
#include <silt/app/run.hpp>
#include <string>
#include <vector>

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

template <class EffectivePressure, class Stage>
int simulate(const SubmergedCollapse& setup, const silt::app::RunOptions& options,
             silt::app::ProfileRecorder& profiles, const std::string& model_name,
             const std::optional<RondonData>& data) {
  auto solver = setup.template make_solver<EffectivePressure, Stage>();
  const double initial_grain_mass = setup.grain_mass(solver);
  const double initial_fluid_mass = setup.fluid_mass(solver);
  const double initial_grain_volume = setup.grain_volume(solver);
  const double initial_front = setup.deposit_front(setup.bed_profile(solver));
  const double initial_height = setup.bed_profile(solver).max().value_or(0.0);

  // The bed profile at each requested time, by time: those at the data's times give R_x.
  std::vector<std::pair<double, silt::analysis::Profile>> kept;
  silt::app::SeriesRecorder front_csv("front.csv", {"front_m", "tip_m"}, silt::app::front_interval);
  silt::app::SeriesRecorder pressure_csv("pore_pressure.csv",
                                         {"excess_pa", "total_pa", "lithostatic_pa", "grains"},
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
      excess.add(t, base.excess());
      pressure_csv.add(
          t, {base.excess(), base.total, base.lithostatic, static_cast<double>(base.count)});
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
  front_csv.write(options.out);
  profiles.write(options.out);
  pressure_csv.write(options.out);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto json = silt::app::summary("submerged_collapse", solver, options, report);
  const auto stop = rest.stop_time();
  json.set("effective_pressure", model_name)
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
  silt::app::write_summary(options, json);
  silt::app::print_outputs(options, report, {"front.csv", "profiles.csv", "pore_pressure.csv"});
  if (!data)
    std::cerr << "submerged_collapse: warning: no data under " << SILT_DATA_DIR
              << "/rondon2011: no comparison in summary.json\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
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
                   "(with --viscous-stage explicit the time step is proportional to 1 / eta_max)",
                   silt::app::Range::above(0));
    cli.add_option("--sound-speed-factor", setup.sound_speed_factor,
                   "c_0 of both phases as a multiple of sqrt(g h_f), h_f the fluid depth", 1.0,
                   100.0);
    std::string model = "terzaghi";
    cli.add_choice("--effective-pressure", model,
                   "pore-pressure model of the sediment's effective pressure",
                   {"terzaghi", "fourtakas-rogers"});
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
    setup.validate();  // before any output folder exists
    silt::app::set_thread_count(options.threads);
    const auto data = RondonData::load(SILT_DATA_DIR);
    using silt::effective_pressure::FourtakasRogers;
    using silt::effective_pressure::TerzaghiColumn;
    const bool terzaghi = model != "fourtakas-rogers";
    return silt::app::with_viscous_stage(stage, [&]<class Stage>(Stage) {
      return terzaghi ? simulate<TerzaghiColumn, Stage>(setup, options, profiles, model, data)
                      : simulate<FourtakasRogers, Stage>(setup, options, profiles, model, data);
    });
  });
}
