// SPDX-License-Identifier: MIT
/// @file
/// Contract of a time-integration policy, and the loop over a composition's integrated fields.
#pragma once

#include <concepts>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/integrated.hpp>
#include <type_traits>

namespace silt {

/// A time integrator advances the system by one step and returns the step it took:
/// ```cpp
/// struct MyIntegrator {
///   using family = silt::family::integrator;
///   using fields = silt::detail::TypeList<>;  // optional: fields of its own
///   template <class System> auto advance(System& system) const;  // -> System::scalar_type
///   void validate() const;
/// };
/// ```
/// advance() may call, on the system: evaluate_rates() (the rates of every integrated field and
/// the stable step), solve_implicit(dt) (after a stage's velocity update, before positions move:
/// the implicit viscous stage), end_stage() (after each stage), particles(). It advances the
/// positions with the velocities and every field of `System::integrated` (Velocity, Density and
/// any a policy declares, see core/integrated.hpp) from its rate, with integrated_for_each; the
/// start-of-step copies field::Start<F> are there for it. A scheme that keeps a copy of the start
/// state may give `restore_start(system)`, the health guard's way back after a failed step.
template <class I>
concept IntegratorPolicy = std::is_same_v<typename I::family, family::integrator> &&
    requires(const I& i) {
  i.validate();
};

namespace integrator {

/// Calls f(Integrated{}) for each integrated field of the list, in order.
template <class... Fields, class F>
void integrated_for_each(detail::TypeList<Fields...>, F&& f) {
  (f(Fields{}), ...);
}

}  // namespace integrator

}  // namespace silt
