// SPDX-License-Identifier: MIT
/// @file
/// A small dam break for the health-guard tests: a 0.5 m water column in the corner of a 1 m
/// tank, dx = 0.05 m. Its step shrinks as the flow speeds up, so a min_time_step just under the
/// first step is crossed after a few healthy steps. `S`: a two-dimensional solver type.
#pragma once

#include <silt/silt.hpp>

namespace silt::test {

template <class S = Solver<2>>
S small_dam_break(double min_time_step = 1e-12) {
  const double dx = 0.05;
  Scene<2> scene(dx);
  scene.add_fluid_block({{0, 0}, {0.5, 0.5}});
  scene.add_tank({{0, 0}, {1.0, 1.0}}, 4);
  SolverConfig<2> config;
  config.particle_spacing = dx;
  config.min_time_step = min_time_step;
  return S(config, scene);
}

}  // namespace silt::test
