// SPDX-License-Identifier: MIT
// Tutorial 02's dye (examples/02_write_a_policy/dye.hpp): a policy with its own integrated field,
// composed without any change to the solver or the integrators.
// - Diffusion: water at rest in a box periodic on both axes (no gravity, so it stays exactly at
//   rest on the lattice), dye C = 1 + 0.5 sin(k x), k = 2 pi / L. Analytic: the mode decays as
//   exp(-kappa k^2 t). Measured over one e-folding at L = 1 m, dx = L/50, h = 2 dx (k h = 0.25):
//   0.52% slower than analytic, 0.19% at dx = L/100 (the kernel's second-order smoothing).
//   Tolerance 1% of the decay rate: a missing factor 2 in the term is 50%, a sign error makes
//   the mode grow, and the 0.01 h^2 regulariser of silt's other pair terms, put in the dye's
//   term, makes it 1.9% slow.
// - Conservation: in a collapsing dyed column the dye mass sum m_i C_i is kept to 1e-12
//   (the term's pair weight is symmetric, walls let no dye through).
// - Composition: the dye adds exactly its two fields and the start copy the integrator keeps.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <silt/silt.hpp>

#include "02_write_a_policy/dye.hpp"

namespace {

using silt::field::Kind;
using tutorial::DyeConcentration;

// The amplitude of sin(k x) in C, by projection over the fluid particles.
template <class Solver>
double mode_amplitude(const Solver& solver, double k) {
  const auto& p = solver.particles();
  double projection = 0, norm = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s =
        std::sin(k * static_cast<double>(p.template get<silt::field::Position>()[i].x()));
    projection += s * (static_cast<double>(p.template get<DyeConcentration>()[i]) - 1.0);
    norm += s * s;
  }
  return projection / norm;
}

}  // namespace

TEST_CASE("Tutorial dye: a sine mode decays at the analytic rate", "[examples][tutorial]") {
  using Solver = silt::Solver<2, tutorial::Dye>;
  constexpr double length = 1.0, height = 0.3, dx = length / 50, kappa = 0.02;
  const double k = 2 * std::numbers::pi / length;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {length, height}});
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  config.gravity.setZero();
  config.periodic = {true, true};
  config.domain = {{0, 0}, {length, height}};
  silt::eos::Tait water;
  water.speed_of_sound = 10;
  Solver solver(config, scene, water, tutorial::Dye{kappa});
  auto& particles = solver.particles();
  for (std::size_t i = 0; i < particles.size(); ++i)
    particles.get<DyeConcentration>()[i] =
        1.0 + 0.5 * std::sin(k * particles.get<silt::field::Position>()[i].x());
  const double a0 = mode_amplitude(solver, k);
  REQUIRE(a0 == Approx(0.5).epsilon(1e-9));
  const double t_end = 1.0 / (kappa * k * k);  // one e-folding
  while (solver.time() < t_end) solver.step();
  const double measured_rate = -std::log(mode_amplitude(solver, k) / a0) / solver.time();
  const double exact_rate = kappa * k * k;
  INFO("decay rate " << measured_rate << " 1/s, analytic " << exact_rate << " 1/s");
  CHECK(measured_rate == Approx(exact_rate).epsilon(0.01));
  // The water stayed at rest: the dye moved by diffusion alone.
  for (const auto& v : particles.get<silt::field::Velocity>()) REQUIRE(v.norm() < 1e-12);
}

TEST_CASE("Tutorial dye: a moving, dyed column keeps its dye", "[examples][tutorial]") {
  using Solver = silt::Solver<2, silt::diffusion::DeltaSph, tutorial::Dye>;
  constexpr double dx = 0.02;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0.0, 0.0}, {0.2, 0.4}});
  scene.add_tank({{0.0, 0.0}, {0.8, 0.6}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  silt::eos::Tait water;
  water.speed_of_sound = 30;
  Solver solver(config, scene, water, tutorial::Dye{1e-2});
  solver.initialise_hydrostatic(0.4);
  auto& particles = solver.particles();
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.get<silt::field::ParticleKind>()[i] == Kind::fluid &&
        particles.get<silt::field::Position>()[i].y() < 0.2)
      particles.get<DyeConcentration>()[i] = 1;
  const double start = tutorial::dye_mass(solver);
  while (solver.time() < 0.2) solver.step();
  // The dye spread (some particles now hold a fraction) and its mass is unchanged.
  double lowest = 1, highest = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.get<silt::field::ParticleKind>()[i] != Kind::fluid) continue;
    const double c = particles.get<DyeConcentration>()[i];
    if (c > 1e-3 && c < 1 - 1e-3) lowest = std::min(lowest, c), highest = std::max(highest, c);
  }
  CHECK(highest > lowest);
  CHECK(tutorial::dye_mass(solver) == Approx(start).epsilon(1e-12));
}

TEST_CASE("Tutorial dye: the policy adds its fields and nothing else", "[examples][tutorial]") {
  using Water = silt::Solver<2, silt::diffusion::DeltaSph>;
  using Dyed = silt::Solver<2, silt::diffusion::DeltaSph, tutorial::Dye>;
  STATIC_REQUIRE(Dyed::has_field<DyeConcentration>);
  STATIC_REQUIRE(Dyed::has_field<silt::field::Start<DyeConcentration>>);
  STATIC_REQUIRE_FALSE(Water::has_field<DyeConcentration>);
  STATIC_REQUIRE(Dyed::field_bytes_per_particle() ==
                 Water::field_bytes_per_particle() + 3 * sizeof(double));
  STATIC_REQUIRE(
      std::is_same_v<Water::Particles,
                     silt::Solver<2, silt::diffusion::DeltaSph, silt::transport::None>::Particles>);
}
