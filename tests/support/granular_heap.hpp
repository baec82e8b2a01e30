// SPDX-License-Identifier: MIT
/// @file
/// The dry granular heap of tests/sediment/granular_heap (the setup and its reasons are stated
/// there): a symmetric triangular heap of mu(I) glass beads H = 0.2 m high on the lattice
/// (dx = H / 10) on a floor of no-slip dynamic boundary particles, Wendland C2 with h = 2 dx,
/// Tait with c_0 = 20 sqrt(g H), density lithostatic per lattice column. Shared with the
/// stability suite.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <silt/rheology/mu_i.hpp>
#include <silt/silt.hpp>
#include <silt/viscosity/rheological.hpp>

namespace silt::test::heap {

inline constexpr double g = 9.81, height = 0.2, dx = height / 10, bulk_density = 1500;
inline constexpr double eta_max = 1.0e4, duration = 1.0;
inline constexpr double repose_deg = 20.90, mu_2_deg = 32.76;

inline double radians(double angle_deg) { return angle_deg * std::numbers::pi / 180; }
inline double degrees(double angle_rad) { return angle_rad * 180 / std::numbers::pi; }

using Viscosity = silt::viscosity::Rheological<silt::rheology::MuI>;
template <class Stage>
using HeapSolver = silt::Solver<2, Viscosity, silt::boundary::DynamicNoSlip, Stage>;

// Lajeunesse et al. (2005) glass beads (NOTES.md); static_friction_deg is atan(mu_s).
inline silt::rheology::MuI glass_beads(double static_friction_deg, double dynamic_friction_deg,
                                       double cap) {
  silt::rheology::MuI mu_i;
  mu_i.mu_s = std::tan(radians(static_friction_deg));
  mu_i.mu_2 = std::tan(radians(dynamic_friction_deg));
  mu_i.inertial_number_scale = 0.279;
  mu_i.grain_diameter = 1.15e-3;
  mu_i.grain_density = 2500;
  mu_i.eta_max = cap;
  return mu_i;
}

/// A heap with slopes of `slope_deg`, viscous stage Stage and viscosity cap `cap`, at rest in
/// lithostatic balance; floor_end is the half length of its floor, m.
template <class Stage>
struct Heap {
  HeapSolver<Stage> solver;
  double floor_end;
};

template <class Stage>
Heap<Stage> make_heap(double slope_deg, double cap = eta_max,
                      double static_friction_deg = repose_deg,
                      double dynamic_friction_deg = mu_2_deg) {
  using Solver = HeapSolver<Stage>;
  const double tan_slope = std::tan(radians(slope_deg));
  const double half_base = height / tan_slope;
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  config.smoothing_ratio = 2.0;
  const double support = Solver::Kernel::support_in_h * config.smoothing_ratio * dx;
  const int layers = static_cast<int>(std::ceil(support / dx - 1e-9));
  // The floor reaches past the base, and past 2.5 H for the flowing heap's runout.
  const long floor_columns =
      std::lround(std::ceil((std::max(half_base, 2.5 * height) + support) / dx));

  // Lattice columns [k dx, (k+1) dx], k in [-floor_columns, floor_columns), filled with the
  // lattice points (k + 1/2, j + 1/2) dx that lie under the slope line.
  silt::Scene<2> scene(dx);
  std::map<long, double> column_top;
  for (long k = -floor_columns; k < floor_columns; ++k) {
    const double surface = height - std::abs((static_cast<double>(k) + 0.5) * dx) * tan_slope;
    const long points = std::lround(std::ceil(surface / dx - 0.5));
    if (points <= 0) continue;
    const double top = static_cast<double>(points) * dx;
    column_top[k] = top;
    scene.add_fluid_block(
        {{static_cast<double>(k) * dx, 0}, {static_cast<double>(k + 1) * dx, top}});
  }
  const double floor_end = static_cast<double>(floor_columns) * dx;
  scene.add_boundary_block({{-floor_end, -layers * dx}, {floor_end, 0}});

  silt::eos::Tait tait;
  tait.reference_density = bulk_density;
  tait.speed_of_sound = 20 * std::sqrt(g * height);
  Heap<Stage> heap{Solver(config, scene, tait,
                          Viscosity{glass_beads(static_friction_deg, dynamic_friction_deg, cap)}),
                   floor_end};
  auto& solver = heap.solver;

  // Lithostatic start, per column: p = rho g (column top - z), carried on into the floor below
  // the column; the bare floor starts at rest density.
  auto& particles = solver.particles();
  const auto& x = particles.template get<silt::field::Position>();
  auto& rho = particles.template get<silt::field::Density>();
  const auto& eos = solver.equation_of_state();
  const double rest_pressure = eos.pressure(bulk_density);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto column = column_top.find(std::lround(std::floor(x[i][0] / dx)));
    const double depth = column == column_top.end() ? 0.0 : std::max(0.0, column->second - x[i][1]);
    rho[i] = eos.density(bulk_density * g * depth + rest_pressure);
  }
  return heap;
}

}  // namespace silt::test::heap
