// SPDX-License-Identifier: MIT
/// @file
/// Symplectic position-Verlet time integration (Leimkuhler et al. 1996, as in DualSPHysics).
#pragma once

#include <cstdint>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>

namespace silt::integrator {

/// Symplectic scheme (Leimkuhler, Reich & Skeel 1996; Crespo et al. 2015, DualSPHysics):
///   half step  x^{n+1/2} = x^n + dt/2 v^n, v^{n+1/2} = v^n + dt/2 a^n, rho^{n+1/2} = rho^n + dt/2
///   D^n, full step  v^{n+1} = v^n + dt a^{n+1/2}, x^{n+1} = x^{n+1/2} + dt/2 v^{n+1},
///              rho^{n+1} = rho^n (2 - eps) / (2 + eps), eps = -(D^{n+1/2} / rho^{n+1/2}) dt.
/// Second order and time reversible. Two force evaluations per step. An implicit viscous stage
/// (Solver::solve_viscosity) acts on each velocity update before the positions that follow.
struct Symplectic {
  using family = silt::family::integrator;
  using fields = detail::TypeList<field::VelocityStart, field::DensityStart>;

  template <class System>
  auto advance(System& system) const {
    using Scalar = typename System::scalar_type;
    auto& p = system.particles();
    auto& x = p.template get<field::Position>();
    auto& v = p.template get<field::Velocity>();
    auto& rho = p.template get<field::Density>();
    auto& v0 = p.template get<field::VelocityStart>();
    auto& rho0 = p.template get<field::DensityStart>();
    const auto& a = p.template get<field::Acceleration>();
    const auto& drho = p.template get<field::DensityRate>();
    const auto n = static_cast<std::int64_t>(p.size());

    const Scalar dt = system.evaluate_rates();
    const Scalar half = Scalar(0.5) * dt;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      v0[i] = v[i];
      rho0[i] = rho[i];
      v[i] = v0[i] + half * a[i];
      rho[i] = rho0[i] + half * drho[i];
    }
    system.solve_viscosity(half);  // an implicit viscous stage, before positions move
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) x[i] += half * v0[i];
    system.end_stage();

    system.evaluate_rates();
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      v[i] = v0[i] + dt * a[i];
      const Scalar eps = -drho[i] / rho[i] * dt;
      rho[i] = rho0[i] * (Scalar(2) - eps) / (Scalar(2) + eps);
    }
    system.solve_viscosity(dt);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) x[i] += half * v[i];
    system.end_stage();
    return dt;
  }

  void validate() const {}
};

}  // namespace silt::integrator
