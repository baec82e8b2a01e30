// SPDX-License-Identifier: MIT
// integrator::Leapfrog (kick-drift-kick, Price et al. 2018, PASA 35, e031) in a small water dam
// break: a column 0.2 m wide and 0.4 m high in a tank 0.8 m long, dx = 0.02 m, dynamic walls,
// delta-SPH. References and tolerances:
// - One force evaluation per step, the first step's included: N steps cost N + 1 evaluations
//   (PredictorCorrector 2 N); a step after the state was reached through a non-const solver
//   evaluates again, one after const access does not.
// - Second order in time: with fixed steps dt, dt/2 and dt/4 the fluid positions' RMS
//   difference from a run at dt/16 falls at least 3 x per halving (4 x for second order, 2 x for
//   first), as it does for PredictorCorrector.
// - The rates a step carries into the next follow the particles through the sort into cells:
//   the wall particles, whose acceleration is zero, never move (with the rates left behind by
//   the sort a wall particle took a fluid particle's acceleration within 50 steps in the
//   movable-bed dam break).
// - The dam break's front after 0.3 s agrees with PredictorCorrector's within one spacing.
#include <catch2/catch.hpp>
#include <cmath>
#include <silt/silt.hpp>
#include <utility>
#include <vector>

#include "water_dam_break/water_dam_break.hpp"

namespace {

using silt::examples::WaterDamBreak;  // its front(): the rightmost fluid particle + dx/2

constexpr double dx = 0.02, column = 0.2, g = 9.81;

template <class... Policies>
using Tank = silt::Solver<2, silt::diffusion::DeltaSph, Policies...>;
using LeapfrogTank = Tank<silt::integrator::Leapfrog>;

template <class S>
S dam_break(double fixed_step = 0) {
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {column, 2 * column}});
  scene.add_tank({{0, 0}, {4 * column, 3 * column}}, 4);  // 2 h deep, h = 2 dx
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  config.fixed_time_step = fixed_step;
  silt::eos::Tait tait;
  tait.speed_of_sound = 10 * std::sqrt(2 * g * 2 * column);
  S solver(config, scene, tait);
  solver.initialise_hydrostatic(2 * column);
  return solver;
}

/// Positions by particle id.
template <class S>
std::vector<silt::Vec<2, double>> positions_by_id(const S& solver) {
  const auto& p = solver.particles();
  const auto& id = p.template get<silt::field::Id>();
  const auto& x = p.template get<silt::field::Position>();
  std::vector<silt::Vec<2, double>> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[id[i]] = x[i];
  return out;
}

/// Fluid positions by id at t_end with fixed steps t_end / steps.
template <class S>
std::vector<silt::Vec<2, double>> fluid_at(double t_end, int steps) {
  auto solver = dam_break<S>(t_end / steps);
  for (int k = 0; k < steps; ++k) solver.step();
  auto x = positions_by_id(std::as_const(solver));
  x.resize(solver.fluid_count());  // the scene adds the fluid first: ids 0 .. fluid_count - 1
  return x;
}

double rms_difference(const std::vector<silt::Vec<2, double>>& a,
                      const std::vector<silt::Vec<2, double>>& b) {
  double sum = 0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace

TEST_CASE("Leapfrog evaluates the rates once per step", "[integrator]") {
  auto leapfrog = dam_break<LeapfrogTank>();
  auto predictor_corrector = dam_break<Tank<>>();
  for (int k = 0; k < 20; ++k) {
    leapfrog.step();
    predictor_corrector.step();
  }
  CHECK(leapfrog.evaluations() == 21);
  CHECK(predictor_corrector.evaluations() == 40);
  CHECK(leapfrog.rates_current());

  static_cast<void>(std::as_const(leapfrog).particles());  // reading keeps the rates
  leapfrog.step();
  CHECK(leapfrog.evaluations() == 22);

  static_cast<void>(leapfrog.particles());  // the state may have changed: evaluate again
  CHECK_FALSE(leapfrog.rates_current());
  leapfrog.step();
  CHECK(leapfrog.evaluations() == 24);
}

TEST_CASE("Leapfrog is second order in time", "[integrator][physics]") {
  // 0.05 s: the column has started to fall and spread (the front moves about 0.3 dx).
  constexpr double t_end = 0.05;
  const auto check_order = [&]<class S>(const char* name, S*) {
    const auto reference = fluid_at<S>(t_end, 3200);
    std::vector<double> errors;
    for (int steps : {200, 400, 800})
      errors.push_back(rms_difference(fluid_at<S>(t_end, steps), reference));
    INFO(name << ": RMS position errors " << errors[0] << ", " << errors[1] << ", " << errors[2]
              << " m at dt = " << t_end / 200 << " s, /2, /4");
    CHECK(errors[0] / errors[1] > 3);
    CHECK(errors[1] / errors[2] > 3);
  };
  check_order("Leapfrog", static_cast<LeapfrogTank*>(nullptr));
  check_order("PredictorCorrector", static_cast<Tank<>*>(nullptr));
}

TEST_CASE("Leapfrog's carried rates follow the particles through the sort", "[integrator]") {
  auto solver = dam_break<LeapfrogTank>();
  const auto start = positions_by_id(std::as_const(solver));
  while (solver.time() < 0.3) solver.step();
  const auto& p = std::as_const(solver).particles();
  const auto& kind = p.get<silt::field::ParticleKind>();
  const auto& id = p.get<silt::field::Id>();
  const auto& x = p.get<silt::field::Position>();
  const auto& v = p.get<silt::field::Velocity>();
  double wall_speed = 0, wall_shift = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (kind[i] == silt::field::Kind::fluid) continue;
    wall_speed = std::max(wall_speed, v[i].norm());
    wall_shift = std::max(wall_shift, (x[i] - start[id[i]]).norm());
  }
  INFO(solver.steps() << " steps: wall particles' largest speed " << wall_speed
                      << " m/s and displacement " << wall_shift << " m");
  CHECK(wall_speed == 0);
  CHECK(wall_shift == 0);

  auto predictor_corrector = dam_break<Tank<>>();
  while (predictor_corrector.time() < solver.time()) predictor_corrector.step();
  INFO("front at " << solver.time() << " s: Leapfrog " << WaterDamBreak::front(solver)
                   << " m, PredictorCorrector " << WaterDamBreak::front(predictor_corrector)
                   << " m");
  CHECK(std::abs(WaterDamBreak::front(solver) - WaterDamBreak::front(predictor_corrector)) < dx);
}
