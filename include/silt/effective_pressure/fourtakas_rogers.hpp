// SPDX-License-Identifier: MIT
/// @file
/// Effective pressure of Fourtakas & Rogers (2016): the water stiffness at the sediment's density.
#pragma once

#include <cmath>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/types.hpp>
#include <silt/effective_pressure/concept.hpp>

namespace silt::effective_pressure {

/// Fourtakas & Rogers (2016, Adv. Water Resour. 92), the paper's Eqs. 20-21 in the form of
/// NOTES.md. For a sediment particle of density rho_i,
///   P_eff = P_t - P_pw,   P_pw = (c_0w^2 rho_0w / gamma) ((rho_i / rho_0sat)^gamma - 1),
/// P_t its Tait pressure, c_0w, rho_0w and gamma those of the water phase and rho_0sat the
/// sediment's reference (saturated) density. With equal sound speeds in both phases this is
/// P_eff = (1 - rho_0w / rho_0sat) P_t: at rest under h1 of water and h2 of sediment it gives
/// (rho_sat - rho_w) g h2 + (1 - rho_w / rho_sat) rho_w g h1, more than Terzaghi's
/// (rho_sat - rho_w) g h2 by the second term.
struct FourtakasRogers {
  using family = silt::family::effective_pressure;
  using fields = detail::TypeList<field::EffectivePressure>;
  static constexpr bool enabled = true;
  static constexpr bool distributes = true;  ///< per particle

  /// P_eff of every particle (effective_pressure::subtract_pore_pressure).
  template <class Particles, class Materials, int Dim, class Scalar>
  void update(Particles& particles, const Materials& materials, const Box<Dim, Scalar>& /*domain*/,
              Scalar /*spacing*/, Scalar gravity) const {
    const auto& x = particles.template get<field::Position>();
    const auto& rho = particles.template get<field::Density>();
    effective_pressure::subtract_pore_pressure(particles, materials, [&](Index i) {
      return pore_pressure(x[i], rho[i], materials, gravity);
    });
  }

  /// P_pw of a sediment particle at x of density rho (Eq. 21), Pa.
  template <int Dim, class Scalar, class Phases>
  [[nodiscard]] Scalar pore_pressure(const Vec<Dim, Scalar>& /*x*/, Scalar rho,
                                     const Phases& phases, Scalar /*gravity*/) const {
    const auto& water = phases.water_eos;
    const double ratio = static_cast<double>(rho) / phases.sediment_eos.rest_density();
    return static_cast<Scalar>(water.stiffness() * (std::pow(ratio, water.gamma) - 1.0));
  }

  void validate() const {}
};

}  // namespace silt::effective_pressure
