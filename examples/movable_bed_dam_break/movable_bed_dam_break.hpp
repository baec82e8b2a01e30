// SPDX-License-Identifier: MIT
/// @file
/// The dam break on a movable bed of Spinewine (2005) and Spinewine & Zech (2007, J. Hydraul.
/// Res. 45), the paper's second case: scene, the two solver types (one per effective-pressure
/// model) and the measurements, shared by the example program and its test.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <silt/analysis/profiles.hpp>
#include <silt/core/validate.hpp>
#include <silt/rheology/materials.hpp>
#include <silt/silt.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "../common/processes.hpp"
#include "../common/spacing.hpp"

namespace silt::examples {

/// A flume 6 m long with a saturated sand bed 0.1 m thick over its whole length; a reservoir
/// 3 m long holds water 0.35 m deep above the bed behind a gate at x = 3 m; the bed surface
/// downstream is dry (NOTES.md, "Dam break on a movable bed": the printed "0.35 m and 3 m" are
/// swapped there). Two phases (phase::WaterSediment): Newtonian water (nu = 1e-6 m^2/s, Owen
/// mixture viscosity near the sediment, Eqs. 17-18) and sand with the mu(I) rheology
/// (Eqs. 12-15) driven by the effective pressure of one of the two models compared in the
/// paper, Terzaghi's water column (Eqs. 22-25) or Fourtakas & Rogers (2016, Eqs. 20-21).
///
/// Gate: none. The paper removes it instantaneously, and Solver cannot delete particles, so
/// the water column is simply released at t = 0 from rest (Ritter's 1892 instantaneous dam
/// break), the limit of an infinitely fast gate. A gate of moving boundary particles (as in
/// GranularCollapse) would drag the water and the sand beside it upwards by its friction and
/// hold the flow back until it had cleared 0.45 m plus a support radius: a delay the paper's
/// gate does not have.
///
/// Walls: dynamic boundary particles with the no-slip wall velocity (boundary::DynamicNoSlip,
/// Adami et al. 2012) under the bed and at x = 0 and x = 6 m, as in tests/sediment, so that
/// the sand feels the floor's friction on the wall face rather than somewhere inside the
/// boundary layers. The flume end is closed: Ritter's front (2 sqrt(g h0) = 3.7 m/s, an upper
/// bound) would reach it at 0.81 s, but the front measured at dx = 0.01 m is at 4.57 m at 1 s
/// (Terzaghi; see main.cpp), 1.4 m short of it, so the end does not matter for the paper's
/// 1 s. Walls rise to twice the total depth, clear of the splash.
///
/// Numerics: Wendland C2 kernel, h = 2 dx, Tait equations of state (Eq. 19) with the same
/// c_0 = 10 sqrt(g H) in both phases, H = 0.45 m the total depth (the largest flow speed,
/// Ritter's 2 sqrt(g h0) = 3.7 m/s, is then Mach 0.18), delta-SPH density diffusion within
/// each phase, leapfrog integration (one force evaluation and one implicit solve per step).
/// Densities start at rest in each column (Solver::initialise_at_rest): hydrostatic water over a
/// bed carrying its own weight and the water's, so that the only unbalanced force at t = 0 is the
/// reservoir's face at the gate.
struct MovableBedDamBreak {
  using Phases = phase::WaterSediment<rheology::MuI>;
  /// The example's composition with a given effective-pressure model and viscous stage (by
  /// default implicit, so that eta_max costs no time step).
  template <class EffectivePressure, class Stage = viscous_stage::Implicit>
  using SolverWith = silt::Solver<2, Phases, EffectivePressure, boundary::DynamicNoSlip,
                                  diffusion::DeltaSph, Stage, integrator::Leapfrog>;
  using TerzaghiSolver = SolverWith<effective_pressure::TerzaghiColumn>;
  using FourtakasRogersSolver = SolverWith<effective_pressure::FourtakasRogers>;
  using Kernel = TerzaghiSolver::Kernel;

  static constexpr double g = 9.81;  ///< m/s^2

  // The experiment (Spinewine 2005; Spinewine & Zech 2007; NOTES.md).
  double flume_length = 6.0;                  ///< m
  double bed_thickness = 0.1;                 ///< saturated sand bed, m
  double reservoir_length = 3.0;              ///< gate position, m from the left wall
  double water_depth = 0.35;                  ///< h0, reservoir water above the bed, m
  double porosity = 0.47;                     ///< of the bed: rho_sat = (1 - n) rho_s + n rho_w
  double water_density = 1000.0;              ///< rho_w, kg/m^3
  double water_kinematic_viscosity = 1.0e-6;  ///< nu, m^2/s
  /// Cap on the mu(I) viscosity, Pa s. A grain under a shear stress tau below its yield stress
  /// mu_s p creeps at |gamma_dot| = tau / eta_max, so eta_max sets how well the bed that should
  /// stay put does. With the default implicit viscous stage it costs no time step (the CFL step
  /// for any eta_max); with --viscous-stage explicit the step 0.125 h^2 rho_sat / eta_max takes
  /// over from the acoustic one cfl h / c_0 above about 250 Pa s at dx = 0.01 (cfl = 0.4). Measured
  /// (explicit, dx = 0.025, Terzaghi), R_x of the bed against the 200 Pa s run at 0.25, 0.5, 0.75,
  /// 1 s: 0.0020, 0.014, 0.036, 0.041 for 50 Pa s and 0.0005, 0.0032, 0.010, 0.020 for 1000 Pa s:
  /// the profiles still move with eta_max below 1000 Pa s, hence the implicit default with 1e4 Pa s
  /// (docs/validation.md).
  double eta_max = 1.0e4;

  // Numerics.
  /// Settings of the implicit viscous stage (viscous_stage::Implicit, the default). Pairs with
  /// an eta below 0.1 Pa s (the water's 1e-3, a sand surface at no effective pressure) are
  /// explicit: their bound 0.125 h^2 1000 / 0.2 is 0.25 s at dx = 0.01, 1500 x the CFL step,
  /// and the solve then leaves out the water: a sixth of the step. The CG stops at a relative
  /// residual of 1e-7, not the library's 1e-8: the profiles at 0.5 s are then as close to a
  /// 1e-10 solve as 1e-8's are, in three quarters of the iterations (docs/accuracy-vs-time.md).
  viscous_stage::Implicit implicit{.tolerance = 1e-7, .explicit_below = 0.1};
  double dx = 0.01;                  ///< particle spacing, m (the paper's resolution)
  double sound_speed_factor = 10.0;  ///< c_0 / sqrt(g H), H = bed_thickness + water_depth
  double smoothing_ratio = 2.0;      ///< h / dx
  /// Courant number of the time step (SolverConfig::cfl, whose default is 0.2). At 0.4 the
  /// profiles stay within what a change of rounding moves them by, in half the steps
  /// (docs/accuracy-vs-time.md).
  double cfl = 0.4;
  double wall_height_factor = 2.0;  ///< wall height / H

  /// H, the total depth behind the gate, m.
  [[nodiscard]] double total_depth() const { return bed_thickness + water_depth; }
  /// Saturated bed density (1 - n) rho_s + n rho_w, kg/m^3: 1892 for the defaults (NOTES.md:
  /// "about 1890").
  [[nodiscard]] double saturated_density() const {
    return (1 - porosity) * sand().grain_density + porosity * water_density;
  }
  /// c_0 of both phases, m/s.
  [[nodiscard]] double sound_speed() const {
    return sound_speed_factor * std::sqrt(g * total_depth());
  }
  /// Support radius of the kernel, m.
  [[nodiscard]] double support_radius() const {
    return Kernel::support_in_h * smoothing_ratio * dx;
  }
  /// Layers of wall particles: ceil(support radius / dx).
  [[nodiscard]] int wall_layers() const {
    return static_cast<int>(std::ceil(Kernel::support_in_h * smoothing_ratio - 1e-9));
  }
  /// Ritter's (1892) front of an ideal dam break on a dry frictionless bed, m from the left
  /// wall: gate + 2 sqrt(g h0) t. The water front on a movable bed is slower (bed friction,
  /// the sand it has to push and carry), so this is an upper bound.
  [[nodiscard]] double ritter_front(double t) const {
    return reservoir_length + 2 * std::sqrt(g * water_depth) * t;
  }

  /// The sand of Spinewine (2005) with this setup's cap (rheology::materials::spinewine_sand).
  [[nodiscard]] rheology::MuI sand() const { return rheology::materials::spinewine_sand(eta_max); }

  /// The two phases: water and saturated sand, both with c_0 = sound_speed().
  [[nodiscard]] Phases phases() const {
    Phases p;
    p.water_eos.reference_density = water_density;
    p.water_eos.speed_of_sound = sound_speed();
    p.water_rheology.dynamic_viscosity = water_density * water_kinematic_viscosity;
    p.sediment_eos.reference_density = saturated_density();
    p.sediment_eos.speed_of_sound = sound_speed();
    p.sediment_rheology = sand();
    return p;
  }

  /// The rule for dx: it must divide every length of the experiment (0.05 m with the defaults).
  [[nodiscard]] std::string dx_rule() const {
    return divides_rule(
               common_divisor({flume_length, bed_thickness, reservoir_length, water_depth})) +
           ", so that the flume, the bed, the reservoir and the water are whole numbers of "
           "spacings";
  }

  /// Throws std::invalid_argument naming the first parameter out of range. Each length of the
  /// experiment must be a whole number of spacings (within 1e-6 dx), so that the lattice
  /// reproduces it (Scene rounds a block to whole spacings): dx must divide 0.05 m with the
  /// defaults (dx_rule()); and the bed must be at least 2 particles thick.
  void validate() const {
    implicit.validate();
    require_positive("flume_length", flume_length);
    require_positive("bed_thickness", bed_thickness);
    require_positive("water_depth", water_depth);
    if (!(reservoir_length > 0 && reservoir_length < flume_length))
      throw_invalid("reservoir_length", reservoir_length, "(0, flume_length)");
    require_in_range("porosity", porosity, 0.0, 1.0, true);
    require_positive("water_density", water_density);
    require_positive("water_kinematic_viscosity", water_kinematic_viscosity);
    require_positive("eta_max", eta_max);
    if (!(dx > 0) || !std::isfinite(dx)) reject_dx(dx, "must be a positive length");
    for (const double length : {flume_length, bed_thickness, reservoir_length, water_depth}) {
      const double cells = length / dx;
      if (std::abs(cells - std::round(cells)) > 1e-6) reject_dx(dx, dx_rule());
    }
    if (bed_thickness < 2 * dx - 1e-12)
      reject_dx(dx, at_most_rule("bed_thickness", bed_thickness, 2));
    require_in_range("sound_speed_factor", sound_speed_factor, 1.0, 100.0);
    require_in_range("smoothing_ratio", smoothing_ratio, 1.0, 4.0);
    require_in_range("cfl", cfl, 0.0, 1.0, /*lower_open=*/true);
    require_in_range("wall_height_factor", wall_height_factor, 1.0, 10.0);
    phases().validate();
  }

  /// The scene: the bed over the whole flume, the reservoir's water above it, the tank.
  [[nodiscard]] Scene<2> scene() const {
    validate();
    Scene<2> s(dx);
    s.add_fluid_block({{0, 0}, {flume_length, bed_thickness}}, phase::sediment);
    s.add_fluid_block({{0, bed_thickness}, {reservoir_length, total_depth()}}, phase::water);
    const double wall_height = std::ceil(wall_height_factor * total_depth() / dx) * dx;
    s.add_tank({{0, 0}, {flume_length, wall_height}}, wall_layers());
    return s;
  }

  /// A solver with effective-pressure model EffectivePressure and viscous stage Stage, at rest
  /// at t = 0; `S` may add policies (a decomposition: examples/common/processes.hpp).
  template <class EffectivePressure, class Stage = viscous_stage::Implicit,
            class S = SolverWith<EffectivePressure, Stage>>
  [[nodiscard]] S make_solver() const {
    SolverConfig<2> config;
    config.particle_spacing = dx;
    config.smoothing_ratio = smoothing_ratio;
    config.cfl = cfl;
    S solver(config, scene(), phases(), viscous_stage::settings<Stage>(implicit));
    solver.initialise_at_rest();
    return solver;
  }

  /// Selects the fluid particles of phase `which` (phase::water or phase::sediment) of the
  /// solver's current order.
  template <class Solver>
  [[nodiscard]] static auto phase_of(const Solver& solver, std::uint8_t which) {
    const auto& p = solver.particles();
    const auto& kind = p.template get<field::ParticleKind>();
    const auto& phase = p.template get<field::Phase>();
    return [&kind, &phase, which](std::size_t i) {
      return kind[i] == field::Kind::fluid && phase[i] == which;
    };
  }

  /// Stations every dx along the flume, at the centres of the lattice columns.
  [[nodiscard]] analysis::Stations stations() const {
    return analysis::Stations::cell_centres(0.0, flume_length, dx);
  }

  /// Top of phase `which` at each station (NaN where absent), m above the flume floor.
  template <class Solver>
  [[nodiscard]] analysis::Profile top_of(const Solver& solver, std::uint8_t which) const {
    analysis::Profile profile =
        analysis::top_profile(solver.particles().template get<field::Position>(),
                              phase_of(solver, which), stations(), dx, 0.75 * dx);
    max_over_processes(profile.height, solver.decomposition());
    return profile;
  }
  /// The bed: top of the sediment, m above the floor.
  template <class Solver>
  [[nodiscard]] analysis::Profile bed_profile(const Solver& solver) const {
    return top_of(solver, phase::sediment);
  }
  /// The free surface: top of the water, m above the floor.
  template <class Solver>
  [[nodiscard]] analysis::Profile free_surface_profile(const Solver& solver) const {
    return top_of(solver, phase::water);
  }

  /// The water front, m from the left wall: the rightmost water particle + dx/2 (the gate
  /// position at t = 0).
  template <class Solver>
  [[nodiscard]] double front(const Solver& solver) const {
    const auto tip = analysis::front(solver.particles().template get<field::Position>(),
                                     phase_of(solver, phase::water), dx);
    const auto front = max_over_processes(tip, solver.decomposition());
    if (!front) throw std::logic_error("movable_bed_dam_break: no water left");
    return *front;
  }

  /// Mass of the fluid particles of both phases, kg per metre of flume width.
  template <class Solver>
  [[nodiscard]] static double fluid_mass(const Solver& solver) {
    const auto& p = solver.particles();
    const auto& kind = p.template get<field::ParticleKind>();
    return solver.decomposition().sum(
        analysis::total_mass(p.template get<field::Mass>(),
                             [&kind](std::size_t i) { return kind[i] == field::Kind::fluid; }));
  }
  /// Mass of the sediment, kg per metre of flume width.
  template <class Solver>
  [[nodiscard]] static double sediment_mass(const Solver& solver) {
    return solver.decomposition().sum(analysis::total_mass(
        solver.particles().template get<field::Mass>(), phase_of(solver, phase::sediment)));
  }
  /// Kinetic energy of the fluid of phase `which`, J per metre of flume width.
  template <class Solver>
  [[nodiscard]] static double kinetic_energy(const Solver& solver, std::uint8_t which) {
    const auto& p = solver.particles();
    return solver.decomposition().sum(analysis::kinetic_energy(
        p.template get<field::Mass>(), p.template get<field::Velocity>(), phase_of(solver, which)));
  }
};

/// The effective-pressure models of --effective-pressure, by name.
inline constexpr std::string_view terzaghi_name = "terzaghi";
inline constexpr std::string_view fourtakas_rogers_name = "fourtakas-rogers";

}  // namespace silt::examples
