// SPDX-License-Identifier: MIT
/// @file
/// A plane channel between two walls of dynamic boundary particles, periodic along the flow and
/// driven by a body force: the setup of Morris, Fox & Zhu (1997) shared by the Poiseuille tests.
#pragma once

#include <cmath>
#include <numbers>
#include <silt/silt.hpp>

namespace silt::test {

/// Plates at y = 0 and y = gap, `cells` particles across, 9 dx long (periodic), the quintic
/// spline with h = dx as in Morris et al., three wall layers (the kernel support).
struct Channel {
  double gap = 1e-3;         ///< plate distance, m
  double body_force = 1e-4;  ///< along x, m/s^2
  int cells = 20;

  [[nodiscard]] double spacing() const { return gap / cells; }

  [[nodiscard]] SolverConfig<2> config() const {
    const double dx = spacing();
    SolverConfig<2> c;
    c.particle_spacing = dx;
    c.gravity = {body_force, 0};
    c.periodic = {true, false};
    c.smoothing_ratio = 1.0;
    c.domain = {{0, -(layers() + 1) * dx}, {width(), gap + (layers() + 1) * dx}};
    return c;
  }

  [[nodiscard]] Scene<2> scene() const {
    const double dx = spacing();
    Scene<2> s(dx);
    s.add_fluid_block({{0, 0}, {width(), gap}});
    s.add_boundary_block({{0, -layers() * dx}, {width(), 0}});
    s.add_boundary_block({{0, gap}, {width(), gap + layers() * dx}});
    return s;
  }

  /// Start-up Poiseuille flow of kinematic viscosity nu at height y, time t (Morris et al. 1997):
  ///   v = F/(2 nu) y (L - y) - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L)
  ///       exp(-(2n+1)^2 pi^2 nu t / L^2).
  [[nodiscard]] double poiseuille_velocity(double y, double t, double nu) const {
    const double pi = std::numbers::pi;
    double v = body_force / (2 * nu) * y * (gap - y);
    for (int n = 0; n < 100; ++n) {
      const double k = 2 * n + 1;
      v -= 4 * body_force * gap * gap / (nu * pi * pi * pi * k * k * k) *
           std::sin(k * pi * y / gap) * std::exp(-k * k * pi * pi * nu * t / (gap * gap));
    }
    return v;
  }

  /// Relative L2 error of the fluid particles' v_x against exact(y).
  template <class Solver, class Exact>
  [[nodiscard]] static double l2_error(const Solver& solver, Exact&& exact) {
    const auto& p = solver.particles();
    const auto& x = p.template get<field::Position>();
    const auto& v = p.template get<field::Velocity>();
    const auto& kind = p.template get<field::ParticleKind>();
    double err = 0, norm = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (kind[i] != field::Kind::fluid) continue;
      const double e = exact(static_cast<double>(x[i][1]));
      err += (v[i][0] - e) * (v[i][0] - e);
      norm += e * e;
    }
    return std::sqrt(err / norm);
  }

 private:
  [[nodiscard]] int layers() const {
    return static_cast<int>(std::ceil(kernel::QuinticSpline::support_in_h));
  }
  // Three neighbour cells along the period keep the periodic search on its fast path.
  [[nodiscard]] double width() const { return 9 * spacing(); }
};

}  // namespace silt::test
