// SPDX-License-Identifier: MIT
/// @file
/// The 3D dam break against a box of MARIN (Kleefsman et al. 2005, J. Comput. Phys. 206;
/// SPHERIC benchmark 2): scene, solver type, the four water-height gauges and the measured
/// heights, shared by the example program and its test.
#pragma once

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <silt/analysis/gauge.hpp>
#include <silt/analysis/profile_error.hpp>
#include <silt/silt.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../common/spacing.hpp"

namespace silt::examples {

/// A tank 3.22 m long, 1 m wide and 1 m high (x from the end wall the water runs to, y across
/// with the centreline at 0, z up); a water column 1.228 m long, the full width and 0.55 m
/// high against the other end wall, released at t = 0; a box 0.161 x 0.403 x 0.161 m on the
/// floor, centred across the tank, from x = 0.6635 m. Geometry and gauge lines as in
/// ../shared/data/kleefsman2005/README.md. Every length but the box's position is rounded to a
/// whole number of spacings dx, so that walls and water sit on the particle lattice; lengths()
/// gives them. At the default dx = 3.22 m / 100 the tank's length and the box's length and height
/// are exact, and the column is 1.2236 x 0.9982 x 0.5474 m. Dynamic boundaries, Wendland C2 kernel,
/// delta-SPH density diffusion and Monaghan's artificial viscosity, as in the 2D water dam break.
struct MarinDamBreak {
  using Solver = silt::Solver<3, diffusion::DeltaSph>;
  /// The same composition in single precision (`dam_break_3d --precision float`).
  using FloatSolver = silt::Solver<3, diffusion::DeltaSph, silt::Precision<float>>;
  static constexpr double g = 9.81;

  double dx = 0.0322;                 ///< particle spacing, m: 3.22 m / 100
  double sound_speed_factor = 10.0;   ///< c_0 / sqrt(2 g H)
  double artificial_viscosity = 0.1;  ///< alpha
  double smoothing_ratio = 1.5;       ///< h / dx

  /// A length of the experiment on the lattice: the nearest whole number of spacings, m.
  [[nodiscard]] double on_lattice(double length) const { return std::lround(length / dx) * dx; }

  struct Lengths {
    double tank_length, tank_width, tank_height;      ///< inner, m
    double column_length, column_height;              ///< m
    double box_x, box_length, box_width, box_height;  ///< the obstacle's near face x and size, m
  };
  [[nodiscard]] Lengths lengths() const {
    return {on_lattice(3.22),  on_lattice(1.0),   on_lattice(1.0),
            on_lattice(1.228), on_lattice(0.55),  0.6635,
            on_lattice(0.161), on_lattice(0.403), on_lattice(0.161)};
  }

  /// The gauges' x, m, on the centreline y = 0: H1 behind the box, H2 in front of it, H3
  /// between the box and the gate, H4 in the reservoir.
  static constexpr std::array<double, 4> gauge_x{0.496, 0.992, 1.488, 2.638};

  /// The rule for dx: at least 4 particles across the box's height, the smallest feature.
  [[nodiscard]] static std::string dx_rule() { return at_most_rule("the box height", 0.161, 4); }
  void validate() const { require_particles_across(dx, "the box height", 0.161, 4); }

  /// The solver; `S` may add policies to Solver's (a decomposition, say), whose objects come as
  /// `extra`.
  template <class S = Solver, class... Extra>
  [[nodiscard]] S make_solver(const Extra&... extra) const {
    validate();
    const Lengths l = lengths();
    const double half_width = 0.5 * l.tank_width;
    Scene<3> scene(dx);
    scene.add_fluid_block({{l.tank_length - l.column_length, -half_width, 0},
                           {l.tank_length, half_width, l.column_height}});
    SolverConfig<3> config;
    config.particle_spacing = dx;
    config.smoothing_ratio = smoothing_ratio;
    const int layers = static_cast<int>(std::ceil(S::Kernel::support_in_h * smoothing_ratio));
    scene.add_tank({{0, -half_width, 0}, {l.tank_length, half_width, l.tank_height}}, layers);
    const double box_half_width = 0.5 * l.box_width;
    scene.add_boundary_block(
        {{l.box_x, -box_half_width, 0}, {l.box_x + l.box_length, box_half_width, l.box_height}});
    eos::Tait tait;
    tait.speed_of_sound = sound_speed_factor * std::sqrt(2 * g * l.column_height);
    viscosity::Artificial viscosity{artificial_viscosity};
    S solver(config, scene, tait, viscosity, extra...);
    solver.initialise_hydrostatic(l.column_height);
    return solver;
  }

  /// The water height at gauge k (analysis::water_height on the line x = gauge_x[k], y = 0,
  /// sampled every dx / 4 from the tank's top down), m. The floor's particles count with the
  /// water's, so that a layer one spacing deep reads its depth: without them the kernel sum
  /// stays below 1/2 in a single row of particles, and the surge's thin tip reads 0.
  /// With a distributed solver the kernel sums are added over the processes.
  template <class S>
  [[nodiscard]] double gauge_height(const S& solver, int k) const {
    const auto& p = solver.particles();
    const auto every = [](std::size_t) { return true; };
    const double top = lengths().tank_height, dz = 0.25 * dx;
    std::vector<double> sums = analysis::water_column_sums(
        p.template get<field::Position>(), p.template get<field::Mass>(),
        p.template get<field::Density>(), every, solver.kernel(),
        typename S::VecType(
            static_cast<typename S::scalar_type>(gauge_x[static_cast<std::size_t>(k)]), 0, 0),
        top, dz);
    solver.decomposition().sum_each(sums);
    return analysis::water_height_from(sums, top, dz);
  }
};

/// The measured heights of ../shared/data/kleefsman2005/water_heights.tsv: each gauge's
/// (t, height) points, s and m.
struct MarinData {
  std::array<std::vector<analysis::ProfilePoint>, 4> gauges;

  /// The table under `directory`/kleefsman2005, or nothing where it is missing.
  static std::optional<MarinData> load(const std::string& directory) {
    std::ifstream in(directory + "/kleefsman2005/water_heights.tsv");
    if (!in) return std::nullopt;
    std::string line;
    if (!std::getline(in, line)) return std::nullopt;  // header
    MarinData data;
    while (std::getline(in, line)) {
      std::istringstream row(line);
      double t = 0;
      std::array<double, 4> h{};
      if (!(row >> t >> h[0] >> h[1] >> h[2] >> h[3])) continue;
      for (std::size_t k = 0; k < 4; ++k) data.gauges[k].push_back({t, h[k]});
    }
    if (data.gauges[0].empty()) return std::nullopt;
    return data;
  }

  /// The last measured time, s.
  [[nodiscard]] double end_time() const { return gauges[0].back().x; }
  /// Gauge k's measured height at `time`, linear between rows (analysis::height_at), m.
  [[nodiscard]] double at(int k, double time) const {
    return analysis::height_at(gauges[static_cast<std::size_t>(k)], time);
  }
  /// The first measured time at which gauge k reads more than `level`, s (infinity if never).
  [[nodiscard]] double first_above(int k, double level) const {
    for (const auto& point : gauges[static_cast<std::size_t>(k)])
      if (point.height > level) return point.x;
    return std::numeric_limits<double>::infinity();
  }
};

}  // namespace silt::examples
