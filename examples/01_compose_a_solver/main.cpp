// SPDX-License-Identifier: MIT
// Tutorial 01: compose a solver of your own.
//
// A silt solver is a type: `silt::Solver<Dim, Policies...>`. Each policy picks one piece of
// physics or numerics; families you leave out take their defaults (README, "Policies").
// Policies may come in any order, and a policy you do not name costs nothing: no particle
// field, no loop. This program builds a small 2D dam break twice, once with the defaults and
// once with a hand-picked composition, and prints what each one stores and how fast it runs.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <silt/app/command_line.hpp>
#include <silt/app/run.hpp>
#include <silt/silt.hpp>

namespace {

// Step 1: describe the scene. Particles sit on a lattice of spacing dx; fluid fills boxes,
// boundary particles make the tank (here three layers of dynamic boundary particles).
silt::Scene<2> make_scene(double dx) {
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({{0.0, 0.0}, {0.5, 1.0}});  // a water column 0.5 m x 1 m
  scene.add_tank({{0.0, 0.0}, {2.0, 1.5}}, 4);      // a tank 2 m long, open at the top
  return scene;
}

// Step 2: pick the policies. Everything here is a compile-time choice.
using DefaultSolver = silt::Solver<2>;  // Wendland C2, Tait, artificial viscosity, ...
using MySolver = silt::Solver<2,        // two dimensions
                              silt::Precision<float>,         // single precision
                              silt::kernel::QuinticSpline,    // Morris et al. (1997) kernel
                              silt::viscosity::Laminar,       // Morris laminar viscosity
                              silt::turbulence::Sps,          // Smagorinsky SPS stress
                              silt::diffusion::DeltaSph,      // delta-SPH density diffusion
                              silt::integrator::Symplectic>;  // symplectic time stepping

// Step 3: give parameters. Policies with parameters are plain aggregates; pass the ones you
// change to the constructor, in any order. Bad values throw std::invalid_argument.
template <class Solver, class... Policies>
Solver make_solver(double dx, const Policies&... policies) {
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  config.smoothing_ratio = 1.3;
  silt::eos::Tait water;
  water.speed_of_sound = 10 * std::sqrt(2 * 9.81 * 1.0);  // 10 x the free-fall speed
  Solver solver(config, make_scene(dx), water, policies...);
  solver.initialise_hydrostatic(1.0);  // start from hydrostatic pressure under z = 1 m
  return solver;
}

// Step 4: run. silt::app::run steps to --t-end, writes ParaView frames and shows progress.
template <class Solver>
void run_and_report(const char* name, Solver solver, silt::app::RunOptions options) {
  options.out /= name;
  const auto report = silt::app::run(solver, options, [](const Solver&) {});
  silt::app::write_summary(options, silt::app::summary(name, solver, options, report));
  std::printf(
      "%-8s %6zu particles, %3zu bytes of fields per particle, SPS stress stored: %s, "
      "%.2e particle-steps/s\n",
      name, solver.size(), Solver::field_bytes_per_particle(),
      Solver::template has_field<silt::field::SpsStress> ? "yes" : "no",
      report.particle_steps_per_second);
  silt::app::print_outputs(options, report, {});
}

}  // namespace

int main(int argc, char** argv) {
  return silt::app::guarded_main("01_compose_a_solver", [&] {
    silt::app::RunOptions defaults;
    defaults.dx = 0.02;
    defaults.t_end = 0.2;
    defaults.out = "out/01_compose_a_solver";
    defaults.frames_every = 0.05;
    silt::app::CommandLine cli("01_compose_a_solver", "Compose two solvers and compare them.",
                               defaults);
    if (!cli.parse(argc, argv)) {
      std::cout << cli.exit_text();
      return 0;
    }
    const auto options = cli.run();
    silt::app::set_thread_count(options.threads);

    run_and_report("default", make_solver<DefaultSolver>(options.dx), options);
    silt::viscosity::Laminar water_viscosity{1e-6};  // nu of water, m^2/s
    run_and_report("custom", make_solver<MySolver>(options.dx, water_viscosity), options);
    return 0;
  });
}
