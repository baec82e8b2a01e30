// SPDX-License-Identifier: MIT
/// @file
/// The water dam break of Martin & Moyce (1952) and Koshizuka & Oka (1996): scene, solver
/// type and the surge-front measurement, shared by the example program and its test.
#pragma once

#include <algorithm>
#include <cmath>
#include <silt/silt.hpp>
#include <string>

#include "../common/spacing.hpp"

namespace silt::examples {

/// A water column L wide and 2L high against the left wall of a tank 4L long (walls 3L high),
/// released at t = 0. Dynamic boundaries, Wendland C2 kernel, delta-SPH density diffusion
/// (Fourtakas et al. 2019), Monaghan's artificial viscosity and leapfrog integration (one force
/// evaluation per step).
struct WaterDamBreak {
  using Solver = silt::Solver<2, diffusion::DeltaSph, integrator::Leapfrog>;
  /// The same composition in single precision (`water_dam_break --precision float`).
  using FloatSolver =
      silt::Solver<2, diffusion::DeltaSph, integrator::Leapfrog, silt::Precision<float>>;

  double column_width = 1.0;          ///< L, m
  double dx = 0.02;                   ///< particle spacing, m
  double sound_speed_factor = 10.0;   ///< c_0 / sqrt(2 g H): 10 x the largest free-fall speed
  double artificial_viscosity = 0.1;  ///< alpha; 0.1 as in the DualSPHysics dam-break cases
  double smoothing_ratio = 2.0;

  [[nodiscard]] double column_height() const { return 2 * column_width; }

  /// The rule for dx: at least 4 particles across the column.
  [[nodiscard]] std::string dx_rule() const { return at_most_rule("L", column_width, 4); }
  /// Throws std::invalid_argument if dx breaks dx_rule() (column_width > 0 is the caller's).
  void validate() const { require_particles_across(dx, "L", column_width, 4); }

  /// The solver; `S` may add policies to Solver's (a decomposition, say), whose objects come as
  /// `extra`.
  template <class S = Solver, class... Extra>
  [[nodiscard]] S make_solver(const Extra&... extra) const {
    validate();
    const double L = column_width, g = 9.81;
    Scene<2> scene(dx);
    scene.add_fluid_block({{0, 0}, {L, 2 * L}});
    SolverConfig<2> config;
    config.particle_spacing = dx;
    config.smoothing_ratio = smoothing_ratio;
    const int layers = static_cast<int>(std::ceil(S::Kernel::support_in_h * smoothing_ratio));
    scene.add_tank({{0, 0}, {4 * L, 3 * L}}, layers);
    eos::Tait tait;
    tait.speed_of_sound = sound_speed_factor * std::sqrt(2 * g * column_height());
    viscosity::Artificial viscosity{artificial_viscosity};
    S solver(config, scene, tait, viscosity, extra...);
    solver.initialise_hydrostatic(column_height());
    return solver;
  }

  /// The surge tip's distance from the left wall: the rightmost fluid particle plus half a
  /// spacing (so that the front is L at t = 0, as in the measurements); over every process
  /// with a distributed solver.
  template <class S>
  [[nodiscard]] static double front(const S& solver) {
    const auto& p = solver.particles();
    const auto& x = p.template get<field::Position>();
    const auto& kind = p.template get<field::ParticleKind>();
    double tip = -1e300;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (kind[i] == field::Kind::fluid) tip = std::max(tip, static_cast<double>(x[i][0]));
    return solver.decomposition().max(tip) + 0.5 * solver.config().particle_spacing;
  }
};

}  // namespace silt::examples
