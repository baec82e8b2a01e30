// SPDX-License-Identifier: MIT
// Solver<Dim, Policies...> composition: defaults, order independence, the particle fields each
// policy adds (and their cost in bytes), constructor validation, and the promise that results
// do not depend on the thread count (bit-for-bit identical positions).
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <silt/core/parallel.hpp>
#include <silt/silt.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "support/errors.hpp"

namespace {

using silt::field::SpsStress;
using silt::field::WallNormal;
using silt::field::WallVelocity;

using silt::test::invalid_argument_message;

// Bytes per particle of the core fields every solver stores, from each tag's element type:
// the solver's core (silt/solver/detail/composition.hpp) and phase::Single's PressureTerm. It
// is spelled out so that adding a per-particle field is a visible change here, as memory per
// particle is a tracked number.
template <int Dim, class S, class... Tags>
constexpr std::size_t tag_bytes() {
  return (0 + ... + sizeof(typename Tags::template type<Dim, S>));
}
template <int Dim, class S>
constexpr std::size_t core_bytes() {
  using namespace silt::field;
  return tag_bytes<Dim, S, Id, Position, Velocity, Density, Pressure, PressureTerm, Mass,
                   ParticleKind, Acceleration, DensityRate>();
}
// PredictorCorrector keeps the start of the step: positions and the integrated fields.
template <int Dim, class S>
constexpr std::size_t predictor_corrector_bytes() {
  using namespace silt::field;
  return tag_bytes<Dim, S, Start<Position>, Start<Velocity>, Start<Density>>();
}

template <int Dim>
silt::SolverConfig<Dim> config_for(double dx) {
  silt::SolverConfig<Dim> config;
  config.particle_spacing = dx;
  return config;
}

// A small dam break: a 10 x 10 water column (dx = 0.01 m) in the corner of a 0.3 x 0.2 m tank
// of 4 boundary layers (support 2h = 4 dx), or of repulsive walls at dx/2.
template <class Solver>
silt::Scene<2> dam_break_scene(double dx) {
  using P = silt::Vec<2, double>;
  silt::Scene<2> scene(dx);
  if constexpr (Solver::multiphase) {  // sediment under the water, so both phases interact
    scene.add_fluid_block({P(0.0, 0.0), P(0.1, 0.05)}, silt::phase::sediment);
    scene.add_fluid_block({P(0.0, 0.05), P(0.1, 0.1)}, silt::phase::water);
  } else {
    scene.add_fluid_block({P(0.0, 0.0), P(0.1, 0.1)});
  }
  if constexpr (std::is_same_v<typename Solver::Boundary, silt::boundary::Repulsive>) {
    scene.add_wall(P(0.0, 0.0), {P(0.3, 0.0)}, P(0.0, 1.0), dx / 2);
    scene.add_wall(P(0.0, 0.0), {P(0.0, 0.2)}, P(1.0, 0.0), dx / 2);
    scene.add_wall(P(0.3, 0.0), {P(0.0, 0.2)}, P(-1.0, 0.0), dx / 2);
  } else {
    scene.add_tank({P(0.0, 0.0), P(0.3, 0.2)}, 4);
  }
  return scene;
}

// Positions ordered by particle Id after `steps` steps.
template <class Solver>
std::vector<typename Solver::VecType> positions_by_id(int steps, double neighbour_skin) {
  const double dx = 0.01;
  const auto scene = dam_break_scene<Solver>(dx);
  auto config = config_for<2>(dx);
  config.neighbour_skin = neighbour_skin;
  auto make = [&] {
    if constexpr (std::is_same_v<typename Solver::Boundary, silt::boundary::Repulsive>) {
      return Solver(config, scene, silt::boundary::Repulsive{dx / 2, 0.1, 0.1});
    } else if constexpr (Solver::multiphase) {
      typename Solver::Phases phases;
      phases.sediment_rheology = silt::rheology::materials::spinewine_sand(50);
      return Solver(config, scene, phases);
    } else {
      return Solver(config, scene);
    }
  };
  Solver solver = make();
  for (int s = 0; s < steps; ++s) solver.step();
  using VecType = typename Solver::VecType;
  const auto& x = solver.particles().template get<silt::field::Position>();
  const auto& id = solver.particles().template get<silt::field::Id>();
  std::vector<VecType> by_id(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) by_id[id[i]] = x[i];
  return by_id;
}

// The same as raw bytes.
template <class Solver>
std::vector<unsigned char> dam_break_positions(int steps, double neighbour_skin = 0.1) {
  const auto by_id = positions_by_id<Solver>(steps, neighbour_skin);
  std::vector<unsigned char> bytes(by_id.size() * sizeof(by_id[0]));
  std::memcpy(bytes.data(), by_id.data(), bytes.size());
  return bytes;
}

template <class Solver>
void check_thread_independence() {
  const int previous = silt::parallel::thread_count();
  // Five steps are ten force evaluations: a race or a thread-order-dependent sum would change
  // low bits in the first one.
  constexpr int steps = 5;
  silt::parallel::set_thread_count(1);
  const auto one = dam_break_positions<Solver>(steps);
  silt::parallel::set_thread_count(2);
  silt::parallel::set_benching(false);  // both threads on every loop, even on a loaded machine
  REQUIRE(silt::parallel::thread_count() == 2);
  const auto two = dam_break_positions<Solver>(steps);
  silt::parallel::set_benching(true);
  silt::parallel::set_thread_count(previous);
  REQUIRE(one.size() == two.size());
  // The promise is exact reproducibility, so the comparison is bitwise, not approximate.
  CHECK(std::memcmp(one.data(), two.data(), one.size()) == 0);
}

/// The neighbour list's skin is a speed knob only. Without a list it is inert: a skin of 0,
/// the default and a wide one give bit-identical runs. With one, the skin sets how often the
/// particles are sorted again (Neighbours::sort_if_moved: at every step with a skin of 0), and
/// so the order of the sums: the runs agree to `round_off` (m) in every position. 150 steps,
/// so that the column is moving and pairs cross the support between sorts (from rest on the
/// lattice, the pairs at the support's edge carry W = 0 exactly, and a list that missed them
/// would pass).
template <class Solver>
void check_skin_independence(double round_off = 0) {
  constexpr int steps = 150;
  const auto reference = positions_by_id<Solver>(steps, 0.1);
  for (const double skin : {0.0, 1.0}) {
    const auto other = positions_by_id<Solver>(steps, skin);
    INFO("neighbour_skin = " << skin);
    REQUIRE(other.size() == reference.size());
    double largest = 0;
    for (std::size_t k = 0; k < other.size(); ++k)
      largest = std::max(largest, double((other[k] - reference[k]).norm()));
    INFO("largest difference " << largest << " m");
    if (round_off == 0)
      CHECK(std::memcmp(other.data(), reference.data(), other.size() * sizeof(other[0])) == 0);
    else
      CHECK(largest <= round_off);
  }
}

}  // namespace

TEST_CASE("Default policies", "[solver][composition]") {
  using S = silt::Solver<2>;
  STATIC_REQUIRE(std::is_same_v<S::Kernel, silt::kernel::WendlandC2>);
  STATIC_REQUIRE(std::is_same_v<S::Eos, silt::eos::Tait>);
  STATIC_REQUIRE(std::is_same_v<S::Viscosity, silt::viscosity::Artificial>);
  STATIC_REQUIRE(std::is_same_v<S::Turbulence, silt::turbulence::None>);
  STATIC_REQUIRE(std::is_same_v<S::Boundary, silt::boundary::Dynamic>);
  STATIC_REQUIRE(std::is_same_v<S::Diffusion, silt::diffusion::None>);
  STATIC_REQUIRE(std::is_same_v<S::Integrator, silt::integrator::PredictorCorrector>);
  STATIC_REQUIRE(std::is_same_v<S::Scalar, double>);
  STATIC_REQUIRE(std::is_same_v<S::scalar_type, double>);
  STATIC_REQUIRE(S::dimension == 2);
  STATIC_REQUIRE(silt::Solver<3>::dimension == 3);
  // A runtime check that the defaults' parameters are the documented ones.
  const auto dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({silt::Vec<2, double>(0, 0), silt::Vec<2, double>(0.02, 0.02)});
  const S solver(config_for<2>(dx), scene);
  REQUIRE(solver.size() == 4);
  CHECK(solver.equation_of_state().gamma == Approx(7.0));
  CHECK(solver.viscosity().alpha == Approx(0.01));
  CHECK(solver.smoothing_length() == Approx(0.02).epsilon(1e-15));
}

TEST_CASE("Policies given in any order compose the same solver", "[solver][composition]") {
  using namespace silt;
  using A = Solver<3, viscosity::Laminar, Precision<float>, integrator::Symplectic, turbulence::Sps,
                   kernel::CubicSpline>;
  using B = Solver<3, kernel::CubicSpline, turbulence::Sps, integrator::Symplectic,
                   Precision<float>, viscosity::Laminar>;
  using C = Solver<3, integrator::Symplectic, viscosity::Laminar, kernel::CubicSpline,
                   Precision<float>, turbulence::Sps, eos::Tait, boundary::Dynamic>;
  STATIC_REQUIRE(std::is_same_v<A::Kernel, B::Kernel>);
  STATIC_REQUIRE(std::is_same_v<A::Kernel, kernel::CubicSpline>);
  STATIC_REQUIRE(std::is_same_v<A::Eos, B::Eos>);
  STATIC_REQUIRE(std::is_same_v<A::Viscosity, viscosity::Laminar>);
  STATIC_REQUIRE(std::is_same_v<A::Viscosity, B::Viscosity>);
  STATIC_REQUIRE(std::is_same_v<A::Turbulence, B::Turbulence>);
  STATIC_REQUIRE(std::is_same_v<A::Boundary, B::Boundary>);
  STATIC_REQUIRE(std::is_same_v<A::Diffusion, B::Diffusion>);
  STATIC_REQUIRE(std::is_same_v<A::Integrator, integrator::Symplectic>);
  STATIC_REQUIRE(std::is_same_v<A::Integrator, B::Integrator>);
  STATIC_REQUIRE(std::is_same_v<A::Scalar, float>);
  STATIC_REQUIRE(std::is_same_v<A::Scalar, B::Scalar>);
  // The particle storage (field list, in a fixed family order) is the same type.
  STATIC_REQUIRE(std::is_same_v<A::Particles, B::Particles>);
  // Naming a default explicitly changes nothing.
  STATIC_REQUIRE(std::is_same_v<A::Particles, C::Particles>);
  STATIC_REQUIRE(std::is_same_v<C::Eos, eos::Tait>);
  CHECK(A::field_bytes_per_particle() == B::field_bytes_per_particle());
}

TEST_CASE("Particle fields follow the chosen policies", "[solver][composition]") {
  using namespace silt;
  using Plain = Solver<2>;
  using WithSps = Solver<2, turbulence::Sps>;
  using WithRepulsive = Solver<2, boundary::Repulsive>;
  using WithSymplectic = Solver<2, integrator::Symplectic>;
  using WithNoSlip = Solver<2, boundary::DynamicNoSlip>;
  STATIC_REQUIRE_FALSE(Plain::has_field<SpsStress>);
  STATIC_REQUIRE(WithSps::has_field<SpsStress>);
  STATIC_REQUIRE_FALSE(Plain::has_field<WallNormal>);
  STATIC_REQUIRE(WithRepulsive::has_field<WallNormal>);
  STATIC_REQUIRE_FALSE(Plain::has_field<WallVelocity>);
  STATIC_REQUIRE(WithNoSlip::has_field<WallVelocity>);
  using silt::field::Start;
  STATIC_REQUIRE(Plain::has_field<Start<field::Position>>);
  STATIC_REQUIRE_FALSE(WithSymplectic::has_field<Start<field::Position>>);
  STATIC_REQUIRE(WithSymplectic::has_field<Start<field::Velocity>>);
  STATIC_REQUIRE(WithSymplectic::has_field<Start<field::Density>>);
  // Diffusion and laminar viscosity need no field of their own.
  STATIC_REQUIRE(std::is_same_v<Solver<2, diffusion::DeltaSph, viscosity::Laminar>::Particles,
                                Plain::Particles>);
  CHECK(Plain::field_bytes_per_particle() ==
        core_bytes<2, double>() + predictor_corrector_bytes<2, double>());
}

TEST_CASE("Field bytes per particle are the sum of the field sizes", "[solver][composition]") {
  using namespace silt;
  // Element sizes (x86-64 and AArch64, Eigen 3.4: fixed-size vectors are unpadded): Id 4,
  // Kind 1, Scalar 8 (double) / 4 (float), Vec2 16 / 8, Vec3 24 / 12, Mat2 32 / 16, Mat3 72 / 36.
  // 2D double: core 4 + 3*16 + 5*8 + 1 = 93, predictor-corrector 2*16 + 8 = 40: 133 bytes;
  // with SPS 133 + 32 = 165; 2D float 4 + 3*8 + 5*4 + 1 + 2*8 + 4 = 69; 3D double 173.
  constexpr std::size_t plain_2d = core_bytes<2, double>() + predictor_corrector_bytes<2, double>();
  STATIC_REQUIRE(Solver<2>::field_bytes_per_particle() == plain_2d);
  // SPS adds exactly one Dim x Dim tensor.
  STATIC_REQUIRE(Solver<2, turbulence::Sps>::field_bytes_per_particle() ==
                 plain_2d + sizeof(Mat<2, double>));
  STATIC_REQUIRE(Solver<3, turbulence::Sps>::field_bytes_per_particle() ==
                 Solver<3>::field_bytes_per_particle() + sizeof(Mat<3, double>));
  STATIC_REQUIRE(Solver<2, turbulence::Sps, Precision<float>>::field_bytes_per_particle() ==
                 Solver<2, Precision<float>>::field_bytes_per_particle() + sizeof(Mat<2, float>));
  // Repulsive walls add a normal; symplectic drops the position copy.
  STATIC_REQUIRE(Solver<2, boundary::Repulsive>::field_bytes_per_particle() ==
                 plain_2d + sizeof(Vec<2, double>));
  STATIC_REQUIRE(Solver<2, integrator::Symplectic>::field_bytes_per_particle() ==
                 plain_2d - sizeof(Vec<2, double>));
  // Float: every Scalar-valued field halves; Id (4 bytes) and Kind (1 byte) do not.
  constexpr std::size_t fixed = sizeof(std::uint32_t) + sizeof(field::Kind);
  constexpr std::size_t plain_2d_float =
      core_bytes<2, float>() + predictor_corrector_bytes<2, float>();
  STATIC_REQUIRE(Solver<2, Precision<float>>::field_bytes_per_particle() == plain_2d_float);
  STATIC_REQUIRE(plain_2d - fixed == 2 * (plain_2d_float - fixed));
  STATIC_REQUIRE(Solver<3>::field_bytes_per_particle() - fixed ==
                 2 * (Solver<3, Precision<float>>::field_bytes_per_particle() - fixed));
  // Memory per particle stays within the storage of the fields (no hidden per-particle state).
  STATIC_REQUIRE(Solver<2>::field_bytes_per_particle() ==
                 Solver<2>::Particles::bytes_per_particle());
}

TEST_CASE("Sediment policies add their fields only when named", "[solver][composition]") {
  using namespace silt;
  using Water = Solver<2, diffusion::DeltaSph>;
  using Dry = Solver<2, viscosity::Rheological<rheology::MuI>>;
  using Saturated = Solver<2, phase::WaterSediment<rheology::MuI>,
                           effective_pressure::TerzaghiColumn, diffusion::DeltaSph>;
  // A water scene's solver is the core solver: no phase, rheology or effective-pressure state.
  STATIC_REQUIRE_FALSE(Water::multiphase);
  STATIC_REQUIRE_FALSE(Water::has_field<field::Phase>);
  STATIC_REQUIRE_FALSE(Water::has_field<field::EffectivePressure>);
  STATIC_REQUIRE_FALSE(Water::has_field<field::DynamicViscosity>);
  STATIC_REQUIRE(std::is_same_v<Water::Particles, Solver<2>::Particles>);
  // Dry granular flow: one phase, a viscosity and strain rate per particle, no pore pressure.
  STATIC_REQUIRE_FALSE(Dry::multiphase);
  STATIC_REQUIRE(Dry::field_bytes_per_particle() ==
                 Water::field_bytes_per_particle() + 2 * sizeof(double));
  STATIC_REQUIRE_FALSE(Dry::has_field<field::EffectivePressure>);
  // Water and sediment: phase (1 byte), strain rate, viscosity, concentration and P_eff, less
  // the p / rho^2 of one material's pressure term (Eq. 6), which two phases do not use.
  STATIC_REQUIRE(Saturated::multiphase);
  STATIC_REQUIRE_FALSE(Saturated::has_field<field::PressureTerm>);
  STATIC_REQUIRE(Saturated::field_bytes_per_particle() ==
                 Water::field_bytes_per_particle() + 1 + 3 * sizeof(double));
}

TEST_CASE("A single-phase solver rejects a scene with sediment particles",
          "[solver][composition][validate]") {
  using namespace silt;
  Scene<2> scene(0.1);
  scene.add_fluid_block({{0, 0}, {1, 1}}, phase::sediment);
  scene.add_tank({{0, 0}, {1, 1}}, 4);
  SolverConfig<2> config;
  config.particle_spacing = 0.1;
  CHECK_THROWS_WITH((Solver<2>(config, scene)), Catch::Contains("single phase"));
  CHECK_NOTHROW(Solver<2, phase::WaterSediment<rheology::Newtonian>>(config, scene));
}

TEST_CASE("Solver constructor rejects overlapping and out-of-domain particles",
          "[solver][composition][validate]") {
  using namespace silt;
  SolverConfig<2> config;
  config.particle_spacing = 0.1;
  Scene<2> twice(0.1);
  twice.add_fluid_block({{0, 0}, {1, 1}});
  twice.add_fluid_block({{0.5, 0}, {1, 1}});  // fills half the first block again
  twice.add_tank({{0, 0}, {1, 1}}, 4);
  CHECK_THROWS_WITH((Solver<2>(config, twice)), Catch::Contains("overlap"));
  Scene<2> once(0.1);
  once.add_fluid_block({{0, 0}, {1, 1}});
  once.add_tank({{0, 0}, {1, 1}}, 4);
  CHECK_NOTHROW(Solver<2>(config, once));
  config.domain = {{-0.5, -0.5}, {0.8, 1.5}};  // cuts off the right of the tank
  CHECK_THROWS_WITH((Solver<2>(config, once)), Catch::Contains("inside SolverConfig::domain"));
}

TEST_CASE("Solver constructor rejects bad parameters", "[solver][composition][validate]") {
  using P = silt::Vec<2, double>;
  const double dx = 0.01;
  silt::Scene<2> scene(dx);
  scene.add_fluid_block({P(0, 0), P(0.05, 0.05)});
  scene.add_tank({P(0, 0), P(0.05, 0.05)}, 4);
  using S = silt::Solver<2>;
  CHECK_NOTHROW(S(config_for<2>(dx), scene));

  auto config = config_for<2>(dx);
  config.cfl = 1.5;
  CHECK_THAT(invalid_argument_message([&] { S(config, scene); }), Catch::Contains("cfl"));
  config.cfl = 0.0;
  CHECK_THAT(invalid_argument_message([&] { S(config, scene); }), Catch::Contains("cfl"));
  config = config_for<2>(dx);
  for (const double skin : {-0.1, 1.5}) {
    config.neighbour_skin = skin;
    CHECK_THAT(invalid_argument_message([&] { S(config, scene); }),
               Catch::Contains("neighbour_skin"));
  }

  silt::Scene<2> other_spacing(0.005);
  other_spacing.add_fluid_block({P(0, 0), P(0.05, 0.05)});
  CHECK_THAT(invalid_argument_message([&] { S(config_for<2>(dx), other_spacing); }),
             Catch::Contains("spacing"));

  silt::Scene<2> walls_only(dx);
  walls_only.add_tank({P(0, 0), P(0.05, 0.05)}, 4);
  CHECK_THAT(invalid_argument_message([&] { S(config_for<2>(dx), walls_only); }),
             Catch::Contains("fluid"));
  silt::Scene<2> empty(dx);
  CHECK_THROWS_AS(S(config_for<2>(dx), empty), std::invalid_argument);

  // A policy object with bad parameters is validated too.
  silt::eos::Tait bad_tait;
  bad_tait.gamma = 0.5;
  CHECK_THAT(invalid_argument_message([&] { S(config_for<2>(dx), scene, bad_tait); }),
             Catch::Contains("Tait.gamma"));
}

// Fails at the time of writing: the kernel member is built from smoothing_ratio * dx before the
// configuration is validated, so the error is the kernel's "smoothing_length must be finite
// and > 0" instead of one naming particle_spacing (see the report for the fix).
TEST_CASE("Solver constructor names particle_spacing when it is not positive",
          "[solver][composition][validate]") {
  using P = silt::Vec<2, double>;
  silt::Scene<2> scene(0.01);
  scene.add_fluid_block({P(0, 0), P(0.05, 0.05)});
  for (double dx : {0.0, -0.01}) {
    INFO("particle_spacing " << dx);
    CHECK_THROWS_AS(silt::Solver<2>(config_for<2>(dx), scene), std::invalid_argument);
    // The constructor promises an error "naming the parameter".
    CHECK_THAT(invalid_argument_message([&] { silt::Solver<2>(config_for<2>(dx), scene); }),
               Catch::Contains("particle_spacing"));
  }
  // Same for a smoothing ratio of zero (h = 0): the message should name smoothing_ratio.
  auto config = config_for<2>(0.01);
  config.smoothing_ratio = 0.0;
  CHECK_THAT(invalid_argument_message([&] { silt::Solver<2>(config, scene); }),
             Catch::Contains("smoothing_ratio"));
}

TEST_CASE("Results do not depend on the thread count with default policies",
          "[solver][composition][parallel]") {
  check_thread_independence<silt::Solver<2>>();
}

TEST_CASE("Results do not depend on the thread count with SPS delta-SPH laminar symplectic float",
          "[solver][composition][parallel]") {
  check_thread_independence<
      silt::Solver<2, silt::turbulence::Sps, silt::diffusion::DeltaSph, silt::viscosity::Laminar,
                   silt::integrator::Symplectic, silt::Precision<float>>>();
}

TEST_CASE("Results do not depend on the thread count with repulsive walls",
          "[solver][composition][parallel]") {
  check_thread_independence<silt::Solver<2, silt::boundary::Repulsive>>();
}

TEST_CASE("Results do not depend on the thread count with water and sediment",
          "[solver][composition][parallel][sediment]") {
  check_thread_independence<
      silt::Solver<2, silt::phase::WaterSediment<silt::rheology::MuI>,
                   silt::effective_pressure::TerzaghiColumn, silt::diffusion::DeltaSph>>();
}

// The implicit viscous stage end to end: the matrix assembly and the CG, whose sums run over
// fixed blocks of 256 particles (tests/linear/conjugate_gradient checks those sums
// directly: solved to its tolerance, CG's result here is insensitive to their last bits).
TEST_CASE("Results do not depend on the thread count with implicit viscosity",
          "[solver][composition][parallel][viscous_stage]") {
  check_thread_independence<
      silt::Solver<2, silt::phase::WaterSediment<silt::rheology::MuI>,
                   silt::effective_pressure::TerzaghiColumn, silt::viscous_stage::Implicit>>();
  check_thread_independence<silt::Solver<2, silt::viscosity::Laminar, silt::viscous_stage::Implicit,
                                         silt::Precision<float>>>();
}

TEST_CASE("Results depend on the neighbour list's skin only in their rounding",
          "[solver][composition]") {
  using Sediment = silt::Solver<2, silt::phase::WaterSediment<silt::rheology::MuI>,
                                silt::effective_pressure::TerzaghiColumn, silt::diffusion::DeltaSph,
                                silt::boundary::DynamicNoSlip, silt::viscous_stage::Implicit>;
  static_assert(Sediment::neighbour_list && Sediment::neighbour_passes == 4);
  check_skin_independence<Sediment>(1e-12);
  using Sps = silt::Solver<2, silt::turbulence::Sps, silt::viscosity::Laminar,
                           silt::boundary::DynamicNoSlip>;
  static_assert(Sps::neighbour_list && Sps::neighbour_passes == 3);
  check_skin_independence<Sps>(1e-12);
  // One pass besides the force pass, or none: no list, and the knob is inert.
  using SpsAlone = silt::Solver<2, silt::turbulence::Sps, silt::viscosity::Laminar>;
  static_assert(!SpsAlone::neighbour_list && SpsAlone::neighbour_passes == 2);
  check_skin_independence<SpsAlone>();
  static_assert(!silt::Solver<2>::neighbour_list);
  check_skin_independence<silt::Solver<2>>();
}
