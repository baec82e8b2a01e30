// SPDX-License-Identifier: MIT
/// @file
/// Two phases, water and a saturated sediment, each with its own equation of state and rheology.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/validate.hpp>
#include <silt/eos/tait.hpp>
#include <silt/rheology/concept.hpp>
#include <silt/rheology/newtonian.hpp>
#include <silt/solver/pair.hpp>
#include <silt/viscosity/laminar.hpp>

namespace silt::phase {

/// Phase indices of WaterSediment, as stored in field::Phase and given to Scene::add_fluid_block.
inline constexpr std::uint8_t water = 0;
inline constexpr std::uint8_t sediment = 1;

/// Water (phase 0) and a saturated sediment (phase 1) in one solver, after the paper's two-phase
/// model. Each phase has its own Tait equation of state (Eq. 19: reference density and sound
/// speed) and its own rheology, so a composition that names this policy names no
/// equation_of_state or viscosity policy beside it. The solver then
/// - takes each particle's mass and rest density from its phase;
/// - evaluates continuity in the volume form D rho_i / Dt = rho_i sum_j (m_j / rho_j) v_ij .
///   grad_i W_ij (Colagrossi & Landrini 2003, J. Comput. Phys. 191), which equals the paper's
///   Eq. 5 within one phase and does not mix the phases' densities across the interface;
/// - writes the pressure term as m_j (P_i + P_j) / (rho_i rho_j) grad_i W_ij (Colagrossi &
///   Landrini 2003), which equals Eq. 6's m_j (P_i / rho_i^2 + P_j / rho_j^2) grad_i W_ij for
///   equal densities: with Eq. 6's form a bed of rho_sat = 1890 kg/m^3 under still water churns
///   within 0.3 s, and sediment rises 7 dx into the water in tests/sediment/two_phase_tank;
/// - adds the interface term R_ij of Grenier et al. (2009, J. Comput. Phys. 228), the paper's
///   Eq. 10, to the pressure term of pairs of unlike phases:
///     R_ij = K (rho_d - rho_l) / (rho_d + rho_l) |(P_i + P_j) / (rho_i rho_j)|,
///   rho_d and rho_l the heavier and lighter reference densities, K = interface_coefficient;
/// - gives each particle the viscosity of its phase's rheology, driven for sediment by the
///   effective pressure (the solver's effective_pressure policy), for water reduced near the
///   interface by the Owen mixture law (Eqs. 17-18, labels as corrected in NOTES.md):
///     nu_mix = nu_water / (1 + C rho_s / rho_f),  C = sum_j delta_j W_ij / sum_j W_ij,
///   over the fluid neighbours j != i, delta_j = 1 for sediment; and couples the phases through
///   the viscous pair term with the harmonic mean of Eq. 16;
/// - applies density diffusion, where named, between particles of the same phase only.
/// Boundary particles belong to the water phase.
template <class SedimentRheology, class WaterRheology = rheology::Newtonian>
struct WaterSediment {
  using family = silt::family::phases;
  using fields = detail::TypeList<field::Phase, field::StrainRate, field::DynamicViscosity,
                                  field::SolidConcentration>;
  static constexpr int count = 2;

  eos::Tait water_eos{};                 ///< water: rho_0 = 1000 kg/m^3 by default
  eos::Tait sediment_eos = saturated();  ///< saturated sediment: rho_0 = rho_sat
  WaterRheology water_rheology{};        ///< Newtonian water, mu = 1e-3 Pa s, by default
  SedimentRheology sediment_rheology{};  ///< e.g. rheology::MuI
  double interface_coefficient = 0.05;   ///< Grenier's K, paper: in [0.01, 0.1]
  bool mixture_viscosity = true;         ///< Owen mixture viscosity for water near sediment

  [[nodiscard]] const eos::Tait& eos(std::uint8_t phase) const {
    return phase == sediment ? sediment_eos : water_eos;
  }

  /// The phase's apparent viscosity eta, Pa s; `concentration` is C of Eq. 18 (water only).
  template <class Scalar>
  [[nodiscard]] Scalar viscosity(std::uint8_t phase, const rheology::State<Scalar>& state,
                                 Scalar concentration) const {
    if (phase == sediment) return sediment_rheology.template viscosity<Scalar>(state);
    const Scalar eta = water_rheology.template viscosity<Scalar>(state);
    if (!mixture_viscosity) return eta;
    const auto density_ratio =
        static_cast<Scalar>(sediment_eos.rest_density() / water_eos.rest_density());
    return eta / (Scalar(1) + concentration * density_ratio);  // Eq. 17
  }

  /// Grenier's R_ij (Eq. 10) for a pair of unlike phases, m^2 / (kg s^2) like P / rho^2.
  template <class Scalar>
  [[nodiscard]] Scalar interface_term(Scalar p_i, Scalar p_j, Scalar rho_i, Scalar rho_j) const {
    const double heavy = std::max(water_eos.rest_density(), sediment_eos.rest_density());
    const double light = std::min(water_eos.rest_density(), sediment_eos.rest_density());
    const auto contrast =
        static_cast<Scalar>(interface_coefficient * (heavy - light) / (heavy + light));
    return contrast * std::abs((p_i + p_j) / (rho_i * rho_j));
  }

  /// The viscous pair term (Eq. 6 in the form of NOTES.md, harmonic mean of Eq. 16).
  template <int Dim, class Scalar>
  [[nodiscard]] Vec<Dim, Scalar> viscous_acceleration(const Pair<Dim, Scalar>& pair, Scalar eta_i,
                                                      Scalar eta_j) const {
    return viscosity::morris_coefficient(viscosity::harmonic_mean(eta_i, eta_j), pair.m_j,
                                         pair.r_dot_grad(), pair.inverse_distance_sq(),
                                         pair.inverse_density_product()) *
           pair.v_ij;
  }

  /// Largest eta / rho_0 over the phases, m^2/s: the viscous time-step bound.
  [[nodiscard]] double max_kinematic_viscosity() const {
    return std::max(water_rheology.max_viscosity() / water_eos.rest_density(),
                    sediment_rheology.max_viscosity() / sediment_eos.rest_density());
  }

  [[nodiscard]] double max_sound_speed() const {
    return std::max(water_eos.sound_speed(), sediment_eos.sound_speed());
  }

  void validate() const {
    water_eos.validate();
    sediment_eos.validate();
    water_rheology.validate();
    sediment_rheology.validate();
    require_in_range("WaterSediment.interface_coefficient", interface_coefficient, 0.0, 1.0);
  }

 private:
  static eos::Tait saturated() {
    eos::Tait tait;
    tait.reference_density = 1890.0;  // Spinewine (2005) sand bed, porosity 0.47 (NOTES.md)
    return tait;
  }
};

}  // namespace silt::phase
