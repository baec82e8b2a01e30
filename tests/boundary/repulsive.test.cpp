// SPDX-License-Identifier: MIT
// Repulsive wall particles (Monaghan & Kos 1999, in the SPHysics form of Rogers et al. 2009) as
// documented in silt/boundary/repulsive.hpp:
//   f = n_j R(psi) P(xi) eps(z, u_n),  q = psi / 2h,  R = A (1 - q) / sqrt(q),  A = 0.01 c0^2 / h,
//   P = (1 + cos(pi xi / db)) / 2 for xi < db,
//   eps = eps(z) + eps(u_n), eps(z) = 0.02 above the still-water level, |z / h0| + 0.02 down to
//   depth h0, 1 below it; eps(u_n) = min(20 |u_n| / c0, 1) when approaching (u_n < 0), else 0.
// Then two solver runs: one particle dropped on a repulsive floor, and a small column dropped
// into a tank of dynamic boundary particles; neither may cross the wall.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <silt/silt.hpp>
#include <stdexcept>
#include <vector>

namespace {

// The solver runs below hold 1 to ~250 particles: starting and joining the team for each loop
// (about 20 per step) then costs more than the work. Results do not depend on the thread count
// (tests/solver/composition.test.cpp checks that), so run them on one thread.
class SingleThread {
 public:
  SingleThread() : previous_(silt::parallel::thread_count()) {
    silt::parallel::set_thread_count(1);
  }
  ~SingleThread() { silt::parallel::set_thread_count(previous_); }

 private:
  int previous_;
};

using Vec2 = silt::Vec<2, double>;

constexpr double c0 = 20.0, h = 0.02, db = 0.01;

// h = 0.02 m, c0 = 20 m/s: A = 0.01 * 400 / 0.02 = 200 m/s^2.
silt::PairConstants<2, double> constants() {
  return {h, 0.01 * h * h, c0, 1000.0, 0.01, Vec2(0.0, -9.81)};
}

// Fluid particle i at x_i, wall particle j at x_j (both velocities folded into v_ij).
silt::Pair<2, double> wall_pair(const silt::PairConstants<2, double>& k, const Vec2& x_i,
                                const Vec2& x_j, const Vec2& v_ij = Vec2::Zero()) {
  const Vec2 r = x_i - x_j;
  return {0, 1, r, r.squaredNorm(), Vec2::Zero(), v_ij, 1000.0, 1000.0, 0.0, 0.0, 0.0, k};
}

// still-water level 0.5 m, depth h0 = 0.5 m.
const silt::boundary::Repulsive walls{db, 0.5, 0.5};

// The documented force magnitude, written out independently of the header.
double documented_magnitude(double psi, double xi, double elevation, double u_n) {
  const double q = psi / (2 * h);
  if (q >= 1 || xi >= db) return 0.0;
  const double r_factor = 0.01 * c0 * c0 / h * (1 - q) / std::sqrt(q);
  const double p_factor = 0.5 * (1 + std::cos(std::numbers::pi * xi / db));
  const double z = elevation - 0.5;
  const double eps_z = z >= 0 ? 0.02 : (-z <= 0.5 ? -z / 0.5 + 0.02 : 1.0);
  const double eps_u = u_n < 0 ? std::min(20 * -u_n / c0, 1.0) : 0.0;
  return r_factor * p_factor * (eps_z + eps_u);
}

}  // namespace

TEST_CASE("Repulsive force matches the documented formula", "[boundary][repulsive]") {
  const auto k = constants();
  const Vec2 n(0.0, 1.0);
  // psi = 0.015, q = 0.375, R = 200 * 0.625 / sqrt(0.375) = 204.12415; xi = 0.003,
  // P = (1 + cos(0.3 pi)) / 2 = 0.79389263; z = 0.015 - 0.5, eps = 0.485 / 0.5 + 0.02 = 0.99.
  // f = 204.12415 * 0.79389263 * 0.99 = 160.43213 m/s^2 along n. Tolerance 1e-12 relative.
  const Vec2 x_i(0.003, 0.015);
  const Vec2 f = walls.acceleration(wall_pair(k, x_i, Vec2::Zero()), n, x_i.y());
  CHECK(f.y() == Approx(160.43212718085357).epsilon(1e-12));
  CHECK(f.x() == Approx(0.0).margin(1e-12));
  // Approaching at u_n = -0.5 m/s adds 20 * 0.5 / 20 = 0.5 to eps: 204.12 * 0.7939 * 1.49.
  const Vec2 f_in =
      walls.acceleration(wall_pair(k, x_i, Vec2::Zero(), Vec2(0.0, -0.5)), n, x_i.y());
  CHECK(f_in.y() == Approx(241.45845403987053).epsilon(1e-12));
  // Approaching at 5 m/s: the approach term is capped at 1, eps = 1.99.
  const Vec2 f_fast =
      walls.acceleration(wall_pair(k, x_i, Vec2::Zero(), Vec2(0.3, -5.0)), n, x_i.y());
  CHECK(f_fast.y() == Approx(322.4847808988875).epsilon(1e-12));
  // A sweep over distances, offsets, elevations within the linear depth range and velocities.
  for (double psi : {0.002, 0.01, 0.021, 0.039})
    for (double xi : {0.0, 0.004, 0.0099})
      for (double elevation : {0.1, 0.3, 0.5, 0.7})
        for (double u_n : {-2.0, -0.1, 0.0, 0.4}) {
          const Vec2 x(xi, psi);
          const Vec2 got =
              walls.acceleration(wall_pair(k, x, Vec2::Zero(), Vec2(0.2, u_n)), n, elevation);
          INFO("psi " << psi << " xi " << xi << " z " << elevation << " u_n " << u_n);
          CHECK(got.y() ==
                Approx(documented_magnitude(psi, xi, elevation, u_n)).epsilon(1e-12).margin(1e-12));
        }
}

// Fails at the time of writing: the code gives min(|z| / h0, 1) + 0.02 = 1.02 below depth h0,
// the header (and SPHysics) say 1 (see the report for the fix).
TEST_CASE("Repulsive depth factor is 1 below the still-water depth as documented",
          "[boundary][repulsive][doc]") {
  // Documented (and SPHysics): eps(z) = 1 for depths below h0. At elevation -0.2 (depth 0.7 m
  // under a 0.5 m still-water depth), at rest: f = R P * 1.
  const auto k = constants();
  const Vec2 x_i(0.0, 0.02);  // q = 0.5, R = 200 * 0.5 / sqrt(0.5) = 141.42136, P = 1
  const Vec2 f = walls.acceleration(wall_pair(k, x_i, Vec2::Zero()), Vec2(0.0, 1.0), -0.2);
  CHECK(f.y() == Approx(141.4213562373095).epsilon(1e-12));
}

TEST_CASE("Repulsive force on a particle sliding along a straight wall is constant",
          "[boundary][repulsive]") {
  // Wall particles at x = k db, k = -10..10, on the line y = 0. A fluid particle at normal
  // distance psi slides along it: the sum over the wall of P(xi) is exactly 1 for the pi form
  // (two neighbours at xi and db - xi give (2 + cos a + cos(pi - a)) / 2 = 1), so the summed
  // normal force is R(psi) eps whatever the tangential position. Tolerance 1e-12 relative
  // (cosine roundings); a 2 pi form would swing by 100% and fail.
  const auto k = constants();
  const Vec2 n(0.0, 1.0);
  for (double psi : {0.004, 0.017, 0.033}) {
    const double q = psi / (2 * h);
    // R(psi) eps(z = psi): eps(z) = (0.5 - psi) / 0.5 + 0.02, the particle at rest.
    const double expected_total = 200.0 * (1 - q) / std::sqrt(q) * ((0.5 - psi) / 0.5 + 0.02);
    for (int step = 0; step <= 40; ++step) {
      const Vec2 x_i(step * db / 40.0 + 0.0013, psi);
      Vec2 total = Vec2::Zero();
      for (int w = -10; w <= 10; ++w)
        total += walls.acceleration(wall_pair(k, x_i, Vec2(w * db, 0.0)), n, x_i.y());
      INFO("psi " << psi << " tangential position " << x_i.x());
      CHECK(total.y() == Approx(expected_total).epsilon(1e-12));
      CHECK(total.x() == Approx(0.0).margin(1e-12 * expected_total));
    }
  }
}

TEST_CASE("Repulsive force vanishes beyond 2h and past db sideways", "[boundary][repulsive]") {
  const auto k = constants();
  const Vec2 n(0.0, 1.0);
  for (const Vec2& x_i : {Vec2(0.0, 2 * h), Vec2(0.0, 2 * h + 1e-9), Vec2(0.002, 3 * h),
                          Vec2(db, 0.01), Vec2(-1.5 * db, 0.01)}) {
    INFO("x_i = " << x_i.transpose());
    // Even a fast approach adds nothing outside the range.
    CHECK(walls.acceleration(wall_pair(k, x_i, Vec2::Zero(), Vec2(0.0, -3.0)), n, 0.1).norm() ==
          Approx(0.0).margin(1e-300));
  }
  // Just inside 2h it is small but positive.
  CHECK(walls.acceleration(wall_pair(k, Vec2(0.0, 2 * h - 1e-4), Vec2::Zero()), n, 0.1).y() > 0);
}

TEST_CASE("Repulsive force points along the wall normal", "[boundary][repulsive]") {
  const auto k = constants();
  // A tilted wall particle: normal (1, 1)/sqrt 2 (into the fluid). Fluid particle at normal
  // distance 0.012 and tangential offset 0.004, moving tangentially and towards the wall.
  const Vec2 n = Vec2(1.0, 1.0).normalized();
  const Vec2 t(-n.y(), n.x());
  const Vec2 x_j(0.3, 0.2);
  const Vec2 x_i = x_j + 0.012 * n + 0.004 * t;
  const Vec2 f = walls.acceleration(wall_pair(k, x_i, x_j, Vec2(-0.3 * n + 2.0 * t)), n, x_i.y());
  const double magnitude = documented_magnitude(0.012, 0.004, x_i.y(), -0.3);
  CHECK(f.dot(n) == Approx(magnitude).epsilon(1e-12));
  CHECK(f.dot(t) == Approx(0.0).margin(1e-12 * magnitude));
  // A particle pushed past the wall line is pushed back out (q is floored at 0.02).
  const Vec2 behind = x_j - 0.002 * n;
  const Vec2 f_back = walls.acceleration(wall_pair(k, behind, x_j), n, behind.y());
  CHECK(f_back.dot(n) > 0);
  CHECK(f_back.dot(t) == Approx(0.0).margin(1e-12 * f_back.norm()));
}

TEST_CASE("Repulsive approach term acts only on approaching particles", "[boundary][repulsive]") {
  const auto k = constants();
  const Vec2 n(0.0, 1.0), x_i(0.002, 0.01);
  const double at_rest = walls.acceleration(wall_pair(k, x_i, Vec2::Zero()), n, 0.3).y();
  const auto with_velocity = [&](const Vec2& v) {
    return walls.acceleration(wall_pair(k, x_i, Vec2::Zero(), v), n, 0.3).y();
  };
  CHECK(with_velocity(Vec2(0.0, 0.7)) == Approx(at_rest).epsilon(1e-14));  // receding
  CHECK(with_velocity(Vec2(1.5, 0.0)) == Approx(at_rest).epsilon(1e-14));  // sliding
  CHECK(with_velocity(Vec2(0.0, -0.2)) > at_rest * 1.1);                   // approaching
  // eps(z) at z = 0.3 is 0.2 / 0.5 + 0.02 = 0.42; approaching at 0.2 m/s adds 0.2.
  CHECK(with_velocity(Vec2(0.0, -0.2)) == Approx(at_rest * (0.42 + 0.2) / 0.42).epsilon(1e-12));
}

TEST_CASE("Repulsive validate names the bad parameter", "[boundary][repulsive]") {
  CHECK_NOTHROW(walls.validate());
  CHECK_THROWS_WITH(silt::boundary::Repulsive{}.validate(),
                    Catch::Contains("Repulsive.wall_spacing"));
  CHECK_THROWS_AS(silt::boundary::Repulsive{}.validate(), std::invalid_argument);
  CHECK_THROWS_WITH((silt::boundary::Repulsive{0.01, 0.0, 0.0}.validate()),
                    Catch::Contains("Repulsive.water_depth"));
}

// --- Solver runs -------------------------------------------------------------------------

TEST_CASE("A particle dropped on a repulsive floor never crosses it and comes to rest",
          "[boundary][repulsive][solver]") {
  // One fluid particle at (0.05, 0.1) above a floor y = 0 of wall particles at db = dx/2, in a
  // box with walls at x = 0 and x = 0.1 (farther than 2h from the particle). It has no fluid
  // neighbours, so only gravity and the wall act. The approach term makes each bounce lose
  // energy, so it must settle where R(psi) eps(psi) = g (P sums to 1 on a straight wall):
  // solved below by bisection from the documented formula. Tolerances: rest height within 0.1%
  // of that psi (after 1 s of a near-critically damped bounce, omega ~ 35 1/s, what is left is
  // ~1e-5 m/s); speed below 0.1 mm/s; x unchanged to 1e-9 m (the floor pushes exactly along +y).
  const SingleThread single_thread;
  const double dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({Vec2(0.045, 0.095), Vec2(0.055, 0.105)});
  REQUIRE(scene.count(silt::field::Kind::fluid) == 1);
  const double ds = dx / 2;
  scene.add_wall(Vec2(0.0, 0.0), {Vec2(0.1, 0.0)}, Vec2(0.0, 1.0), ds);
  scene.add_wall(Vec2(0.0, 0.0), {Vec2(0.0, 0.2)}, Vec2(1.0, 0.0), ds);
  scene.add_wall(Vec2(0.1, 0.0), {Vec2(0.0, 0.2)}, Vec2(-1.0, 0.0), ds);

  silt::SolverConfig<2> config;
  config.particle_spacing = dx;  // h = 2 dx = 0.02 m
  // Still-water level 0.06 m, h0 = 0.5 m: at rest near the floor eps(z) is about 0.1, which
  // makes the bounce close to critically damped (the approach term adds 20 |u_n| / c0 to eps on
  // the way in only): settled well within 1 s.
  const double still_water_level = 0.06, water_depth = 0.5;
  const silt::boundary::Repulsive floor_walls{ds, still_water_level, water_depth};
  using Solver = silt::Solver<2, silt::boundary::Repulsive>;
  Solver solver(config, scene, silt::eos::Tait{}, floor_walls);

  // Equilibrium: g = A (1 - q) / sqrt(q) * eps(z = psi), q = psi / 2h, eps(z) documented.
  const double hh = solver.smoothing_length();
  const auto weight_balance = [&](double psi) {
    const double q = psi / (2 * hh);
    const double depth = still_water_level - psi;
    const double eps_z = depth <= 0 ? 0.02 : std::min(depth / water_depth + 0.02, 1.0);
    return 0.01 * c0 * c0 / hh * (1 - q) / std::sqrt(q) * eps_z - 9.81;
  };
  double lo = 1e-6, hi = 2 * hh;  // weight_balance(lo) > 0 > weight_balance(hi)
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (weight_balance(mid) > 0 ? lo : hi) = mid;
  }
  const double psi_rest = 0.5 * (lo + hi);

  const auto fluid_index = [&] {
    const auto& kind = solver.particles().get<silt::field::ParticleKind>();
    return static_cast<std::size_t>(std::find(kind.begin(), kind.end(), silt::field::Kind::fluid) -
                                    kind.begin());
  };
  double lowest = 1.0;
  while (solver.time() < 1.0) {
    solver.step();
    const std::size_t i = fluid_index();
    lowest = std::min(lowest, solver.particles().get<silt::field::Position>()[i].y());
  }
  const std::size_t i = fluid_index();
  const Vec2 x = solver.particles().get<silt::field::Position>()[i];
  const Vec2 v = solver.particles().get<silt::field::Velocity>()[i];
  INFO("rest psi " << psi_rest << ", final x " << x.transpose() << ", v " << v.transpose()
                   << ", lowest " << lowest << ", steps " << solver.steps());
  CHECK(lowest > 0.0);
  CHECK(x.y() == Approx(psi_rest).epsilon(1e-3));
  CHECK(v.norm() < 1e-4);
  CHECK(x.x() == Approx(0.05).margin(1e-9));
}

TEST_CASE("A column dropped into a tank of dynamic boundary particles never crosses the floor",
          "[boundary][dynamic][solver]") {
  // 3 x 6 fluid particles (dx = 0.01 m) released 0.1 m above the floor of a tank with 3 layers
  // of dynamic boundary particles (the header asks for layers >= support / dx: 3 at h/dx = 1.5).
  // Impact speed sqrt(2 g 0.1) = 1.4 m/s against c0 = 20 m/s. Over 0.6 s (fall 0.14 s, then
  // splash and settle) every fluid particle must stay inside the tank: y > 0 (the floor face,
  // dx/2 above the top layer) and 0 < x < 0.11.
  const SingleThread single_thread;
  const double dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({Vec2(0.04, 0.1), Vec2(0.07, 0.16)});
  const silt::Box<2, double> inner{Vec2(0.0, 0.0), Vec2(0.11, 0.3)};
  scene.add_tank(inner, 3);
  silt::SolverConfig<2> config;
  config.particle_spacing = dx;
  config.smoothing_ratio = 1.5;
  silt::Solver<2> solver(config, scene);
  REQUIRE(solver.fluid_count() == 18);

  double lowest = 1.0, leftmost = 1.0, rightmost = -1.0;
  while (solver.time() < 0.6) {
    solver.step();
    const auto& x = solver.particles().get<silt::field::Position>();
    const auto& kind = solver.particles().get<silt::field::ParticleKind>();
    for (std::size_t i = 0; i < solver.size(); ++i) {
      if (kind[i] != silt::field::Kind::fluid) continue;
      lowest = std::min(lowest, x[i].y());
      leftmost = std::min(leftmost, x[i].x());
      rightmost = std::max(rightmost, x[i].x());
    }
  }
  INFO("lowest " << lowest << " leftmost " << leftmost << " rightmost " << rightmost << " steps "
                 << solver.steps());
  CHECK(lowest > 0.0);
  CHECK(leftmost > 0.0);
  CHECK(rightmost < 0.11);
  // The column did reach the floor (it is not held up in the air).
  CHECK(lowest < 0.02);
}
