// SPDX-License-Identifier: MIT
/// @file
/// Contract of a time-integration policy, and the loop over a composition's integrated fields.
#pragma once

#include <concepts>
#include <cstddef>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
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
/// state may give `restore_start(system)`, the health guard's way back after a failed step. A
/// scheme that begins a step with the rates of the last step's last evaluation declares
/// `static constexpr bool carries_rates = true;` (the sort into cells then reorders every
/// field but the start-of-step copies, and checkpoints keep them) and evaluates only where the
/// system's rates_current() is false, taking rates_time_step() as the step otherwise.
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

/// For particle i and each integrated field F of List: keeps the start copy and advances it,
/// Start<F> = F, F = Start<F> + dt D F / Dt (the first stage of a two-stage scheme).
template <class List, class Particles, class Scalar>
void start_and_advance(Particles& p, std::size_t i, Scalar dt) {
  integrated_for_each(List{}, [&](auto f) {
    using F = decltype(f);
    auto& value = p.template get<typename F::field>();
    auto& start = p.template get<field::Start<typename F::field>>();
    start[i] = value[i];
    value[i] = start[i] + dt * p.template get<typename F::rate>()[i];
  });
}

/// For particle i and each integrated field F of List: F = Start<F> + dt D F / Dt.
template <class List, class Particles, class Scalar>
void advance_from_start(Particles& p, std::size_t i, Scalar dt) {
  integrated_for_each(List{}, [&](auto f) {
    using F = decltype(f);
    p.template get<typename F::field>()[i] = p.template get<field::Start<typename F::field>>()[i] +
                                             dt * p.template get<typename F::rate>()[i];
  });
}

/// Puts the positions and every integrated field back to their start-of-step copies
/// (field::Start): restore_start of a scheme that keeps them for the whole step.
template <class System>
void restore_from_start(System& system) {
  auto& p = system.particles();
  p.template get<field::Position>() = p.template get<field::Start<field::Position>>();
  integrated_for_each(typename System::integrated{}, [&](auto f) {
    using F = decltype(f);
    p.template get<typename F::field>() = p.template get<field::Start<typename F::field>>();
  });
}

}  // namespace integrator

}  // namespace silt
