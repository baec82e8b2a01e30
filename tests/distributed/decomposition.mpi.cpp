// SPDX-License-Identifier: MIT
// distributed::Mpi under `mpirun -np N` (ctest runs N = 1, 2, 3). Every process runs each case
// three ways: shared among all processes, alone (MPI_COMM_SELF, the same composition on one
// process) and with the default single-process solver. Checks:
// - every particle's position, velocity and density on N processes equal the one-process run's
//   to the bit: each cell's particles go in id order, so every particle's sums are added in the
//   same order whatever the boxes (distributed/mpi.hpp), and the time step is a minimum;
// - each particle is owned by exactly one process, its mass unchanged (the mass is kept
//   exactly), and particles did cross the boxes' faces (migration was exercised);
// - the one-process run agrees with silt::Solver's default (which keeps each cell's particles in
//   the order they arrive, so its sums differ in order): round-off that grows with the steps,
//   bounded here by a tolerance stated per case (the Darcy case's solve error, submerged_darcy);
// - in a periodic box of water translating at a uniform velocity (no gravity), every particle
//   is where x0 + U t puts it, on whichever process now owns it.
// Exit status 0 when all pass; each check prints PASS/FAIL on rank 0.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <silt/distributed/mpi.hpp>
#include <silt/silt.hpp>
#include <sstream>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "dam_break_3d/dam_break_3d.hpp"
#include "movable_bed_dam_break/movable_bed_dam_break.hpp"
#include "submerged_collapse/submerged_collapse.hpp"
#include "water_dam_break/water_dam_break.hpp"

namespace {

using namespace silt;

int failures = 0;

int rank() { return distributed::rank_of(MPI_COMM_WORLD); }

void report(bool pass, const std::string& what) {
  const int all_pass = distributed::all_reduce(MPI_COMM_WORLD, pass ? 1 : 0, MPI_MIN);
  if (all_pass == 0) ++failures;
  if (rank() == 0) std::printf("%s %s\n", all_pass ? "PASS" : "FAIL", what.c_str());
}

/// Index of each id in `particles`.
template <class Particles>
std::unordered_map<std::uint32_t, std::size_t> by_id(const Particles& particles) {
  std::unordered_map<std::uint32_t, std::size_t> index;
  const auto& id = particles.template get<field::Id>();
  for (std::size_t i = 0; i < id.size(); ++i) index[id[i]] = i;
  return index;
}

/// Owner of each scene particle, -1 where none, summed over the processes (so -1 + ranks' ...):
/// entry k = the rank that owns id k, or a negative or out-of-range value when none or several.
template <class S>
std::vector<int> owners(const S& solver) {
  const auto n = solver.scene_count();
  std::vector<int> owner(n, 0), count(n, 0);
  for (const auto id : solver.particles().template get<field::Id>()) {
    owner[id] = rank();
    count[id] = 1;
  }
  distributed::all_reduce_in_place(MPI_COMM_WORLD, owner, MPI_SUM);
  distributed::all_reduce_in_place(MPI_COMM_WORLD, count, MPI_SUM);
  for (std::size_t k = 0; k < n; ++k)
    if (count[k] != 1) owner[k] = -1;
  return owner;
}

/// Solver S with the MPI decomposition added: an example's composition, distributed.
template <class S>
struct AddMpi;
template <int Dim, class... Policies>
struct AddMpi<silt::Solver<Dim, Policies...>> {
  using type = silt::Solver<Dim, Policies..., distributed::Mpi>;
};
template <class S>
using WithMpi = typename AddMpi<S>::type;

/// Runs `steps` steps of `shared` (on every process), `alone` (this process only) and `plain`
/// (silt::Solver's default decomposition) and checks them as the file's comment says.
template <class Shared, class Plain>
void compare(const std::string& name, Shared& shared, Shared alone, Plain plain, int steps,
             double plain_tolerance, bool must_migrate = true) {
  shared.adopt();  // until now every process held the whole scene
  const std::vector<int> first_owner = owners(shared);
  for (int s = 0; s < steps; ++s) {
    shared.step();
    alone.step();
    plain.step();
  }
  const std::vector<int> owner = owners(shared);
  std::size_t unowned = 0, migrated = 0;
  for (std::size_t k = 0; k < owner.size(); ++k) {
    if (owner[k] < 0) ++unowned;
    if (owner[k] != first_owner[k]) ++migrated;
  }
  report(unowned == 0, name + ": each of " + std::to_string(owner.size()) +
                           " particles owned by one process (" + std::to_string(unowned) +
                           " not; boxes bisected again " +
                           std::to_string(shared.decomposition().rebalances()) + " times)");
  if (must_migrate && distributed::size_of(MPI_COMM_WORLD) > 1)
    report(migrated > 0, name + ": " + std::to_string(migrated) + " particles changed process");

  const auto& p = shared.particles();
  const auto& q = alone.particles();
  const auto index = by_id(q);
  const auto& x = p.template get<field::Position>();
  const auto& v = p.template get<field::Velocity>();
  const auto& rho = p.template get<field::Density>();
  const auto& m = p.template get<field::Mass>();
  const auto& id = p.template get<field::Id>();
  std::size_t differ = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t j = index.at(id[i]);
    if (x[i] != q.template get<field::Position>()[j] ||
        v[i] != q.template get<field::Velocity>()[j] ||
        rho[i] != q.template get<field::Density>()[j] || m[i] != q.template get<field::Mass>()[j])
      ++differ;
  }
  differ = distributed::all_reduce(MPI_COMM_WORLD, static_cast<std::uint64_t>(differ), MPI_SUM);
  report(differ == 0 && shared.time() == alone.time(),
         name + ": after " + std::to_string(steps) +
             " steps (t = " + std::to_string(shared.time()) + " s) " + std::to_string(differ) +
             " particles differ from the one-process run in x, v, rho or m (0 to the bit)");

  const auto plain_index = by_id(plain.particles());
  double worst = 0;
  const auto& xq = q.template get<field::Position>();
  for (std::size_t j = 0; j < q.size(); ++j) {
    const std::size_t k = plain_index.at(q.template get<field::Id>()[j]);
    worst = std::max(worst, (xq[j] - plain.particles().template get<field::Position>()[k]).norm());
  }
  std::ostringstream text;
  text << name << ": one process against the default solver: largest |dx| = " << worst
       << " m (tolerance " << plain_tolerance << " m)";
  report(worst <= plain_tolerance, text.str());
}

void water_dam_break() {
  examples::WaterDamBreak setup;
  setup.dx = 0.05;
  using Shared = WithMpi<examples::WaterDamBreak::Solver>;
  // max_imbalance = 1, checked every step: the boxes are bisected again at almost every step,
  // which must change nothing either.
  auto shared = setup.make_solver<Shared>(distributed::Mpi(MPI_COMM_WORLD, 1.0, 1));
  compare("water dam break (2D, dx = L / 20)", shared,
          setup.make_solver<Shared>(distributed::Mpi(MPI_COMM_SELF)), setup.make_solver(), 400,
          1e-12);
}

/// A water column in a 3D tank, small enough for three solvers per process.
struct Tank3d {
  using Solver = silt::Solver<3, diffusion::DeltaSph>;
  double dx = 0.05;
  template <class S = Solver, class... Extra>
  [[nodiscard]] S make_solver(const Extra&... extra) const {
    Scene<3> scene(dx);
    scene.add_fluid_block({{0, 0, 0}, {0.4, 0.3, 0.4}});
    scene.add_tank({{0, 0, 0}, {1.0, 0.3, 0.6}}, 3);
    SolverConfig<3> config;
    config.particle_spacing = dx;
    config.smoothing_ratio = 1.5;
    eos::Tait tait;
    tait.speed_of_sound = 10 * std::sqrt(2 * 9.81 * 0.4);
    S solver(config, scene, tait, extra...);
    solver.initialise_hydrostatic(0.4);
    return solver;
  }
};

void tank_3d() {
  Tank3d setup;
  using Shared = silt::Solver<3, diffusion::DeltaSph, distributed::Mpi>;
  auto shared = setup.make_solver<Shared>(distributed::Mpi(MPI_COMM_WORLD));
  compare("3D tank (dx = 0.05 m)", shared,
          setup.make_solver<Shared>(distributed::Mpi(MPI_COMM_SELF)), setup.make_solver(), 300,
          1e-12);
}

/// A Bingham column collapsing between extrapolated slip walls: a wall pass, a gradient pass
/// (per-particle viscosity) and the force pass gathering over a Verlet list, each pass after a
/// halo update.
struct BinghamCollapse {
  using Viscosity = viscosity::Rheological<rheology::Bingham>;
  using Solver = silt::Solver<2, Viscosity, boundary::ExtrapolatedSlip>;
  double dx = 0.02;
  template <class S = Solver, class... Extra>
  [[nodiscard]] S make_solver(const Extra&... extra) const {
    Scene<2> scene(dx);
    scene.add_fluid_block({{0, 0}, {0.3, 0.3}});
    scene.add_tank({{0, 0}, {1.0, 0.5}}, 3);
    SolverConfig<2> config;
    config.particle_spacing = dx;
    config.smoothing_ratio = 1.5;
    eos::Tait tait;
    tait.speed_of_sound = 10 * std::sqrt(2 * 9.81 * 0.3);
    rheology::Bingham bingham;
    bingham.yield_stress = 10;
    bingham.plastic_viscosity = 0.05;
    bingham.regularisation_exponent = 100;
    bingham.eta_max = 1.0;
    S solver(config, scene, tait, Viscosity{bingham}, extra...);
    solver.initialise_hydrostatic(0.3);
    return solver;
  }
};

void bingham_collapse() {
  BinghamCollapse setup;
  using Shared =
      silt::Solver<2, BinghamCollapse::Viscosity, boundary::ExtrapolatedSlip, distributed::Mpi>;
  static_assert(Shared::neighbour_list && Shared::gradient_pass);
  auto shared = setup.make_solver<Shared>(distributed::Mpi(MPI_COMM_WORLD));
  compare("Bingham collapse (2D, extrapolated walls, Verlet list)", shared,
          setup.make_solver<Shared>(distributed::Mpi(MPI_COMM_SELF)), setup.make_solver(), 300,
          1e-12);
}

/// compare() on a sediment scene of the movable bed's materials at rest (initialise_at_rest),
/// `stage` the viscous stage's policy object.
template <class Shared, class Plain, class Stage>
void compare_at_rest(const std::string& name, const examples::MovableBedDamBreak& setup,
                     const Scene<2>& scene, const Stage& stage, int steps, double plain_tolerance) {
  const auto make = [&]<class S>(std::type_identity<S>, const auto&... extra) {
    SolverConfig<2> config;
    config.particle_spacing = setup.dx;
    config.smoothing_ratio = setup.smoothing_ratio;
    S solver(config, scene, setup.phases(), stage, extra...);
    solver.initialise_at_rest();
    return solver;
  };
  auto shared = make(std::type_identity<Shared>{}, distributed::Mpi(MPI_COMM_WORLD));
  compare(name, shared, make(std::type_identity<Shared>{}, distributed::Mpi(MPI_COMM_SELF)),
          make(std::type_identity<Plain>{}), steps, plain_tolerance, false);
}

/// The sediment composition of the movable bed with EffectivePressure and Stage, distributed.
template <class EffectivePressure, class Stage>
using SharedBed = WithMpi<examples::MovableBedDamBreak::SolverWith<EffectivePressure, Stage>>;

/// The movable bed of Spinewine (2005), two phases, effective pressure EffectivePressure (the
/// Terzaghi column reaching across processes, or Fourtakas & Rogers per particle), densities
/// at rest column by column, viscous stage Stage.
template <class EffectivePressure, class Stage = viscous_stage::Explicit>
void movable_bed(const std::string& name, int steps, double plain_tolerance = 1e-12) {
  examples::MovableBedDamBreak setup;
  setup.dx = 0.025;
  compare_at_rest<SharedBed<EffectivePressure, Stage>,
                  examples::MovableBedDamBreak::SolverWith<EffectivePressure, Stage>>(
      name, setup, setup.scene(), viscous_stage::settings<Stage>(setup.implicit), steps,
      plain_tolerance);
}

/// The submerged collapse of a loose column (Rondon et al. 2011) with dilatancy and the Darcy
/// excess pore pressure on the Terzaghi column: the Darcy solve's unknowns, CG and line search
/// across processes. The column is 16 cm long in the 24 cm tank, so that the boxes' faces
/// cross the grains. Against the default solver the difference is not round-off: each Newton
/// solve stops within its tolerance, 1e-3 Pa, of the solution, in an iterate that follows the
/// order of the sums. A pressure error dp moves a particle by about dp / (rho dx) t^2 / 2,
/// 1.8e-8 m for dp = 1e-3 Pa, rho = 1825 kg/m^3 and t = 0.016 s: the bound is 2e-8 m
/// (measured 3.8e-9 m; 1.05e-6 m when the Newton cap of 30 left solves unconverged). Without
/// the example's confinement floor (a per-particle bound, nothing to distribute): with it the
/// Newton iterations stop further from the solution, 6.6e-8 m at the 1e-3 Pa tolerance and
/// 1.8e-9 m at 1e-4 Pa, so the bound above does not hold for it.
void submerged_darcy() {
  examples::SubmergedCollapse setup;
  setup.dx = 0.004;
  setup.column_length = 0.16;
  setup.confinement_floor = 0;
  using Model = examples::SubmergedCollapse::Dilatant;
  using Shared = silt::Solver<2, examples::SubmergedCollapse::PhasesWith<rheology::MuJ>, Model,
                              boundary::DynamicNoSlip, diffusion::DeltaSph, viscous_stage::Explicit,
                              distributed::Mpi>;
  auto shared = setup.make_solver<rheology::MuJ, Model, viscous_stage::Explicit, Shared>(
      distributed::Mpi(MPI_COMM_WORLD));
  compare("submerged loose column 16 cm long (Darcy excess pore pressure, dx = 4 mm)", shared,
          setup.make_solver<rheology::MuJ, Model, viscous_stage::Explicit, Shared>(
              distributed::Mpi(MPI_COMM_SELF)),
          setup.make_solver<rheology::MuJ, Model>(), 100, 2e-8, false);
}

/// A sediment bed under water in a tank taller than wide, so that the boxes are cut across
/// the columns: the Terzaghi column's surface must come from the process above.
void tall_bed() {
  examples::MovableBedDamBreak setup;
  setup.dx = 0.025;
  Scene<2> scene(setup.dx);
  scene.add_fluid_block({{0, 0}, {0.2, 0.5}}, phase::sediment);
  scene.add_fluid_block({{0, 0.5}, {0.2, 1.0}}, phase::water);
  scene.add_tank({{0, 0}, {0.2, 1.2}}, setup.wall_layers());
  using EffectivePressure = effective_pressure::TerzaghiColumn;
  using Stage = viscous_stage::Explicit;
  compare_at_rest<SharedBed<EffectivePressure, Stage>,
                  examples::MovableBedDamBreak::SolverWith<EffectivePressure, Stage>>(
      "sediment under water in a tall tank (Terzaghi column across processes)", setup, scene,
      Stage{}, 200, 1e-12);
}

/// Water filling a periodic box, every particle at one velocity U, no gravity: the pressure
/// is uniform and the velocity differences are zero, so every pair term cancels and each
/// particle moves to x0 + U t (the periodic image), whichever process it has moved to.
struct Translation {
  using Solver = silt::Solver<2, diffusion::DeltaSph>;
  double dx = 0.02;
  Vec<2, double> velocity{2.0, 1.0};
  template <class S = Solver, class... Extra>
  [[nodiscard]] S make_solver(const Extra&... extra) const {
    Scene<2> scene(dx);
    scene.add_fluid_block({{0, 0}, {1.0, 0.5}}, velocity);
    SolverConfig<2> config;
    config.particle_spacing = dx;
    config.domain = {{0, 0}, {1.0, 0.5}};
    config.periodic = {true, true};
    config.gravity.setZero();
    eos::Tait tait;
    tait.speed_of_sound = 20;
    return S(config, scene, tait, extra...);
  }
};

void translation() {
  Translation setup;
  using Shared = silt::Solver<2, diffusion::DeltaSph, distributed::Mpi>;
  auto shared = setup.make_solver<Shared>(distributed::Mpi(MPI_COMM_WORLD));
  const auto start = setup.make_solver();
  compare("periodic translation (2D)", shared,
          setup.make_solver<Shared>(distributed::Mpi(MPI_COMM_SELF)), setup.make_solver(), 375,
          1e-12);
  const auto index = by_id(start.particles());
  const auto& x = shared.particles().get<field::Position>();
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto k = index.at(shared.particles().get<field::Id>()[i]);
    const Vec<2, double> expected =
        start.particles().get<field::Position>()[k] + setup.velocity * shared.time();
    worst = std::max(worst, shared.neighbour_grid().displacement(x[i], expected).norm());
  }
  worst = distributed::all_reduce(MPI_COMM_WORLD, worst, MPI_MAX);
  std::ostringstream text;
  text << "periodic translation (2D): at t = " << shared.time() << " s every particle within "
       << worst << " m of x0 + U t (tolerance 1e-12 m: round-off in pair terms that cancel)";
  report(worst <= 1e-12, text.str());
}

}  // namespace

int main(int argc, char** argv) {
  distributed::Session session(argc, argv);
  try {
    water_dam_break();
    tank_3d();
    bingham_collapse();
    movable_bed<effective_pressure::TerzaghiColumn>("movable bed (Terzaghi column, dx = 0.025 m)",
                                                    300);
    movable_bed<effective_pressure::FourtakasRogers>(
        "movable bed (Fourtakas & Rogers, dx = 0.025 m)", 100);
    tall_bed();
    submerged_darcy();
    // The implicit viscous solve: conjugate gradient with sums per cell and halo updates of
    // its vectors. The default solver sums in other blocks, so its solves differ in round-off
    // (4e-16 m after 100 steps, measured).
    movable_bed<effective_pressure::TerzaghiColumn, viscous_stage::Implicit>(
        "movable bed (Terzaghi column, implicit viscosity, dx = 0.025 m)", 100, 1e-12);
    translation();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "rank %d: %s\n", rank(), error.what());
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  return failures == 0 ? 0 : 1;
}
