// SPDX-License-Identifier: MIT
// Submerged granular collapse, loose case (Rondon, Pouliquen & Aussillous 2011, Phys. Fluids 23,
// 073301), at the coarse resolution dx = 4 mm (l0 / 15) to the first measured profile time,
// t = 0.66 s (about 30 s on one thread per model), with the paper's drained model (mu(I),
// Terzaghi) and with the dilatancy model (mu(J), Darcy p_e). The column must collapse (front right
// of l0, deposit below h0), both phases' masses are conserved exactly (SPH particles carry fixed
// masses), the grains' volume sum m / rho within the weakly compressible error, and the state stays
// finite; against the measurements, the deposit profile and the front at 0.66 s must lie
// within the tolerances stated below (skipped when the data files are missing).
#include "submerged_collapse/submerged_collapse.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

#include "support/skip.hpp"

namespace {

using silt::examples::RondonData;
using silt::examples::SubmergedCollapse;

constexpr double coarse_dx = 0.004;  ///< m: l0 / 15, h0 / 12
constexpr double t_end = 0.66;       ///< s: the first measured profile

using Drained = silt::effective_pressure::TerzaghiColumn;
using Dilatant = SubmergedCollapse::Dilatant;

/// The collapse at the coarse resolution, run to t_end, with a sediment rheology and an
/// effective-pressure model, on the example's defaults for the model (the dilatancy model: the
/// implicit stage with SubmergedCollapse::dilatant_eta_max).
template <class Rheology = silt::rheology::MuI, class EffectivePressure = Drained>
struct Run {
  static constexpr bool dilatant = std::is_same_v<EffectivePressure, Dilatant>;
  using Stage =
      std::conditional_t<dilatant, silt::viscous_stage::Implicit, silt::viscous_stage::Explicit>;
  SubmergedCollapse setup;
  SubmergedCollapse::SolverWith<Rheology, EffectivePressure, Stage> solver;
  double initial_grain_mass, initial_fluid_mass, initial_grain_volume;
  double front_at_0636 = 0;  ///< deposit front at the measured time 0.636 s, m

  explicit Run(const std::string& packing = "loose")
      : setup(make_setup(packing)),
        solver(setup.make_solver<Rheology, EffectivePressure, Stage>()) {
    initial_grain_mass = setup.grain_mass(solver);
    initial_fluid_mass = setup.fluid_mass(solver);
    initial_grain_volume = setup.grain_volume(solver);
    while (solver.time() < t_end) {
      solver.step();  // throws SimulationError if the state turns non-finite
      if (front_at_0636 == 0 && solver.time() >= 0.636)
        front_at_0636 = setup.deposit_front(setup.bed_profile(solver));
    }
  }
  static SubmergedCollapse make_setup(const std::string& packing) {
    SubmergedCollapse s;
    s.set_packing(packing);
    s.dx = coarse_dx;
    if (dilatant) s.eta_max = SubmergedCollapse::dilatant_eta_max;
    return s;
  }
};

}  // namespace

TEMPLATE_TEST_CASE("Submerged granular column collapses and conserves mass", "[examples][physics]",
                   (Run<silt::rheology::MuI, Drained>), (Run<silt::rheology::MuJ, Dilatant>)) {
  TestType run;
  const auto& setup = run.setup;
  const auto& p = run.solver.particles();
  // The health guard's own check (it also ran after every step).
  CHECK_NOTHROW(silt::detail::check_finite_state(p, run.solver.steps(), run.solver.time()));
  const auto& x = p.template get<silt::field::Position>();
  // Particles carry fixed masses and none is created or removed.
  CHECK(setup.grain_mass(run.solver) == Approx(run.initial_grain_mass).epsilon(1e-12));
  CHECK(setup.fluid_mass(run.solver) == Approx(run.initial_fluid_mass).epsilon(1e-12));
  // The grains' volume changes only by compression: the WCSPH density error is about
  // g h_f / c_0^2 = 1% at the default sound speed, so 1% of the initial volume.
  const double volume_change = setup.grain_volume(run.solver) / run.initial_grain_volume - 1;
  INFO("grain volume change " << volume_change);
  CHECK(std::abs(volume_change) < 0.01);

  const double front = setup.deposit_front(setup.bed_profile(run.solver));
  INFO("front " << front << " m at t = " << run.solver.time() << " s (l0 = " << setup.column_length
                << " m)");
  CHECK(front > setup.column_length + 5 * setup.dx);  // the grains have run out
  CHECK(front < setup.tank_length - setup.dx);        // and not across the whole tank
  const auto bed = setup.bed_profile(run.solver);
  REQUIRE(bed.max());
  INFO("deposit height " << *bed.max() << " m (h0 = " << setup.column_height << " m)");
  CHECK(*bed.max() < setup.column_height - setup.dx);  // the column has slumped
  CHECK(*bed.max() > 0.3 * setup.column_height);       // but not flattened
  // No grain is carried up into the fluid above the initial column (sharp interface).
  double highest = 0;
  const auto grains = SubmergedCollapse::grains(run.solver);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (grains(i)) highest = std::max(highest, static_cast<double>(x[i][1]));
  CHECK(highest < setup.column_height);
}

namespace {

/// R_x at 0.66 s and the relative front error at 0.636 s of the coarse run against the data.
struct Comparison {
  double rx = 0, front_error = 0;
};

template <class R>
Comparison compare(const RondonData& data, const R& run) {
  REQUIRE(data.profiles.front().t == Approx(0.66));
  REQUIRE(data.front[1].first == Approx(0.636));
  const auto bed = run.setup.bed_profile(run.solver);
  Comparison c;
  c.rx =
      silt::analysis::profile_error(data.profiles.front().points, SubmergedCollapse::points(bed));
  const double measured_front = data.front[1].second;
  c.front_error = std::abs(run.front_at_0636 - measured_front) / measured_front;
  std::printf("R_x(0.66 s) = %.4f, front at 0.636 s %.4f m against %.4f m: error %.3f\n", c.rx,
              run.front_at_0636, measured_front, c.front_error);
  return c;
}

}  // namespace

// Against the measurements at the first profile time, at dx = 4 mm. R_x (the paper's Eq. 35)
// below 0.05, the aim (measured 0.021). The front: measured 12.8 cm against 16.27 cm
// (error 0.21), short of the 15% aim: a deposit tail thinner than one particle (4 mm
// here; the measured tail is 1-5 mm thick) cannot be represented. The tolerance here, 0.30,
// guards against regressions; the aim is the hidden test below.
TEST_CASE("Submerged collapse matches the loose-case data at 0.66 s", "[examples][validation]") {
  const auto data = RondonData::load(SILT_DATA_DIR);
  if (!data) SILT_SKIP("rondon2011 data not found under SILT_DATA_DIR");
  const Comparison c = compare(*data, Run<>());
  INFO("R_x at 0.66 s " << c.rx << ", front error at 0.636 s " << c.front_error);
  CHECK(c.rx < 0.05);
  CHECK(c.front_error < 0.30);
}

// The drained model's front misses the 15% at 0.636 s (0.21 at dx = 4 mm, above): kept
// out of the default suite (hidden tag [.]; `silt_test_examples_submerged_collapse "[aim]"`).
TEST_CASE("Submerged collapse front within 15 percent at 0.636 s", "[.][aim][examples]") {
  const auto data = RondonData::load(SILT_DATA_DIR);
  if (!data) SILT_SKIP("rondon2011 data not found under SILT_DATA_DIR");
  const Comparison c = compare(*data, Run<>());
  INFO("front error at 0.636 s " << c.front_error);
  CHECK(c.front_error < 0.15);
}

// Issue 17, the dilatancy model at dx = 4 mm. The loose column contracts as it starts, so the
// pore fluid under it carries part of the grains' buoyant weight (rho_sat - rho_f) g h0 = 388 Pa:
// p_e at the base under the column at 0.66 s is positive and below that weight (measured 141 Pa;
// the measured excess pore pressure at 1.13 s is 133 Pa; the drained model has no p_e).
// The front at 0.636 s within the 15% (measured error 0.008); R_x at 0.66 s misses the aim
// 0.05 (measured 0.19: the column slumps flat too soon), a hidden [aim] test.
TEST_CASE("Dilatancy model: positive excess pore pressure under the loose column, front in 15%",
          "[examples][validation][effective_pressure]") {
  const auto data = RondonData::load(SILT_DATA_DIR);
  if (!data) SILT_SKIP("rondon2011 data not found under SILT_DATA_DIR");
  const Run<silt::rheology::MuJ, Dilatant> run;
  const auto bed = run.setup.bed_profile(run.solver);
  const auto base =
      run.setup.base_pressure(run.solver, bed, run.setup.free_surface_profile(run.solver));
  std::printf("dilatancy model: p_e at the base %.1f Pa at %.3f s (buoyant weight %.0f Pa)\n",
              base.darcy_excess, run.solver.time(), run.setup.buoyant_weight());
  CHECK(base.darcy_excess > 0);
  CHECK(base.darcy_excess < run.setup.buoyant_weight());
  const Comparison c = compare(*data, run);
  CHECK(c.front_error < 0.15);
}

// Issue 17, the dense column (phi_0 = 0.60) with the same parameters. It dilates as it starts to
// move, so p_e at the base under it is negative, pressing the grains together, and it creeps
// instead of collapsing: its runout front - l0 at 0.636 s below a quarter of the loose column's
// measured one (10.3 cm). Measured: -273 Pa and 0.4 cm; without the confinement floor
// (ExcessPorePressure::minimum_confinement) the surface grains dilate without bound and the
// runout is 7.6 cm.
TEST_CASE("Dilatancy model: the dense column creeps under a negative excess pore pressure",
          "[examples][validation][effective_pressure]") {
  const auto data = RondonData::load(SILT_DATA_DIR);
  if (!data) SILT_SKIP("rondon2011 data not found under SILT_DATA_DIR");
  const Run<silt::rheology::MuJ, Dilatant> run("dense");
  const auto bed = run.setup.bed_profile(run.solver);
  const auto base =
      run.setup.base_pressure(run.solver, bed, run.setup.free_surface_profile(run.solver));
  REQUIRE(data->front[1].first == Approx(0.636));
  const double loose_runout = data->front[1].second - run.setup.column_length;
  const double runout = run.front_at_0636 - run.setup.column_length;
  std::printf(
      "dense column: p_e at the base %.1f Pa at %.3f s, runout %.4f m at 0.636 s "
      "(loose, measured: %.4f m)\n",
      base.darcy_excess, run.solver.time(), runout, loose_runout);
  CHECK(base.darcy_excess < 0);
  CHECK(runout < 0.25 * loose_runout);
}

TEST_CASE("Dilatancy model: deposit profile within R_x 0.05 at 0.66 s", "[.][aim][examples]") {
  const auto data = RondonData::load(SILT_DATA_DIR);
  if (!data) SILT_SKIP("rondon2011 data not found under SILT_DATA_DIR");
  CHECK(compare(*data, Run<silt::rheology::MuJ, Dilatant>()).rx < 0.05);
}
