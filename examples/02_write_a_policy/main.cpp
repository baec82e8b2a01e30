// SPDX-License-Identifier: MIT
// Tutorial 02: write a policy (dye.hpp) and compose it. A water column collapses in a tank as
// in the water dam break, with its lower half dyed; the dye is carried by the flow and diffuses.
// ParaView shows the frames' dye_concentration; the program prints the dye mass at the start
// and the end (kept to round-off) and writes summary.json.
#include <cstdio>
#include <iostream>
#include <silt/app/command_line.hpp>
#include <silt/app/run.hpp>
#include <silt/silt.hpp>

#include "dye.hpp"

// Step 3: compose. The dye is one more policy in the list; leave it out and the solver is
// exactly the water dam break's, field for field.
using Solver = silt::Solver<2, silt::diffusion::DeltaSph, tutorial::Dye>;

int main(int argc, char** argv) {
  return silt::app::guarded_main("02_write_a_policy", [&] {
    silt::app::RunOptions defaults;
    defaults.dx = 0.02;
    defaults.t_end = 0.5;
    defaults.out = "out/02_write_a_policy";
    defaults.frames_every = 0.05;
    tutorial::Dye dye;
    silt::app::CommandLine cli("02_write_a_policy",
                               "A dam break carrying a diffusing dye (tutorial policy).", defaults);
    cli.add_option("--diffusivity", dye.diffusivity, "dye diffusivity kappa in m^2/s", 0.0, 1.0);
    if (!cli.parse(argc, argv)) {
      std::cout << cli.usage();
      return 0;
    }
    const auto options = cli.run();
    silt::app::set_thread_count(options.threads);

    silt::Scene<2> scene(options.dx);
    scene.add_fluid_block({{0.0, 0.0}, {0.5, 1.0}});
    scene.add_tank({{0.0, 0.0}, {2.0, 1.5}}, 4);
    silt::SolverConfig<2> config;
    config.particle_spacing = options.dx;
    silt::eos::Tait water;
    water.speed_of_sound = 10 * std::sqrt(2 * 9.81 * 1.0);
    Solver solver(config, scene, water, dye);
    solver.initialise_hydrostatic(1.0);
    // Step 4: give the field its initial values: dye in the lower half of the column.
    auto& particles = solver.particles();
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles.get<silt::field::ParticleKind>()[i] == silt::field::Kind::fluid &&
          particles.get<silt::field::Position>()[i].y() < 0.5)
        particles.get<tutorial::DyeConcentration>()[i] = 1;

    const double start = tutorial::dye_mass(solver);
    const auto report = silt::app::run(solver, options, [](const Solver&) {});
    const double end = tutorial::dye_mass(solver);
    auto json = silt::app::summary("02_write_a_policy", solver, options, report);
    json.set("dye_diffusivity", dye.diffusivity)
        .set("dye_mass_start", start)
        .set("dye_mass_end", end);
    silt::app::write_summary(options, json);
    if (!options.quiet)
      std::printf("dye mass %.15g kg at the start, %.15g kg at t = %g s (relative change %.1e)\n",
                  start, end, solver.time(), (end - start) / start);
    silt::app::print_outputs(options, report, {});
    return 0;
  });
}
