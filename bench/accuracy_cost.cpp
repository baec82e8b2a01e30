// SPDX-License-Identifier: MIT
// What accuracy costs in time (issue 5 items 3-4, issue 7): analytic cases run with one knob
// changed at a time, each reporting its error against the analytic answer and the wall time of
// its stepping loop, and the step time of the water dam break with each optional policy on.
// Run through scripts/accuracy-vs-time.sh, which writes docs/data/ and the figure of
// docs/accuracy-vs-time.md; the measured numbers live there, not here.
//
// Usage: accuracy_cost analytic|policies [--quick]
//   analytic   CSV: case,knob,setting,particles,steps,wall_s,error,error_measure,repeats
//              - plane Poiseuille start-up (Morris et al. 1997, tests/solver/poiseuille):
//                relative L2 error of v_x at t = 0.2 s; knobs resolution, kernel, precision,
//                integrator, viscous stage, each against the baseline (quintic h = dx, double,
//                predictor-corrector, explicit, 20 particles across);
//              - Bingham plane Poiseuille (tests/solver/bingham_poiseuille): relative L2 error
//                against the analytic steady profile at t = 0.6 s, 10 particles across (the
//                explicit step falls as 1 / eta_max); knob eta_max, explicit and implicit
//                viscous stage;
//              - saturated bed at rest (tests/sediment/bed_at_rest, dx = 1 cm, 1 s): largest
//                layer error of P_eff against Terzaghi's (rho_sat - rho_w) g h2, relative to
//                its bottom value, for both effective-pressure models; knob c_0.
//              wall_s times the stepping loop only (steady_clock); a run under 5 s is repeated
//              3 times and wall_s is the median (the error does not change between repeats).
//   policies   CSV: scene,solver,policy,particles,ms_per_step,ms_min,ms_max,
//                   particle_steps_per_s,bytes_per_particle,timings,steps_per_timing
//              The water dam break of examples/water_dam_break (column L = 1 m, L / dx = 50):
//              median of 5 timings of 20 steps each, after 20 warm-up steps.
//   --quick    shrinks every run (end times / 10, coarser dam break, fewer timings): a smoke
//              check of the program and the script, not a measurement.
// Threads: SILT_NUM_THREADS (the script sets 1).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <silt/silt.hpp>
#include <string>
#include <vector>

#include "../examples/water_dam_break/water_dam_break.hpp"
#include "../tests/support/channel.hpp"

namespace {

using Clock = std::chrono::steady_clock;

bool quick = false;

/// One analytic run: what was changed, its size and cost, and its error.
struct Run {
  std::string case_name, knob, setting;
  std::size_t particles = 0, steps = 0;
  double wall_s = 0, error = 0;
  std::string error_measure;
  int repeats = 1;
};

void print_header() {
  std::printf("case,knob,setting,particles,steps,wall_s,error,error_measure,repeats\n");
}

void print(const Run& r) {
  std::printf("%s,%s,%s,%zu,%zu,%.6g,%.6g,%s,%d\n", r.case_name.c_str(), r.knob.c_str(),
              r.setting.c_str(), r.particles, r.steps, r.wall_s, r.error, r.error_measure.c_str(),
              r.repeats);
  std::fflush(stdout);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Runs `once` (returning a Run with its wall time), repeating it up to 3 times in all when the
/// first run was short, and reports the median wall time.
template <class Once>
Run measured(Once&& once) {
  Run run = once();
  std::vector<double> walls{run.wall_s};
  if (run.wall_s < 5.0)
    while (walls.size() < 3) walls.push_back(once().wall_s);
  run.wall_s = median(walls);
  run.repeats = static_cast<int>(walls.size());
  return run;
}

/// Steps `solver` until `t_end`; returns the wall time of the loop alone, s.
template <class Solver>
double step_until(Solver& solver, double t_end) {
  const auto start = Clock::now();
  while (solver.time() < t_end) solver.step();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// --- Plane channel (Morris, Fox & Zhu 1997) --------------------------------------------------

constexpr double channel_gap = 1e-3, channel_force = 1e-4, channel_rho = 1000;

/// The channel of tests/support/channel.hpp for any kernel and h / dx: as many wall layers as
/// the support needs and a period of three support widths (the neighbour search's fast path).
template <class Kernel>
struct KernelChannel {
  int cells = 20;
  double smoothing_ratio = 1.0;

  [[nodiscard]] double spacing() const { return channel_gap / cells; }
  [[nodiscard]] int layers() const {
    return static_cast<int>(std::ceil(Kernel::support_in_h * smoothing_ratio - 1e-9));
  }
  [[nodiscard]] double width() const { return 3 * layers() * spacing(); }

  [[nodiscard]] silt::SolverConfig<2> config() const {
    const double dx = spacing();
    silt::SolverConfig<2> c;
    c.particle_spacing = dx;
    c.gravity = {channel_force, 0};
    c.periodic = {true, false};
    c.smoothing_ratio = smoothing_ratio;
    c.domain = {{0, -(layers() + 1) * dx}, {width(), channel_gap + (layers() + 1) * dx}};
    return c;
  }

  [[nodiscard]] silt::Scene<2> scene() const {
    const double dx = spacing();
    silt::Scene<2> s(dx);
    s.add_fluid_block({{0, 0}, {width(), channel_gap}});
    s.add_boundary_block({{0, -layers() * dx}, {width(), 0}});
    s.add_boundary_block({{0, channel_gap}, {width(), channel_gap + layers() * dx}});
    return s;
  }
};

silt::eos::Linear slow_sound() {
  silt::eos::Linear eos;
  eos.speed_of_sound = 1e-3;  // Morris et al.'s low-Mach setup, well above the peak speed
  return eos;
}

/// Poiseuille start-up to t = 0.2 s: relative L2 error of v_x against the analytic series.
template <class Kernel, class... Policies>
Run poiseuille(const std::string& knob, const std::string& setting, int cells,
               double smoothing_ratio) {
  constexpr double nu = 1e-6;
  const double t_end = quick ? 0.02 : 0.2;
  return measured([&] {
    const KernelChannel<Kernel> channel{cells, smoothing_ratio};
    silt::Solver<2, Kernel, silt::viscosity::Laminar, silt::eos::Linear,
                 silt::boundary::DynamicNoSlip, Policies...>
        solver(channel.config(), channel.scene(), slow_sound(), silt::viscosity::Laminar{nu});
    Run run;
    run.case_name = "poiseuille";
    run.knob = knob;
    run.setting = setting;
    run.wall_s = step_until(solver, t_end);
    const silt::test::Channel series{channel_gap, channel_force};
    run.error = silt::test::Channel::l2_error(
        solver, [&](double y) { return series.poiseuille_velocity(y, solver.time(), nu); });
    run.particles = solver.size();
    run.steps = solver.steps();
    run.error_measure = "rel_L2_vx_t" + std::string(quick ? "0.02" : "0.2");
    return run;
  });
}

void poiseuille_sweep() {
  using silt::kernel::CubicSpline;
  using silt::kernel::QuinticSpline;
  using silt::kernel::WendlandC2;
  print(poiseuille<QuinticSpline>("baseline", "quintic h=dx double PC explicit 20", 20, 1.0));
  print(poiseuille<QuinticSpline>("resolution", "10 across", 10, 1.0));
  print(poiseuille<QuinticSpline>("resolution", "40 across", 40, 1.0));
  print(poiseuille<WendlandC2>("kernel", "WendlandC2 h=2dx", 20, 2.0));
  print(poiseuille<CubicSpline>("kernel", "CubicSpline h=1.3dx", 20, 1.3));
  print(poiseuille<QuinticSpline, silt::Precision<float>>("precision", "float", 20, 1.0));
  print(
      poiseuille<QuinticSpline, silt::integrator::Symplectic>("integrator", "Symplectic", 20, 1.0));
  print(poiseuille<QuinticSpline, silt::viscous_stage::Implicit>("viscous_stage", "implicit", 20,
                                                                 1.0));
}

// --- Bingham plane Poiseuille ------------------------------------------------------------------

/// Bingham channel (plug the middle quarter) to t = 0.6 s against the analytic steady profile.
template <class Stage>
Run bingham(double eta_max_over_mu_p, const std::string& stage_name) {
  constexpr double half_gap = channel_gap / 2, mu_p = 1e-3;
  constexpr double yield_stress = channel_rho * channel_force * half_gap / 4;
  const auto exact = [&](double y) {
    const double y_rel = std::abs(y - half_gap), y0 = yield_stress / (channel_rho * channel_force);
    const double r = std::max(y_rel, y0);
    return channel_rho * channel_force * (half_gap * half_gap - r * r) / (2 * mu_p) -
           yield_stress * (half_gap - r) / mu_p;
  };
  const double t_end = quick ? 0.06 : 0.6;
  return measured([&] {
    const KernelChannel<silt::kernel::QuinticSpline> channel{10, 1.0};
    silt::rheology::Bingham rheology;
    rheology.yield_stress = yield_stress;
    rheology.plastic_viscosity = mu_p;
    rheology.regularisation_exponent = 1e3 * mu_p / (channel_rho * channel_force * half_gap);
    rheology.eta_max = eta_max_over_mu_p * mu_p;
    using Viscosity = silt::viscosity::Rheological<silt::rheology::Bingham>;
    silt::Solver<2, silt::kernel::QuinticSpline, Viscosity, silt::eos::Linear,
                 silt::boundary::DynamicNoSlip, Stage>
        solver(channel.config(), channel.scene(), slow_sound(), Viscosity{rheology});
    char setting[64];
    std::snprintf(setting, sizeof setting, "eta_max %g mu_p %s", eta_max_over_mu_p,
                  stage_name.c_str());
    Run run;
    run.case_name = "bingham_poiseuille";
    run.knob = "eta_max " + stage_name;
    run.setting = setting;
    run.wall_s = step_until(solver, t_end);
    run.error = silt::test::Channel::l2_error(solver, exact);
    run.particles = solver.size();
    run.steps = solver.steps();
    run.error_measure = "rel_L2_vx_steady";
    return run;
  });
}

void bingham_sweep() {
  for (double ratio : {5.0, 15.0, 50.0})
    print(bingham<silt::viscous_stage::Explicit>(ratio, "explicit"));
  for (double ratio : {5.0, 15.0, 50.0})
    print(bingham<silt::viscous_stage::Implicit>(ratio, "implicit"));
}

// --- Saturated bed at rest ---------------------------------------------------------------------

/// The bed of tests/sediment/bed_at_rest (0.1 m of sediment under 0.1 m of water, 0.3 m wide,
/// dx = 1 cm): the largest interior layer error of P_eff against Terzaghi after `duration`.
template <class EffectivePressure>
Run bed_at_rest(const std::string& model, double sound_speed_factor) {
  constexpr double g = 9.81, dx = 0.01, width = 0.3, bed = 0.1, water = 0.1;
  constexpr double rho_w = 1000, rho_sat = 1890;
  const double duration = quick ? 0.05 : 1.0;
  return measured([&] {
    using Phases = silt::phase::WaterSediment<silt::rheology::MuI>;
    using Solver = silt::Solver<2, Phases, EffectivePressure, silt::boundary::DynamicNoSlip,
                                silt::diffusion::DeltaSph>;
    silt::Scene<2> scene(dx);
    scene.add_fluid_block({{0, 0}, {width, bed}}, silt::phase::sediment);
    scene.add_fluid_block({{0, bed}, {width, bed + water}}, silt::phase::water);
    silt::SolverConfig<2> config;
    config.particle_spacing = dx;
    const int layers = static_cast<int>(std::ceil(Solver::Kernel::support_in_h * 2.0));
    scene.add_tank({{0, 0}, {width, bed + water}}, layers);
    Phases phases;
    phases.sediment_rheology = silt::rheology::materials::spinewine_sand(50);
    phases.water_eos.speed_of_sound = phases.sediment_eos.speed_of_sound =
        sound_speed_factor * std::sqrt(g * (bed + water));
    phases.sediment_eos.reference_density = rho_sat;
    Solver solver(config, scene, phases);
    solver.initialise_at_rest();
    // Initial positions by id: layers are the initial rows.
    const auto& p = solver.particles();
    std::vector<silt::Vec<2, double>> start(solver.size());
    for (std::size_t i = 0; i < solver.size(); ++i)
      start[p.template get<silt::field::Id>()[i]] =
          p.template get<silt::field::Position>()[i].template cast<double>();

    Run run;
    run.case_name = "bed_at_rest";
    run.knob = "effective_pressure c0";
    char setting[64];
    std::snprintf(setting, sizeof setting, "%s c0=%g sqrt(gH)", model.c_str(), sound_speed_factor);
    run.setting = setting;
    run.wall_s = step_until(solver, duration);

    const double support = Solver::Kernel::support_in_h * solver.smoothing_length();
    const double bottom = (rho_sat - rho_w) * g * bed;
    std::map<long, std::pair<double, int>> layer;  // row -> (sum, count)
    const auto& id = p.template get<silt::field::Id>();
    const auto& phase = p.template get<silt::field::Phase>();
    const auto& kind = p.template get<silt::field::ParticleKind>();
    const auto& p_eff = p.template get<silt::field::EffectivePressure>();
    for (std::size_t i = 0; i < solver.size(); ++i) {
      if (kind[i] != silt::field::Kind::fluid || phase[i] != silt::phase::sediment) continue;
      const auto& x0 = start[id[i]];
      if (x0.x() < support || x0.x() > width - support) continue;
      auto& [sum, count] = layer[std::lround(std::floor(x0.y() / dx))];
      sum += static_cast<double>(p_eff[i]);
      ++count;
    }
    for (const auto& [row, entry] : layer) {
      const double h2 = bed - (static_cast<double>(row) + 0.5) * dx;
      const double terzaghi = (rho_sat - rho_w) * g * h2;
      run.error = std::max(run.error, std::abs(entry.first / entry.second - terzaghi) / bottom);
    }
    run.particles = solver.size();
    run.steps = solver.steps();
    run.error_measure = "max_layer_Peff_vs_Terzaghi";
    return run;
  });
}

void bed_sweep() {
  using silt::effective_pressure::FourtakasRogers;
  using silt::effective_pressure::TerzaghiColumn;
  for (double factor : {10.0, 20.0}) {
    print(bed_at_rest<TerzaghiColumn>("TerzaghiColumn", factor));
    print(bed_at_rest<FourtakasRogers>("FourtakasRogers", factor));
  }
}

// --- Step cost of the optional policies (water dam break) --------------------------------------

using silt::examples::WaterDamBreak;

struct StepCost {
  double median_ms = 0, min_ms = 0, max_ms = 0, bytes_per_particle = 0;
  std::size_t particles = 0;
  int timings = 0, steps_per_timing = 0;
};

template <class Solver>
StepCost time_steps(Solver& solver) {
  const int warm_up = quick ? 2 : 20, timings = quick ? 1 : 5, steps = quick ? 2 : 20;
  for (int k = 0; k < warm_up; ++k) solver.step();
  std::vector<double> ms;
  for (int t = 0; t < timings; ++t) {
    const auto start = Clock::now();
    for (int k = 0; k < steps; ++k) solver.step();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count() / steps);
  }
  StepCost cost;
  cost.median_ms = median(ms);
  cost.min_ms = *std::min_element(ms.begin(), ms.end());
  cost.max_ms = *std::max_element(ms.begin(), ms.end());
  cost.bytes_per_particle = solver.bytes_per_particle();
  cost.particles = solver.size();
  cost.timings = timings;
  cost.steps_per_timing = steps;
  return cost;
}

void print_cost(const std::string& scene, const std::string& solver, const std::string& policy,
                const StepCost& c) {
  std::printf("%s,%s,%s,%zu,%.4f,%.4f,%.4f,%.4g,%.1f,%d,%d\n", scene.c_str(), solver.c_str(),
              policy.c_str(), c.particles, c.median_ms, c.min_ms, c.max_ms,
              static_cast<double>(c.particles) / (1e-3 * c.median_ms), c.bytes_per_particle,
              c.timings, c.steps_per_timing);
  std::fflush(stdout);
}

WaterDamBreak dam_break_setup() {
  WaterDamBreak setup;
  setup.dx = setup.column_width / (quick ? 20.0 : 50.0);
  return setup;
}

double dam_break_sound_speed(const WaterDamBreak& setup) {
  return setup.sound_speed_factor * std::sqrt(2 * 9.81 * setup.column_height());
}

/// The scene of WaterDamBreak::make_solver for another single-phase solver type; `given` are
/// the policy objects beside the Tait equation (its viscosity).
template <class Solver, class... Given>
StepCost single_phase_cost(const Given&... given) {
  const WaterDamBreak setup = dam_break_setup();
  const double L = setup.column_width;
  silt::Scene<2> scene(setup.dx);
  scene.add_fluid_block({{0, 0}, {L, 2 * L}});
  silt::SolverConfig<2> config;
  config.particle_spacing = setup.dx;
  config.smoothing_ratio = setup.smoothing_ratio;
  const int layers =
      static_cast<int>(std::ceil(Solver::Kernel::support_in_h * setup.smoothing_ratio));
  scene.add_tank({{0, 0}, {4 * L, 3 * L}}, layers);
  silt::eos::Tait tait;
  tait.speed_of_sound = dam_break_sound_speed(setup);
  Solver solver(config, scene, tait, given...);
  solver.initialise_hydrostatic(setup.column_height());
  return time_steps(solver);
}

/// The Spinewine sand's solid fraction (porosity 0.47, NOTES.md), for the dilatancy model.
constexpr double sand_solid_fraction = 0.53;

/// The same tank and column in a two-phase solver type: all water (`sediment_height` 0, so no
/// pair is of unlike phases) or its lower `sediment_height` saturated sand.
template <class Solver, class... Given>
StepCost two_phase_cost(double sediment_height, typename Solver::Phases phases,
                        const Given&... given) {
  const WaterDamBreak setup = dam_break_setup();
  const double L = setup.column_width;
  silt::Scene<2> scene(setup.dx);
  if (sediment_height > 0)
    scene.add_fluid_block({{0, 0}, {L, sediment_height}}, silt::phase::sediment);
  scene.add_fluid_block({{0, sediment_height}, {L, 2 * L}}, silt::phase::water);
  if constexpr (Solver::template has_field<silt::field::SolidFraction>)  // the dilatancy model
    if (sediment_height > 0)
      scene.set_solid_fraction({{0, 0}, {L, sediment_height}}, silt::phase::sediment,
                               sand_solid_fraction);
  silt::SolverConfig<2> config;
  config.particle_spacing = setup.dx;
  config.smoothing_ratio = setup.smoothing_ratio;
  const int layers =
      static_cast<int>(std::ceil(Solver::Kernel::support_in_h * setup.smoothing_ratio));
  scene.add_tank({{0, 0}, {4 * L, 3 * L}}, layers);
  phases.water_eos.speed_of_sound = phases.sediment_eos.speed_of_sound =
      dam_break_sound_speed(setup);
  Solver solver(config, scene, phases, given...);
  solver.initialise_at_rest();
  return time_steps(solver);
}

void policy_sweep() {
  namespace d = silt::diffusion;
  namespace vs = silt::viscous_stage;
  namespace ep = silt::effective_pressure;
  std::printf(
      "scene,solver,policy,particles,ms_per_step,ms_min,ms_max,particle_steps_per_s,"
      "bytes_per_particle,timings,steps_per_timing\n");
  const WaterDamBreak setup = dam_break_setup();
  const silt::viscosity::Artificial artificial{setup.artificial_viscosity};
  const silt::viscosity::Laminar laminar{1e-6};  // water, m^2/s

  // Single phase: the example's solver (Artificial, DeltaSph) and what each policy adds to it.
  const std::string water = "water";
  print_cost(water, "single", "core (no diffusion)",
             single_phase_cost<silt::Solver<2>>(artificial));
  print_cost(water, "single", "DeltaSph (example)",
             single_phase_cost<silt::Solver<2, d::DeltaSph>>(artificial));
  print_cost(water, "single", "DeltaSph + Sps",
             single_phase_cost<silt::Solver<2, d::DeltaSph, silt::turbulence::Sps>>(artificial));
  print_cost(water, "single", "DeltaSph + Laminar",
             single_phase_cost<silt::Solver<2, d::DeltaSph, silt::viscosity::Laminar>>(laminar));
  print_cost(
      water, "single", "DeltaSph + Laminar + Implicit",
      single_phase_cost<silt::Solver<2, d::DeltaSph, silt::viscosity::Laminar, vs::Implicit>>(
          laminar));

  // Two phases: the all-water scene (what naming the sediment physics costs a water scene; no
  // pair is of unlike phases) and the column's lower half made sediment (pairs for the Grenier
  // term and the Owen law to act on).
  using Phases = silt::phase::WaterSediment<silt::rheology::MuI>;
  Phases phases;
  phases.sediment_rheology = silt::rheology::materials::spinewine_sand(1.0);
  Phases no_grenier = phases, no_owen = phases;
  no_grenier.interface_coefficient = 0;
  no_owen.mixture_viscosity = false;
  Phases capped = phases;
  capped.sediment_rheology = silt::rheology::materials::spinewine_sand(1e4);
  using Total = silt::Solver<2, Phases, ep::Total, d::DeltaSph>;
  using Terzaghi = silt::Solver<2, Phases, ep::TerzaghiColumn, d::DeltaSph>;
  using Fourtakas = silt::Solver<2, Phases, ep::FourtakasRogers, d::DeltaSph>;
  using TotalImplicit = silt::Solver<2, Phases, ep::Total, d::DeltaSph, vs::Implicit>;
  for (const double sediment : {0.0, setup.column_width}) {
    const std::string scene = sediment > 0 ? "water over sediment" : "water";
    print_cost(scene, "two-phase", "Total (K = 0.05 and Owen on)",
               two_phase_cost<Total>(sediment, phases));
    print_cost(scene, "two-phase", "Total K = 0", two_phase_cost<Total>(sediment, no_grenier));
    print_cost(scene, "two-phase", "Total Owen off", two_phase_cost<Total>(sediment, no_owen));
    print_cost(scene, "two-phase", "TerzaghiColumn", two_phase_cost<Terzaghi>(sediment, phases));
    print_cost(scene, "two-phase", "FourtakasRogers", two_phase_cost<Fourtakas>(sediment, phases));
    print_cost(scene, "two-phase", "Total + Implicit (eta_max 1)",
               two_phase_cost<TotalImplicit>(sediment, phases));
    if (sediment > 0)
      print_cost(scene, "two-phase", "Total + Implicit (eta_max 1e4)",
                 two_phase_cost<TotalImplicit>(sediment, capped));
  }
  // The dilatancy model (issue 17) against the same drained solver without it: mu(J) with the
  // sand's friction, phi = 0.53, the Darcy excess pore pressure on the Terzaghi column.
  const std::string sand = "water over sediment";
  print_cost(sand, "two-phase", "TerzaghiColumn + Implicit (eta_max 1e4)",
             two_phase_cost<silt::Solver<2, Phases, ep::TerzaghiColumn, d::DeltaSph, vs::Implicit>>(
                 setup.column_width, capped));
  using DilatantPhases = silt::phase::WaterSediment<silt::rheology::MuJ>;
  DilatantPhases dilatant;
  dilatant.sediment_rheology.mu_1 = capped.sediment_rheology.mu_s;
  dilatant.sediment_rheology.mu_2 = capped.sediment_rheology.mu_2;
  dilatant.sediment_rheology.fluid_viscosity = 1e-3;
  dilatant.sediment_rheology.eta_max = 1e4;
  ep::ExcessPorePressure<> pore;
  pore.permeability.grain_diameter = capped.sediment_rheology.grain_diameter;
  print_cost(
      sand, "two-phase", "ExcessPorePressure<TerzaghiColumn> + MuJ + Implicit (eta_max 1e4)",
      two_phase_cost<
          silt::Solver<2, DilatantPhases, ep::ExcessPorePressure<>, d::DeltaSph, vs::Implicit>>(
          setup.column_width, dilatant, pore));
}

}  // namespace

int main(int argc, char** argv) {
  std::string mode;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--quick") == 0)
      quick = true;
    else
      mode = argv[k];
  }
  if (mode == "analytic") {
    print_header();
    poiseuille_sweep();
    bingham_sweep();
    bed_sweep();
    return 0;
  }
  if (mode == "policies") {
    policy_sweep();
    return 0;
  }
  std::fprintf(stderr, "usage: accuracy_cost analytic|policies [--quick]\n");
  return 2;
}
