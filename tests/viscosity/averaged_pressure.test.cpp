// SPDX-License-Identifier: MIT
// The pressure a single-phase rheology sees (viscosity::Rheological::averaged_pressure): the
// kernel average of p_j + rho_j g . r_ij, the neighbours' pressures carried hydrostatically to
// particle i. Reference: in a water column initialised hydrostatically, p = rho g (H - z) at
// every particle, so the average must equal rho g (H - z_i) at every fluid particle, the top
// layer included, where the kernel is cut by the free surface and a plain average of p_j would
// read the deeper, higher pressures. Tolerance: 0.5% of rho g H at every particle (measured
// 6e-5; the plain average, without the g . r_ij term, misses by 2.9% of rho g H and fails; the
// hydrostatic start itself is exact to rounding). The rheology below returns the pressure it is
// handed as its viscosity, so the DynamicViscosity field shows it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <silt/silt.hpp>

namespace {

/// A test rheology: eta = the pressure it is given (clipped at 0), so eta shows that pressure.
struct EchoPressure {
  using family = silt::family::rheology;
  template <class Scalar>
  [[nodiscard]] Scalar viscosity(const silt::rheology::State<Scalar>& state) const {
    return std::max(state.pressure, Scalar(0));
  }
  [[nodiscard]] double max_viscosity() const { return 1e5; }
  void validate() const {}
};

constexpr double depth = 0.5, width = 0.5, g = 9.81, rho0 = 1000;

/// Largest |eta_i - rho g (H - z_i)| / (rho g H) over the fluid after one tiny step from the
/// hydrostatic start, with the average on or off; boundary policy Walls.
template <class Walls>
double worst_pressure_error(bool averaged) {
  const double dx = depth / 20;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {width, depth}});
  scene.add_tank({{0, 0}, {width, depth}}, 4);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  config.fixed_time_step = 1e-8;  // one evaluation of the start state; nothing moves
  silt::eos::Tait tait;
  tait.reference_density = rho0;
  tait.speed_of_sound = 20 * std::sqrt(g * depth);
  silt::viscosity::Rheological<EchoPressure> viscosity;
  viscosity.averaged_pressure = averaged;
  silt::Solver<2, silt::viscosity::Rheological<EchoPressure>, Walls> solver(config, scene, tait,
                                                                            viscosity);
  solver.initialise_hydrostatic(depth);
  solver.step();
  const auto& p = solver.particles();
  const auto& x = p.template get<silt::field::Position>();
  const auto& eta = p.template get<silt::field::DynamicViscosity>();
  const auto& kind = p.template get<silt::field::ParticleKind>();
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (kind[i] != silt::field::Kind::fluid) continue;
    const double expected = rho0 * g * (depth - x[i][1]);
    worst = std::max(worst, std::abs(double(eta[i]) - expected) / (rho0 * g * depth));
  }
  return worst;
}

}  // namespace

TEST_CASE("The rheology sees the hydrostatic kernel average of the pressure",
          "[viscosity][rheological][physics]") {
  const double averaged = worst_pressure_error<silt::boundary::Extrapolated>(true);
  const double own = worst_pressure_error<silt::boundary::Extrapolated>(false);
  INFO("worst error / (rho g H): averaged " << averaged << ", particle's own " << own);
  CHECK(averaged < 0.005);
  // The particle's own pressure is the hydrostatic start itself.
  CHECK(own < 1e-6);
  // Dynamic boundary particles start from the same extrapolated pressure.
  CHECK(worst_pressure_error<silt::boundary::Dynamic>(true) < 0.005);
}
