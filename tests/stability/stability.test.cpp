// SPDX-License-Identifier: MIT
// Stability suite (ctest -L stability): hard cases at CI size. Every case asserts, at every
// step, the health guard's finite state (a SimulationError fails the test) and, sampled every
// few steps: mass conserved exactly (SPH particles carry fixed masses and none may be lost),
// the mechanical energy sum m (|v|^2 / 2 - g . x) of the fluid never above its start value by
// more than 1% of M |g| H (no growth beyond the work of gravity; compression stores a little),
// no fluid particle through a wall (centres stay inside the tank's inner faces, with dx/2 of
// slack for dynamic walls), plus the case's own physical check, stated with it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <silt/silt.hpp>
#include <string>
#include <vector>

#include "support/granular_heap.hpp"

namespace {

constexpr double g = 9.81;

struct Invariants {
  double start_mass = 0, start_energy = 0, energy_scale = 0;
  double worst_energy_gain = 0;     // max (E - E0) / (M g H)
  double worst_wall_excursion = 0;  // max distance of a fluid centre outside the inner box, m
  bool mass_kept = true;
};

/// Total mass, summed in particle-id order so that the neighbour sort cannot change its rounding.
template <class Solver>
double total_mass(const Solver& solver) {
  const auto& m = solver.particles().template get<silt::field::Mass>();
  const auto& id = solver.particles().template get<silt::field::Id>();
  std::vector<double> by_id(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) by_id[id[i]] = m[i];
  double mass = 0;
  for (const double value : by_id) mass += value;
  return mass;
}

template <class Solver>
double mechanical_energy(const Solver& solver) {
  const auto& p = solver.particles();
  const auto& x = p.template get<silt::field::Position>();
  const auto& v = p.template get<silt::field::Velocity>();
  const auto& m = p.template get<silt::field::Mass>();
  const auto& kind = p.template get<silt::field::ParticleKind>();
  const auto gravity = solver.config().gravity;
  double energy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (kind[i] != silt::field::Kind::fluid) continue;
    energy += m[i] * (0.5 * v[i].template cast<double>().squaredNorm() -
                      gravity.dot(x[i].template cast<double>()));
  }
  return energy;
}

/// Runs `solver` to `t_end` checking the invariants every `every` steps; `inner` is the box the
/// walls enclose (no top wall: the last axis is open upwards), `height` the flow height H.
template <class Solver, class Check>
Invariants run_checked(Solver& solver, double t_end,
                       const silt::Box<Solver::dimension, double>& inner, double height,
                       Check&& check, int every = 10) {
  constexpr int dim = Solver::dimension;
  Invariants inv;
  inv.start_mass = total_mass(solver);
  inv.start_energy = mechanical_energy(solver);
  double fluid_mass = 0;
  const auto& kind = solver.particles().template get<silt::field::ParticleKind>();
  const auto& m = solver.particles().template get<silt::field::Mass>();
  for (std::size_t i = 0; i < solver.size(); ++i)
    if (kind[i] == silt::field::Kind::fluid) fluid_mass += m[i];
  inv.energy_scale = fluid_mass * g * height;
  const double slack = 0.5 * solver.config().particle_spacing;
  for (long step = 0; solver.time() < t_end; ++step) {
    solver.step();
    if (step % every != 0 && solver.time() < t_end) continue;
    inv.mass_kept = inv.mass_kept && total_mass(solver) == inv.start_mass;
    inv.worst_energy_gain = std::max(
        inv.worst_energy_gain, (mechanical_energy(solver) - inv.start_energy) / inv.energy_scale);
    const auto& x = solver.particles().template get<silt::field::Position>();
    for (std::size_t i = 0; i < solver.size(); ++i) {
      if (kind[i] != silt::field::Kind::fluid) continue;
      for (int d = 0; d < dim; ++d) {
        const double xd = x[i][d];
        inv.worst_wall_excursion = std::max(inv.worst_wall_excursion, inner.lower[d] - xd - slack);
        if (d < dim - 1)
          inv.worst_wall_excursion =
              std::max(inv.worst_wall_excursion, xd - inner.upper[d] - slack);
      }
    }
    check(solver);
  }
  return inv;
}

void require_invariants(const Invariants& inv) {
  INFO("energy gain " << inv.worst_energy_gain << " of M g H; wall excursion "
                      << inv.worst_wall_excursion << " m");
  CHECK(inv.mass_kept);
  CHECK(inv.worst_energy_gain <= 0.01);
  CHECK(inv.worst_wall_excursion <= 0.0);
}

template <class Solver>
double max_speed(const Solver& solver) {
  double speed = 0;
  const auto& v = solver.particles().template get<silt::field::Velocity>();
  const auto& kind = solver.particles().template get<silt::field::ParticleKind>();
  for (std::size_t i = 0; i < solver.size(); ++i)
    if (kind[i] == silt::field::Kind::fluid)
      speed = std::max(speed, static_cast<double>(v[i].norm()));
  return speed;
}

/// A tank of width x height (2D) with `layers` of dynamic wall particles and `depth` of water.
template <class Solver>
Solver water_tank(double width, double depth, double dx, double sound_factor) {
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {width, depth}});
  scene.add_tank({{0, 0}, {width, depth}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  silt::eos::Tait tait;
  tait.speed_of_sound = sound_factor * std::sqrt(g * depth);
  Solver solver(config, scene, tait);
  solver.initialise_hydrostatic(depth);
  return solver;
}

}  // namespace

// Own check: the water stays at rest, every speed below 1% of sqrt(g H) from 5 sqrt(H/g) on
// (after the start-up transient), over 50 sqrt(H/g).
template <class Precision>
void hydrostatic_long_run() {
  using Solver = silt::Solver<2, Precision, silt::diffusion::DeltaSph>;
  constexpr double depth = 0.2, dx = depth / 10;
  auto solver = water_tank<Solver>(0.2, depth, dx, 20);
  const double t_scale = std::sqrt(depth / g);
  double worst = 0;
  const auto inv = run_checked(solver, 50 * t_scale, {{0, 0}, {0.2, depth}}, depth, [&](auto& s) {
    if (s.time() > 5 * t_scale) worst = std::max(worst, max_speed(s) / std::sqrt(g * depth));
  });
  require_invariants(inv);
  INFO("max speed after settling " << worst << " sqrt(g H)");
  CHECK(worst < 0.01);
}

TEST_CASE("Stability: hydrostatic tank over 50 sqrt(H/g)", "[stability]") {
  hydrostatic_long_run<silt::Precision<double>>();
}

TEST_CASE("Stability: hydrostatic tank over 50 sqrt(H/g) in float", "[stability][float]") {
  hydrostatic_long_run<silt::Precision<float>>();
}

// A water block thrown at 2 m/s against the right wall of its tank (c_0 = 40 m/s, 20 times the
// jet): it must splash up and back, not through. Own check: the block reaches the wall and
// bounces (some particle moves left at the end of the run).
template <class Precision>
void jet_against_wall() {
  using Solver = silt::Solver<2, Precision, silt::diffusion::DeltaSph>;
  constexpr double dx = 0.01, width = 0.5, speed = 2.0;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {0.1, 0.1}}, silt::Vec<2, double>(speed, 0));
  scene.add_tank({{0, 0}, {width, 0.4}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  silt::eos::Tait tait;
  tait.speed_of_sound = 20 * speed;
  Solver solver(config, scene, tait);
  double reach = 0, leftward = 0;
  const auto inv = run_checked(solver, 0.4, {{0, 0}, {width, 0.4}}, 0.4, [&](auto& s) {
    const auto& x = s.particles().template get<silt::field::Position>();
    const auto& v = s.particles().template get<silt::field::Velocity>();
    const auto& kind = s.particles().template get<silt::field::ParticleKind>();
    leftward = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (kind[i] != silt::field::Kind::fluid) continue;
      reach = std::max(reach, static_cast<double>(x[i][0]));
      leftward = std::max(leftward, -static_cast<double>(v[i][0]));
    }
  });
  require_invariants(inv);
  INFO("reach " << reach << " m, fastest leftward " << leftward << " m/s");
  CHECK(reach > width - 3 * dx);
  CHECK(leftward > 0.1 * speed);
}

TEST_CASE("Stability: a fast water jet against a wall", "[stability]") {
  jet_against_wall<silt::Precision<double>>();
}

TEST_CASE("Stability: a fast water jet against a wall in float", "[stability][float]") {
  jet_against_wall<silt::Precision<float>>();
}

// Impulsive gate removal: a water column 0.2 m high held by a gate that leaves upwards at
// 5 m/s (faster than the free-fall speed sqrt(2 g H) = 2 m/s). The gate does work on the water
// while it drags past it (1.8% of M g H here, 14% at 20 m/s), so the energy bound is checked
// from the moment the gate's lower edge has cleared the water by a kernel support. Own check:
// the front has travelled at least one column width by T = t sqrt(2 g / L) = 2.5 (Martin &
// Moyce 1952: Z = 2 at T = 1.9).
TEST_CASE("Stability: impulsive gate removal", "[stability]") {
  using Solver = silt::Solver<2, silt::diffusion::DeltaSph>;
  constexpr double dx = 0.01, column = 0.1, height = 0.2, length = 0.6;
  constexpr double gate_speed = 5.0;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {column, height}});
  scene.add_tank({{0, 0}, {length, 0.4}}, 4);
  scene.add_boundary_block({{column, 0}, {column + 4 * dx, height + 4 * dx}},
                           silt::Vec<2, double>(0, gate_speed));
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  config.domain = {{-0.1, -0.1}, {length + 0.1, 3.0}};  // room for the gate to leave
  silt::eos::Tait tait;
  tait.speed_of_sound = 10 * std::sqrt(2 * g * height);
  Solver solver(config, scene, tait);
  solver.initialise_hydrostatic(height);
  const double support = Solver::Kernel::support_in_h * solver.smoothing_length();
  while (solver.time() < (height + support) / gate_speed) solver.step();
  double front = 0;
  const double t_end = 2.5 * std::sqrt(column / g) / std::sqrt(2.0);
  const auto inv = run_checked(solver, t_end, {{0, 0}, {length, 0.4}}, height, [&](auto& s) {
    const auto& x = s.particles().template get<silt::field::Position>();
    const auto& kind = s.particles().template get<silt::field::ParticleKind>();
    for (std::size_t i = 0; i < s.size(); ++i)
      if (kind[i] == silt::field::Kind::fluid)
        front = std::max(front, static_cast<double>(x[i][0]));
  });
  require_invariants(inv);
  INFO("front " << front << " m");
  CHECK(front > 2 * column);
}

// Two phases at rest over 5 s (a bed of rho_sat = 1890 under water, dx = 2 cm, Terzaghi): own
// check, no grain moves more than dx / 2.
TEST_CASE("Stability: two-phase tank at rest over 5 s", "[stability][sediment]") {
  using Phases = silt::phase::WaterSediment<silt::rheology::MuI>;
  using Solver = silt::Solver<2, Phases, silt::effective_pressure::TerzaghiColumn,
                              silt::boundary::DynamicNoSlip, silt::diffusion::DeltaSph>;
  constexpr double dx = 0.02, width = 0.3, bed = 0.1, depth = 0.2;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {width, bed}}, silt::phase::sediment);
  scene.add_fluid_block({{0, bed}, {width, depth}}, silt::phase::water);
  scene.add_tank({{0, 0}, {width, depth}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  Phases phases;
  phases.sediment_rheology = silt::rheology::materials::spinewine_sand(50);
  phases.water_eos.speed_of_sound = phases.sediment_eos.speed_of_sound = 10 * std::sqrt(g * depth);
  Solver solver(config, scene, phases);
  solver.initialise_at_rest();
  std::vector<silt::Vec<2, double>> start(solver.size());
  {
    const auto& x = solver.particles().get<silt::field::Position>();
    const auto& id = solver.particles().get<silt::field::Id>();
    for (std::size_t i = 0; i < solver.size(); ++i) start[id[i]] = x[i];
  }
  double moved = 0;
  const auto inv = run_checked(solver, 5.0, {{0, 0}, {width, depth}}, depth, [&](auto& s) {
    const auto& x = s.particles().template get<silt::field::Position>();
    const auto& id = s.particles().template get<silt::field::Id>();
    const auto& phase = s.particles().template get<silt::field::Phase>();
    for (std::size_t i = 0; i < s.size(); ++i)
      if (phase[i] == silt::phase::sediment) moved = std::max(moved, (x[i] - start[id[i]]).norm());
  });
  require_invariants(inv);
  INFO("largest grain displacement " << moved / dx << " dx");
  CHECK(moved < dx / 2);
}

// Density ratios 2.7 and 10: a heavy block (mu(I) sand, eta_max at the top of the range that
// keeps the step acoustic, 1e3 Pa s... here 50) slumps under water. Own check: no heavy particle
// rises more than 2 dx above the block's top, and the block's front advances.
void heavy_block(double density, double eta_max) {
  using Phases = silt::phase::WaterSediment<silt::rheology::MuI>;
  using Solver = silt::Solver<2, Phases, silt::effective_pressure::TerzaghiColumn,
                              silt::boundary::DynamicNoSlip, silt::diffusion::DeltaSph>;
  constexpr double dx = 0.02, width = 0.4, depth = 0.2, block = 0.1;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {block, block}}, silt::phase::sediment);
  scene.add_fluid_block({{block, 0}, {width, block}}, silt::phase::water);
  scene.add_fluid_block({{0, block}, {width, depth}}, silt::phase::water);
  scene.add_tank({{0, 0}, {width, depth}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  Phases phases;
  phases.sediment_eos.reference_density = density;
  phases.sediment_rheology = silt::rheology::materials::spinewine_sand(eta_max);
  phases.water_eos.speed_of_sound = phases.sediment_eos.speed_of_sound = 10 * std::sqrt(g * depth);
  Solver solver(config, scene, phases);
  solver.initialise_at_rest();
  double highest = 0, front = 0;
  const auto inv = run_checked(
      solver, 1.0, {{0, 0}, {width, depth}}, depth,
      [&](auto& s) {
        const auto& x = s.particles().template get<silt::field::Position>();
        const auto& phase = s.particles().template get<silt::field::Phase>();
        for (std::size_t i = 0; i < s.size(); ++i) {
          if (phase[i] != silt::phase::sediment) continue;
          highest = std::max(highest, static_cast<double>(x[i][1]));
          front = std::max(front, static_cast<double>(x[i][0]));
        }
      },
      1);
  require_invariants(inv);
  const double top = block - dx / 2;
  INFO("highest grain " << (highest - top) / dx << " dx above the block; front advanced "
                        << (front - top) / dx << " dx");
  CHECK(highest - top <= 2 * dx);
  CHECK(front - top >= dx);
}

TEST_CASE("Stability: density ratio 2.7 under water", "[stability][sediment]") {
  heavy_block(2700, 50);
}

TEST_CASE("Stability: density ratio 10 under water", "[stability][sediment]") {
  heavy_block(10000, 50);
}

// A dry granular layer at rest (mu(I) glass beads of Lajeunesse et al. 2005, bulk density
// 1500 kg/m^3) 0.1 m deep: its free surface has near-zero pressure and shear, where mu(I) is at
// its least regular, and eta_max is at the top of its range, 1e6 Pa s, through the implicit
// viscous stage at the CFL step (the explicit viscous bound would be 0.125 h^2 rho / eta_max =
// 7.5e-8 s). Double and float. Own check: no grain moves more than dx/4 over 2 s
// (20 sqrt(H/g)), and the mean step stays above 1000 x the explicit viscous bound.
template <class Precision>
void granular_layer_at_rest() {
  using Viscosity = silt::viscosity::Rheological<silt::rheology::MuI>;
  using Solver = silt::Solver<2, Precision, Viscosity, silt::boundary::DynamicNoSlip,
                              silt::viscous_stage::Implicit>;
  constexpr double dx = 0.01, width = 0.3, depth = 0.1, density = 1500, eta_max = 1e6;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {width, depth}});
  scene.add_tank({{0, 0}, {width, depth}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  silt::eos::Tait tait;
  tait.reference_density = density;
  tait.speed_of_sound = 10 * std::sqrt(g * depth);
  Solver solver(config, scene, tait,
                Viscosity{silt::rheology::materials::lajeunesse_glass_beads(eta_max)});
  solver.initialise_hydrostatic(depth);
  std::vector<silt::Vec<2, double>> start(solver.size());
  {
    const auto& x = solver.particles().template get<silt::field::Position>();
    const auto& id = solver.particles().template get<silt::field::Id>();
    for (std::size_t i = 0; i < solver.size(); ++i) start[id[i]] = x[i].template cast<double>();
  }
  double moved = 0;
  const auto inv = run_checked(solver, 2.0, {{0, 0}, {width, depth}}, depth, [&](auto& s) {
    const auto& x = s.particles().template get<silt::field::Position>();
    const auto& id = s.particles().template get<silt::field::Id>();
    const auto& kind = s.particles().template get<silt::field::ParticleKind>();
    for (std::size_t i = 0; i < s.size(); ++i)
      if (kind[i] == silt::field::Kind::fluid)
        moved = std::max(moved, (x[i].template cast<double>() - start[id[i]]).norm());
  });
  require_invariants(inv);
  const double h = solver.smoothing_length();
  const double explicit_bound = 0.125 * h * h * density / eta_max;
  const double mean_step = solver.time() / static_cast<double>(solver.steps());
  INFO("largest grain displacement "
       << moved / dx << " dx; mean step " << mean_step << " s, " << mean_step / explicit_bound
       << " x the explicit viscous bound; CG iterations " << solver.viscous_solves().iterations
       << " in " << solver.viscous_solves().solves << " solves");
  CHECK(moved < dx / 4);
  CHECK(mean_step > 1000 * explicit_bound);
}

TEST_CASE("Stability: granular layer at rest with eta_max = 1e6 Pa s", "[stability][sediment]") {
  granular_layer_at_rest<silt::Precision<double>>();
}

TEST_CASE("Stability: granular layer at rest with eta_max = 1e6 Pa s in float",
          "[stability][sediment][float]") {
  granular_layer_at_rest<silt::Precision<float>>();
}

// The granular heap of tests/sediment/granular_heap (15 deg slopes, below the repose angle of
// 20.9 deg): its free surface has near-zero pressure and shear, with eta_max at the top of its
// range, 1e6 Pa s, through the implicit viscous stage at the CFL step, over 1 s
// (7 sqrt(H/g)). Own check: no grain moves more than dx / 20 (measured in the sediment test:
// 0.0052 dx).
TEST_CASE("Stability: granular heap below the repose angle with eta_max = 1e6 Pa s",
          "[stability][sediment]") {
  namespace heap = silt::test::heap;
  auto built = heap::make_heap<silt::viscous_stage::Implicit>(15.0, 1e6);
  auto& solver = built.solver;
  std::vector<silt::Vec<2, double>> start(solver.size());
  {
    const auto& x = solver.particles().get<silt::field::Position>();
    const auto& id = solver.particles().get<silt::field::Id>();
    for (std::size_t i = 0; i < solver.size(); ++i) start[id[i]] = x[i];
  }
  double moved = 0;
  const auto inv = run_checked(
      solver, 1.0, {{-built.floor_end, 0}, {built.floor_end, 1}}, heap::height, [&](auto& s) {
        const auto& x = s.particles().template get<silt::field::Position>();
        const auto& id = s.particles().template get<silt::field::Id>();
        const auto& kind = s.particles().template get<silt::field::ParticleKind>();
        for (std::size_t i = 0; i < s.size(); ++i)
          if (kind[i] == silt::field::Kind::fluid)
            moved = std::max(moved, (x[i] - start[id[i]]).norm());
      });
  require_invariants(inv);
  INFO("largest grain displacement " << moved / heap::dx << " dx");
  CHECK(moved < heap::dx / 20);
}
