// SPDX-License-Identifier: MIT
/// @file
/// Contract of a viscous-stage policy: how the viscous term is integrated in time.
#pragma once

#include <concepts>
#include <silt/core/family.hpp>
#include <type_traits>

namespace silt {

/// A viscous stage says whether the viscous term leaves the force pass to be solved implicitly,
/// and holds its solve:
/// ```cpp
/// struct MyStage {
///   using family = silt::family::viscous_stage;
///   static constexpr bool implicit = true;
///   template <int Dim, class Scalar> struct Workspace { ... };  // held by the solver
///   // After a stage's velocity update, before positions move: the solve over dt.
///   template <class System, class Workspace, class Scalar>
///   void solve(System& system, Workspace& workspace, Scalar dt) const;
///   void validate() const;
/// };
/// ```
/// viscous_stage::Explicit (implicit = false) solves nothing: the viscous term stays in the force
/// pass under the explicit viscous bound of the time step.
template <class S>
concept ViscousStagePolicy = std::is_same_v<typename S::family, family::viscous_stage> &&
    requires(const S& s) {
  { S::implicit } -> std::convertible_to<bool>;
  typename S::template Workspace<2, double>;
  s.validate();
};

}  // namespace silt
