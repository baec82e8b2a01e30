// SPDX-License-Identifier: MIT
// A saturated sediment bed at rest under still water (the paper's Fig. 3 column): a bed
// h_bed = 0.1 m deep of rho_sat = 1890 kg/m^3 (Spinewine 2005 sand, NOTES.md) under
// h_water = 0.1 m of water, in a tank 0.3 m wide with no-slip dynamic walls, dx = 1 cm, c_0 = 20
// sqrt(g H) (the WCSPH compressibility error is O(g H / c_0^2): at 10 sqrt(g H) it alone is 6%).
// References: Terzaghi's effective stress, P_eff = (rho_sat - rho_w) g h2 at depth h2 below the
// bed surface (paper Eqs. 22-25); the Fourtakas & Rogers (2016) model (Eqs. 20-21) with equal
// sound speeds predicts P_eff = (1 - rho_w / rho_sat) P_t, P_t = rho_w g h1 + rho_sat g h2.
// Tolerances: the 5% for Terzaghi, as the largest error of a layer's mean P_eff
// relative to its value at the bottom of the bed, (rho_sat - rho_w) g h_bed, over the interior
// layers (one support radius from the walls, as in the hydrostatic test); the Fourtakas-Rogers
// profile against its own prediction with the same measure; over 2 s the bed surface stays
// flat (spread of the column tops below dx / 2) and no grain moves more than dx / 4.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <silt/silt.hpp>
#include <type_traits>
#include <vector>

namespace {

constexpr double g = 9.81, dx = 0.01, width = 0.3, bed = 0.1, water = 0.1;
constexpr double rho_w = 1000, rho_sat = 1890;

struct BedResult {
  double terzaghi_error = 0;         // max layer |P_eff - (rho_sat - rho_w) g h2| / bottom value
  double excess_pressure = 0;        // max |p_e| of any grain at the end (dilatancy model), Pa
  double solid_fraction_change = 0;  // max |phi - phi_0| of a grain below the top two rows
  double surface_solid_fraction_change = 0;  // the same in the top two rows
  double model_error = 0;                    // the same against the model's own prediction
  double max_displacement = 0;               // of any sediment particle over the run, m
  double surface_spread = 0;                 // max - min of the column tops of the bed, m
  std::size_t unconverged_solves = 0;        // Darcy solves that stopped unconverged
};

/// The sand's sediment rheology: mu(I) (NOTES.md), or mu(J) with dilatancy with the sand's
/// friction angle for the dilatancy model.
template <class Rheology>
Rheology sand(double eta_max) {
  const auto mu_i = silt::rheology::materials::spinewine_sand(eta_max);
  if constexpr (std::is_same_v<Rheology, silt::rheology::MuJ>) {
    silt::rheology::MuJ mu_j;
    mu_j.mu_1 = mu_i.mu_s;
    mu_j.mu_2 = mu_i.mu_2;
    mu_j.fluid_viscosity = 1e-3;
    mu_j.eta_max = eta_max;
    return mu_j;
  } else {
    return mu_i;
  }
}

constexpr double solid_fraction = 0.53;  // porosity 0.47 (NOTES.md)

template <class EffectivePressure, class Stage = silt::viscous_stage::Explicit,
          class Rheology = silt::rheology::MuI>
BedResult run_bed(double duration, double eta_max = 50, double minimum_confinement = 0) {
  using Phases = silt::phase::WaterSediment<Rheology>;
  using Solver = silt::Solver<2, Phases, EffectivePressure, silt::boundary::DynamicNoSlip,
                              silt::diffusion::DeltaSph, Stage>;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {width, bed}}, silt::phase::sediment);
  scene.add_fluid_block({{0, bed}, {width, bed + water}}, silt::phase::water);
  scene.set_solid_fraction({{0, 0}, {width, bed}}, silt::phase::sediment, solid_fraction);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  const int layers = static_cast<int>(std::ceil(Solver::Kernel::support_in_h * 2.0));
  scene.add_tank({{0, 0}, {width, bed + water}}, layers);

  Phases phases;
  phases.sediment_rheology = sand<Rheology>(eta_max);
  phases.water_eos.speed_of_sound = phases.sediment_eos.speed_of_sound =
      20 * std::sqrt(g * (bed + water));  // WCSPH error O(g H / c_0^2), as in the hydrostatic test
  phases.sediment_eos.reference_density = rho_sat;
  EffectivePressure model{};
  if constexpr (requires { model.permeability.grain_diameter; })
    model.permeability.grain_diameter = silt::rheology::materials::spinewine_sand(1).grain_diameter;
  if constexpr (requires { model.minimum_confinement; })
    model.minimum_confinement = minimum_confinement;
  Solver solver(config, scene, phases, model);
  solver.initialise_at_rest();

  const auto& particles = solver.particles();
  std::vector<silt::Vec<2, double>> start(solver.size());
  for (std::size_t i = 0; i < solver.size(); ++i)
    start[particles.template get<silt::field::Id>()[i]] =
        particles.template get<silt::field::Position>()[i].template cast<double>();

  BedResult result;
  while (solver.time() < duration) {
    solver.step();
    const auto& x = particles.template get<silt::field::Position>();
    const auto& id = particles.template get<silt::field::Id>();
    const auto& phase = particles.template get<silt::field::Phase>();
    for (std::size_t i = 0; i < solver.size(); ++i) {
      if (phase[i] != silt::phase::sediment) continue;
      result.max_displacement =
          std::max(result.max_displacement, (x[i].template cast<double>() - start[id[i]]).norm());
    }
  }

  // Layer means of P_eff against the references, by initial row, interior columns only.
  const double support = Solver::Kernel::support_in_h * solver.smoothing_length();
  const double bottom = (rho_sat - rho_w) * g * bed;
  std::map<long, std::pair<double, int>> layer;  // row -> (sum, count)
  std::map<long, double> top;                    // column -> top of the bed
  const auto& x = particles.template get<silt::field::Position>();
  const auto& id = particles.template get<silt::field::Id>();
  const auto& phase = particles.template get<silt::field::Phase>();
  const auto& kind = particles.template get<silt::field::ParticleKind>();
  const auto& p_eff = particles.template get<silt::field::EffectivePressure>();
  for (std::size_t i = 0; i < solver.size(); ++i) {
    if (kind[i] != silt::field::Kind::fluid || phase[i] != silt::phase::sediment) continue;
    const auto column = std::lround(std::floor(start[id[i]].x() / dx));
    top[column] = std::max(top.count(column) ? top[column] : -1.0, double(x[i].y()));
    if (start[id[i]].x() < support || start[id[i]].x() > width - support) continue;
    auto& [sum, count] = layer[std::lround(std::floor(start[id[i]].y() / dx))];
    sum += p_eff[i];
    ++count;
  }
  for (const auto& [row, entry] : layer) {
    const double h2 = bed - (row + 0.5) * dx, h1 = water;
    const double mean = entry.first / entry.second;
    const double terzaghi = (rho_sat - rho_w) * g * h2;
    const double fourtakas = (1 - rho_w / rho_sat) * (rho_w * g * h1 + rho_sat * g * h2);
    const double own = std::is_same_v<EffectivePressure, silt::effective_pressure::FourtakasRogers>
                           ? fourtakas
                           : terzaghi;
    std::printf(
        "  row %2ld  h2 = %.3f m  P_eff = %8.2f Pa  Terzaghi %8.2f  Fourtakas-Rogers %8.2f\n", row,
        h2, mean, terzaghi, fourtakas);
    result.terzaghi_error = std::max(result.terzaghi_error, std::abs(mean - terzaghi) / bottom);
    result.model_error = std::max(result.model_error, std::abs(mean - own) / bottom);
  }
  if constexpr (Solver::template has_field<silt::field::ExcessPorePressure>) {
    result.unconverged_solves = solver.effective_pressure().solve_record().unconverged;
    const auto& p_e = particles.template get<silt::field::ExcessPorePressure>();
    const auto& phi = particles.template get<silt::field::SolidFraction>();
    for (std::size_t i = 0; i < solver.size(); ++i) {
      if (kind[i] != silt::field::Kind::fluid || phase[i] != silt::phase::sediment) continue;
      result.excess_pressure = std::max(result.excess_pressure, std::abs(double(p_e[i])));
      const double change = std::abs(double(phi[i]) - solid_fraction);
      if (start[id[i]].y() < bed - 2 * dx)
        result.solid_fraction_change = std::max(result.solid_fraction_change, change);
      else
        result.surface_solid_fraction_change =
            std::max(result.surface_solid_fraction_change, change);
    }
  }
  double low = 1e9, high = -1e9;
  for (const auto& [column, z] : top) {
    low = std::min(low, z);
    high = std::max(high, z);
  }
  result.surface_spread = high - low;
  return result;
}

}  // namespace

TEST_CASE("Terzaghi effective pressure of a bed at rest is (rho_sat - rho_w) g h2",
          "[sediment][physics]") {
  const BedResult r = run_bed<silt::effective_pressure::TerzaghiColumn>(2.0);
  INFO("Terzaghi: layer error " << r.terzaghi_error << " of (rho_sat - rho_w) g h_bed, "
                                << "max grain displacement " << r.max_displacement / dx
                                << " dx, surface spread " << r.surface_spread / dx << " dx");
  std::printf("Terzaghi bed: error %.4f, displacement %.4f dx, spread %.4f dx\n", r.terzaghi_error,
              r.max_displacement / dx, r.surface_spread / dx);
  CHECK(r.terzaghi_error < 0.05);
  CHECK(r.max_displacement < dx / 4);
  CHECK(r.surface_spread < dx / 2);
}

TEST_CASE("Fourtakas-Rogers effective pressure of a bed at rest follows its formula",
          "[sediment][physics]") {
  const BedResult r = run_bed<silt::effective_pressure::FourtakasRogers>(2.0);
  INFO("Fourtakas-Rogers: error " << r.model_error << " against its prediction, "
                                  << r.terzaghi_error << " against Terzaghi's");
  std::printf("Fourtakas-Rogers bed: own error %.4f, Terzaghi error %.4f, displacement %.4f dx\n",
              r.model_error, r.terzaghi_error, r.max_displacement / dx);
  CHECK(r.model_error < 0.05);
  CHECK(r.max_displacement < dx / 4);
  CHECK(r.surface_spread < dx / 2);
}

// Issue 7: the same bed with the implicit viscous stage and eta_max = 1e4 Pa s (two phases, the
// water's viscosity through the Owen mixture law across the interface) at the CFL step: the
// effective pressure is as accurate and the grains hold better.
TEST_CASE("A bed at rest under water holds with implicit viscosity and eta_max = 1e4 Pa s",
          "[sediment][physics][viscous_stage]") {
  const BedResult r =
      run_bed<silt::effective_pressure::TerzaghiColumn, silt::viscous_stage::Implicit>(2.0, 1e4);
  std::printf("Terzaghi bed, implicit: error %.4f, displacement %.4f dx, spread %.4f dx\n",
              r.terzaghi_error, r.max_displacement / dx, r.surface_spread / dx);
  CHECK(r.terzaghi_error < 0.05);
  CHECK(r.max_displacement < dx / 4);
  CHECK(r.surface_spread < dx / 2);
}

// Issue 17: the same bed with mu(J), dilatancy and the Darcy excess pore pressure on the Terzaghi
// column (implicit viscosity, eta_max = 1e4 Pa s, as above), over 0.5 s. At rest the skeleton
// neither contracts nor dilates, so p_e stays 0 and phi at phi_0; tolerances: |p_e| below 1% of
// the buoyant weight at the bottom of the bed, (rho_sat - rho_w) g h_bed = 873 Pa, and
// |phi - phi_0| below 1e-3 below the top two rows, with the Terzaghi checks above unchanged.
// Known limitation, printed, not asserted: the top row dilates (measured 0.011 in 0.5 s). Its
// P_eff at rest, (rho_sat - rho_w) g dx / 2 = 44 Pa, is within the WCSPH pressure noise, so it
// is often clipped to 0; then J = eta_f |gamma_dot| / P_eff is unbounded, phi_eq(J) -> 0, and the
// velocity noise of a bed at rest (|gamma_dot| ~ 0.01 1/s) dilates it. The confinement floor of
// the next case bounds it.
TEST_CASE("A bed at rest keeps p_e = 0 and phi with the dilatancy model on",
          "[sediment][physics][effective_pressure]") {
  const BedResult r = run_bed<silt::effective_pressure::ExcessPorePressure<>,
                              silt::viscous_stage::Implicit, silt::rheology::MuJ>(0.5, 1e4);
  std::printf(
      "Dilatant bed: error %.4f, |p_e| %.3f Pa, |phi - phi_0| %.2e (top two rows %.2e), "
      "displacement %.4f dx, unconverged Darcy solves %zu\n",
      r.terzaghi_error, r.excess_pressure, r.solid_fraction_change, r.surface_solid_fraction_change,
      r.max_displacement / dx, r.unconverged_solves);
  CHECK(r.unconverged_solves == 0);  // at rest every Darcy solve meets its tolerance
  CHECK(r.terzaghi_error < 0.05);
  CHECK(r.excess_pressure < 0.01 * (rho_sat - rho_w) * g * bed);
  CHECK(r.solid_fraction_change < 1e-3);
  CHECK(r.max_displacement < dx / 4);
  CHECK(r.surface_spread < dx / 2);
}

// Issue 17: the same with the floor on P_eff of ExcessPorePressure at the buoyant weight of half a
// particle layer, (rho_sat - rho_w) g dx / 2 = 44 Pa, which bounds J at the surface. Then the top
// two rows keep their packing: |phi - phi_0| below 5e-3, a tenth of the step between Rondon et
// al.'s loose and dense packings (0.55, 0.60). Measured: they contract by 1.3e-3 (phi_0 = 0.53
// lies below phi_eq(J) at the floor, and the bed at rest has velocity noise), where without the
// floor they dilate by 0.011 (the case above). Everything else holds as above.
TEST_CASE("A bed at rest keeps phi in its top rows with the dilatancy model's confinement floor",
          "[sediment][physics][effective_pressure]") {
  const BedResult r =
      run_bed<silt::effective_pressure::ExcessPorePressure<>, silt::viscous_stage::Implicit,
              silt::rheology::MuJ>(0.5, 1e4, (rho_sat - rho_w) * g * dx / 2);
  std::printf(
      "Dilatant bed with the floor: |p_e| %.3f Pa, |phi - phi_0| %.2e (top two rows %.2e), "
      "displacement %.4f dx\n",
      r.excess_pressure, r.solid_fraction_change, r.surface_solid_fraction_change,
      r.max_displacement / dx);
  CHECK(r.unconverged_solves == 0);
  CHECK(r.terzaghi_error < 0.05);
  CHECK(r.excess_pressure < 0.01 * (rho_sat - rho_w) * g * bed);
  CHECK(r.solid_fraction_change < 1e-3);
  CHECK(r.surface_solid_fraction_change < 5e-3);
  CHECK(r.max_displacement < dx / 4);
}

// Issue 17: a composition that does not name the dilatancy model stores none of its fields.
static_assert(
    !silt::Solver<2, silt::phase::WaterSediment<silt::rheology::MuI>,
                  silt::effective_pressure::TerzaghiColumn>::has_field<silt::field::SolidFraction>);
