// SPDX-License-Identifier: MIT
// One full solver step (the neighbour sort, the force evaluation and the update of the
// examples' integrator::Leapfrog) of the movable-bed dam break of examples/movable_bed_dam_break
// (BM_MovableBedStep, below; ...AllImplicit with the water's viscosity in the solve too) and of
// the water dam break of examples/water_dam_break: a column L = 1 m wide, 2L high, Arg = L / dx
// particles across it. The solver is built and advanced 20 untimed steps first (buffers
// allocated, threads started, particles in cell order); the timed steps then carry on the same
// flow. items/s = particle-steps/s. Threads: SILT_NUM_THREADS.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <silt/silt.hpp>
#include <type_traits>

#include "../examples/movable_bed_dam_break/movable_bed_dam_break.hpp"
#include "../examples/water_dam_break/water_dam_break.hpp"

namespace {

using silt::examples::WaterDamBreak;
/// The example's composition in float.
using FloatSolver = WaterDamBreak::FloatSolver;

constexpr int warm_up_steps = 20;

/// WaterDamBreak::make_solver for another solver type: the same scene, config and policies.
template <class SolverType>
SolverType make_dam_break_solver(const WaterDamBreak& setup) {
  const double L = setup.column_width, g = 9.81;
  silt::Scene<2> scene(setup.dx);
  scene.add_fluid_block({{0, 0}, {L, 2 * L}});
  silt::SolverConfig<2> config;
  config.particle_spacing = setup.dx;
  config.smoothing_ratio = setup.smoothing_ratio;
  const int layers =
      static_cast<int>(std::ceil(SolverType::Kernel::support_in_h * setup.smoothing_ratio));
  scene.add_tank({{0, 0}, {4 * L, 3 * L}}, layers);
  silt::eos::Tait tait;
  tait.speed_of_sound = setup.sound_speed_factor * std::sqrt(2 * g * setup.column_height());
  silt::viscosity::Artificial viscosity{setup.artificial_viscosity};
  SolverType solver(config, scene, tait, viscosity);
  solver.initialise_hydrostatic(setup.column_height());
  return solver;
}

WaterDamBreak make_setup(const benchmark::State& state) {
  WaterDamBreak setup;
  setup.dx = setup.column_width / static_cast<double>(state.range(0));
  return setup;
}

template <class SolverType>
void time_steps(benchmark::State& state, SolverType& solver) {
  for (int k = 0; k < warm_up_steps; ++k) solver.step();
  for (auto _ : state) benchmark::DoNotOptimize(solver.step());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(solver.size()));
  state.counters["particles"] = static_cast<double>(solver.size());
  state.counters["bytes_per_particle"] = solver.bytes_per_particle();
  state.counters["threads"] = silt::parallel::thread_count();
}

void BM_WaterDamBreakStep(benchmark::State& state) {
  auto solver = make_setup(state).make_solver();
  time_steps(state, solver);
}

/// The example's solver at h = Arg2 / 10 dx instead of its 2 dx: what the neighbour count
/// (about 50 per particle at 2 dx, 21 at 1.3 dx) costs. Beside BM_MinimalKernelStep's same Args.
void BM_WaterDamBreakStepSmoothing(benchmark::State& state) {
  WaterDamBreak setup = make_setup(state);
  setup.smoothing_ratio = 0.1 * static_cast<double>(state.range(1));
  auto solver = setup.make_solver();
  time_steps(state, solver);
}

void BM_WaterDamBreakStepFloat(benchmark::State& state) {
  auto solver = make_dam_break_solver<FloatSolver>(make_setup(state));
  time_steps(state, solver);
}

/// The same water dam break through a solver whose type names the sediment policies
/// (WaterSediment with mu(I), Terzaghi columns): every particle is water, so the flow differs
/// from BM_WaterDamBreakStep only in its viscosity (Newtonian water instead of artificial): the
/// difference in time and bytes is what naming the sediment physics costs a water scene.
void BM_WaterDamBreakStepSedimentPolicies(benchmark::State& state) {
  const WaterDamBreak setup = make_setup(state);
  using Phases = silt::phase::WaterSediment<silt::rheology::MuI>;
  using SedimentSolver = silt::Solver<2, Phases, silt::effective_pressure::TerzaghiColumn,
                                      silt::diffusion::DeltaSph, silt::integrator::Leapfrog>;
  const double L = setup.column_width, g = 9.81;
  silt::Scene<2> scene(setup.dx);
  scene.add_fluid_block({{0, 0}, {L, 2 * L}}, silt::phase::water);
  silt::SolverConfig<2> config;
  config.particle_spacing = setup.dx;
  config.smoothing_ratio = setup.smoothing_ratio;
  const int layers =
      static_cast<int>(std::ceil(SedimentSolver::Kernel::support_in_h * setup.smoothing_ratio));
  scene.add_tank({{0, 0}, {4 * L, 3 * L}}, layers);
  Phases phases;
  phases.water_eos.speed_of_sound = phases.sediment_eos.speed_of_sound =
      setup.sound_speed_factor * std::sqrt(2 * g * setup.column_height());
  phases.sediment_rheology = silt::rheology::materials::spinewine_sand(1.0);
  SedimentSolver solver(config, scene, phases);
  solver.initialise_at_rest();
  time_steps(state, solver);
}

/// One step of the movable-bed dam break of examples/movable_bed_dam_break (Spinewine 2005) at
/// dx = 1 / Arg m (Arg = 40: 0.025 m; 100: the example's and the paper's 0.01 m), with its solver:
/// two phases, mu(I) sediment, Terzaghi effective pressure, implicit viscous stage. The timed
/// steps carry on from the 20 untimed ones after the release from rest, so they show the first
/// moments of the flow (the CG needs fewer iterations than later, when the bed is sheared).
void BM_MovableBedStep(benchmark::State& state) {
  silt::examples::MovableBedDamBreak setup;
  setup.dx = 1.0 / static_cast<double>(state.range(0));
  auto solver = setup.make_solver<silt::effective_pressure::TerzaghiColumn>();
  time_steps(state, solver);
}

/// The same with every pair in the implicit solve (explicit_below = 0; the example leaves the
/// pairs below 0.1 Pa s, the water's, to the force pass).
void BM_MovableBedStepAllImplicit(benchmark::State& state) {
  silt::examples::MovableBedDamBreak setup;
  setup.dx = 1.0 / static_cast<double>(state.range(0));
  setup.implicit.explicit_below = 0;
  auto solver = setup.make_solver<silt::effective_pressure::TerzaghiColumn>();
  time_steps(state, solver);
}

}  // namespace

BENCHMARK(BM_MovableBedStep)->Arg(40)->Arg(100)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MovableBedStepAllImplicit)->Arg(100)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WaterDamBreakStepSedimentPolicies)
    ->Arg(50)
    ->Arg(100)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WaterDamBreakStep)
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WaterDamBreakStepSmoothing)
    ->Args({100, 13})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WaterDamBreakStepFloat)
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
