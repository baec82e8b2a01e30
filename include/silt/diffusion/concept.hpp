// SPDX-License-Identifier: MIT
/// @file
/// Contract of a density-diffusion policy.
#pragma once

#include <concepts>
#include <silt/core/family.hpp>
#include <silt/core/pair.hpp>
#include <type_traits>

namespace silt {

/// A density-diffusion policy adds a term to the continuity equation of pairs within one
/// material; one that runs (`enabled`) gives it from the pair:
/// ```cpp
/// struct MyDiffusion {
///   using family = silt::family::density_diffusion;
///   static constexpr bool enabled = true;
///   template <int Dim, class Scalar>
///   Scalar density_rate(const Pair<Dim, Scalar>& pair) const;  // kg/m^3/s on i from j
///   void validate() const;
/// };
/// ```
/// A density_rate templated on the pair type that also takes a LanePair (core/pair.hpp), with no
/// branch on the pair's values, lets the force pass run in vector lanes (diffusion::DeltaSph).
/// diffusion::None (enabled = false) has no term and costs nothing.
template <class D, int Dim, class Scalar>
concept DiffusionPolicy = std::is_same_v<typename D::family, family::density_diffusion> &&
    requires(const D& d) {
  { D::enabled } -> std::convertible_to<bool>;
  d.validate();
} &&(!D::enabled || requires(const D& d, const Pair<Dim, Scalar>& pair) {
  { d.density_rate(pair) } -> std::convertible_to<Scalar>;
});

}  // namespace silt
