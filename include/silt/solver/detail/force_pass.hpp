// SPDX-License-Identifier: MIT
/// @file
/// The force pass: every policy's pair terms summed into accelerations and density rates.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <silt/core/detail/always_inline.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/pair.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <silt/integrator/time_step.hpp>
#include <silt/solver/detail/lane_pass.hpp>
#include <span>
#include <type_traits>

namespace silt::detail {

/// What PairRates::add sums for one particle.
template <int Dim, class Scalar>
struct PairRateSums {
  Vec<Dim, Scalar> acc = Vec<Dim, Scalar>::Zero();  ///< acceleration, m/s^2 (without gravity)
  Scalar drho = 0;                                  ///< density rate, kg/m^3/s
  Scalar max_mu = 0;  ///< the largest time_step::pair_mu of the particle's pairs
};

/// The pair terms of one force evaluation, in the order they are summed: the wall force where
/// walls are outside the SPH sums, continuity (materials), pressure (materials), viscosity
/// (materials, unless the viscous stage is implicit and solves the pair), turbulence, density
/// diffusion (within one material), and the pair's |mu_ij| for the time step.
template <class System>
struct PairRates {
  using Scalar = typename System::scalar_type;
  using VecType = typename System::VecType;
  static constexpr int dim = System::dimension;

  /// Adds the rates particle i gets from neighbour j (not both boundary particles; r_ij and
  /// grad_w = grad_i W_ij seen from i, k the constants of i's material) to `sums`.
  SILT_ALWAYS_INLINE static void add(const System& system, Index i, Index j, bool fluid_i,
                                     bool fluid_j, const VecType& r_ij, Scalar r_sq,
                                     const VecType& grad_w, const PairConstants<dim, Scalar>& k,
                                     PairRateSums<dim, Scalar>& sums) {
    const auto& particles = system.particles();
    const auto& materials = system.materials();
    const auto& boundary = system.boundary();
    const auto& v = particles.template get<field::Velocity>();
    const auto& rho = particles.template get<field::Density>();
    const auto& p = particles.template get<field::Pressure>();
    const auto& m = particles.template get<field::Mass>();
    const VecType v_ij = v[i] - v[j];
    if constexpr (!System::Boundary::in_sph_sums) {
      if (!fluid_i) return;  // a wall particle outside the sums takes no part
      if (!fluid_j) {        // ... and gives its fluid neighbours a force only
        const Pair<dim, Scalar> pair{i,    j,    r_ij, r_sq, VecType::Zero(), v_ij, rho[i], rho[j],
                                     p[i], p[j], m[j], k};
        sums.acc += boundary.wall_force(pair, particles);
        return;
      }
    }
    sums.drho += materials.continuity(m[j], rho[i], rho[j], v_ij, grad_w);
    if (!fluid_i) return;  // a wall particle in the sums only integrates density
    const Pair<dim, Scalar> pair{
        i,      j,      r_ij, r_sq, grad_w, v[i] - boundary.viscous_velocity(j, fluid_j, particles),
        rho[i], rho[j], p[i], p[j], m[j],   k};
    sums.acc -= materials.pressure_acceleration(pair, fluid_j, particles);
    if constexpr (!System::implicit_viscosity) {
      sums.acc += materials.viscous_acceleration(pair, fluid_j, particles);
    } else {
      if (system.viscous_stage().explicit_pair(system, i, j, fluid_j))
        sums.acc += materials.viscous_acceleration(pair, fluid_j, particles);
    }
    if constexpr (System::Turbulence::enabled)
      sums.acc += system.turbulence().pair_acceleration(pair, particles);
    if constexpr (System::Diffusion::enabled) {
      if (fluid_j && materials.same_material(pair, particles))
        sums.drho += system.diffusion().density_rate(pair);
    }
    sums.max_mu = std::max(sums.max_mu, time_step::pair_mu(k.smoothing_length, v_ij, r_ij,
                                                           pair.inverse_distance_sq()));
  }
};

/// The symmetric pair sums of force_pass, in scalars: each pair is visited once, over the
/// cells, and its rates added to both particles (grad_j W_ji = -grad_i W_ij), each side with the
/// constants of its own material. Sets every particle's acceleration (without gravity) and
/// density rate; returns the largest |mu_ij| of each material's particles.
template <class System>
std::array<typename System::scalar_type, System::Materials::count> symmetric_pair_sums(
    System& system) {
  using Scalar = typename System::scalar_type;
  using VecType = typename System::VecType;
  using Sums = PairRateSums<System::dimension, Scalar>;
  auto& particles = system.particles();
  const auto& x = particles.template get<field::Position>();
  const auto& kind = particles.template get<field::ParticleKind>();
  auto& a = particles.template get<field::Acceleration>();
  auto& drho = particles.template get<field::DensityRate>();
  const auto& kernel = system.kernel();
  const auto& materials = system.materials();
  const std::span<const VecType> positions(x.data(), x.size());
  const auto constants = system.pair_constants();
  using Rates = PairRates<System>;
  const auto n = static_cast<std::int64_t>(particles.size());
  const auto is_fluid = [&](Index i) { return kind[i] == field::Kind::fluid; };
  const auto gradient = [&](const VecType& r_ij, Scalar r_sq) SILT_ALWAYS_INLINE_LAMBDA -> VecType {
    return kernel.gradient_factor(std::sqrt(r_sq)) * r_ij;
  };

  parallel::for_each(n, [&](std::int64_t i) {
    a[i].setZero();
    drho[i] = 0;
  });
  // The largest |mu_ij| of each material's particles: the bound of material p is
  // h / (c_p + its largest |mu_ij|).
  using MaxMu = std::array<Scalar, System::Materials::count>;
  return system.neighbours().template for_each_pair<MaxMu>(
      positions,
      [&](MaxMu& local_max_mu, Index i, auto&& later) SILT_ALWAYS_INLINE_LAMBDA {
        const bool fluid_i = is_fluid(i);
        const std::uint8_t phase_i = materials.phase_of(i, particles);
        Sums sums_i;
        later([&](Index j, const VecType& r_ij, Scalar r_sq) SILT_ALWAYS_INLINE_LAMBDA {
          const bool fluid_j = is_fluid(j);
          if (!fluid_i && !fluid_j) return;  // wall-wall pairs carry no physics
          const std::uint8_t phase_j = materials.phase_of(j, particles);
          const VecType grad_w = gradient(r_ij, r_sq);
          Sums sums_j;
          Rates::add(system, i, j, fluid_i, fluid_j, r_ij, r_sq, grad_w, constants[phase_i],
                     sums_i);
          Rates::add(system, j, i, fluid_j, fluid_i, -r_ij, r_sq, -grad_w, constants[phase_j],
                     sums_j);
          a[j] += sums_j.acc;
          drho[j] += sums_j.drho;
          local_max_mu[phase_j] = std::max(local_max_mu[phase_j], sums_j.max_mu);
        });
        a[i] += sums_i.acc;
        drho[i] += sums_i.drho;
        local_max_mu[phase_i] = std::max(local_max_mu[phase_i], sums_i.max_mu);
      },
      [](MaxMu left, const MaxMu& right) {
        for (std::size_t phase = 0; phase < left.size(); ++phase)
          left[phase] = std::max(left[phase], right[phase]);
        return left;
      });
}

/// The lanes the force pass runs in where the composition has a lane form: the target's widest
/// vector of Scalar, if it holds at least 4 (AVX and wider; with SSE2's 2 doubles the lane pass
/// is slower than the symmetric one, docs/throughput.md); void for the symmetric pass.
template <class Scalar>
struct ForceLanes {
  using type = void;
};
#if defined(SILT_LANES)
template <class Scalar>
requires(lanes::width<lanes::Native<Scalar>> >= 4) struct ForceLanes<Scalar> {
  using type = lanes::Native<Scalar>;
};
#endif
template <class Scalar>
using force_lanes_t = typename ForceLanes<Scalar>::type;

/// Sets every particle's acceleration (gravity included; zero for boundary particles) and
/// density rate from the pair terms, and returns the stable step of Monaghan & Kos (1999):
/// CFL min over fluid i of sqrt(h / |a_i|) and h / (c_0 + max_j |mu_ij|), capped by the
/// explicit viscous bound (with an implicit stage, of the pairs it leaves explicit). The pair
/// sums are lane_pair_sums in `Lanes` (lane_pass.hpp, `lanes_of` its workspace) where the
/// composition has a lane form for them (lane_force_pass_v) and the grid no periodic axis,
/// symmetric_pair_sums otherwise; `Lanes` = void for the symmetric pass always.
template <class Lanes, class System>
typename System::scalar_type force_pass(
    System& system, LaneFields<System::dimension, typename System::scalar_type>& lanes_of) {
  using Scalar = typename System::scalar_type;
  auto& particles = system.particles();
  const auto& kind = particles.template get<field::ParticleKind>();
  auto& a = particles.template get<field::Acceleration>();
  const auto& materials = system.materials();
  const auto constants = system.pair_constants();
  const Scalar h = system.kernel().smoothing_length();
  const auto n = static_cast<std::int64_t>(particles.size());
  const auto is_fluid = [&](Index i) { return kind[i] == field::Kind::fluid; };
  std::array<Scalar, System::Materials::count> max_mu{};
  bool summed = false;
#if defined(SILT_LANES)
  if constexpr (!std::is_void_v<Lanes>) {
    if constexpr (lane_force_pass_v<System, Lanes>) {
      const auto& periodic = system.neighbour_grid().config().periodic;
      if (std::none_of(periodic.begin(), periodic.end(), [](bool p) { return p; })) {
        max_mu[0] = lane_pair_sums<Lanes>(system, lanes_of);
        summed = true;
      }
    }
  }
#endif
  if (!summed) max_mu = symmetric_pair_sums(system);
  static_cast<void>(lanes_of);
  // Gravity added; a fluid particle's force bound (not a halo copy's, whose sums lack the
  // neighbours beyond the halo).
  const Scalar min_dt_force = parallel::reduce(
      n, std::numeric_limits<Scalar>::max(),
      [&](std::int64_t ii, Scalar& min_dt) {
        const auto i = static_cast<Index>(ii);
        if (!is_fluid(i)) {
          a[i].setZero();
          return;
        }
        a[i] += constants[materials.phase_of(i, particles)].gravity;
        const Scalar acc_norm = a[i].norm();
        if (acc_norm > 0 && system.owns(i))
          min_dt = std::min(min_dt, time_step::force_bound(h, acc_norm));
      },
      [](Scalar left, Scalar right) { return std::min(left, right); });
  Scalar min_dt_acoustic = std::numeric_limits<Scalar>::max();
  for (std::size_t phase = 0; phase < max_mu.size(); ++phase)
    min_dt_acoustic = std::min(
        min_dt_acoustic, time_step::acoustic_bound(h, constants[phase].sound_speed, max_mu[phase]));

  Scalar dt = static_cast<Scalar>(system.config().cfl) * std::min(min_dt_force, min_dt_acoustic);
  // The explicit viscous bound: of every pair, or of those an implicit stage leaves explicit.
  double nu_max = 0;
  if constexpr (System::implicit_viscosity)
    nu_max = system.viscous_stage().explicit_kinematic_viscosity(system);
  else
    nu_max = materials.max_kinematic_viscosity();
  if (nu_max > 0) dt = std::min(dt, time_step::viscous_bound(h, nu_max));
  return dt;
}

}  // namespace silt::detail
