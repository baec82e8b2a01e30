// SPDX-License-Identifier: MIT
/// @file
/// Contract of a phase (materials) policy, and how the solver binds one to its other policies.
#pragma once

#include <array>
#include <concepts>
#include <cstdint>
#include <silt/core/family.hpp>
#include <silt/core/pair.hpp>
#include <type_traits>

namespace silt {

/// The phase policy is the solver's materials: it says what each particle is made of and owns
/// the pair forms that depend on it. A policy P either is its materials (phase::WaterSediment)
/// or, like phase::Single, gives `template <class Eos, class Viscosity> struct Bound` that the
/// solver fills with its equation-of-state and viscosity policies. The materials M provide:
/// ```cpp
///   static constexpr int count;                     // materials, phase indices 0 .. count - 1
///   static constexpr bool gradient_pass;            // needs the gradient pass (per-particle eta)
///   static constexpr bool wall_gradient;            // ... at boundary particles too
///   static constexpr bool linear_viscous_term;      // viscous pair term c_ij v_ij
///   const Eos& eos(std::uint8_t phase) const;       // each material's equation of state
///   std::uint8_t phase_of(Index i, const Particles&) const;
///   Scalar rest_pressure<Scalar>(std::uint8_t phase) const;
///   void prepare(Index i, Particles&) const;        // pressure (and what the pair terms cache)
///   void set_pressure(Index i, Scalar p, Particles&) const;  // p and its density (walls)
///   Scalar continuity(m_j, rho_i, rho_j, v_ij, grad_w) const;              // D rho_i / Dt term
///   Vec pressure_acceleration(const Pair&, bool fluid_j, const Particles&) const;  // subtracted
///   Vec viscous_acceleration(const Pair&, bool fluid_j, const Particles&) const;
///   bool same_material(const Pair&, const Particles&) const;  // density diffusion joins i, j
///   // where gradient_pass: GradientSums<Dim, Scalar>, start_gradient, add_gradient,
///   // correct_gradient, finish_gradient (as a per-particle viscosity's, viscosity/concept.hpp)
///   double max_kinematic_viscosity() const;         // m^2/s, the explicit viscous bound
///   void validate() const;
/// ```
template <class M, int Dim, class Scalar, class Particles>
concept PhasePolicy = requires(const M& m, Particles& particles, const Pair<Dim, Scalar>& pair,
                               const Vec<Dim, Scalar>& vec, Scalar s, std::uint8_t phase) {
  { M::count } -> std::convertible_to<int>;
  { M::gradient_pass } -> std::convertible_to<bool>;
  { M::wall_gradient } -> std::convertible_to<bool>;
  { M::linear_viscous_term } -> std::convertible_to<bool>;
  m.eos(phase).rest_density();
  { m.phase_of(Index{}, particles) } -> std::convertible_to<std::uint8_t>;
  { m.template rest_pressure<Scalar>(phase) } -> std::convertible_to<Scalar>;
  m.prepare(Index{}, particles);
  m.set_pressure(Index{}, s, particles);
  { m.continuity(s, s, s, vec, vec) } -> std::convertible_to<Scalar>;
  { m.pressure_acceleration(pair, true, particles) } -> std::convertible_to<Vec<Dim, Scalar>>;
  { m.viscous_acceleration(pair, true, particles) } -> std::convertible_to<Vec<Dim, Scalar>>;
  { m.same_material(pair, particles) } -> std::convertible_to<bool>;
  { m.max_kinematic_viscosity() } -> std::convertible_to<double>;
  m.validate();
};

namespace phase {

/// The pair constants seen from each material of `materials`, indexed by phase.
template <int Dim, class Scalar, class Materials>
[[nodiscard]] std::array<PairConstants<Dim, Scalar>, Materials::count> pair_constants(
    const Materials& materials, Scalar h, Scalar spacing, const Vec<Dim, Scalar>& gravity) {
  std::array<PairConstants<Dim, Scalar>, Materials::count> constants{};
  for (int phase = 0; phase < Materials::count; ++phase) {
    const auto& eos = materials.eos(static_cast<std::uint8_t>(phase));
    constants[phase] =
        make_pair_constants<Dim, Scalar>(h, static_cast<Scalar>(eos.sound_speed()),
                                         static_cast<Scalar>(eos.rest_density()), spacing, gravity);
  }
  return constants;
}

/// The materials of phase policy P in a solver whose equation-of-state and viscosity policies
/// are Eos and Viscosity: P::Bound<Eos, Viscosity> where P has one, else P.
template <class P, class Eos, class Viscosity>
struct Bind {
  using type = P;
};
template <class P, class Eos, class Viscosity>
requires requires { typename P::template Bound<Eos, Viscosity>; }
struct Bind<P, Eos, Viscosity> {
  using type = typename P::template Bound<Eos, Viscosity>;
};
template <class P, class Eos, class Viscosity>
using bind_t = typename Bind<P, Eos, Viscosity>::type;

}  // namespace phase

}  // namespace silt
