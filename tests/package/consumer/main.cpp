// SPDX-License-Identifier: MIT
// A downstream program built against silt as a user builds it (installed: find_package;
// vendored: add_subdirectory, tests/package/subdirectory): the README's example, a water column
// collapsing in a tank, stepped to argv[1] seconds (the README's 1 s when not given). It checks
// that the solver stepped, that the water stayed finite and in the tank and began to fall, and,
// where the build passes SILT_EXPECTED_VERSION, that the headers are that version.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <silt/silt.hpp>
#include <string_view>

int main(int argc, char** argv) {
  const double t_end = argc > 1 ? std::atof(argv[1]) : 1.0;
#ifdef SILT_EXPECTED_VERSION
  if (silt::version != SILT_EXPECTED_VERSION) {
    std::fprintf(stderr, "headers are silt %s, the package says %s\n", SILT_VERSION_STRING,
                 SILT_EXPECTED_VERSION);
    return 1;
  }
#endif

  // The README's example ("Using silt in your project"), unchanged but for the end time.
  silt::Scene<2> scene(0.01);                   // particle spacing dx
  scene.add_fluid_block({{0, 0}, {0.5, 1.0}});  // water column
  scene.add_tank({{0, 0}, {2.0, 1.5}}, 4);      // 4 layers of wall particles
  silt::SolverConfig<2> config;
  config.particle_spacing = 0.01;
  silt::eos::Tait water{.reference_density = 1000, .speed_of_sound = 45};
  silt::Solver<2, silt::diffusion::DeltaSph> solver(config, scene, water);
  solver.initialise_hydrostatic(1.0);
  while (solver.time() < t_end) solver.step();

  // The water (0.5 m x 1 m, 5000 particles) is still in the tank and has begun to fall.
  const auto& p = solver.particles();
  const auto& x = p.get<silt::field::Position>();
  const auto& v = p.get<silt::field::Velocity>();
  const auto& kind = p.get<silt::field::ParticleKind>();
  double fastest = 0;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (kind[i] != silt::field::Kind::fluid) continue;
    ++fluid;
    const bool inside = x[i][0] > 0 && x[i][0] < 2.0 && x[i][1] > 0 && x[i][1] < 1.5;
    if (!inside || !std::isfinite(v[i].norm())) {
      std::fprintf(stderr, "fluid particle %zu left the tank or turned non-finite\n", i);
      return 1;
    }
    fastest = std::max(fastest, v[i].norm());
  }
  std::printf("silt %s: %zu particles, %zu steps to t = %g s, fastest fluid %.3g m/s\n",
              SILT_VERSION_STRING, solver.size(), solver.steps(), solver.time(), fastest);
  // Free fall reaches g t after t; at the column's corner the water is at least a tenth as fast.
  const bool ok =
      solver.steps() > 0 && solver.time() >= t_end && fluid == 5000 && fastest > 0.1 * 9.81 * t_end;
  return ok ? 0 : 1;
}
