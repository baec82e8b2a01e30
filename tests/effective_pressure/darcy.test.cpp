// SPDX-License-Identifier: MIT
// The Darcy pore-pressure solve (effective_pressure::DarcySolve) against the analytic profile of
// a uniformly dilating layer. A sediment layer H = 0.1 m deep under 0.05 m of clear water in a
// tank with walls, conductivity kappa = k / eta_f uniform, the skeleton's volume-change rate D
// uniform: div(kappa grad p) = D with p = 0 at the top of the layer (the clear water) and no flux
// through the floor has the solution
//   p(z) = (-D / (2 kappa)) (H^2 - z^2),
// positive under a contracting layer (D < 0). The side walls let no fluid through, which the
// one-dimensional solution satisfies. The solve imposes p = 0 at the skeleton's outermost row
// (dx/2 below the layer's face) and beyond; the error measure is the largest error of a solved
// row's mean over the columns a support radius from the side walls, relative to p(0).
// Tolerance: 2% (the issue's) at dx = H / 40; the error is first order in dx (measured: 2.3% at
// H / 20, 1.3% at H / 40), checked as a fall by at least 0.7 from H / 20 to H / 40. With p = 0
// imposed at the clear-water particles only, the zero sits about dx above the face, and the
// error is 9.5% at H / 20.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <silt/silt.hpp>
#include <utility>
#include <vector>

namespace {

constexpr double width = 0.2, layer = 0.1, water = 0.05;

using Phases = silt::phase::WaterSediment<silt::rheology::MuJ>;
using Solver = silt::Solver<2, Phases, silt::effective_pressure::ExcessPorePressure<>,
                            silt::boundary::DynamicNoSlip>;

Phases phases() {
  Phases p;
  p.sediment_rheology.fluid_viscosity = 1e-3;
  p.sediment_rheology.eta_max = 10;
  p.sediment_eos.reference_density = 1900;
  p.water_eos.speed_of_sound = p.sediment_eos.speed_of_sound = 20;
  return p;
}

Solver make_solver(double dx) {
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {width, layer}}, silt::phase::sediment);
  scene.add_fluid_block({{0, layer}, {width, layer + water}}, silt::phase::water);
  scene.set_solid_fraction({{0, 0}, {width, layer}}, silt::phase::sediment, 0.58);
  const int layers = static_cast<int>(std::ceil(Solver::Kernel::support_in_h * 2.0));
  scene.add_tank({{0, 0}, {width, layer + water}}, layers);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  silt::effective_pressure::ExcessPorePressure<> pore;
  pore.permeability.grain_diameter = 1e-3;
  Solver solver(config, scene, phases(), pore);
  solver.initialise_at_rest();
  return solver;
}

/// The largest error of a solved row's mean p against the analytic profile, relative to p(0),
/// for a uniform rate `rate` (1/s) and conductivity `kappa`.
double profile_error(const Solver& solver, double rate, double kappa) {
  const double dx = solver.config().particle_spacing;
  const long surface_row = std::lround(layer / dx) - 1;
  const auto& particles = solver.particles();
  const auto& kind = particles.get<silt::field::ParticleKind>();
  const auto& phase = particles.get<silt::field::Phase>();
  const auto skeleton = [&](silt::Index i) {
    return kind[i] == silt::field::Kind::fluid && phase[i] == silt::phase::sediment;
  };
  const auto pore_fluid = [&](silt::Index i) {
    return kind[i] == silt::field::Kind::fluid && phase[i] == silt::phase::water;
  };
  std::vector<double> conductivity(solver.size(), 0.0);
  for (std::size_t i = 0; i < solver.size(); ++i)
    if (skeleton(static_cast<silt::Index>(i))) conductivity[i] = kappa;
  std::vector<double> p(solver.size(), 0.0);
  silt::effective_pressure::DarcySolve solve;
  const auto report = solve.solve(
      solver, skeleton, pore_fluid, std::span<const double>(conductivity),
      [&](silt::Index, double) {
        return std::pair<double, double>{rate, 0.0};
      },
      std::span<double>(p));
  REQUIRE(report.converged);
  const double support = Solver::Kernel::support_in_h * solver.smoothing_length();
  const auto& x = particles.get<silt::field::Position>();
  std::map<long, std::pair<double, int>> rows;
  for (std::size_t i = 0; i < solver.size(); ++i) {
    if (!skeleton(static_cast<silt::Index>(i))) continue;
    if (x[i].x() < support || x[i].x() > width - support) continue;
    const long row = std::lround(std::floor(x[i].y() / dx));
    if (row == surface_row) continue;  // p = 0 imposed there
    auto& [sum, count] = rows[row];
    sum += p[i];
    ++count;
  }
  const double scale = -rate / (2 * kappa);
  const double bottom = std::abs(scale) * layer * layer;
  double worst = 0;
  for (const auto& [row, entry] : rows) {
    const double z = (row + 0.5) * dx;
    const double exact = scale * (layer * layer - z * z);
    const double mean = entry.first / entry.second;
    worst = std::max(worst, std::abs(mean - exact) / bottom);
    std::printf("  z = %.4f m  p = %10.4f Pa  analytic %10.4f Pa\n", z, mean, exact);
  }
  return worst;
}

}  // namespace

TEST_CASE("Darcy solve: a uniformly contracting layer has the parabolic pore pressure (2%)",
          "[effective_pressure][physics]") {
  const double kappa = 1e-7, rate = -1e-3;  // p(0) = 50 Pa
  const double coarse = profile_error(make_solver(layer / 20), rate, kappa);
  const double fine = profile_error(make_solver(layer / 40), rate, kappa);
  std::printf("Darcy layer: largest row error %.4f of p(0) at H/20, %.4f at H/40\n", coarse, fine);
  CHECK(fine < 0.02);
  CHECK(fine < 0.7 * coarse);
}

TEST_CASE("Darcy solve: a dilating layer has the same profile with the opposite sign",
          "[effective_pressure][physics]") {
  CHECK(profile_error(make_solver(layer / 40), 2e-3, 1e-7) < 0.02);
}

TEST_CASE("ExcessPorePressure names a sediment particle without a solid fraction",
          "[effective_pressure][validation]") {
  const double dx = layer / 10;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {width, layer}}, silt::phase::sediment);
  scene.add_fluid_block({{0, layer}, {width, layer + water}}, silt::phase::water);
  scene.add_tank({{0, 0}, {width, layer + water}},
                 static_cast<int>(std::ceil(Solver::Kernel::support_in_h * 2.0)));
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  silt::effective_pressure::ExcessPorePressure<> pore;
  pore.permeability.grain_diameter = 1e-3;
  Solver solver(config, scene, phases(), pore);  // no Scene::set_solid_fraction
  solver.initialise_at_rest();
  CHECK_THROWS_WITH(solver.step(),
                    Catch::Contains("ExcessPorePressure: sediment particle") &&
                        Catch::Contains("has solid fraction 0.000000, outside (0, 1): set it "
                                        "with Scene::set_solid_fraction"));
}
