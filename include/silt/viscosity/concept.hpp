// SPDX-License-Identifier: MIT
/// @file
/// Contract of a viscosity policy.
#pragma once

#include <concepts>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/pair.hpp>
#include <type_traits>

namespace silt {

/// Whether a viscosity policy gives each particle its own viscosity from its strain rate
/// (`static constexpr bool per_particle = true;`): the solver then runs a velocity-gradient
/// pass and stores eta and |gamma_dot| per particle.
template <class V>
inline constexpr bool per_particle_viscosity_v = requires {
  requires V::per_particle;
};

/// Whether a per-particle viscosity policy enters momentum through its stress tensor
/// (`static constexpr bool stress_form = true;`, e.g. StressDivergence): the solver then stores
/// tau_i = stress(grad u_i, eta_i) and calls acceleration(pair, tau_i, tau_j).
template <class V>
inline constexpr bool stress_form_viscosity_v = requires {
  requires V::stress_form;
};

/// Whether a viscosity policy's pair term is c_ij v_ij, a scalar coefficient times the pair's
/// relative velocity (`static constexpr bool linear_in_velocity = true;`, e.g. Laminar and
/// Rheological): what an implicit viscous stage (viscous_stage::Implicit) needs.
template <class V>
inline constexpr bool linear_viscosity_v = !stress_form_viscosity_v<V> && requires {
  requires V::linear_in_velocity;
};

/// Whether a per-particle viscosity policy also needs the gradient pass at boundary particles
/// (`static constexpr bool wall_gradient = true;`, StressDivergence: their own stress).
template <class V>
inline constexpr bool wall_gradient_viscosity_v = requires {
  requires V::wall_gradient;
};

/// A viscosity policy adds a pair term to the momentum equation of particle i:
/// ```cpp
/// struct MyViscosity {
///   using family = silt::family::viscosity;
///   template <int Dim, class Scalar>
///   Vec<Dim, Scalar> acceleration(const Pair<Dim, Scalar>& pair) const;  // m/s^2 on i from j
///   double max_kinematic_viscosity(double rest_density) const;  // m^2/s, viscous step bound
///   void validate() const;
/// };
/// ```
/// An acceleration templated on the pair type that also takes a LanePair (core/pair.hpp), with
/// no branch on the pair's values, lets the force pass run in vector lanes
/// (viscosity::Artificial).
/// A per-particle policy (`per_particle = true`) instead provides
/// `Scalar particle_viscosity(const Mat<Dim, Scalar>& grad_u, Scalar pressure, Scalar density,
/// Scalar& strain_rate) const` and `acceleration(pair, eta_i, eta_j)`; a stress-form one
/// `Mat stress(grad_u, eta) const` and `acceleration(pair, tau_i, tau_j)`. A per-particle
/// policy takes part in the gradient pass (see viscosity::Rheological): `GradientSums<Dim,
/// Scalar>`, `start_gradient<Dim, Scalar>(i, particles, kernel)`, `add_gradient(sums, term,
/// particles)` for each neighbour (core/gradient_term.hpp), optionally
/// `correct_gradient(fluid_i, grad_u, sums)`, and `finish_gradient(i, fluid_i, grad_u, sums,
/// particles)`, which writes its fields.
template <class V, int Dim, class Scalar>
concept ViscosityPolicy = std::is_same_v<typename V::family, family::viscosity> &&
    requires(const V& v, double rest_density) {
  { v.max_kinematic_viscosity(rest_density) } -> std::convertible_to<double>;
  v.validate();
} &&
    (per_particle_viscosity_v<V>
         ? requires(const V& v, const Pair<Dim, Scalar>& pair, const Mat<Dim, Scalar>& grad_u,
                    Scalar s, Scalar& out) {
             { v.template particle_viscosity<Dim, Scalar>(grad_u, s, s, out) } -> std::same_as<Scalar>;
           } && (stress_form_viscosity_v<V>
                     ? requires(const V& v, const Pair<Dim, Scalar>& pair,
                                const Mat<Dim, Scalar>& tau, Scalar s) {
                         { v.template stress<Dim, Scalar>(tau, s) } -> std::convertible_to<Mat<Dim, Scalar>>;
                         { v.template acceleration<Dim, Scalar>(pair, tau, tau) } -> std::convertible_to<Vec<Dim, Scalar>>;
                       }
                     : requires(const V& v, const Pair<Dim, Scalar>& pair, Scalar s) {
                         { v.template acceleration<Dim, Scalar>(pair, s, s) } -> std::convertible_to<Vec<Dim, Scalar>>;
                       })
         : requires(const V& v, const Pair<Dim, Scalar>& pair) {
             { v.acceleration(pair) } -> std::convertible_to<Vec<Dim, Scalar>>;
           });

namespace viscosity {

/// The viscous acceleration of particle pair.i from pair.j under policy `viscosity`, with each
/// particle's eta or tau from `particles` where the policy stores them; a boundary particle j
/// (fluid_j false) shows eta_i.
template <class V, int Dim, class Scalar, class Particles>
[[nodiscard]] SILT_ALWAYS_INLINE Vec<Dim, Scalar> pair_acceleration(const V& viscosity,
                                                                    const Pair<Dim, Scalar>& pair,
                                                                    bool fluid_j,
                                                                    const Particles& particles) {
  if constexpr (stress_form_viscosity_v<V>) {
    const auto& tau = particles.template get<field::ViscousStress>();
    return viscosity.acceleration(pair, tau[pair.i], tau[pair.j]);
  } else if constexpr (per_particle_viscosity_v<V>) {
    const auto& eta = particles.template get<field::DynamicViscosity>();
    return viscosity.acceleration(pair, eta[pair.i], fluid_j ? eta[pair.j] : eta[pair.i]);
  } else {
    return viscosity.acceleration(pair);
  }
}

}  // namespace viscosity

}  // namespace silt
