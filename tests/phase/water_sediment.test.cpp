// SPDX-License-Identifier: MIT
// The two-phase material policy and the effective-pressure models against hand-computed values:
// Grenier's interface term (paper Eq. 10), the Owen mixture viscosity (Eqs. 17-18), the
// Fourtakas-Rogers pore pressure (Eq. 21) and the Terzaghi water column (Eqs. 22-25), whose
// surfaces must follow the particles. Tolerances: 1e-12 relative (exact arithmetic up to
// rounding).
#include <catch2/catch.hpp>
#include <cmath>
#include <silt/silt.hpp>
#include <span>
#include <vector>

#include "support/errors.hpp"

namespace {

using Phases = silt::phase::WaterSediment<silt::rheology::MuI>;

Phases sand_under_water() {
  Phases phases;
  phases.sediment_rheology = silt::rheology::materials::spinewine_sand(50);
  return phases;  // rho_w = 1000, rho_sat = 1890, c_0 = 20 m/s in both
}

}  // namespace

TEST_CASE("Grenier interface term is K (rho_d - rho_l)/(rho_d + rho_l) |P_i + P_j|/(rho_i rho_j)",
          "[phase]") {
  Phases phases = sand_under_water();
  phases.interface_coefficient = 0.05;
  const double expected =
      0.05 * (1890.0 - 1000.0) / (1890.0 + 1000.0) * std::abs(3000.0 + 2000.0) / (1010.0 * 1900.0);
  CHECK(phases.interface_term(3000.0, 2000.0, 1010.0, 1900.0) == Approx(expected).epsilon(1e-12));
  // Positive for negative pressures too (the absolute value), and independent of which phase
  // is the heavier.
  CHECK(phases.interface_term(-3000.0, -2000.0, 1010.0, 1900.0) == Approx(expected).epsilon(1e-12));
  std::swap(phases.water_eos.reference_density, phases.sediment_eos.reference_density);
  CHECK(phases.interface_term(3000.0, 2000.0, 1010.0, 1900.0) == Approx(expected).epsilon(1e-12));
  phases.interface_coefficient = 0;
  CHECK(phases.interface_term(3000.0, 2000.0, 1010.0, 1900.0) == 0.0);
}

TEST_CASE("Owen mixture viscosity divides the water viscosity by 1 + C rho_s / rho_f", "[phase]") {
  Phases phases = sand_under_water();
  const silt::rheology::State<double> state{10.0, 500.0, 1000.0};
  const double mu = phases.water_rheology.dynamic_viscosity;
  CHECK(phases.viscosity(silt::phase::water, state, 0.0) == Approx(mu).epsilon(1e-12));
  CHECK(phases.viscosity(silt::phase::water, state, 0.5) ==
        Approx(mu / (1 + 0.5 * 1890.0 / 1000.0)).epsilon(1e-12));
  phases.mixture_viscosity = false;
  CHECK(phases.viscosity(silt::phase::water, state, 0.5) == Approx(mu).epsilon(1e-12));
  // Sediment takes its own rheology, whatever C is.
  CHECK(phases.viscosity(silt::phase::sediment, state, 0.5) ==
        Approx(phases.sediment_rheology.viscosity(state)).epsilon(1e-12));
  // The viscous step bound is the larger eta_max / rho_0 of the two phases.
  CHECK(phases.max_kinematic_viscosity() == Approx(50.0 / 1890.0).epsilon(1e-12));
}

TEST_CASE("Fourtakas-Rogers pore pressure is the water stiffness at the sediment density ratio",
          "[phase][effective_pressure]") {
  const Phases phases = sand_under_water();
  const silt::effective_pressure::FourtakasRogers model;
  const silt::Vec<2, double> x(0.1, 0.2);
  const double b_w = 20.0 * 20.0 * 1000.0 / 7.0;
  CHECK(model.pore_pressure(x, 1890.0, phases, 9.81) == Approx(0.0).margin(1e-9));
  CHECK(model.pore_pressure(x, 1890.0 * 1.01, phases, 9.81) ==
        Approx(b_w * (std::pow(1.01, 7) - 1)).epsilon(1e-12));
  // With equal sound speeds P_eff = P_t - P_pw = (1 - rho_w / rho_sat) P_t.
  const double rho = 1890.0 * 1.004;
  const double p_t = phases.sediment_eos.pressure(rho);
  CHECK(p_t - model.pore_pressure(x, rho, phases, 9.81) ==
        Approx((1 - 1000.0 / 1890.0) * p_t).epsilon(1e-12));
}

TEST_CASE("Terzaghi columns follow the top of the flow in each column",
          "[phase][effective_pressure]") {
  const Phases phases = sand_under_water();
  constexpr double dx = 0.1, g = 9.81;
  silt::effective_pressure::TerzaghiColumn model;
  const silt::Box<2, double> domain{{0, 0}, {1, 1}};
  std::vector<silt::Vec<2, double>> x = {{0.05, 0.05}, {0.05, 0.35}, {0.55, 0.15}, {0.55, 0.95}};
  std::vector<silt::field::Kind> kind = {silt::field::Kind::fluid, silt::field::Kind::fluid,
                                         silt::field::Kind::fluid, silt::field::Kind::boundary};
  model.update_surfaces(std::span<const silt::Vec<2, double>>(x),
                        std::span<const silt::field::Kind>(kind), domain, dx);
  // Column 0: top particle at 0.35, surface dx/2 above; boundary particles do not count.
  CHECK(model.surface_elevation(x[0]) == Approx(0.40).epsilon(1e-12));
  CHECK(model.surface_elevation(x[2]) == Approx(0.20).epsilon(1e-12));
  CHECK(model.pore_pressure(x[0], 1890.0, phases, g) == Approx(1000.0 * g * 0.35).epsilon(1e-12));
  // Above the surface (a point of an empty column height) the pore pressure is 0, not negative.
  CHECK(model.pore_pressure(silt::Vec<2, double>(0.55, 0.5), 1890.0, phases, g) == 0.0);
  // The surface moves with the particles at the next update.
  x[1].y() = 0.65;
  x[2].x() = 0.05;
  model.update_surfaces(std::span<const silt::Vec<2, double>>(x),
                        std::span<const silt::field::Kind>(kind), domain, dx);
  CHECK(model.surface_elevation(x[0]) == Approx(0.70).epsilon(1e-12));
  CHECK(model.surface_elevation(silt::Vec<2, double>(0.55, 0.0)) == -HUGE_VAL);
}

TEST_CASE("Terzaghi columns in 3D are x-y columns", "[phase][effective_pressure]") {
  silt::effective_pressure::TerzaghiColumn model;
  const silt::Box<3, double> domain{{0, 0, 0}, {1, 1, 1}};
  std::vector<silt::Vec<3, double>> x = {{0.05, 0.05, 0.1}, {0.05, 0.95, 0.7}, {0.05, 0.05, 0.3}};
  std::vector<silt::field::Kind> kind(3, silt::field::Kind::fluid);
  model.update_surfaces(std::span<const silt::Vec<3, double>>(x),
                        std::span<const silt::field::Kind>(kind), domain, 0.1);
  CHECK(model.surface_elevation(x[0]) == Approx(0.35).epsilon(1e-12));  // not 0.75: other y
  CHECK(model.surface_elevation(x[1]) == Approx(0.75).epsilon(1e-12));
}

TEST_CASE("Two-phase parameters are validated with their names", "[phase][validate]") {
  Phases phases = sand_under_water();
  phases.interface_coefficient = 2;
  CHECK_THAT(silt::test::invalid_argument_message([&] { phases.validate(); }),
             Catch::Contains("WaterSediment.interface_coefficient"));
  phases = sand_under_water();
  phases.sediment_eos.speed_of_sound = -1;
  CHECK_THAT(silt::test::invalid_argument_message([&] { phases.validate(); }),
             Catch::Contains("Tait.speed_of_sound"));
  silt::effective_pressure::TerzaghiColumn model;
  model.column_width = 0;
  CHECK_THAT(silt::test::invalid_argument_message([&] { model.validate(); }),
             Catch::Contains("TerzaghiColumn.column_width"));
}

TEST_CASE("initialise_at_rest equals initialise_hydrostatic for one fluid on the lattice",
          "[phase][solver]") {
  constexpr double dx = 0.05, depth = 0.5;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {0.5, depth}});
  scene.add_tank({{0, 0}, {0.5, depth}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  silt::Solver<2> by_columns(config, scene), by_surface(config, scene);
  by_columns.initialise_at_rest();
  by_surface.initialise_hydrostatic(depth);
  const auto& kind = by_columns.particles().get<silt::field::ParticleKind>();
  const auto& a = by_columns.particles().get<silt::field::Density>();
  const auto& b = by_surface.particles().get<silt::field::Density>();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (kind[i] != silt::field::Kind::fluid) continue;
    INFO("particle " << i);
    CHECK(a[i] == Approx(b[i]).epsilon(1e-12));
  }
}

namespace {

// The effective_pressure field of a bed under water after one evaluation of the rates: P_t -
// P_pw for every sediment particle, with P_pw the model's own pore pressure, and 0 for water
// and wall particles, which carry no effective stress (issue 19: they showed their total
// pressure, so that colouring frames by effective_pressure showed mostly the water).
template <class Model>
void check_effective_pressure_field() {
  using Solver = silt::Solver<2, Phases, Model, silt::boundary::DynamicNoSlip>;
  constexpr double dx = 0.02, g = 9.81;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {0.2, 0.1}}, silt::phase::sediment);
  scene.add_fluid_block({{0, 0.1}, {0.2, 0.2}}, silt::phase::water);
  scene.add_tank({{0, 0}, {0.2, 0.2}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  Solver solver(config, scene, sand_under_water());
  solver.initialise_at_rest();
  solver.evaluate_rates();
  const auto& p = solver.particles();
  const auto& x = p.template get<silt::field::Position>();
  const auto& rho = p.template get<silt::field::Density>();
  const auto& pressure = p.template get<silt::field::Pressure>();
  const auto& p_eff = p.template get<silt::field::EffectivePressure>();
  const auto& phase = p.template get<silt::field::Phase>();
  const auto& kind = p.template get<silt::field::ParticleKind>();
  int sediment = 0, others = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (kind[i] == silt::field::Kind::fluid && phase[i] == silt::phase::sediment) {
      const double pore =
          solver.effective_pressure().pore_pressure(x[i], rho[i], solver.phases(), g);
      REQUIRE(p_eff[i] == Approx(pressure[i] - pore).epsilon(1e-12).margin(1e-9));
      REQUIRE(p_eff[i] > 0);  // under the weight of the grains above
      ++sediment;
    } else {
      REQUIRE(p_eff[i] == 0.0);
      ++others;
    }
  }
  CHECK(sediment == 50);
  CHECK(others > 50);
}

}  // namespace

TEST_CASE("effective_pressure is P_t - P_pw in the sediment and 0 elsewhere (Terzaghi)",
          "[phase][effective_pressure]") {
  check_effective_pressure_field<silt::effective_pressure::TerzaghiColumn>();
}

TEST_CASE("effective_pressure is P_t - P_pw in the sediment and 0 elsewhere (Fourtakas-Rogers)",
          "[phase][effective_pressure]") {
  check_effective_pressure_field<silt::effective_pressure::FourtakasRogers>();
}
