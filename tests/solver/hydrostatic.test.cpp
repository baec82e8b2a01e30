// SPDX-License-Identifier: MIT
// Hydrostatic tank: water at rest in a tank must settle to p = rho g (H - z) and stay still.
// Reference: the exact equilibrium of the column, p_i = g * (mass per unit area above particle
// i) = rho_0 g (H_0 - z_i0), with z_i0 the particle's initial height in the fill of height H_0
// (the weight above a particle does not change as the column compresses).
// Tolerances are the issue's: pressure within 2% in the interior (one support radius from the
// walls, below the top fifth where rho g (H - z) is small against SPH noise), speeds below
// 0.5% of sqrt(g H), checked every sqrt(H/g)/2 over 20 sqrt(H/g) after 3 sqrt(H/g) of settling.
#include <catch2/catch.hpp>
#include <cmath>
#include <silt/silt.hpp>
#include <vector>

namespace {

constexpr double depth = 0.5, g = 9.81;

struct TankResult {
  double max_pressure_error = 0;  // max |p - p_exact| / p_exact over interior particles
  double max_speed_ratio = 0;     // max |v| / sqrt(g H) over all fluid particles
  double checked_time = 0;        // time over which both were checked, in sqrt(H/g)
  // max |p_w - rho g (H - z_w)| / (rho g H) over the floor's top layer of boundary particles
  double max_wall_pressure_error = 0;
  // max |mean height of the particles that started in the lowest layer - dx/2| / dx
  double max_floor_offset = 0;
};

template <int Dim>
silt::Box<Dim, double> water_box() {
  silt::Box<Dim, double> water;
  water.lower.setZero();
  water.upper.setConstant(depth);
  return water;
}

// Walls of repulsive particles at spacing dx/2 on the faces of the water box.
template <int Dim>
void add_repulsive_tank(silt::Scene<Dim>& scene, double dx) {
  using P = silt::Vec<Dim, double>;
  const double ds = dx / 2;
  for (int axis = 0; axis < Dim; ++axis) {
    for (int side = 0; side < (axis == Dim - 1 ? 1 : 2); ++side) {
      P origin = P::Zero();
      origin[axis] = side * depth;
      P normal = P::Zero();
      normal[axis] = side == 0 ? 1 : -1;
      std::array<P, Dim - 1> edges;
      for (int k = 0, e = 0; k < Dim; ++k)
        if (k != axis) edges[e++] = P::Unit(k) * depth;
      scene.add_wall(origin, edges, normal, ds);
    }
  }
}

template <int Dim, class... Policies>
TankResult run_tank(int cells, double smoothing_ratio, double settle, double hold) {
  using Solver = silt::Solver<Dim, Policies...>;
  constexpr bool repulsive = std::is_same_v<typename Solver::Boundary, silt::boundary::Repulsive>;
  const double dx = depth / cells;
  silt::Scene<Dim> scene(dx);
  scene.add_fluid_block(water_box<Dim>());
  silt::SolverConfig<Dim> config;
  config.particle_spacing = dx;
  config.smoothing_ratio = smoothing_ratio;
  const int layers =
      static_cast<int>(std::ceil(Solver::Kernel::support_in_h * config.smoothing_ratio));
  if constexpr (repulsive) {
    add_repulsive_tank(scene, dx);
  } else {
    scene.add_tank(water_box<Dim>(), layers);
  }

  silt::eos::Tait tait;
  // c_0 = 20 sqrt(g H): the WCSPH compressibility error of the column is O(g H / c_0^2).
  tait.speed_of_sound = 20 * std::sqrt(g * depth);
  silt::boundary::Repulsive walls{dx / 2, depth, depth};
  auto make = [&] {
    if constexpr (repulsive)
      return Solver(config, scene, tait, walls);
    else
      return Solver(config, scene, tait);
  };
  Solver solver = make();
  solver.initialise_hydrostatic(depth);

  const auto& particles = solver.particles();
  std::vector<double> initial_height(solver.size());
  for (std::size_t i = 0; i < solver.size(); ++i)
    initial_height[particles.template get<silt::field::Id>()[i]] =
        particles.template get<silt::field::Position>()[i][Dim - 1];
  const double t_unit = std::sqrt(depth / g);
  const double margin = solver.kernel().support_radius();
  TankResult result;
  double next_check = settle * t_unit;
  while (solver.time() < (settle + hold) * t_unit) {
    solver.step();
    if (solver.time() < next_check) continue;
    next_check += 0.5 * t_unit;
    const auto& x = particles.template get<silt::field::Position>();
    const auto& v = particles.template get<silt::field::Velocity>();
    const auto& pressure = particles.template get<silt::field::Pressure>();
    const auto& kind = particles.template get<silt::field::ParticleKind>();
    const auto& id = particles.template get<silt::field::Id>();
    double lowest_layer_height = 0;
    int lowest_layer_count = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double z = x[i][Dim - 1];
      if (kind[i] != silt::field::Kind::fluid) {
        bool floor_top = z < 0 && z > -dx;
        for (int d = 0; d < Dim - 1; ++d) floor_top = floor_top && x[i][d] > 0 && x[i][d] < depth;
        if (floor_top)
          result.max_wall_pressure_error = std::max(
              result.max_wall_pressure_error,
              std::abs(double(pressure[i]) - 1000.0 * g * (depth - z)) / (1000.0 * g * depth));
        continue;
      }
      if (initial_height[id[i]] < dx) {
        lowest_layer_height += z;
        ++lowest_layer_count;
      }
      result.max_speed_ratio =
          std::max(result.max_speed_ratio, double(v[i].norm()) / std::sqrt(g * depth));
      const double expected = 1000.0 * g * (depth - initial_height[id[i]]);
      bool interior = expected > 0.2 * 1000.0 * g * depth && x[i][Dim - 1] > margin;
      for (int d = 0; d < Dim - 1; ++d)
        interior = interior && x[i][d] > margin && x[i][d] < depth - margin;
      if (interior)
        result.max_pressure_error = std::max(result.max_pressure_error,
                                             std::abs(double(pressure[i]) - expected) / expected);
    }
    result.max_floor_offset =
        std::max(result.max_floor_offset,
                 std::abs(lowest_layer_height / lowest_layer_count - 0.5 * dx) / dx);
    result.checked_time = solver.time() / t_unit - settle;
  }
  return result;
}

void check(const TankResult& r) {
  INFO("max pressure error " << r.max_pressure_error << ", max speed / sqrt(gH) "
                             << r.max_speed_ratio << ", floor offset / dx " << r.max_floor_offset
                             << ", floor pressure error " << r.max_wall_pressure_error);
  CHECK(r.checked_time >= 20.0);
  CHECK(r.max_pressure_error < 0.02);
  CHECK(r.max_speed_ratio < 0.005);
}

}  // namespace

TEST_CASE("2D hydrostatic tank with dynamic boundaries", "[solver][physics]") {
  check(run_tank<2>(20, 2.0, 3.0, 20.0));
}

// Extrapolated walls (Adami et al. 2012), with delta-SPH as they are meant to be used: besides
// the checks above, the floor's top layer of boundary particles carries the hydrostatic
// pressure of its depth, rho g (H - z_w), within 1% of rho g H, and the lowest layer of water
// stays half a spacing above the floor face, within 0.1 dx (no gap opens). Measured: pressure
// 0.46%, floor 0.58%, offset 3e-4 dx. Without density diffusion a layered (odd-even) pressure
// mode stays in the top quarter of the water, +-3% of the local pressure at 0.78 H, and the
// 2% pressure check fails (Dynamic walls damp it to 0.93%).
TEST_CASE("2D hydrostatic tank with extrapolated boundaries", "[solver][physics][boundary]") {
  const TankResult r =
      run_tank<2, silt::boundary::Extrapolated, silt::diffusion::DeltaSph>(20, 2.0, 3.0, 20.0);
  check(r);
  CHECK(r.max_wall_pressure_error < 0.01);
  CHECK(r.max_floor_offset < 0.1);
}

TEST_CASE("2D hydrostatic tank in single precision", "[solver][physics][float]") {
  check(run_tank<2, silt::Precision<float>>(20, 2.0, 3.0, 20.0));
}

// 3D at coarse resolution: the quintic spline with h = dx keeps the 3D neighbourhood small
// (about 110 neighbours) and its lattice gradient moment within 0.1% (Wendland C2 needs
// h/dx >= 1.5 to hold a tank at rest, which costs more).
TEST_CASE("3D hydrostatic tank at coarse resolution", "[solver][physics][3d]") {
  check(run_tank<3, silt::kernel::QuinticSpline>(10, 1.0, 3.0, 20.0));
}
