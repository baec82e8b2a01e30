// SPDX-License-Identifier: MIT
/// @file
/// Contract of an effective-pressure policy: the pressure that drives the grain skeleton.
#pragma once

#include <concepts>
#include <cstdint>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/parallel.hpp>
#include <type_traits>

namespace silt {

/// Materials with a pore fluid and a grain skeleton, as an effective-pressure model needs them
/// (phase::WaterSediment): the two equations of state, and which phase is the skeleton.
template <class M>
concept SaturatedMaterials = requires(const M& m) {
  { m.water_eos.rest_density() } -> std::convertible_to<double>;
  { m.water_eos.stiffness() } -> std::convertible_to<double>;
  { m.water_eos.gamma } -> std::convertible_to<double>;
  { m.sediment_eos.rest_density() } -> std::convertible_to<double>;
  { M::skeleton_phase } -> std::convertible_to<std::uint8_t>;
};

/// An effective-pressure policy says whether it runs; one that runs (`enabled`) stores
/// field::EffectivePressure for every particle at every force evaluation, after the pressures:
/// ```cpp
/// struct MyModel {
///   using family = silt::family::effective_pressure;
///   using fields = silt::detail::TypeList<silt::field::EffectivePressure>;
///   static constexpr bool enabled = true;
///   template <class Particles, class Materials, int Dim, class Scalar>
///   void update(Particles&, const Materials&, const Box<Dim, Scalar>& domain, Scalar spacing,
///               Scalar gravity);   // |g|, m/s^2
///   void validate() const;
/// };
/// ```
/// effective_pressure::Total (enabled = false) stores nothing: the rheology sees the pressure.
template <class E>
concept EffectivePressurePolicy = std::is_same_v<typename E::family, family::effective_pressure> &&
    requires(const E& e) {
  { E::enabled } -> std::convertible_to<bool>;
  e.validate();
};

namespace effective_pressure {

/// P_eff = P_t - pore_pressure(i) (Terzaghi's effective stress) for every fluid particle of the
/// skeleton phase, and 0 for every other particle, which carries no effective stress.
template <class Particles, class Materials, class PorePressure>
void subtract_pore_pressure(Particles& particles, const Materials& materials,
                            PorePressure&& pore_pressure) {
  const auto& p = particles.template get<field::Pressure>();
  const auto& kind = particles.template get<field::ParticleKind>();
  auto& p_eff = particles.template get<field::EffectivePressure>();
  using Scalar = std::decay_t<decltype(p[0])>;
  const auto n = static_cast<std::int64_t>(particles.size());
  parallel::for_each(n, [&](std::int64_t ii) {
    const auto i = static_cast<Index>(ii);
    p_eff[i] = materials.phase_of(i, particles) == Materials::skeleton_phase &&
                       kind[i] == field::Kind::fluid
                   ? p[i] - pore_pressure(i)
                   : Scalar(0);
  });
}

/// model.update(particles, materials, domain, spacing, gravity), handing it the decomposition
/// `group` as well where it takes one (a model that reduces over the particles, e.g.
/// TerzaghiColumn's column surfaces).
template <class Model, class Particles, class Materials, class Domain, class Scalar, class Group>
void update_model(Model& model, Particles& particles, const Materials& materials,
                  const Domain& domain, Scalar spacing, Scalar gravity, const Group& group) {
  if constexpr (requires { model.update(particles, materials, domain, spacing, gravity, group); })
    model.update(particles, materials, domain, spacing, gravity, group);
  else
    model.update(particles, materials, domain, spacing, gravity);
}

}  // namespace effective_pressure

}  // namespace silt
