// SPDX-License-Identifier: MIT
/// @file
/// Predictor-corrector time integration (Monaghan 2005, as in SPHysics).
#pragma once

#include <cstdint>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/parallel.hpp>
#include <silt/integrator/concept.hpp>

namespace silt::integrator {

/// Predictor-corrector scheme of Monaghan (2005, Rep. Prog. Phys. 68) as in SPHysics
/// (Gomez-Gesteira et al. 2012). With phi every integrated field (velocity, density, ...) and F
/// its rate:
///   predictor  phi^{n+1/2} = phi^n + dt/2 F^n,
///   corrector  phi^{n+1/2} = phi^n + dt/2 F^{n+1/2},
///   final      phi^{n+1}   = 2 phi^{n+1/2} - phi^n.
/// The step dt comes from the rates at t^n. Two force evaluations per step. Positions advance
/// with the mean of the start and end velocities; an implicit viscous stage (the system's
/// solve_implicit) acts on each stage's velocity before they do.
struct PredictorCorrector {
  using family = silt::family::integrator;
  using fields = detail::TypeList<field::Start<field::Position>>;

  /// Advances `system` by one step and returns the step taken.
  template <class System>
  auto advance(System& system) const {
    using Scalar = typename System::scalar_type;
    using Integrated = typename System::integrated;
    auto& p = system.particles();
    auto& x = p.template get<field::Position>();
    auto& v = p.template get<field::Velocity>();
    auto& x0 = p.template get<field::Start<field::Position>>();
    const auto& v0 = p.template get<field::Start<field::Velocity>>();
    const auto n = static_cast<std::int64_t>(p.size());

    const Scalar dt = system.evaluate_rates();
    const Scalar half = Scalar(0.5) * dt;
    parallel::for_each(n, [&](std::int64_t i) {
      x0[i] = x[i];
      start_and_advance<Integrated>(p, static_cast<std::size_t>(i), half);
    });
    system.solve_implicit(half);  // an implicit viscous stage, before positions move
    parallel::for_each(n, [&](std::int64_t i) { x[i] = x0[i] + half * v0[i]; });
    system.end_stage();

    system.evaluate_rates();
    parallel::for_each(n, [&](std::int64_t i) {
      advance_from_start<Integrated>(p, static_cast<std::size_t>(i), dt);
    });
    system.solve_implicit(dt);
    parallel::for_each(n, [&](std::int64_t i) {
      x[i] = x0[i] + half * (v0[i] + v[i]);  // = 2 x^{n+1/2} - x^n, x^{n+1/2} with the mean v
    });
    system.end_stage();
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
