// SPDX-License-Identifier: MIT
/// @file
/// `Solver<Dim, Policies...>`: weakly compressible SPH composed from policies at compile time.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <silt/boundary/dynamic.hpp>
#include <silt/boundary/dynamic_no_slip.hpp>
#include <silt/core/particle_set.hpp>
#include <silt/core/policy.hpp>
#include <silt/core/precision.hpp>
#include <silt/diffusion/none.hpp>
#include <silt/eos/concept.hpp>
#include <silt/eos/tait.hpp>
#include <silt/integrator/predictor_corrector.hpp>
#include <silt/kernel/concept.hpp>
#include <silt/kernel/wendland_c2.hpp>
#include <silt/neighbour/cell_list.hpp>
#include <silt/neighbour/verlet_list.hpp>
#include <silt/phase/water_sediment.hpp>
#include <silt/scene/scene.hpp>
#include <silt/solver/config.hpp>
#include <silt/solver/detail/composition.hpp>
#include <silt/solver/health.hpp>
#include <silt/solver/pair.hpp>
#include <silt/turbulence/none.hpp>
#include <silt/viscosity/artificial.hpp>
#include <silt/viscosity/concept.hpp>
#include <silt/viscous_stage/conjugate_gradient.hpp>
#include <silt/viscous_stage/row_blocks.hpp>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace silt {

/// A weakly compressible SPH solver. Policies come in any order, at most one per family;
/// a family left out takes its default:
///
/// | family            | default                          | alternatives                      |
/// |-------------------|----------------------------------|-----------------------------------|
/// | precision         | Precision<double>                | Precision<float>                  |
/// | kernel            | kernel::WendlandC2               | CubicSpline, QuinticSpline        |
/// | equation_of_state | eos::Tait                        | eos::Linear                       |
/// | viscosity         | viscosity::Artificial            | viscosity::Laminar                |
/// | turbulence        | turbulence::None                 | turbulence::Sps                   |
/// | boundary          | boundary::Dynamic                | boundary::Repulsive               |
/// | density_diffusion | diffusion::None                  | diffusion::DeltaSph               |
/// | integrator        | integrator::PredictorCorrector   | integrator::Symplectic            |
/// | viscous_stage     | viscous_stage::Explicit          | viscous_stage::Implicit           |
///
/// The particle arrays are exactly the core fields plus those the chosen policies declare, and
/// optional passes (the velocity-gradient pass of SPS, the diffusion term) are compiled in only
/// when their policy is named. All particle and pair loops run under OpenMP, and every
/// particle's sums come in a fixed order, so results do not depend on the thread count. The
/// passes find the neighbours in a cell list rebuilt every step. With one pass per force
/// evaluation, the force pass visits each pair once and adds its rates to both particles
/// (symmetric_force_pass); a composition with several passes per evaluation fills a Verlet list
/// from the cells instead (neighbour_list), and each of its passes gathers over every
/// particle's own neighbours in the list.
template <int Dim, class... Policies>
requires SupportedDim<Dim>
class Solver {
  using composition = detail::Composition<Dim, Policies...>;

 public:
  using scalar_type = typename composition::scalar_type;
  using Scalar = scalar_type;
  using Kernel = typename composition::kernel;
  using Eos = typename composition::equation_of_state;
  using Viscosity = typename composition::viscosity;
  using Turbulence = typename composition::turbulence;
  using Boundary = typename composition::boundary;
  using Diffusion = typename composition::density_diffusion;
  using Integrator = typename composition::integrator;
  using Phases = typename composition::phases;
  using EffectivePressure = typename composition::effective_pressure;
  using ViscousStage = typename composition::viscous_stage;
  using Particles = ParticleSet<Dim, Scalar, typename composition::field_list>;
  using VecType = Vec<Dim, Scalar>;
  static constexpr int dimension = Dim;
  /// Whether particles belong to several materials (a phase policy such as WaterSediment).
  static constexpr bool multiphase = composition::multiphase;
  /// Whether the viscous term is solved implicitly (viscous_stage::Implicit).
  static constexpr bool implicit_viscosity = ViscousStage::implicit;

  /// Whether this composition stores particle field Tag.
  template <class Tag>
  static constexpr bool has_field = Particles::template has<Tag>;

  /// Bytes of particle-field storage per particle (the neighbour grid comes on top).
  static constexpr std::size_t field_bytes_per_particle() {
    return Particles::bytes_per_particle();
  }

  /// Builds the solver from the run parameters, a scene and any policy objects whose
  /// parameters differ from the defaults (in any order). Throws std::invalid_argument naming
  /// the parameter when one is out of range.
  template <class... Given>
  Solver(const SolverConfig<Dim>& config, const Scene<Dim>& scene, const Given&... given)
      : config_(config),
        kernel_(checked_smoothing_length(config)),
        cells_(make_grid(config, scene)) {
    (assign(given), ...);
    eos_.validate();
    viscosity_.validate();
    turbulence_.validate();
    boundary_.validate();
    diffusion_.validate();
    integrator_.validate();
    phases_.validate();
    effective_.validate();
    viscous_stage_.validate();
    load(scene);
    rebuild_neighbours();
    check_overlaps();
  }

  /// Whether a failed step() leaves the solver at the state that step started from (the
  /// integrator keeps a copy of it, as PredictorCorrector does).
  static constexpr bool restores_last_good_state = requires(const Integrator& i, Solver& s) {
    i.restore_start(s);
  };

  /// Advances one time step; returns the step taken. Throws SimulationError, naming the
  /// step, time, particle and field, if the state turned non-finite or the step collapsed
  /// below SolverConfig::min_time_step; where restores_last_good_state, the solver is then
  /// back at the state, time and step count the failed step started from.
  Scalar step() {
    rebuild_neighbours();
    const double start_time = time_;
    const std::size_t start_steps = steps_;
    Scalar dt = 0;
    try {
      dt = integrator_.advance(*this);  // an implicit viscous solve may fail inside
      time_ += static_cast<double>(dt);
      ++steps_;
      last_dt_ = dt;
      detail::check_finite_state(particles_, steps_, time_);
      detail::check_inside_domain(particles_, cells_.config().domain, config_.periodic,
                                  config_.open_lower, config_.open_upper, steps_, time_);
      if (!(static_cast<double>(dt) >= config_.min_time_step)) {
        std::ostringstream message;
        message << "time step " << dt << " s at step " << steps_ << ", t = " << time_
                << " s fell below min_time_step = " << config_.min_time_step << " s";
        throw SimulationError(message.str());
      }
    } catch (const SimulationError& error) {
      if constexpr (restores_last_good_state) {
        integrator_.restore_start(*this);
        time_ = start_time;
        steps_ = start_steps;
        update_pressure();  // the frame of the restored state shows its own pressure
        std::ostringstream message;
        message << error.what() << "; the solver is back at step " << steps_ << ", t = " << time_
                << " s";
        throw SimulationError(message.str());
      } else {
        throw;
      }
    }
    if (config_.has_open_faces()) remove_outflow();
    return dt;
  }

  /// Fluid particles removed so far through the open faces of the domain
  /// (SolverConfig::open_lower, open_upper).
  [[nodiscard]] std::size_t removed_count() const { return removed_; }

  /// Sets every particle's density to hydrostatic equilibrium under a free surface at
  /// `surface_elevation` (pressure rho_0 |g| (z_s - z), zero above it), via the equation of state.
  void initialise_hydrostatic(double surface_elevation) {
    static_assert(!multiphase, "initialise_hydrostatic: use initialise_at_rest() with phases");
    auto& x = particles_.template get<field::Position>();
    auto& rho = particles_.template get<field::Density>();
    const double g = config_.gravity.norm();
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const double depth = std::max(0.0, surface_elevation - static_cast<double>(x[i][Dim - 1]));
      const double p = eos_.rest_density() * g * depth;
      rho[i] = eos_.template density<Scalar>(static_cast<Scalar>(p) +
                                             eos_.template pressure<Scalar>(rest_density()));
    }
  }

  /// Sets every fluid particle's density so that its pressure carries the weight of the fluid
  /// above it in its vertical column (columns dx wide; each particle stands for dx of height at
  /// its phase's rest density, the top one for dx/2), and every boundary particle's from its
  /// fluid neighbours extrapolated hydrostatically (Adami et al. 2012). For layered fluids at
  /// rest, such as a sediment bed under water; the particles must sit on the scene lattice.
  void initialise_at_rest();

  /// Replaces the particle state, the time and the step count (restart from a checkpoint, see
  /// io::read_checkpoint). The particles are the scene's, less those an open face has removed:
  /// without open faces the count must not change.
  void restore_state(Particles particles, double time, std::size_t steps) {
    if (particles.size() > scene_count_ ||
        (particles.size() != scene_count_ && !config_.has_open_faces()))
      throw std::invalid_argument(
          "restore_state: the particle count differs from the scene's (fewer only where open "
          "faces removed some)");
    particles_ = std::move(particles);
    time_ = time;
    steps_ = steps;
    const auto& kind = particles_.template get<field::ParticleKind>();
    fluid_count_ =
        static_cast<std::size_t>(std::count(kind.begin(), kind.end(), field::Kind::fluid));
    removed_ = scene_count_ - particles_.size();
    rebuild_neighbours();
  }

  /// Particles in the scene the solver was built from (removed ones included).
  [[nodiscard]] std::size_t scene_count() const { return scene_count_; }

  // --- Integrator interface -------------------------------------------------------------

  /// Computes accelerations and density rates for the current state; returns the stable step.
  Scalar evaluate_rates() {
    refresh_neighbours();
    update_pressure();
    if constexpr (Boundary::no_slip) update_walls();
    if constexpr (gradient_pass) update_velocity_gradient_terms();
    const Scalar dt = force_pass();
    return config_.fixed_time_step > 0 ? static_cast<Scalar>(config_.fixed_time_step) : dt;
  }

  /// Called by the integrator once a stage has set the velocities from the other forces, before
  /// positions move: with viscous_stage::Implicit solves the viscous term over `dt` (see
  /// there); with the default explicit stage does nothing. Throws SimulationError if the solve
  /// does not converge.
  void solve_viscosity(Scalar dt);

  /// Called by the integrator after each stage's update: periodic wrap, boundary density.
  void end_stage() {
    auto& x = particles_.template get<field::Position>();
    auto& rho = particles_.template get<field::Density>();
    const auto& kind = particles_.template get<field::ParticleKind>();
    const auto n = static_cast<std::int64_t>(particles_.size());
    const bool any_periodic =
        std::any_of(config_.periodic.begin(), config_.periodic.end(), [](bool p) { return p; });
    const Scalar rho0 = rest_density();
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      if (any_periodic) x[i] = cells_.wrap(x[i]);
      if constexpr (requires { boundary_.correct_density(rho0, rho0); }) {
        if (kind[i] == field::Kind::boundary) rho[i] = boundary_.correct_density(rho[i], rho0);
      }
    }
  }

  // --- Access ---------------------------------------------------------------------------

  [[nodiscard]] Particles& particles() { return particles_; }
  [[nodiscard]] const Particles& particles() const { return particles_; }
  [[nodiscard]] std::size_t size() const { return particles_.size(); }
  [[nodiscard]] std::size_t fluid_count() const { return fluid_count_; }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] std::size_t steps() const { return steps_; }
  [[nodiscard]] Scalar last_time_step() const { return last_dt_; }
  [[nodiscard]] const SolverConfig<Dim>& config() const { return config_; }
  [[nodiscard]] const Eos& equation_of_state() const {
    static_assert(!multiphase, "equation_of_state(): the phase policy holds one per phase");
    return eos_;
  }
  [[nodiscard]] const Phases& phases() const { return phases_; }
  [[nodiscard]] const EffectivePressure& effective_pressure() const { return effective_; }
  [[nodiscard]] const Viscosity& viscosity() const { return viscosity_; }
  [[nodiscard]] const ViscousStage& viscous_stage() const { return viscous_stage_; }
  /// The implicit viscous solves so far (viscous_stage::Implicit only).
  [[nodiscard]] const auto& viscous_solves() const {
    static_assert(implicit_viscosity, "viscous_solves(): the viscous stage is explicit");
    return viscous_system_.statistics;
  }
  [[nodiscard]] const Boundary& boundary() const { return boundary_; }
  [[nodiscard]] const auto& kernel() const { return kernel_; }
  [[nodiscard]] const auto& neighbour_grid() const { return cells_; }
  [[nodiscard]] Scalar smoothing_length() const { return kernel_.smoothing_length(); }
  /// rho_0 of the fluid (of the water phase, which boundary particles belong to, with phases).
  [[nodiscard]] Scalar rest_density() const { return rest_density(0); }
  /// rho_0 of material `phase`.
  [[nodiscard]] Scalar rest_density(std::uint8_t phase) const {
    return static_cast<Scalar>(eos(phase).rest_density());
  }
  /// Bytes held by the neighbour list (0 where the composition has none).
  [[nodiscard]] std::size_t neighbour_list_bytes() const {
    if constexpr (neighbour_list)
      return neighbours_.memory_bytes();
    else
      return 0;
  }
  /// Bytes held by particle fields, the neighbour grid and the neighbour list, per particle.
  [[nodiscard]] double bytes_per_particle() const {
    return static_cast<double>(field_bytes_per_particle()) +
           static_cast<double>(cells_.memory_bytes() + neighbour_list_bytes() +
                               order_.capacity() * sizeof(Index)) /
               static_cast<double>(std::max<std::size_t>(1, size()));
  }

 private:
  template <class G>
  void assign(const G& given) {
    if constexpr (std::is_same_v<G, Eos>)
      eos_ = given;
    else if constexpr (std::is_same_v<G, Viscosity>)
      viscosity_ = given;
    else if constexpr (std::is_same_v<G, Turbulence>)
      turbulence_ = given;
    else if constexpr (std::is_same_v<G, Boundary>)
      boundary_ = given;
    else if constexpr (std::is_same_v<G, Diffusion>)
      diffusion_ = given;
    else if constexpr (std::is_same_v<G, Integrator>)
      integrator_ = given;
    else if constexpr (std::is_same_v<G, Phases>)
      phases_ = given;
    else if constexpr (std::is_same_v<G, EffectivePressure>)
      effective_ = given;
    else if constexpr (std::is_same_v<G, ViscousStage>)
      viscous_stage_ = given;
    else if constexpr (requires { viscosity_.rheology; } &&
                       std::is_same_v<G, decltype(viscosity_.rheology)>)
      viscosity_.rheology = given;  // a rheology stands for its Rheological viscosity
    else
      static_assert(detail::always_false<G>,
                    "silt::Solver: a constructor argument is not one of this solver's policies");
  }

  /// h, after the config has been validated (so a bad dx is reported as such).
  static Scalar checked_smoothing_length(const SolverConfig<Dim>& config) {
    config.validate();
    return static_cast<Scalar>(config.smoothing_ratio * config.particle_spacing);
  }

  static neighbour::CellList<Dim, Scalar> make_grid(const SolverConfig<Dim>& config,
                                                    const Scene<Dim>& scene) {
    const double support = Kernel::support_in_h * config.smoothing_ratio * config.particle_spacing;
    Box<Dim, double> domain = config.domain;
    if (!((domain.upper - domain.lower).array() > 0).all()) {
      domain = scene.bounds();
      domain.lower.array() -= 2 * support;
      domain.upper.array() += 2 * support;
    }
    typename neighbour::CellList<Dim, Scalar>::Config grid;
    grid.domain = {domain.lower.template cast<Scalar>(), domain.upper.template cast<Scalar>()};
    grid.support_radius = static_cast<Scalar>(support);
    grid.periodic = config.periodic;
    return neighbour::CellList<Dim, Scalar>(grid);
  }

  void load(const Scene<Dim>& scene) {
    if (std::abs(scene.spacing() - config_.particle_spacing) > 1e-9 * config_.particle_spacing)
      throw_invalid("scene spacing", scene.spacing(), "equal to SolverConfig::particle_spacing");
    fluid_count_ = scene.count(field::Kind::fluid);
    scene_count_ = scene.particles().size();
    if (fluid_count_ == 0)
      throw std::invalid_argument("the scene has no fluid particles: add a fluid block");
    const auto& source = scene.particles();
    particles_.resize(source.size());
    const double volume = std::pow(config_.particle_spacing, Dim);
    const auto& domain = cells_.config().domain;
    for (std::size_t i = 0; i < source.size(); ++i) {
      const auto& s = source[i];
      check_phase(s);
      const Scalar rho0 = rest_density(s.phase);
      for (int d = 0; d < Dim; ++d) {
        if (config_.periodic[d] &&
            !(s.position[d] >= domain.lower[d] && s.position[d] < domain.upper[d]))
          throw_invalid("particle position on a periodic axis", s.position[d],
                        "inside [domain.lower, domain.upper)");
        if (!(s.position[d] >= domain.lower[d] && s.position[d] <= domain.upper[d]))
          throw_invalid("scene particle " + std::to_string(i) + " coordinate " + std::to_string(d),
                        s.position[d],
                        "inside SolverConfig::domain [" + std::to_string(domain.lower[d]) + ", " +
                            std::to_string(domain.upper[d]) + "]");
      }
      particles_.template get<field::Id>()[i] = static_cast<std::uint32_t>(i);
      particles_.template get<field::Position>()[i] = s.position.template cast<Scalar>();
      particles_.template get<field::Velocity>()[i] = s.velocity.template cast<Scalar>();
      particles_.template get<field::Density>()[i] = rho0;
      particles_.template get<field::Mass>()[i] = static_cast<Scalar>(rho0 * volume);
      particles_.template get<field::ParticleKind>()[i] = s.kind;
      if constexpr (has_field<field::WallNormal>)
        particles_.template get<field::WallNormal>()[i] = s.normal.template cast<Scalar>();
      if constexpr (multiphase) particles_.template get<field::Phase>()[i] = s.phase;
      if constexpr (implicit_viscosity)
        particles_.template get<field::ViscousAcceleration>()[i].setZero();
    }
  }

  /// Rejects a scene in which a fluid particle sits within dx/4 of another particle (two blocks
  /// filled over each other, say): such pairs blow up at the first step. Boundary particles
  /// may sit closer to each other (repulsive walls are lines at spacing dx/2).
  void check_overlaps() const {
    const auto& x = particles_.template get<field::Position>();
    const auto& kind = particles_.template get<field::ParticleKind>();
    const auto& id = particles_.template get<field::Id>();
    const std::span<const VecType> positions(x.data(), x.size());
    const double limit = 0.25 * config_.particle_spacing;
    for (Index i = 0; i < static_cast<Index>(particles_.size()); ++i) {
      if (kind[i] != field::Kind::fluid) continue;
      for_each_neighbour(i, positions, [&](Index j, const VecType&, Scalar r_sq) {
        if (!(static_cast<double>(r_sq) < limit * limit)) return;
        std::ostringstream message;
        message << "scene particles " << id[i] << " and " << id[j]
                << " overlap: " << std::sqrt(static_cast<double>(r_sq))
                << " m apart, less than dx/4 = " << limit
                << " m (two blocks filled over each other?)";
        throw std::invalid_argument(message.str());
      });
    }
  }

  static void check_phase(const SceneParticle<Dim>& s) {
    if (s.phase == 0) return;
    if (!multiphase)
      throw std::invalid_argument("the scene has particles of phase " + std::to_string(s.phase) +
                                  " but the solver has a single phase: name a phase policy such as "
                                  "silt::phase::WaterSediment");
    if (s.kind != field::Kind::fluid)
      throw std::invalid_argument("boundary particles belong to phase 0 (water); got phase " +
                                  std::to_string(s.phase));
    if (s.phase >= Phases::count)
      throw_invalid("scene particle phase", s.phase,
                    "[0, " + std::to_string(Phases::count - 1) + "]");
  }

  /// The equation of state of material `phase`.
  [[nodiscard]] const auto& eos(std::uint8_t phase) const {
    if constexpr (multiphase)
      return phases_.eos(phase);
    else
      return eos_;
  }

  /// Phase of particle i (0 in a single-phase solver).
  [[nodiscard]] std::uint8_t phase_of(Index i) const {
    if constexpr (multiphase)
      return particles_.template get<field::Phase>()[i];
    else
      return 0;
  }

  /// Removes the fluid particles beyond an open face of the domain (outflow) and counts them.
  void remove_outflow() {
    const auto& x = particles_.template get<field::Position>();
    const auto& kind = particles_.template get<field::ParticleKind>();
    const auto& domain = cells_.config().domain;
    std::vector<unsigned char> keep(particles_.size(), 1);
    bool any = false;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      if (kind[i] != field::Kind::fluid) continue;
      for (int d = 0; d < Dim; ++d) {
        if ((config_.open_lower[d] && x[i][d] < domain.lower[d]) ||
            (config_.open_upper[d] && x[i][d] > domain.upper[d])) {
          keep[i] = 0;
          any = true;
        }
      }
    }
    if (!any) return;
    const std::size_t dropped = particles_.keep_only(keep);
    removed_ += dropped;
    fluid_count_ -= dropped;
  }

  /// Sorts particles by cell (counting sort), carries the persistent fields along and fills
  /// the neighbour list.
  void rebuild_neighbours() {
    const auto& x = particles_.template get<field::Position>();
    cells_.build(std::span<const VecType>(x.data(), x.size()), order_);
    particles_.for_each_field([&](auto tag, auto& column) {
      if constexpr (!decltype(tag)::transient)
        permute(column);
      else
        column.resize(order_.size());
    });
    fill_neighbour_list();
  }

  /// The neighbour list (where the composition has one) from the cells of the last rebuild,
  /// for the positions now.
  void fill_neighbour_list() {
    if constexpr (neighbour_list) {
      const auto& x = particles_.template get<field::Position>();
      neighbours_.fill(cells_, std::span<const VecType>(x.data(), x.size()),
                       static_cast<Scalar>(config_.neighbour_skin) * cells_.support_radius());
    }
  }

  /// Refills the neighbour list if a particle has moved more than half its skin since it was
  /// filled: afterwards every pass sees exactly the neighbours a scan of the cells would give.
  void refresh_neighbours() {
    if constexpr (neighbour_list) {
      const auto& x = particles_.template get<field::Position>();
      if (!neighbours_.valid(std::span<const VecType>(x.data(), x.size()))) fill_neighbour_list();
    }
  }

  /// column[k] = column[order[k]] through a scratch buffer shared by every field type.
  template <class T>
  void permute(std::vector<T>& column) {
    static_assert(std::is_trivially_destructible_v<T> && alignof(T) <= alignof(ScratchBlock));
    const std::size_t n = order_.size();
    scratch_.resize((n * sizeof(T) + sizeof(ScratchBlock) - 1) / sizeof(ScratchBlock));
    T* buffer = std::launder(reinterpret_cast<T*>(scratch_.data()));
    const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < count; ++k) new (buffer + k) T(column[order_[k]]);
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < count; ++k) column[k] = buffer[k];
  }

  /// Pressure from each particle's equation of state; with an effective-pressure model also the
  /// effective pressure P_eff = P_t - P_pw of every sediment particle (P for water and walls).
  void update_pressure() {
    const auto& x = particles_.template get<field::Position>();
    const auto& rho = particles_.template get<field::Density>();
    auto& p = particles_.template get<field::Pressure>();
    auto& p_term = particles_.template get<field::PressureTerm>();
    const auto n = static_cast<std::int64_t>(particles_.size());
#pragma omp parallel for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<Index>(ii);
      p[i] = eos(phase_of(i)).template pressure<Scalar>(rho[i]);
      p_term[i] = p[i] / (rho[i] * rho[i]);
    }
    if constexpr (EffectivePressure::enabled) {
      const auto& kind = particles_.template get<field::ParticleKind>();
      auto& p_eff = particles_.template get<field::EffectivePressure>();
      const auto spacing = static_cast<Scalar>(config_.particle_spacing);
      const auto g = static_cast<Scalar>(config_.gravity.norm());
      effective_.update(std::span<const VecType>(x.data(), x.size()),
                        std::span<const field::Kind>(kind.data(), kind.size()),
                        cells_.config().domain, spacing, phases_);
#pragma omp parallel for schedule(static)
      for (std::int64_t ii = 0; ii < n; ++ii) {
        const auto i = static_cast<Index>(ii);
        p_eff[i] = phase_of(i) == phase::sediment && kind[i] == field::Kind::fluid
                       ? p[i] - effective_.pore_pressure(x[i], rho[i], phases_, g)
                       : p[i];
      }
    }
  }

  /// The pressure driving particle i's rheology.
  [[nodiscard]] Scalar rheology_pressure(Index i) const {
    if constexpr (EffectivePressure::enabled)
      return particles_.template get<field::EffectivePressure>()[i];
    else
      return particles_.template get<field::Pressure>()[i];
  }

  /// Constants of the pairs seen from a particle of material `phase`.
  PairConstants<Dim, Scalar> pair_constants(std::uint8_t phase = 0) const {
    const Scalar h = kernel_.smoothing_length();
    return {h,
            Scalar(0.01) * h * h,
            static_cast<Scalar>(eos(phase).sound_speed()),
            rest_density(phase),
            static_cast<Scalar>(config_.particle_spacing),
            config_.gravity.template cast<Scalar>()};
  }

  /// pair_constants of every phase, indexed by phase.
  std::array<PairConstants<Dim, Scalar>, Phases::count> all_pair_constants() const {
    std::array<PairConstants<Dim, Scalar>, Phases::count> constants{};
    for (int phase = 0; phase < Phases::count; ++phase)
      constants[phase] = pair_constants(static_cast<std::uint8_t>(phase));
    return constants;
  }

  /// Largest eta / rho_0 of the flow, m^2/s (the viscous time-step bound).
  [[nodiscard]] double max_kinematic_viscosity() const {
    if constexpr (multiphase)
      return phases_.max_kinematic_viscosity();
    else
      return viscosity_.max_kinematic_viscosity(eos_.rest_density());
  }

  /// Whether each particle stores its own viscosity (a rheology, or several phases).
  static constexpr bool per_particle_eta = multiphase || per_particle_viscosity_v<Viscosity>;
  /// Whether a single-phase viscosity may hand its rheology the kernel-averaged pressure
  /// (viscosity::Rheological::averaged_pressure).
  static constexpr bool averaged_rheology_pressure =
      !multiphase && requires(const Viscosity& viscosity) {
    { viscosity.averaged_pressure } -> std::convertible_to<bool>;
  };
  /// Whether the velocity-gradient pass runs before the force pass.
  static constexpr bool gradient_pass = Turbulence::enabled || per_particle_eta;

 public:
  /// Passes over the neighbours per force evaluation: the force pass, and the velocity-gradient
  /// pass, the wall pass and the implicit assembly where the composition has them.
  static constexpr int neighbour_passes =
      1 + int{gradient_pass} + int{Boundary::no_slip} + int{implicit_viscosity};
  /// Whether the passes scan a neighbour list (neighbour::VerletList) instead of the cells. Its
  /// fill costs about one scan of the cells and a scan of it about half of one, so it pays from
  /// two passes per evaluation; in 2D with h = 2 dx it holds about 55 entries per particle,
  /// 270-290 bytes with its bookkeeping (bytes_per_particle() counts them).
  static constexpr bool neighbour_list = neighbour_passes > 1;
  /// Whether the force pass visits each pair once and adds its rates to both particles (half
  /// the candidates and kernel evaluations of a pass that gathers each particle's own; the
  /// water dam break steps about 1.35 x faster, docs/throughput.md). Where the passes share a
  /// neighbour list they gather over it instead.
  static constexpr bool symmetric_force_pass = !neighbour_list && !multiphase;

 private:
  /// Calls f(j, r_ij, r_sq) for each neighbour j of particle i (see CellList::for_each_neighbour).
  template <class F>
  SILT_ALWAYS_INLINE void for_each_neighbour(Index i, std::span<const VecType> positions,
                                             F&& f) const {
    if constexpr (neighbour_list)
      neighbours_.for_each_neighbour(i, positions, f);
    else
      cells_.for_each_neighbour(i, positions, f);
  }

  /// The pressure p_j + rho_j g . r_ij of particle j carried hydrostatically to x_i, r_ij =
  /// x_i - x_j (Adami et al. 2012): what the wall extrapolation and the averaged rheology
  /// pressure sum.
  template <class T>
  [[nodiscard]] static T carried_pressure(T p_j, T rho_j, const Vec<Dim, T>& gravity,
                                          const Vec<Dim, T>& r_ij) {
    return p_j + rho_j * gravity.dot(r_ij);
  }

  /// Kernel-weighted sums over the fluid neighbours f of boundary particle j: weight = sum W_jf,
  /// velocity = sum v_f W_jf and, if WithPressure, pressure = sum carried_pressure(f -> j) W_jf
  /// with p_f = pressure(f), rho_f = density(f).
  struct WallSums {
    Scalar weight = 0;
    VecType velocity = VecType::Zero();
    double pressure = 0;
  };
  template <bool WithPressure, class PressureOf, class DensityOf>
  [[nodiscard]] WallSums wall_sums(Index j, PressureOf&& pressure, DensityOf&& density) const;

  /// Velocity of each boundary particle for the viscous terms (no-slip boundary policies) and,
  /// with boundary::Extrapolated, its pressure and density from the fluid (Adami et al. 2012).
  void update_walls();

  /// Velocity particle j shows to the viscous terms of its fluid neighbours.
  [[nodiscard]] const VecType& viscous_velocity(Index j) const {
    if constexpr (Boundary::no_slip) {
      if (particles_.template get<field::ParticleKind>()[j] != field::Kind::fluid)
        return particles_.template get<field::WallVelocity>()[j];
    }
    return particles_.template get<field::Velocity>()[j];
  }

  /// The velocity gradient of each fluid particle, grad u_i = -sum_j (m_j / rho_j) v_ij (x) grad_i
  /// W_ij, handed to the turbulence policy (SPS stress).
  void update_velocity_gradient_terms();

  /// The pair loop: continuity, pressure, viscosity, turbulence, diffusion, walls, gravity.
  /// Returns the stable step.
  Scalar force_pass();

  /// What add_pair_rates sums for one particle.
  struct PairRateSums {
    VecType acc = VecType::Zero();  ///< acceleration, m/s^2 (without gravity)
    Scalar drho = 0;                ///< density rate, kg/m^3/s
    Scalar max_mu = 0;              ///< the largest |mu_ij| = h |v_ij . r_ij| / (r^2 + 0.01 h^2)
  };
  /// Adds the rates particle i gets from neighbour j (not both boundary particles; r_ij and
  /// grad_w = grad_i W_ij seen from i, k the constants of i's phase) to `sums`: the physics of
  /// the force pass, pair by pair.
  SILT_ALWAYS_INLINE void add_pair_rates(Index i, Index j, bool fluid_i, bool fluid_j,
                                         const VecType& r_ij, Scalar r_sq, const VecType& grad_w,
                                         const PairConstants<Dim, Scalar>& k,
                                         PairRateSums& sums) const;

  /// The viscous acceleration of fluid particle i from neighbour j (pair.i, pair.j): the
  /// viscosity policy's pair term, or the phase policy's.
  [[nodiscard]] VecType viscous_pair_acceleration(const Pair<Dim, Scalar>& pair,
                                                  bool fluid_j) const;

  /// Fills viscous_system_ with M + dt K, its diagonal and the right-hand side M v* + dt K_w v_w
  /// for the velocities v* now in the particle arrays (viscous_stage::Implicit).
  void assemble_viscous_system(Scalar dt);

  /// The implicit viscous stage's matrix, right-hand side, CG work vectors and statistics.
  struct ViscousSystem {
    /// M + dt K: diagonal m_i + dt sum_j w_ij (1 for boundary rows), and an entry dt w_ij for
    /// each fluid neighbour j of a fluid particle i (the matrix holds -dt w_ij)
    viscous_stage::RowBlocks<Dim, Scalar> matrix;
    std::vector<VecType> rhs;        ///< m_i v*_i + dt sum_walls w_ij v_w (0 for boundary)
    std::vector<VecType> predicted;  ///< v*, the velocities before the solve
    viscous_stage::CgWorkspace<Dim, Scalar> work;
    struct Statistics {
      std::size_t solves = 0;             ///< CG solves so far
      std::size_t iterations = 0;         ///< their iterations, in all
      int max_iterations = 0;             ///< the most any one took
      viscous_stage::SolveReport last{};  ///< the last solve
    } statistics;
  };
  struct NoViscousSystem {};

  SolverConfig<Dim> config_;
  typename Kernel::template Bound<Dim, Scalar> kernel_;
  [[no_unique_address]] Eos eos_{};
  [[no_unique_address]] Viscosity viscosity_{};
  [[no_unique_address]] Turbulence turbulence_{};
  [[no_unique_address]] Boundary boundary_{};
  [[no_unique_address]] Diffusion diffusion_{};
  [[no_unique_address]] Integrator integrator_{};
  [[no_unique_address]] Phases phases_{};
  [[no_unique_address]] EffectivePressure effective_{};
  [[no_unique_address]] ViscousStage viscous_stage_{};
  [[no_unique_address]] std::conditional_t<implicit_viscosity, ViscousSystem, NoViscousSystem>
      viscous_system_{};
  neighbour::CellList<Dim, Scalar> cells_;
  struct NoNeighbourList {};
  /// Every pass's neighbours, from cells_ (where neighbour_list).
  [[no_unique_address]] std::conditional_t<neighbour_list, neighbour::VerletList<Dim, Scalar>,
                                           NoNeighbourList>
      neighbours_;
  Particles particles_;
  std::vector<Index> order_;
  struct alignas(64) ScratchBlock {
    std::byte bytes[64];
  };
  std::vector<ScratchBlock> scratch_;
  std::size_t fluid_count_ = 0;
  std::size_t scene_count_ = 0;  ///< particles in the scene
  std::size_t removed_ = 0;      ///< fluid particles removed through open faces
  double time_ = 0.0;
  std::size_t steps_ = 0;
  Scalar last_dt_ = 0;
};

}  // namespace silt

#include <silt/solver/detail/force_pass.hpp>
