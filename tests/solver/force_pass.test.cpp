// SPDX-License-Identifier: MIT
// The force pass against a brute-force sum over all pairs. The pass visits each pair once and
// adds its rates to both particles, slab colour after colour; here every particle's acceleration,
// density rate and the time step are recomputed by looping over all N^2 pairs with the same
// policies' pair terms, on a disordered state (random velocities, densities off rest by up to
// 1%), with walls, repulsive walls, and periodic axes (slab 0 of a periodic last axis has its
// own colour). Reference: the sums of paper Eqs. 5-6 with Monaghan's viscosity and delta-SPH;
// tolerance 1e-10 of the largest value, far above summation-order rounding (1e-15) and far
// below any missing or doubled pair term.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <silt/silt.hpp>
#include <type_traits>

namespace {

using P2 = silt::Vec<2, double>;

/// Velocities of the fluid up to 1 m/s and every density within 1% of rest, reproducibly.
template <class Solver>
void disorder(Solver& solver) {
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto& particles = solver.particles();
  auto& v = particles.template get<silt::field::Velocity>();
  auto& rho = particles.template get<silt::field::Density>();
  const auto& kind = particles.template get<silt::field::ParticleKind>();
  for (std::size_t i = 0; i < solver.size(); ++i) {
    if (kind[i] == silt::field::Kind::fluid)
      for (int d = 0; d < Solver::dimension; ++d) v[i][d] = unit(random);
    rho[i] *= 1 + 0.01 * unit(random);
  }
}

/// Evaluates the rates and compares them, and the step, with the brute-force sums. `evaluate`
/// computes them (returning the step): by default Solver::evaluate_rates.
template <class Solver, class Evaluate>
void check_against_all_pairs(Solver& solver, Evaluate&& evaluate) {
  constexpr int Dim = Solver::dimension;
  using Vec = typename Solver::VecType;
  disorder(solver);
  const double dt = evaluate(solver);
  const auto& particles = solver.particles();
  const auto& x = particles.template get<silt::field::Position>();
  const auto& v = particles.template get<silt::field::Velocity>();
  const auto& rho = particles.template get<silt::field::Density>();
  const auto& p = particles.template get<silt::field::Pressure>();
  const auto& m = particles.template get<silt::field::Mass>();
  const auto& kind = particles.template get<silt::field::ParticleKind>();
  const auto& a = particles.template get<silt::field::Acceleration>();
  const auto& drho = particles.template get<silt::field::DensityRate>();
  const auto& kernel = solver.kernel();
  const auto& config = solver.config();
  const double h = solver.smoothing_length(), support = kernel.support_radius();
  const double c0 = solver.equation_of_state().sound_speed();
  const silt::PairConstants<Dim, double> k{
      h, 0.01 * h * h, c0, solver.rest_density(), config.particle_spacing, config.gravity};
  constexpr bool repulsive = !Solver::Boundary::in_sph_sums;

  const std::size_t n = solver.size();
  std::vector<Vec> a_ref(n, Vec::Zero());
  std::vector<double> drho_ref(n, 0.0);
  double min_dt_force = 1e300, min_dt_acoustic = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const bool fluid_i = kind[i] == silt::field::Kind::fluid;
    double max_mu = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const bool fluid_j = kind[j] == silt::field::Kind::fluid;
      const Vec r_ij = solver.neighbour_grid().displacement(x[i], x[j]);
      const double r_sq = r_ij.squaredNorm();
      if (j == i || !(r_sq < support * support) || (!fluid_i && !fluid_j)) continue;
      if (repulsive && !fluid_i) continue;
      const Vec v_ij = v[i] - v[j];
      const auto pair_with = [&](const Vec& grad_w) {
        return silt::Pair<Dim, double>{static_cast<silt::Index>(i),
                                       static_cast<silt::Index>(j),
                                       r_ij,
                                       r_sq,
                                       grad_w,
                                       v_ij,
                                       rho[i],
                                       rho[j],
                                       p[i],
                                       p[j],
                                       m[j],
                                       k};
      };
      if constexpr (repulsive) {
        if (!fluid_j) {
          a_ref[i] += solver.boundary().acceleration(
              pair_with(Vec::Zero()), particles.template get<silt::field::WallNormal>()[j],
              x[i][Dim - 1]);
          continue;
        }
      }
      const Vec grad_w = kernel.gradient_factor(std::sqrt(r_sq)) * r_ij;
      drho_ref[i] += m[j] * v_ij.dot(grad_w);  // Eq. 5
      if (!fluid_i) continue;
      const auto pair = pair_with(grad_w);
      a_ref[i] -= m[j] * (p[i] / (rho[i] * rho[i]) + p[j] / (rho[j] * rho[j])) * grad_w;  // Eq. 6
      a_ref[i] += solver.viscosity().acceleration(pair);
      if constexpr (Solver::Diffusion::enabled) {
        if (fluid_j) drho_ref[i] += typename Solver::Diffusion{}.density_rate(pair);
      }
      max_mu = std::max(max_mu, std::abs(h * v_ij.dot(r_ij) / (r_sq + 0.01 * h * h)));
    }
    if (!fluid_i) {
      a_ref[i].setZero();
      if (repulsive) drho_ref[i] = 0;
      continue;
    }
    a_ref[i] += config.gravity;
    min_dt_force = std::min(min_dt_force, std::sqrt(h / a_ref[i].norm()));
    min_dt_acoustic = std::min(min_dt_acoustic, h / (c0 + max_mu));
  }

  double a_scale = 0, drho_scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a_scale = std::max(a_scale, a_ref[i].norm());
    drho_scale = std::max(drho_scale, std::abs(drho_ref[i]));
  }
  REQUIRE(a_scale > 0);
  REQUIRE(drho_scale > 0);
  double a_error = 0, drho_error = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a_error = std::max(a_error, (a[i] - a_ref[i]).norm());
    drho_error = std::max(drho_error, std::abs(drho[i] - drho_ref[i]));
  }
  INFO("max |a| = " << a_scale << " m/s^2, max |drho/dt| = " << drho_scale << " kg/m^3/s");
  CHECK(a_error <= 1e-10 * a_scale);
  CHECK(drho_error <= 1e-10 * drho_scale);
  const double dt_ref = config.cfl * std::min(min_dt_force, min_dt_acoustic);
  CHECK(dt == Approx(dt_ref).epsilon(1e-12));
}

template <class Solver>
void check_against_all_pairs(Solver& solver) {
  check_against_all_pairs(solver, [](Solver& s) { return s.evaluate_rates(); });
}

silt::SolverConfig<2> config_2d(double dx) {
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  return config;
}

/// A block of water 0.1 m square in the corner of a tank 0.3 x 0.2 m, 4 layers of walls.
silt::Scene<2> block_in_tank(double dx) {
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({P2(0.0, 0.0), P2(0.1, 0.1)});
  scene.add_tank({P2(0.0, 0.0), P2(0.3, 0.2)}, 4);
  return scene;
}

}  // namespace

TEST_CASE("The force pass sums every pair once on each side: dynamic walls and delta-SPH",
          "[solver][force_pass]") {
  using Solver = silt::Solver<2, silt::diffusion::DeltaSph>;
  const double dx = 0.01;
  const silt::Scene<2> scene = block_in_tank(dx);
  Solver solver(config_2d(dx), scene);
  check_against_all_pairs(solver);
}

TEST_CASE("The force pass sums every pair once on each side: repulsive walls",
          "[solver][force_pass]") {
  using Solver = silt::Solver<2, silt::boundary::Repulsive>;
  const double dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({P2(0.0, 0.0), P2(0.1, 0.1)});
  scene.add_wall(P2(0.0, 0.0), {P2(0.3, 0.0)}, P2(0.0, 1.0), dx / 2);
  scene.add_wall(P2(0.0, 0.0), {P2(0.0, 0.2)}, P2(1.0, 0.0), dx / 2);
  Solver solver(config_2d(dx), scene, silt::boundary::Repulsive{dx / 2, 0.1, 0.1});
  check_against_all_pairs(solver);
}

TEST_CASE("The force pass sums every pair once on each side: periodic axes",
          "[solver][force_pass]") {
  // Periodic both ways, so the slabs wrap (slab 0 reaches the last one); 6 and 4 cells across.
  using Solver = silt::Solver<2, silt::diffusion::DeltaSph>;
  const double dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({P2(0.0, 0.0), P2(0.24, 0.16)});
  auto config = config_2d(dx);
  config.periodic = {true, true};
  config.domain = {P2(0.0, 0.0), P2(0.24, 0.16)};
  Solver solver(config, scene);
  REQUIRE(solver.neighbour_grid().slab_count() == 4);
  check_against_all_pairs(solver);
}

TEST_CASE("The force pass sums every pair once on each side: 3D, periodic on every axis",
          "[solver][force_pass]") {
  using P3 = silt::Vec<3, double>;
  using Solver = silt::Solver<3, silt::diffusion::DeltaSph>;
  const double dx = 0.02;
  silt::Scene<3> scene(dx);
  scene.add_fluid_block({P3(0.0, 0.0, 0.0), P3(0.16, 0.16, 0.24)});
  silt::SolverConfig<3> config;
  config.particle_spacing = dx;
  config.periodic = {true, true, true};
  config.domain = {P3(0.0, 0.0, 0.0), P3(0.16, 0.16, 0.24)};
  Solver solver(config, scene);
  REQUIRE(solver.neighbour_grid().slab_count() == 3);
  check_against_all_pairs(solver);
}

TEST_CASE("The force pass sums every pair once on each side: two materials, implicit stage",
          "[solver][force_pass]") {
  // Water over sediment (mu(I), Terzaghi column) with the implicit stage leaving the water's
  // pairs explicit, and a sound speed per material, so that each side of a pair takes its own
  // material's constants and each material its own acoustic bound. The reference sums the
  // composition's own pair terms (detail::PairRates) over all N^2 ordered pairs: what is checked
  // is the traversal, each pair once on each side, and the step of each material's bound.
  using Phases = silt::phase::WaterSediment<silt::rheology::MuI>;
  using Solver = silt::Solver<2, Phases, silt::effective_pressure::TerzaghiColumn,
                              silt::boundary::DynamicNoSlip, silt::diffusion::DeltaSph,
                              silt::viscous_stage::Implicit>;
  using Vec = Solver::VecType;
  const double dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({P2(0.0, 0.0), P2(0.12, 0.05)}, silt::phase::sediment);
  scene.add_fluid_block({P2(0.0, 0.05), P2(0.12, 0.1)}, silt::phase::water);
  scene.add_tank({P2(0.0, 0.0), P2(0.3, 0.2)}, 4);
  Phases phases;
  phases.sediment_eos.reference_density = 2650;
  // The faster sound in the sediment: the step is its bound, h / (c_s + its largest |mu_ij|).
  phases.water_eos.speed_of_sound = 10;
  phases.sediment_eos.speed_of_sound = 20;
  phases.sediment_rheology = silt::rheology::materials::spinewine_sand(50);
  silt::viscous_stage::Implicit stage;
  stage.explicit_below = 0.1;
  Solver solver(config_2d(dx), scene, phases, stage);
  disorder(solver);
  const double dt = solver.evaluate_rates();

  const auto& particles = solver.particles();
  const auto& x = particles.get<silt::field::Position>();
  const auto& kind = particles.get<silt::field::ParticleKind>();
  const auto& a = particles.get<silt::field::Acceleration>();
  const auto& drho = particles.get<silt::field::DensityRate>();
  const auto& materials = solver.materials();
  const auto constants = solver.pair_constants();
  const double h = solver.smoothing_length(), support = solver.kernel().support_radius();
  const std::size_t n = solver.size();
  double min_dt_force = 1e300;
  std::array<double, Phases::count> max_mu{};
  double a_error = 0, drho_error = 0, a_scale = 0, drho_scale = 0;
  std::size_t sediment_pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto ii = static_cast<silt::Index>(i);
    const bool fluid_i = kind[i] == silt::field::Kind::fluid;
    const auto phase_i = materials.phase_of(ii, particles);
    silt::detail::PairRateSums<2, double> sums;
    for (std::size_t j = 0; j < n; ++j) {
      const auto jj = static_cast<silt::Index>(j);
      const bool fluid_j = kind[j] == silt::field::Kind::fluid;
      const Vec r_ij = solver.neighbour_grid().displacement(x[i], x[j]);
      const double r_sq = r_ij.squaredNorm();
      if (j == i || !(r_sq < support * support) || (!fluid_i && !fluid_j)) continue;
      if (fluid_i && fluid_j && phase_i == silt::phase::sediment &&
          materials.phase_of(jj, particles) == silt::phase::sediment)
        ++sediment_pairs;
      const Vec grad_w = solver.kernel().gradient_factor(std::sqrt(r_sq)) * r_ij;
      silt::detail::PairRates<Solver>::add(solver, ii, jj, fluid_i, fluid_j, r_ij, r_sq, grad_w,
                                           constants[phase_i], sums);
    }
    Vec a_ref = Vec::Zero();
    if (fluid_i) {
      a_ref = sums.acc + constants[phase_i].gravity;
      min_dt_force = std::min(min_dt_force, std::sqrt(h / a_ref.norm()));
      max_mu[phase_i] = std::max(max_mu[phase_i], sums.max_mu);
    }
    a_scale = std::max(a_scale, a_ref.norm());
    drho_scale = std::max(drho_scale, std::abs(sums.drho));
    a_error = std::max(a_error, (a[i] - a_ref).norm());
    drho_error = std::max(drho_error, std::abs(drho[i] - sums.drho));
  }
  REQUIRE(sediment_pairs > 0);
  REQUIRE(max_mu[silt::phase::water] > 0);
  REQUIRE(max_mu[silt::phase::sediment] > 0);
  double min_dt_acoustic = 1e300;
  for (std::size_t phase = 0; phase < max_mu.size(); ++phase)
    min_dt_acoustic = std::min(min_dt_acoustic, h / (constants[phase].sound_speed + max_mu[phase]));
  double dt_ref = solver.config().cfl * std::min(min_dt_force, min_dt_acoustic);
  const double nu_max = solver.viscous_stage().explicit_kinematic_viscosity(solver);
  REQUIRE(nu_max > 0);
  dt_ref = std::min(dt_ref, silt::time_step::viscous_bound(h, nu_max));
  INFO("max |a| = " << a_scale << " m/s^2, max |drho/dt| = " << drho_scale << " kg/m^3/s");
  CHECK(a_error <= 1e-10 * a_scale);
  CHECK(drho_error <= 1e-10 * drho_scale);
  CHECK(dt == Approx(dt_ref).epsilon(1e-12));
}

#if defined(SILT_LANES)
namespace {

/// Checks the force pass in lanes Lanes (detail::lane_pair_sums) against the brute-force sums,
/// whatever lanes the target's own builds use: the rates are evaluated as usual (for the
/// pressures), then the pair sums redone in Lanes. The walls move too (random velocities up to
/// 1 m/s), so that a wall-wall pair would add to a wall's density rate. The lane pass must have
/// run (its workspace filled), not the symmetric pass it falls back to.
template <class Lanes, class Solver>
void check_lanes_against_all_pairs(Solver& solver) {
  STATIC_REQUIRE(silt::detail::lane_force_pass_v<Solver, Lanes>);
  std::mt19937 random(678);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto& particles = solver.particles();
  auto& v = particles.template get<silt::field::Velocity>();
  const auto& kind = particles.template get<silt::field::ParticleKind>();
  for (std::size_t i = 0; i < solver.size(); ++i)
    if (kind[i] != silt::field::Kind::fluid)
      for (int d = 0; d < Solver::dimension; ++d) v[i][d] = unit(random);
  silt::detail::LaneFields<Solver::dimension, double> lanes_of;
  check_against_all_pairs(solver, [&](Solver& s) {
    s.evaluate_rates();
    return silt::detail::force_pass<Lanes>(s, lanes_of);
  });
  CHECK(lanes_of.x[0].size() >= solver.size());
}

}  // namespace

TEST_CASE("The force pass in lanes sums every pair on each side: dynamic walls and delta-SPH",
          "[solver][force_pass][lanes]") {
  // 4 and 8 lanes: the rows of 3 cells hold 20-40 slots here, so both widths end rows in
  // partly filled vectors, whose lanes past the row's end must stay out of the sums.
  using Solver = silt::Solver<2, silt::diffusion::DeltaSph>;
  const double dx = 0.01;
  const silt::Scene<2> scene = block_in_tank(dx);
  Solver four(config_2d(dx), scene);
  check_lanes_against_all_pairs<silt::lanes::Fixed<double, 4>>(four);
  Solver eight(config_2d(dx), scene);
  check_lanes_against_all_pairs<silt::lanes::Fixed<double, 8>>(eight);
}

TEST_CASE("The force pass in lanes sums every pair on each side: a grid one cell wide",
          "[solver][force_pass][lanes]") {
  // A column one cell wide: each row of the stencil is one cell, and the slots after it (the
  // next row's) lie within the support of the particles near its top, so the lanes past a
  // row's end must be masked by index, not only by distance, or they count twice.
  using Solver = silt::Solver<2, silt::diffusion::DeltaSph>;
  const double dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({P2(0.0, 0.0), P2(0.03, 0.2)});
  scene.add_tank({P2(0.0, 0.0), P2(0.03, 0.3)}, 1);  // walls from x = -0.005 to 0.035 m
  auto config = config_2d(dx);
  config.domain = {P2(-0.015, -0.015), P2(0.045, 0.35)};
  Solver solver(config, scene);
  REQUIRE(solver.neighbour_grid().cell_count(0) == 1);
  check_lanes_against_all_pairs<silt::lanes::Fixed<double, 8>>(solver);
}

TEST_CASE("The force pass in lanes sums every pair on each side: no density diffusion, 3D",
          "[solver][force_pass][lanes]") {
  using P3 = silt::Vec<3, double>;
  {
    using Solver = silt::Solver<2>;
    const double dx = 0.01;
    const silt::Scene<2> scene = block_in_tank(dx);
    Solver solver(config_2d(dx), scene);
    check_lanes_against_all_pairs<silt::lanes::Fixed<double, 4>>(solver);
  }
  {
    // 9 rows of cells per particle, and walls on every face.
    using Solver = silt::Solver<3, silt::diffusion::DeltaSph>;
    const double dx = 0.02;
    silt::Scene<3> scene(dx);
    scene.add_fluid_block({P3(0.0, 0.0, 0.0), P3(0.12, 0.1, 0.1)});
    scene.add_tank({P3(0.0, 0.0, 0.0), P3(0.2, 0.1, 0.16)}, 4);
    silt::SolverConfig<3> config;
    config.particle_spacing = dx;
    Solver solver(config, scene);
    check_lanes_against_all_pairs<silt::lanes::Fixed<double, 8>>(solver);
  }
}

TEST_CASE("The force pass in lanes: periodic axes fall back to the symmetric pass",
          "[solver][force_pass][lanes]") {
  using Solver = silt::Solver<2, silt::diffusion::DeltaSph>;
  const double dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({P2(0.0, 0.0), P2(0.24, 0.16)});
  auto config = config_2d(dx);
  config.periodic = {true, false};
  config.domain = {P2(0.0, 0.0), P2(0.24, 0.3)};
  Solver solver(config, scene);
  silt::detail::LaneFields<2, double> lanes_of;
  check_against_all_pairs(solver, [&](Solver& s) {
    s.evaluate_rates();
    return silt::detail::force_pass<silt::lanes::Fixed<double, 4>>(s, lanes_of);
  });
  CHECK(lanes_of.x[0].empty());
}

TEST_CASE("The force pass in lanes, in float, agrees with the symmetric pass",
          "[solver][force_pass][lanes]") {
  // Single precision: the two passes add the same terms in other orders, so they agree to
  // float rounding of the sums (relative 1e-7 per term, a few hundred terms), checked at 1e-5
  // of the largest value; a missing or doubled term is of order 1e-2 of it.
  using Solver = silt::Solver<2, silt::diffusion::DeltaSph, silt::Precision<float>>;
  using Vec = Solver::VecType;
  const double dx = 0.01;
  const silt::Scene<2> scene = block_in_tank(dx);
  Solver solver(config_2d(dx), scene);
  disorder(solver);
  silt::detail::LaneFields<2, float> lanes_of;
  solver.evaluate_rates();
  const float dt_symmetric = silt::detail::force_pass<void>(solver, lanes_of);
  const auto& particles = solver.particles();
  const std::vector<Vec> a = particles.get<silt::field::Acceleration>();
  const std::vector<float> drho = particles.get<silt::field::DensityRate>();
  const float dt_lanes = silt::detail::force_pass<silt::lanes::Fixed<float, 8>>(solver, lanes_of);
  REQUIRE(lanes_of.x[0].size() >= solver.size());
  const auto& a_lanes = particles.get<silt::field::Acceleration>();
  const auto& drho_lanes = particles.get<silt::field::DensityRate>();
  double a_scale = 0, drho_scale = 0, a_error = 0, drho_error = 0;
  for (std::size_t i = 0; i < solver.size(); ++i) {
    a_scale = std::max(a_scale, double(a[i].norm()));
    drho_scale = std::max(drho_scale, double(std::abs(drho[i])));
    a_error = std::max(a_error, double((a_lanes[i] - a[i]).norm()));
    drho_error = std::max(drho_error, double(std::abs(drho_lanes[i] - drho[i])));
  }
  CHECK(a_error <= 1e-5 * a_scale);
  CHECK(drho_error <= 1e-5 * drho_scale);
  CHECK(dt_lanes == Approx(dt_symmetric).epsilon(1e-5));
}

TEST_CASE("The force pass in lanes only for the compositions it has a lane form for",
          "[solver][force_pass][lanes]") {
  using Lanes = silt::lanes::Fixed<double, 4>;
  STATIC_REQUIRE(
      silt::detail::lane_force_pass_v<silt::Solver<2, silt::diffusion::DeltaSph>, Lanes>);
  // Walls with a no-slip velocity, a per-particle viscosity, a kernel with pieces, two
  // materials, a neighbour list: the symmetric pass.
  STATIC_REQUIRE(
      !silt::detail::lane_force_pass_v<silt::Solver<2, silt::boundary::DynamicNoSlip>, Lanes>);
  STATIC_REQUIRE(
      !silt::detail::lane_force_pass_v<silt::Solver<2, silt::viscosity::Laminar>, Lanes>);
  STATIC_REQUIRE(
      !silt::detail::lane_force_pass_v<silt::Solver<2, silt::kernel::CubicSpline>, Lanes>);
  STATIC_REQUIRE(!silt::detail::lane_force_pass_v<
                 silt::Solver<2, silt::phase::WaterSediment<silt::rheology::MuI>,
                              silt::effective_pressure::TerzaghiColumn>,
                 Lanes>);
}
#endif
