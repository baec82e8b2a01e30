// SPDX-License-Identifier: MIT
/// @file
/// Kick-drift-kick leapfrog with one force evaluation per step (Price et al. 2018, Phantom).
#pragma once

#include <cstdint>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/parallel.hpp>
#include <silt/integrator/concept.hpp>

namespace silt::integrator {

/// Kick-drift-kick leapfrog (velocity Verlet) in the form of Phantom (Price et al. 2018, Publ.
/// Astron. Soc. Aust. 35, e031, Sect. 2.3.1), with phi every integrated field (velocity,
/// density, ...) and F its rate:
///   predict  phi*      = phi^n + dt F^n             (the state F^{n+1} is evaluated at),
///   drift    x^{n+1}   = x^n + dt/2 (v^n + v*)      (= x^n + dt v^{n+1/2}),
///   correct  phi^{n+1} = (phi^n + phi*)/2 + dt/2 F^{n+1}  (= phi^n + dt/2 (F^n + F^{n+1})).
/// One force evaluation per step: F^{n+1} and the step it bounds are the next step's F^n and dt
/// (the system's rates_current() and rates_time_step()), so a step evaluates twice only where
/// the state was changed since the last evaluation. For rates of the positions alone this is
/// velocity Verlet, second order and time reversible; rates that depend on phi see phi*, which
/// differs from phi^{n+1} by O(dt^2), so the scheme stays second order.
/// An implicit viscous stage (the system's solve_implicit) acts once per step, over dt, on the
/// predicted v* before the positions move: backward Euler for the viscous term, so that the
/// evaluation sees velocities the viscous stage has relaxed, as the stages of
/// PredictorCorrector do. The correction keeps the solve's viscous acceleration a_v
/// (field::ViscousAcceleration): v^{n+1} = (v^n + v*)/2 + dt/2 (a^{n+1} + a_v). Keeps the start
/// of the step, so a failed step is undone (restore_start).
struct Leapfrog {
  using family = silt::family::integrator;
  using fields = detail::TypeList<field::Start<field::Position>>;
  static constexpr bool carries_rates = true;  ///< F^{n+1} is the next step's F^n

  /// Advances `system` by one step and returns the step taken.
  template <class System>
  auto advance(System& system) const {
    using Scalar = typename System::scalar_type;
    using Integrated = typename System::integrated;
    const Scalar dt = system.rates_current() ? system.rates_time_step() : system.evaluate_rates();
    const Scalar half = Scalar(0.5) * dt;
    auto& p = system.particles();
    auto& x = p.template get<field::Position>();
    auto& x0 = p.template get<field::Start<field::Position>>();
    auto& v = p.template get<field::Velocity>();
    const auto& v0 = p.template get<field::Start<field::Velocity>>();
    const auto n = static_cast<std::int64_t>(p.size());

    parallel::for_each(n, [&](std::int64_t i) {
      x0[i] = x[i];
      start_and_advance<Integrated>(p, static_cast<std::size_t>(i), dt);  // phi*
    });
    system.solve_implicit(dt);  // an implicit viscous stage, before positions move
    parallel::for_each(n, [&](std::int64_t i) { x[i] = x0[i] + half * (v0[i] + v[i]); });
    system.end_stage();

    system.evaluate_rates();
    parallel::for_each(n, [&](std::int64_t i) {
      integrated_for_each(Integrated{}, [&](auto f) {
        using F = decltype(f);
        auto& value = p.template get<typename F::field>();
        value[i] = Scalar(0.5) * (p.template get<field::Start<typename F::field>>()[i] + value[i]) +
                   half * p.template get<typename F::rate>()[i];
      });
      if constexpr (System::implicit_viscosity)  // the solve's share of v^{n+1}
        v[i] += half * p.template get<field::ViscousAcceleration>()[i];
    });
    system.end_stage();  // the boundary policy's density correction of phi^{n+1}
    return dt;
  }

  /// Puts the state back to where the last advance() started (its stored copies): the health
  /// guard's way back to the last good state after a failed step.
  template <class System>
  void restore_start(System& system) const {
    restore_from_start(system);
  }

  void validate() const {}
};

}  // namespace silt::integrator
