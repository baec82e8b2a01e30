// SPDX-License-Identifier: MIT
// The implicit viscous stage (viscous_stage::Implicit, issue 7) against the explicit term and
// analytic solutions, in the plane channel of Morris, Fox & Zhu (1997, J. Comput. Phys. 136):
// plates L = 1 mm apart, rho = 1000 kg/m^3, periodic along the flow, driven by a body force F.
// References and tolerances:
// - Newtonian start-up (nu = 1e-6 m^2/s, F = 1e-4 m/s^2, 20 particles across): implicit and
//   explicit at the same step, 0.3 of the explicit viscous bound 0.125 h^2 / nu, agree within 1%
//   (relative L2 over the fluid, issue 7) at every sample time; the implicit one matches the
//   analytic series within the 2% of tests/solver/poiseuille.
// - Bingham (the plug of tests/solver/bingham_poiseuille, eta_max = 15 mu_p, 10 particles
//   across): implicit and explicit at the explicit viscous bound agree within 1% at steady
//   state.
// - The split at explicit_below (Bingham, as above): the same 1% against the explicit term.
// - Stiff: nu = 1e-3 m^2/s, F = 0.1 m/s^2, fixed step 100 x the explicit bound. The implicit
//   steady profile matches the analytic one within 2% and the speed never exceeds the analytic
//   peak by more than 2% (no growth), with predictor-corrector and with leapfrog (one solve per
//   step); the explicit scheme at that step grows past 10 x the
//   peak (measured 6e10 x within 160 steps; it is stable up to 4 x the bound).
// - Adaptive step: with the implicit stage the solver's step is the CFL bound, above 10 x
//   the explicit viscous bound here.
// - 3D: the same Newtonian channel, 10 particles across, periodic in x and z, implicit at the
//   CFL step (16 x the viscous bound): the analytic series within 3% at t = 0.5 s.
#include <catch2/catch.hpp>
#include <cmath>
#include <silt/rheology/bingham.hpp>
#include <silt/silt.hpp>
#include <silt/viscosity/rheological.hpp>
#include <silt/viscous_stage/implicit.hpp>
#include <utility>
#include <vector>

#include "support/channel.hpp"

namespace {

constexpr double gap = 1e-3, rho = 1000;

template <class... Policies>
using ChannelSolver = silt::Solver<2, silt::kernel::QuinticSpline, silt::eos::Linear,
                                   silt::boundary::DynamicNoSlip, Policies...>;

silt::eos::Linear slow_sound() {
  silt::eos::Linear eos;
  eos.speed_of_sound = 1e-3;  // Morris et al.'s low-Mach setup, well above the peak speed
  return eos;
}

/// Fluid v_x by particle id.
template <class Solver>
std::vector<double> velocity_by_id(const Solver& solver) {
  const auto& p = solver.particles();
  const auto& id = p.template get<silt::field::Id>();
  const auto& v = p.template get<silt::field::Velocity>();
  const auto& kind = p.template get<silt::field::ParticleKind>();
  std::vector<double> out(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (kind[i] == silt::field::Kind::fluid) out[id[i]] = static_cast<double>(v[i][0]);
  return out;
}

/// ||a - b|| / ||b||.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, norm = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    diff += (a[k] - b[k]) * (a[k] - b[k]);
    norm += b[k] * b[k];
  }
  return std::sqrt(diff / norm);
}

double viscous_bound(double dx, double nu) { return 0.125 * dx * dx / nu; }  // h = dx here

/// Newtonian channel, nu and F given, at a fixed step (0: adaptive); v_x by id at each time.
template <class... Policies>
std::vector<std::vector<double>> newtonian_run(const silt::test::Channel& channel, double nu,
                                               double fixed_step, const std::vector<double>& times,
                                               double* last_step = nullptr) {
  auto config = channel.config();
  config.fixed_time_step = fixed_step;
  ChannelSolver<silt::viscosity::Laminar, Policies...> solver(config, channel.scene(), slow_sound(),
                                                              silt::viscosity::Laminar{nu});
  std::vector<std::vector<double>> out;
  for (double t : times) {
    while (solver.time() < t - 1e-12) solver.step();
    out.push_back(velocity_by_id(solver));
  }
  if (last_step) *last_step = static_cast<double>(solver.last_time_step());
  return out;
}

/// The Bingham channel's body force [m/s^2] and plastic viscosity [Pa s].
constexpr double plug_force = 1e-4, mu_p = 1e-3;

/// The Bingham channel's rheology (tests/solver/bingham_poiseuille): the plug is the middle
/// quarter of the gap, eta_max = 15 mu_p.
silt::rheology::Bingham bingham_plug() {
  constexpr double half_gap = gap / 2;
  silt::rheology::Bingham bingham;
  bingham.yield_stress = rho * plug_force * half_gap / 4;
  bingham.plastic_viscosity = mu_p;
  bingham.regularisation_exponent = 1e3 * mu_p / (rho * plug_force * half_gap);
  bingham.eta_max = 15 * mu_p;
  return bingham;
}

/// Relative L2 error of v_x by id against the analytic start-up series at time t.
template <class Solver>
double analytic_error(const Solver& solver, const silt::test::Channel& channel, double nu) {
  return silt::test::Channel::l2_error(
      solver, [&](double y) { return channel.poiseuille_velocity(y, solver.time(), nu); });
}

}  // namespace

TEST_CASE("Implicit and explicit viscosity agree on Newtonian Poiseuille flow",
          "[viscous_stage][physics]") {
  constexpr double nu = 1e-6;
  const silt::test::Channel channel{gap, 1e-4, 20};
  const double step = 0.3 * viscous_bound(channel.spacing(), nu);
  const std::vector<double> times = {0.0225, 0.1125, 0.5};
  const auto explicit_v = newtonian_run<>(channel, nu, step, times);
  const auto implicit_v = newtonian_run<silt::viscous_stage::Implicit>(channel, nu, step, times);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double difference = relative_difference(implicit_v[k], explicit_v[k]);
    INFO("t = " << times[k] << " s: implicit against explicit " << difference);
    CHECK(difference < 0.01);
  }

  auto config = channel.config();
  config.fixed_time_step = step;
  ChannelSolver<silt::viscosity::Laminar, silt::viscous_stage::Implicit> solver(
      config, channel.scene(), slow_sound(), silt::viscosity::Laminar{nu});
  for (double t : times) {
    while (solver.time() < t - 1e-12) solver.step();
    const double error = analytic_error(solver, channel, nu);
    INFO("t = " << t << " s: implicit against the analytic series " << error);
    CHECK(error < 0.02);
  }
}

// With explicit_below at 5 mu_p the sheared layers by the walls (eta about 1.3 mu_p there) go
// to the force pass and the plug (15 mu_p) to the solve; the split run agrees with the explicit
// one within the same 1%. It fails without the force pass's share (no viscosity by the walls)
// or with both (the walls' pairs counted twice).
TEST_CASE("Implicit and explicit viscosity agree on Bingham Poiseuille flow",
          "[viscous_stage][physics][rheology]") {
  const silt::test::Channel channel{gap, plug_force, 10};
  const silt::rheology::Bingham bingham = bingham_plug();
  using Viscosity = silt::viscosity::Rheological<silt::rheology::Bingham>;
  using ImplicitSolver = ChannelSolver<Viscosity, silt::viscous_stage::Implicit>;
  auto config = channel.config();
  config.fixed_time_step = viscous_bound(channel.spacing(), bingham.eta_max / rho);
  const auto run = [&](auto& solver) {
    while (solver.time() < 0.6) solver.step();
    return velocity_by_id(solver);
  };
  ChannelSolver<Viscosity> explicit_solver(config, channel.scene(), slow_sound(),
                                           Viscosity{bingham});
  ImplicitSolver implicit_solver(config, channel.scene(), slow_sound(), Viscosity{bingham});
  const auto explicit_v = run(explicit_solver);
  const double difference = relative_difference(run(implicit_solver), explicit_v);
  INFO("steady state: implicit against explicit " << difference);
  CHECK(difference < 0.01);

  silt::viscous_stage::Implicit split;
  split.explicit_below = 5 * mu_p;
  ImplicitSolver split_solver(config, channel.scene(), slow_sound(), Viscosity{bingham}, split);
  const double split_difference = relative_difference(run(split_solver), explicit_v);
  const auto& p = split_solver.particles();
  const auto& eta = p.get<silt::field::DynamicViscosity>();
  const auto& kind = p.get<silt::field::ParticleKind>();
  std::size_t below = 0, above = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (kind[i] == silt::field::Kind::fluid) (eta[i] < split.explicit_below ? below : above) += 1;
  INFO("split at 5 mu_p against explicit " << split_difference << "; " << below
                                           << " fluid particles below the split, " << above
                                           << " above");
  CHECK(split_difference < 0.01);
  CHECK(below > 0);  // both parts of the split take part
  CHECK(above > 0);
  // A particle below the split keeps v* exactly: no viscous acceleration from the solve, even
  // where it was above the split at an earlier solve (a warm start from that solve's a_v left a
  // remainder of it there).
  const auto& a_viscous = p.get<silt::field::ViscousAcceleration>();
  std::size_t below_with_solve_acceleration = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (kind[i] == silt::field::Kind::fluid && eta[i] < split.explicit_below)
      below_with_solve_acceleration += a_viscous[i] != silt::Vec<2, double>::Zero();
  CHECK(below_with_solve_acceleration == 0);
  // The step keeps the explicit bound of the split's pairs, eta below 2 explicit_below.
  CHECK(split.explicit_kinematic_viscosity(split_solver) == Approx(2 * split.explicit_below / rho));

  silt::viscous_stage::Implicit bad = split;
  bad.explicit_below = -1;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("explicit_below"));
  bad.explicit_below = 1e-3;
  bad.picard_iterations = 1;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("picard_iterations = 0"));
}

// Picard iterations re-solve with eta from the solved velocity: for the Bingham plug at the
// explicit bound the lagged eta is already within 1% of them, and each stage then takes
// 1 + picard_iterations solves.
TEST_CASE("Picard iterations of the implicit viscous stage", "[viscous_stage][rheology]") {
  const silt::test::Channel channel{gap, plug_force, 10};
  const silt::rheology::Bingham bingham = bingham_plug();
  using Viscosity = silt::viscosity::Rheological<silt::rheology::Bingham>;
  using Solver = ChannelSolver<Viscosity, silt::viscous_stage::Implicit>;
  auto config = channel.config();
  config.fixed_time_step = 4 * viscous_bound(channel.spacing(), bingham.eta_max / rho);
  silt::viscous_stage::Implicit picard;
  picard.picard_iterations = 2;
  Solver lagged(config, channel.scene(), slow_sound(), Viscosity{bingham});
  Solver iterated(config, channel.scene(), slow_sound(), Viscosity{bingham}, picard);
  while (lagged.time() < 0.3) lagged.step();
  while (iterated.time() < 0.3) iterated.step();
  const double difference = relative_difference(velocity_by_id(iterated), velocity_by_id(lagged));
  INFO("Picard against lagged eta: " << difference);
  CHECK(difference < 0.01);
  CHECK(iterated.viscous_solves().solves == 3 * 2 * iterated.steps());
  CHECK(lagged.viscous_solves().solves == 2 * lagged.steps());
}

namespace {
/// The stiff channel (nu = 1e-3 m^2/s, F = 0.1 m/s^2) at a fixed step 100 x the explicit viscous
/// bound, implicit, to steady state: the steady error and the largest speed over the peak.
template <class... Policies>
std::pair<double, double> stiff_implicit_run() {
  constexpr double nu = 1e-3, force = 0.1;
  const silt::test::Channel channel{gap, force, 20};
  auto config = channel.config();
  config.fixed_time_step = 100 * viscous_bound(channel.spacing(), nu);
  const double peak = force * gap * gap / (8 * nu);
  const double steady = 5 * gap * gap / nu;  // the slowest mode has decayed to e^-49
  ChannelSolver<silt::viscosity::Laminar, silt::viscous_stage::Implicit, Policies...> solver(
      config, channel.scene(), slow_sound(), silt::viscosity::Laminar{nu});
  double max_speed = 0;
  while (solver.time() < steady) {
    solver.step();
    for (const auto& v : std::as_const(solver).particles().template get<silt::field::Velocity>())
      max_speed = std::max(max_speed, v.norm());
  }
  return {analytic_error(solver, channel, nu), max_speed / peak};
}
}  // namespace

TEST_CASE("Implicit viscosity is stable and accurate at 100 times the explicit viscous step",
          "[viscous_stage][physics][stability]") {
  constexpr double nu = 1e-3, force = 0.1;
  const silt::test::Channel channel{gap, force, 20};
  const double step = 100 * viscous_bound(channel.spacing(), nu);
  auto config = channel.config();
  config.fixed_time_step = step;
  const double peak = force * gap * gap / (8 * nu);
  const double steady = 5 * gap * gap / nu;  // the slowest mode has decayed to e^-49

  const auto [error, max_speed] = stiff_implicit_run<>();
  INFO("step " << step << " s: steady error " << error << ", max speed " << max_speed
               << " x the analytic peak");
  CHECK(error < 0.02);
  CHECK(max_speed < 1.02);
  // The leapfrog integrator solves once per step, over the whole step (integrator/leapfrog.hpp).
  const auto [leapfrog_error, leapfrog_max_speed] =
      stiff_implicit_run<silt::integrator::Leapfrog>();
  INFO("leapfrog: steady error " << leapfrog_error << ", max speed " << leapfrog_max_speed
                                 << " x the analytic peak");
  CHECK(leapfrog_error < 0.02);
  CHECK(leapfrog_max_speed < 1.02);

  ChannelSolver<silt::viscosity::Laminar> explicit_solver(config, channel.scene(), slow_sound(),
                                                          silt::viscosity::Laminar{nu});
  double explicit_max_speed = 0;
  while (explicit_solver.time() < steady && explicit_max_speed < 10 * peak) {
    explicit_solver.step();
    for (const auto& v : explicit_solver.particles().get<silt::field::Velocity>())
      explicit_max_speed = std::max(explicit_max_speed, v.norm());
  }
  INFO("explicit at the same step: max speed " << explicit_max_speed / peak << " x the peak");
  CHECK(explicit_max_speed > 10 * peak);
}

TEST_CASE("With implicit viscosity the adaptive step ignores the viscous bound",
          "[viscous_stage]") {
  constexpr double nu = 1e-6;
  const silt::test::Channel channel{gap, 1e-4, 20};
  double implicit_step = 0, explicit_step = 0;
  newtonian_run<silt::viscous_stage::Implicit>(channel, nu, 0, {0.05}, &implicit_step);
  newtonian_run<>(channel, nu, 0, {0.05}, &explicit_step);
  const double bound = viscous_bound(channel.spacing(), nu);
  INFO("implicit step " << implicit_step << " s, explicit " << explicit_step << " s, viscous bound "
                        << bound << " s");
  CHECK(explicit_step <= bound * (1 + 1e-9));
  CHECK(implicit_step > 10 * bound);
}

TEST_CASE("The implicit solve reports its iterations and a failed solve is an error",
          "[viscous_stage][health]") {
  constexpr double nu = 1e-6;
  const silt::test::Channel channel{gap, 1e-4, 20};
  silt::viscous_stage::Implicit stage;
  stage.tolerance = 1e-10;
  ChannelSolver<silt::viscosity::Laminar, silt::viscous_stage::Implicit> solver(
      channel.config(), channel.scene(), slow_sound(), silt::viscosity::Laminar{nu}, stage);
  for (int k = 0; k < 5; ++k) solver.step();
  const auto& statistics = solver.viscous_solves();
  INFO("solves " << statistics.solves << ", iterations " << statistics.iterations << ", last "
                 << statistics.last.iterations << " to " << statistics.last.residual);
  CHECK(statistics.solves == 10);  // two stages a step
  CHECK(statistics.iterations > 0);
  CHECK(statistics.last.converged);
  CHECK(statistics.last.residual <= stage.tolerance);

  stage.max_iterations = 1;
  ChannelSolver<silt::viscosity::Laminar, silt::viscous_stage::Implicit> starved(
      channel.config(), channel.scene(), slow_sound(), silt::viscosity::Laminar{nu}, stage);
  const auto before = velocity_by_id(starved);
  CHECK_THROWS_WITH(starved.step(),
                    Catch::Contains("did not converge") && Catch::Contains("after 1 iterations"));
  CHECK(starved.steps() == 0);
  CHECK(starved.time() == 0.0);
  CHECK(velocity_by_id(starved) == before);  // back at the last good state

  stage.tolerance = 0;
  CHECK_THROWS_WITH(
      (ChannelSolver<silt::viscosity::Laminar, silt::viscous_stage::Implicit>(
          channel.config(), channel.scene(), slow_sound(), silt::viscosity::Laminar{nu}, stage)),
      Catch::Contains("viscous_stage::Implicit.tolerance"));
}

TEST_CASE("Implicit viscosity in 3D matches the analytic Poiseuille series",
          "[viscous_stage][physics]") {
  constexpr double nu = 1e-6, force = 1e-4;
  constexpr int cells = 10, layers = 3;
  const double dx = gap / cells, width = 9 * dx;
  silt::SolverConfig<3> config;
  config.particle_spacing = dx;
  config.smoothing_ratio = 1.0;
  config.gravity = {force, 0, 0};
  config.periodic = {true, false, true};
  config.domain = {{0, -(layers + 1) * dx, 0}, {width, gap + (layers + 1) * dx, width}};
  silt::Scene<3> scene(dx);
  scene.add_fluid_block({{0, 0, 0}, {width, gap, width}});
  scene.add_boundary_block({{0, -layers * dx, 0}, {width, 0, width}});
  scene.add_boundary_block({{0, gap, 0}, {width, gap + layers * dx, width}});
  silt::Solver<3, silt::kernel::QuinticSpline, silt::eos::Linear, silt::boundary::DynamicNoSlip,
               silt::viscosity::Laminar, silt::viscous_stage::Implicit>
      solver(config, scene, slow_sound(), silt::viscosity::Laminar{nu});
  while (solver.time() < 0.5) solver.step();
  const silt::test::Channel channel{gap, force, cells};
  const double error = analytic_error(solver, channel, nu);
  INFO(solver.steps() << " steps of " << solver.last_time_step() << " s (viscous bound "
                      << viscous_bound(dx, nu) << " s): L2 error " << error);
  CHECK(error < 0.03);
  CHECK(solver.last_time_step() > 10 * viscous_bound(dx, nu));
}
