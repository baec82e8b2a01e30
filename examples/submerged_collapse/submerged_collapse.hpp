// SPDX-License-Identifier: MIT
/// @file
/// The submerged granular collapse of Rondon, Pouliquen & Aussillous (2011, Phys. Fluids 23,
/// 073301), loose case, the paper's third case: scene, solver type, measurements (deposit and
/// free-surface profiles, front, base pressure) and the measured data, shared by the example
/// program and its test.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <silt/analysis/profile_error.hpp>
#include <silt/analysis/profiles.hpp>
#include <silt/core/validate.hpp>
#include <silt/rheology/materials.hpp>
#include <silt/silt.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "../common/processes.hpp"
#include "../common/spacing.hpp"

namespace silt::examples {

/// A column of glass beads l0 = 6 cm long and h0 = 4.8 cm high, saturated with a viscous
/// water-oil mixture, against the left wall of a tank l_f = 24 cm long filled with the same
/// fluid to h_f = 10 cm (NOTES.md, "Submerged column collapse"; Rondon et al. 2011, loose
/// packing, volume fraction 0.55). Two phases (phase::WaterSediment): the fluid is Newtonian
/// (rho_f = 1000 kg/m^3, eta_f = 0.012 Pa s), the saturated column (rho_sat = 1825 kg/m^3) follows
/// mu(I) (the paper's Eqs. 12-15, materials::rondon_beads) driven by the Terzaghi effective
/// pressure P_eff = P_t - rho_f g (z_fs - z) (Eqs. 22-25; effective_pressure::TerzaghiColumn) or,
/// as an option, by Fourtakas & Rogers' (Eqs. 20-21).
///
/// Release: the column is released at t = 0, without a gate. The paper models "the sudden
/// removal of the gate" (its Sec. 7.3), and in the experiment the gate is pulled out in a time
/// short against the collapse (the front has moved only 0.9 cm by the first measurement, 0.085
/// s, and the collapse lasts seconds): a gate lifted at a finite speed through a viscous fluid
/// would also drag fluid and grains upwards (granular_collapse measured 5 mm of lift for a dry
/// gate), an artefact with no counterpart in the measured profiles.
///
/// Numerics: Wendland C2 kernel, h = 2 dx, Tait equations of state with one sound speed
/// c_0 = sound_speed_factor sqrt(g h_f) for both phases (WCSPH compressibility O(g h_f / c_0^2):
/// 1% at the default factor 10, against flow speeds below 0.3 m/s, 3% of c_0), delta-SPH density
/// diffusion within each phase, predictor-corrector integration, and no-slip dynamic
/// boundaries (boundary::DynamicNoSlip; the fluid is 12 times as viscous as water and the base
/// of a granular collapse is rough in the experiment), 4 layers on the particles' lattice, so
/// the wall faces lie dx/2 outside the outermost fluid particles. The state starts at rest in
/// layered hydrostatic equilibrium (Solver::initialise_at_rest), so that every particle's total
/// pressure is the weight of the fluid and sediment above it.
///
/// mu(I) is evaluated with the grain density, I = |gamma_dot| D / sqrt(p_eff / rho_s)
/// (MuI::solid_fraction = 1, the paper's Eq. 12 as printed, as in granular_collapse).
struct SubmergedCollapse {
  /// The phases with a given sediment rheology (MuI for the drained model, MuJ with the
  /// dilatancy model).
  template <class Rheology>
  using PhasesWith = phase::WaterSediment<Rheology>;
  /// The solver with a given sediment rheology, effective-pressure model and viscous stage
  /// (explicit by default: see eta_max).
  template <class Rheology, class EffectivePressure, class Stage = viscous_stage::Explicit>
  using SolverWith = silt::Solver<2, PhasesWith<Rheology>, EffectivePressure,
                                  boundary::DynamicNoSlip, diffusion::DeltaSph, Stage>;
  /// The pore-pressure feedback on the Terzaghi column (--pore-pressure darcy).
  using Dilatant = effective_pressure::ExcessPorePressure<effective_pressure::TerzaghiColumn>;
  /// The default: the paper's drained model.
  using Solver = SolverWith<rheology::MuI, effective_pressure::TerzaghiColumn>;

  static constexpr double g = 9.81;  ///< m/s^2

  // The experiment (Rondon et al. 2011; NOTES.md): loose packing unless set_packing("dense").
  double column_length = 0.06;        ///< l0, m
  double column_height = 0.048;       ///< h0, m
  double tank_length = 0.24;          ///< l_f, m
  double fluid_depth = 0.10;          ///< h_f, m (free surface above the bed)
  double solid_fraction = 0.55;       ///< phi_0 of the column
  double grain_density = 2500.0;      ///< rho_s, kg/m^3 (glass beads)
  double saturated_density = 1825.0;  ///< rho_sat = phi_0 rho_s + (1 - phi_0) rho_f, kg/m^3
  double fluid_density = 1000.0;      ///< rho_f, kg/m^3
  double fluid_viscosity = 0.012;     ///< eta_f, Pa s (water and Ucon oil)

  /// Rondon et al.'s two packings: "loose" (phi_0 = 0.55, h0 = 4.8 cm) and "dense" (phi_0 =
  /// 0.60, h0 = 4.2 cm), both l0 = 6 cm; rho_sat follows phi_0.
  void set_packing(const std::string& packing) {
    if (packing == "loose") {
      solid_fraction = 0.55;
      column_height = 0.048;
    } else if (packing == "dense") {
      solid_fraction = 0.60;
      column_height = 0.042;
    } else {
      throw std::invalid_argument("packing '" + packing + "' is invalid: loose or dense");
    }
    saturated_density = solid_fraction * grain_density + (1 - solid_fraction) * fluid_density;
  }
  /// Cap on the mu(I) viscosity, Pa s. It bounds the viscous step 0.125 h^2 rho_sat / eta_max,
  /// which equals the acoustic step at about 45 Pa s for dx = 2 mm (so 40 costs no extra steps
  /// there, 100 would cost 2.2 x), and sets the creep rate of grains that should be at rest,
  /// |gamma_dot| ~ mu_s P_eff / eta_max (about 4 1/s at the base of the initial column for 40
  /// Pa s). Measured at dx = 4 mm to 4 s: eta_max = 100 instead of 40 leaves the front
  /// unchanged at every data time (0.128 m at 0.636 s, 0.144 m at 3.94 s) and the deposit 3 mm
  /// higher at 4 s (R_x(4 s) 0.056 instead of 0.045; 0.024, 0.016, 0.022 instead of 0.021,
  /// 0.017, 0.026 at 0.66, 1.32, 2 s): the runout is set by friction, not by the cap, and the
  /// creep under the cap lowers the late deposit. With the implicit viscous stage
  /// (--viscous-stage implicit) the cap costs no step, and at 1e4 Pa s (dx = 4 mm, 4 s: 25152
  /// steps, the same as explicit with 40 Pa s, for 1.6 x the wall time) R_x is 0.024, 0.019,
  /// 0.028, 0.085 at 0.66, 1.32, 2, 4 s: without the creep the deposit stays higher than the
  /// measured one, the missing dilatancy - pore-pressure coupling (main.cpp) shows, and R_x(4 s)
  /// exceeds the aim of 0.05. So this case keeps the explicit stage with 40 Pa s by default,
  /// which at dx = 2 mm costs no extra steps.
  double eta_max = 40.0;
  /// eta_max with the dilatancy model (--pore-pressure darcy), which takes the implicit stage:
  /// there the pore pressure, not the cap, is to set how the column creeps, so the cap is high
  /// enough not to (docs/validation.md compares 40, 1e4 and 1e5 Pa s).
  static constexpr double dilatant_eta_max = 1e4;
  /// The dilatancy model's floor on the drained P_eff in units of (rho_sat - rho_f) g dx / 2, the
  /// buoyant weight that a particle's own half layer puts on its centre (minimum_confinement(),
  /// ExcessPorePressure::minimum_confinement); 0 turns it off (docs/validation.md: what it
  /// changes).
  double confinement_floor = 1.0;
  /// K of the dilatancy law tan(psi) = K (phi - phi_eq) (rheology::MuJ), the one constant
  /// issue 17 allows to calibrate on the loose case; Pailha & Pouliquen's 4.09 by default.
  double dilatancy_coefficient = rheology::MuJ{}.dilatancy_coefficient;

  // Numerics.
  /// CG settings of the implicit viscous stage (viscous_stage::Implicit, --viscous-stage).
  viscous_stage::Implicit implicit{};
  double dx = 2.0e-3;                ///< particle spacing, m
  double sound_speed_factor = 10.0;  ///< c_0 / sqrt(g h_f)
  double smoothing_ratio = 2.0;      ///< h / dx
  /// Tank walls above the free surface, as a multiple of h_f (room for the surface to move).
  double wall_height_factor = 1.2;

  /// t* = sqrt(h0 / g), s: the free-fall time scale of the column.
  [[nodiscard]] double time_scale() const { return std::sqrt(column_height / g); }
  /// c_0 of both phases, m/s.
  [[nodiscard]] double sound_speed() const {
    return sound_speed_factor * std::sqrt(g * fluid_depth);
  }
  /// Layers of wall particles: ceil(support radius / dx).
  [[nodiscard]] int wall_layers() const {
    return static_cast<int>(std::ceil(Solver::Kernel::support_in_h * smoothing_ratio - 1e-9));
  }
  /// The buoyant weight of the initial column per unit area at the bed, (rho_sat - rho_f) g h0,
  /// Pa: the effective pressure at the base at rest, the scale of the excess pore pressure.
  [[nodiscard]] double buoyant_weight() const {
    return (saturated_density - fluid_density) * g * column_height;
  }

  /// P_min of the dilatancy model (ExcessPorePressure::minimum_confinement), Pa: confinement_floor
  /// times the buoyant weight of half a particle layer, (rho_sat - rho_f) g dx / 2.
  [[nodiscard]] double minimum_confinement() const {
    return confinement_floor * (saturated_density - fluid_density) * g * dx / 2;
  }

  /// The sediment rheology: the mu(I) beads of Rondon et al. (2011) (materials::rondon_beads),
  /// or mu(J) with dilatancy (materials::rondon_beads_mu_j), with this setup's cap.
  template <class Rheology>
  [[nodiscard]] Rheology rheology() const {
    if constexpr (std::is_same_v<Rheology, rheology::MuJ>) {
      auto mu_j = rheology::materials::rondon_beads_mu_j(fluid_viscosity, eta_max);
      mu_j.dilatancy_coefficient = dilatancy_coefficient;
      return mu_j;
    } else {
      return rheology::materials::rondon_beads(eta_max);
    }
  }

  /// The two phases: Newtonian fluid and the sediment, one sound speed.
  template <class Rheology>
  [[nodiscard]] PhasesWith<Rheology> phases() const {
    PhasesWith<Rheology> phases;
    phases.water_eos.reference_density = fluid_density;
    phases.water_eos.speed_of_sound = sound_speed();
    phases.sediment_eos.reference_density = saturated_density;
    phases.sediment_eos.speed_of_sound = sound_speed();
    phases.water_rheology.dynamic_viscosity = fluid_viscosity;
    phases.sediment_rheology = rheology<Rheology>();
    return phases;
  }

  /// The rule for dx: at least 4 particles across the column's length and height.
  [[nodiscard]] std::string dx_rule() const {
    return at_most_rule("min(l0, h0)", std::min(column_length, column_height), 4);
  }

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const {
    implicit.validate();
    require_positive("column_length", column_length);
    require_positive("column_height", column_height);
    if (!(tank_length > column_length))
      throw_invalid("tank_length", tank_length, "(column_length, inf)");
    if (!(fluid_depth > column_height))
      throw_invalid("fluid_depth", fluid_depth, "(column_height, inf): a submerged column");
    if (!(saturated_density > fluid_density))
      throw_invalid("saturated_density", saturated_density, "(fluid_density, inf)");
    require_positive("fluid_density", fluid_density);
    require_positive("fluid_viscosity", fluid_viscosity);
    require_particles_across(dx, "min(l0, h0)", std::min(column_length, column_height), 4);
    require_in_range("sound_speed_factor", sound_speed_factor, 1.0, 100.0);
    require_in_range("wall_height_factor", wall_height_factor, 1.0, 10.0);
    require_in_range("confinement_floor", confinement_floor, 0.0, 10.0);
    phases<rheology::MuI>().validate();
    phases<rheology::MuJ>().validate();
  }

  /// The scene: the column, the fluid beside and above it, and the tank.
  [[nodiscard]] Scene<2> scene() const {
    validate();
    const double l0 = column_length, h0 = column_height;
    Scene<2> scene(dx);
    scene.add_fluid_block({{0, 0}, {l0, h0}}, phase::sediment);
    scene.add_fluid_block({{l0, 0}, {tank_length, h0}}, phase::water);
    scene.add_fluid_block({{0, h0}, {tank_length, fluid_depth}}, phase::water);
    scene.set_solid_fraction({{0, 0}, {l0, h0}}, phase::sediment, solid_fraction);
    scene.add_tank({{0, 0}, {tank_length, wall_height_factor * fluid_depth}}, wall_layers());
    return scene;
  }

  /// The effective-pressure policy: the drained model alone, or the pore-pressure feedback
  /// on it with the beads' permeability.
  template <class EffectivePressure>
  [[nodiscard]] EffectivePressure effective_pressure() const {
    EffectivePressure model{};
    if constexpr (requires { model.permeability.grain_diameter; })
      model.permeability.grain_diameter = rheology::materials::rondon_beads(eta_max).grain_diameter;
    if constexpr (requires { model.minimum_confinement; })
      model.minimum_confinement = minimum_confinement();
    return model;
  }

  /// The solver at rest in layered hydrostatic equilibrium, ready to release the column; S
  /// with `extra` policies (a decomposition) where given.
  template <class Rheology, class EffectivePressure, class Stage = viscous_stage::Explicit,
            class S = SolverWith<Rheology, EffectivePressure, Stage>, class... Extra>
  [[nodiscard]] S make_solver(const Extra&... extra) const {
    SolverConfig<2> config;
    config.particle_spacing = dx;
    config.smoothing_ratio = smoothing_ratio;
    S solver(config, scene(), phases<Rheology>(), effective_pressure<EffectivePressure>(),
             viscous_stage::settings<Stage>(implicit), extra...);
    solver.initialise_at_rest();
    return solver;
  }

  /// Whether particle i (of the solver's current order) is a grain (saturated sediment).
  template <class S>
  [[nodiscard]] static auto grains(const S& solver) {
    const auto& kind = solver.particles().template get<field::ParticleKind>();
    const auto& phase = solver.particles().template get<field::Phase>();
    return [&kind, &phase](std::size_t i) {
      return kind[i] == field::Kind::fluid && phase[i] == phase::sediment;
    };
  }

  /// Whether particle i is fluid of either phase (for the free surface).
  template <class S>
  [[nodiscard]] static auto any_fluid(const S& solver) {
    const auto& kind = solver.particles().template get<field::ParticleKind>();
    return [&kind](std::size_t i) { return kind[i] == field::Kind::fluid; };
  }

  /// Stations every dx along the tank, at the centres of the lattice columns.
  [[nodiscard]] analysis::Stations stations() const {
    return analysis::Stations::cell_centres(0.0, tank_length, dx);
  }

  /// Top of the particles `which` selects at each station (NaN where there are none), m above
  /// the bed, over the processes.
  template <class S, class Which>
  [[nodiscard]] analysis::Profile top_of(const S& solver, const Which& which) const {
    analysis::Profile profile = analysis::top_profile(
        solver.particles().template get<field::Position>(), which, stations(), dx, 0.75 * dx);
    max_over_processes(profile.height, solver.decomposition());
    return profile;
  }
  /// Top of the grains at each station, m above the bed.
  template <class S>
  [[nodiscard]] analysis::Profile bed_profile(const S& solver) const {
    return top_of(solver, grains(solver));
  }
  /// Top of the fluid (either phase) at each station, m above the bed.
  template <class S>
  [[nodiscard]] analysis::Profile free_surface_profile(const S& solver) const {
    return top_of(solver, any_fluid(solver));
  }

  /// The leading edge of the granular deposit, m from the left wall: the right face (station +
  /// dx/2) of the last station of the unbroken run of stations holding grains that starts at
  /// the left wall. Grains carried ahead of the deposit, separated from it by an empty station,
  /// do not count (the experiment's front is the deposit's visible edge); l0 at t = 0.
  [[nodiscard]] static double deposit_front(const analysis::Profile& bed) {
    double front = 0;
    for (std::size_t k = 0; k < bed.stations.count && bed.has(k); ++k)
      front = bed.stations.at(k) + 0.5 * bed.stations.spacing;
    return front;
  }

  /// The rightmost grain + dx/2, m: includes grains in suspension ahead of the deposit.
  template <class S>
  [[nodiscard]] double tip(const S& solver) const {
    const auto x = max_over_processes(
        analysis::front(solver.particles().template get<field::Position>(), grains(solver), dx),
        solver.decomposition());
    if (!x) throw std::logic_error("submerged_collapse: no grains left");
    return *x;
  }

  /// The sediment profile as points for analysis::profile_error: height 0 where there are no
  /// grains (the measured profiles run down to the bed).
  [[nodiscard]] static std::vector<analysis::ProfilePoint> points(const analysis::Profile& bed) {
    std::vector<analysis::ProfilePoint> out;
    for (std::size_t k = 0; k < bed.stations.count; ++k)
      out.push_back({bed.stations.at(k), bed.has(k) ? bed.height[k] : 0.0});
    return out;
  }

  /// The model's pressure at the base under the column, in Pa, averaged over the grains whose
  /// centres lie within the bottom `base_rows` rows (z < base_rows dx) and whose x lies in
  /// [base_window_begin, base_window_end] l0 (the middle half of the column by default: the
  /// data's README places the sensor "at the base under the column").
  ///
  /// Definition. The experiment measures the fluid pressure at the base minus hydrostatic, u_e;
  /// by Terzaghi's principle it lowers the grains' effective pressure below their buoyant
  /// weight, P_eff = P_lith - rho_f g (z_fs - z) - u_e, and with it their friction. In this
  /// model the fluid pressure in the sediment is the Terzaghi water column, P_pw = rho_f g (z_fs -
  /// z), which has no excess by construction; what the model can carry instead is a departure
  /// of its total (mixture) pressure P_t, from the equation of state, from the lithostatic
  /// value of the column at rest,
  ///   P_lith(z) = rho_f g (z_fs - z_s) + rho_sat g (z_s - z),
  /// z_s the current top of the grains and z_fs the current free surface at the grain's station
  /// (so that the slumping of the column itself does not read as a pressure change). Since
  /// P_eff = P_t - P_pw, P_t - P_lith = P_eff - (rho_sat - rho_f) g (z_s - z) exactly (up to the
  /// column width of TerzaghiColumn): the part of the grains' buoyant weight that the model's
  /// effective pressure fails to carry is P_lith - P_t. That is the model's counterpart of u_e
  /// in its effect on the rheology, and what is reported as `excess`: positive, like the loose
  /// column's u_e, when the grains are unloaded (less friction); negative when they are pressed
  /// harder than their weight (e.g. by the inertia of a column decelerating on the bed). It is
  /// 0 at t = 0 (initialise_at_rest). Its physical content is inertial and acoustic, not the
  /// dilatancy-driven pore-pressure feedback of the experiment (Pailha & Pouliquen 2009, J.
  /// Fluid Mech. 633), which the model does not contain.
  struct BasePressure {
    double total = std::numeric_limits<double>::quiet_NaN();        ///< mean P_t, Pa
    double lithostatic = std::numeric_limits<double>::quiet_NaN();  ///< mean P_lith, Pa
    std::size_t count = 0;                                          ///< grains averaged
    /// Mean p_e of the Darcy model over the same grains, Pa (NaN without that model).
    double darcy_excess = std::numeric_limits<double>::quiet_NaN();
    /// Mean phi over the same grains (NaN without the dilatancy model).
    double solid_fraction = std::numeric_limits<double>::quiet_NaN();
    /// P_lith - P_t, Pa (NaN when no grain lies in the window).
    [[nodiscard]] double excess() const { return lithostatic - total; }
  };
  double base_window_begin = 0.25;  ///< left end of the base window, in units of l0
  double base_window_end = 0.75;    ///< right end of the base window, in units of l0
  int base_rows = 2;                ///< rows above the bed in the base window

  template <class S>
  [[nodiscard]] BasePressure base_pressure(const S& solver, const analysis::Profile& bed,
                                           const analysis::Profile& surface) const {
    const auto& p = solver.particles();
    const auto& x = p.template get<field::Position>();
    const auto& rho = p.template get<field::Density>();
    const auto is_grain = grains(solver);
    const auto& eos = solver.phases().sediment_eos;
    const auto stations = bed.stations;
    double total = 0, lithostatic = 0, darcy = 0, phi = 0;
    std::size_t count = 0;
    constexpr bool dilatant = S::template has_field<field::ExcessPorePressure>;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!is_grain(i)) continue;
      const double xi = static_cast<double>(x[i][0]), z = static_cast<double>(x[i][1]);
      if (!(z < base_rows * dx && xi >= base_window_begin * column_length &&
            xi <= base_window_end * column_length))
        continue;
      const auto k = static_cast<std::size_t>(
          std::clamp(std::floor((xi - stations.first) / stations.spacing + 0.5), 0.0,
                     static_cast<double>(stations.count - 1)));
      if (!bed.has(k) || !surface.has(k)) continue;
      const double z_s = bed.height[k], z_fs = surface.height[k];
      total += static_cast<double>(eos.template pressure<double>(static_cast<double>(rho[i])));
      lithostatic += fluid_density * g * (z_fs - z_s) + saturated_density * g * (z_s - z);
      if constexpr (dilatant) {
        darcy += static_cast<double>(p.template get<field::ExcessPorePressure>()[i]);
        phi += static_cast<double>(p.template get<field::SolidFraction>()[i]);
      }
      ++count;
    }
    std::vector<double> sums = {total, lithostatic, darcy, phi, static_cast<double>(count)};
    solver.decomposition().sum_each(sums);  // over the processes
    BasePressure out;
    out.count = static_cast<std::size_t>(sums[4]);
    if (out.count > 0) {
      out.total = sums[0] / sums[4];
      out.lithostatic = sums[1] / sums[4];
      if constexpr (dilatant) {
        out.darcy_excess = sums[2] / sums[4];
        out.solid_fraction = sums[3] / sums[4];
      }
    }
    return out;
  }

  /// Mass of the grains, kg per metre of tank width.
  template <class S>
  [[nodiscard]] static double grain_mass(const S& solver) {
    return solver.decomposition().sum(
        analysis::total_mass(solver.particles().template get<field::Mass>(), grains(solver)));
  }

  /// Mass of all fluid particles (both phases), kg per metre of tank width.
  template <class S>
  [[nodiscard]] static double fluid_mass(const S& solver) {
    return solver.decomposition().sum(
        analysis::total_mass(solver.particles().template get<field::Mass>(), any_fluid(solver)));
  }

  /// Volume of the grains (saturated sediment), sum m_i / rho_i, m^2 per metre of tank width.
  template <class S>
  [[nodiscard]] static double grain_volume(const S& solver) {
    const auto& p = solver.particles();
    const auto& m = p.template get<field::Mass>();
    const auto& rho = p.template get<field::Density>();
    const auto is_grain = grains(solver);
    double volume = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (is_grain(i)) volume += static_cast<double>(m[i]) / static_cast<double>(rho[i]);
    return solver.decomposition().sum(volume);
  }

  /// Kinetic energy of the grains, J per metre of tank width.
  template <class S>
  [[nodiscard]] static double kinetic_energy(const S& solver) {
    const auto& p = solver.particles();
    return solver.decomposition().sum(analysis::kinetic_energy(
        p.template get<field::Mass>(), p.template get<field::Velocity>(), grains(solver)));
  }
};

/// The loose-case measurements of Rondon et al. (2011) as distributed with the SedFoam
/// tutorials (../shared/data/rondon2011/README.md), in SI units.
struct RondonData {
  /// A measured deposit profile at time t, s: points (x, height) in m.
  struct TimedProfile {
    double t = 0;
    std::string label;  ///< the time as in the file name ("0.66")
    std::vector<analysis::ProfilePoint> points;
  };
  /// (time s, value) pairs.
  using Series = std::vector<std::pair<double, double>>;

  std::vector<TimedProfile> profiles;  ///< at 0.66, 1.32, 2 and 4 s
  Series front;                        ///< front position from the left wall, m (file: cm)
  Series excess_pore_pressure;         ///< at the base under the column, Pa

  /// The profile times of the data set, s, and their labels in the file names.
  static constexpr std::pair<double, const char*> profile_times[] = {
      {0.66, "0.66"}, {1.32, "1.32"}, {2.0, "2"}, {4.0, "4"}};

  /// Two numeric columns after a header line; empty if the file cannot be read.
  static Series read_columns(const std::string& path) {
    Series out;
    std::ifstream in(path);
    std::string line;
    if (!std::getline(in, line)) return out;  // header
    while (std::getline(in, line)) {
      std::istringstream row(line);
      double a = 0, b = 0;
      if (row >> a >> b) out.emplace_back(a, b);
    }
    return out;
  }

  /// Reads <directory>/rondon2011/; nullopt if any file is missing or empty.
  static std::optional<RondonData> load(const std::string& directory) {
    const std::string base = directory + "/rondon2011/";
    RondonData data;
    for (const auto& [t, label] : profile_times) {
      TimedProfile profile{t, label, {}};
      for (const auto& [x, y] : read_columns(base + "loose_profile_t" + label + "s.tsv"))
        profile.points.push_back({x, y});
      if (profile.points.empty()) return std::nullopt;
      data.profiles.push_back(std::move(profile));
    }
    constexpr double metres_per_cm = 0.01;  // the front file is in cm (README)
    for (const auto& [t, cm] : read_columns(base + "loose_front.tsv"))
      data.front.emplace_back(t, cm * metres_per_cm);
    data.excess_pore_pressure = read_columns(base + "loose_excess_pore_pressure.tsv");
    if (data.front.empty() || data.excess_pore_pressure.empty()) return std::nullopt;
    return data;
  }
};

/// A time series sampled by the run, read back by linear interpolation.
struct TimeSeries {
  std::vector<double> t, value;

  void add(double time, double v) {
    t.push_back(time);
    value.push_back(v);
  }
  /// The value at time, linear between samples; NaN outside [t.front(), t.back()].
  [[nodiscard]] double at(double time) const {
    if (t.empty() || time < t.front() || time > t.back())
      return std::numeric_limits<double>::quiet_NaN();
    const auto upper = std::lower_bound(t.begin(), t.end(), time);
    const auto k = static_cast<std::size_t>(upper - t.begin());
    if (k == 0) return value[0];
    const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
    return value[k - 1] + w * (value[k] - value[k - 1]);
  }
};

}  // namespace silt::examples
