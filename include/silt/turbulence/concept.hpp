// SPDX-License-Identifier: MIT
/// @file
/// Contract of a turbulence (sub-particle-scale stress) policy.
#pragma once

#include <concepts>
#include <silt/core/family.hpp>
#include <type_traits>

namespace silt {

/// A turbulence policy says whether it runs; one that runs (`enabled`) takes part in the
/// gradient pass and the force pass:
/// ```cpp
/// struct MyTurbulence {
///   using family = silt::family::turbulence;
///   using fields = silt::detail::TypeList<MyStress>;  // its own particle fields
///   static constexpr bool enabled = true;
///   // After grad u_i is summed (dx the particle spacing): store what the force pass needs.
///   template <class Mat, class Particles>
///   void finish_gradient(Index i, const Mat& grad_u, Scalar dx, Particles& particles) const;
///   // The acceleration of pair.i from pair.j, m/s^2.
///   template <int Dim, class Scalar, class Particles>
///   Vec<Dim, Scalar> pair_acceleration(const Pair<Dim, Scalar>& pair, const Particles&) const;
///   void validate() const;
/// };
/// ```
/// turbulence::None (enabled = false) has neither hook and costs nothing.
template <class T>
concept TurbulencePolicy = std::is_same_v<typename T::family, family::turbulence> &&
    requires(const T& t) {
  { T::enabled } -> std::convertible_to<bool>;
  t.validate();
};

}  // namespace silt
