// SPDX-License-Identifier: MIT
/// @file
/// Symplectic position-Verlet time integration (Leimkuhler et al. 1996, as in DualSPHysics).
#pragma once

#include <cstdint>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/integrated.hpp>
#include <silt/core/parallel.hpp>
#include <silt/integrator/concept.hpp>
#include <type_traits>

namespace silt::integrator {

/// Symplectic scheme (Leimkuhler, Reich & Skeel 1996; Crespo et al. 2015, DualSPHysics), with
/// phi every integrated field and F its rate:
///   half step  x^{n+1/2} = x^n + dt/2 v^n,  phi^{n+1/2} = phi^n + dt/2 F^n,
///   full step  phi^{n+1} = phi^n + dt F^{n+1/2},  x^{n+1} = x^{n+1/2} + dt/2 v^{n+1},
/// except that a field of integrated_form::Relative (the density) closes with
///   rho^{n+1} = rho^n (2 - eps) / (2 + eps),  eps = -(D^{n+1/2} / rho^{n+1/2}) dt.
/// Second order and time reversible. Two force evaluations per step. An implicit viscous stage
/// (the system's solve_implicit) acts on each velocity update before the positions that follow.
struct Symplectic {
  using family = silt::family::integrator;

  template <class System>
  auto advance(System& system) const {
    using Scalar = typename System::scalar_type;
    using Integrated = typename System::integrated;
    auto& p = system.particles();
    auto& x = p.template get<field::Position>();
    const auto& v = p.template get<field::Velocity>();
    const auto& v0 = p.template get<field::Start<field::Velocity>>();
    const auto n = static_cast<std::int64_t>(p.size());

    const Scalar dt = system.evaluate_rates();
    const Scalar half = Scalar(0.5) * dt;
    parallel::for_each(n, [&](std::int64_t i) {
      start_and_advance<Integrated>(p, static_cast<std::size_t>(i), half);
    });
    system.solve_implicit(half);  // an implicit viscous stage, before positions move
    parallel::for_each(n, [&](std::int64_t i) { x[i] += half * v0[i]; });
    system.end_stage();

    system.evaluate_rates();
    parallel::for_each(n, [&](std::int64_t i) {
      integrated_for_each(Integrated{}, [&](auto f) {
        using F = decltype(f);
        auto& value = p.template get<typename F::field>();
        const auto& start = p.template get<field::Start<typename F::field>>();
        const auto& rate = p.template get<typename F::rate>();
        if constexpr (std::is_same_v<typename F::form, integrated_form::Relative>) {
          const Scalar eps = -rate[i] / value[i] * dt;
          value[i] = start[i] * (Scalar(2) - eps) / (Scalar(2) + eps);
        } else {
          value[i] = start[i] + dt * rate[i];
        }
      });
    });
    system.solve_implicit(dt);
    parallel::for_each(n, [&](std::int64_t i) { x[i] += half * v[i]; });
    system.end_stage();
    return dt;
  }

  void validate() const {}
};

}  // namespace silt::integrator
