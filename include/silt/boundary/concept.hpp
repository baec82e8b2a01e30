// SPDX-License-Identifier: MIT
/// @file
/// Contract of a boundary (wall) policy.
#pragma once

#include <concepts>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/pair.hpp>
#include <type_traits>

namespace silt {

/// Whether boundary policy B runs the wall pass: before the other passes of every force
/// evaluation, for each boundary particle w, sums of its fluid neighbours
/// (`typename B::template WallSums<Dim, Scalar>`, with `add(W_wf, v_f, p_f, rho_f, g, r_wf)`,
/// boundary/wall_sums.hpp) handed to `finish_wall(w, sums, particles, materials)`.
template <class B>
inline constexpr bool wall_pass_v = requires {
  typename B::template WallSums<2, double>;
};

/// A boundary policy says how wall particles take part in the flow:
/// ```cpp
/// struct MyWalls {
///   using family = silt::family::boundary;
///   static constexpr bool in_sph_sums = true;  // walls enter the SPH sums as particles
///   // The velocity wall particle j shows to the viscous terms of its neighbours (fluid_j:
///   // whether j is a fluid particle, then its own velocity).
///   template <class Particles>
///   const Vec<Dim, Scalar>& viscous_velocity(Index j, bool fluid_j, const Particles&) const;
///   void validate() const;
///   // Optional: correct_density(rho, rho_0) at the end of every stage (boundary particles);
///   // the wall pass (wall_pass_v); where !in_sph_sums, the force of wall particle j on fluid
///   // particle i, wall_force(pair, particles) -> Vec (m/s^2).
/// };
/// ```
template <class B, class Particles>
concept BoundaryPolicy = std::is_same_v<typename B::family, family::boundary> &&
    requires(const B& b, const Particles& particles, Index j) {
  { B::in_sph_sums } -> std::convertible_to<bool>;
  b.viscous_velocity(j, true, particles);
  b.validate();
};

}  // namespace silt
