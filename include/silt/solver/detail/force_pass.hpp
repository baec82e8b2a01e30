// SPDX-License-Identifier: MIT
/// @file
/// The solver's pair loops. Included at the end of solver.hpp; not for direct use.
#pragma once

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <silt/core/strain_rate.hpp>
#include <silt/solver/solver.hpp>
#include <vector>

namespace silt {

template <int Dim, class... Policies>
requires SupportedDim<Dim>
void Solver<Dim, Policies...>::initialise_at_rest() {
  const auto& x = particles_.template get<field::Position>();
  const auto& kind = particles_.template get<field::ParticleKind>();
  auto& rho = particles_.template get<field::Density>();
  const double dx = config_.particle_spacing;
  const double g = config_.gravity.norm();
  const auto column = [&](Index i) {
    std::array<long, Dim - 1> key{};
    for (int d = 0; d + 1 < Dim; ++d) key[d] = std::lround(std::floor(x[i][d] / dx));
    return key;
  };
  std::vector<Index> fluid;
  for (Index i = 0; i < static_cast<Index>(particles_.size()); ++i)
    if (kind[i] == field::Kind::fluid) fluid.push_back(i);
  std::sort(fluid.begin(), fluid.end(), [&](Index a, Index b) {
    const auto ka = column(a), kb = column(b);
    return ka != kb ? ka < kb : x[a][Dim - 1] > x[b][Dim - 1];  // top first in each column
  });
  std::vector<double> gauge(particles_.size(), 0.0);  // pressure above the rest pressure, Pa
  double weight = 0;                                  // of the column above, Pa
  for (std::size_t k = 0; k < fluid.size(); ++k) {
    const Index i = fluid[k];
    if (k == 0 || column(fluid[k - 1]) != column(i)) weight = 0;
    const double layer = static_cast<double>(rest_density(phase_of(i))) * g * dx;
    gauge[i] = weight + 0.5 * layer;
    weight += layer;
  }
  // Boundary particles: the fluid's pressure extrapolated through the wall.
  for (Index j = 0; j < static_cast<Index>(particles_.size()); ++j) {
    if (kind[j] == field::Kind::fluid) continue;
    const WallSums sums = wall_sums<true>(
        j, [&](Index f) { return gauge[f]; },
        [&](Index f) { return static_cast<double>(rest_density(phase_of(f))); });
    gauge[j] = sums.weight > 0 ? std::max(0.0, sums.pressure / sums.weight) : 0.0;
  }
  for (Index i = 0; i < static_cast<Index>(particles_.size()); ++i) {
    const auto& state = eos(phase_of(i));
    const Scalar rest_pressure = state.template pressure<Scalar>(rest_density(phase_of(i)));
    rho[i] = state.template density<Scalar>(static_cast<Scalar>(gauge[i]) + rest_pressure);
  }
}

template <int Dim, class... Policies>
requires SupportedDim<Dim>
template <bool WithPressure, class PressureOf, class DensityOf>
auto Solver<Dim, Policies...>::wall_sums(Index j, PressureOf&& pressure, DensityOf&& density) const
    -> WallSums {
  const auto& x = particles_.template get<field::Position>();
  const auto& v = particles_.template get<field::Velocity>();
  const auto& kind = particles_.template get<field::ParticleKind>();
  const Vec<Dim, double> gravity = config_.gravity;
  WallSums sums;
  for_each_neighbour(j, {x.data(), x.size()}, [&](Index f, const VecType& r_jf, Scalar r_sq) {
    if (kind[f] != field::Kind::fluid) return;
    const Scalar w = kernel_.value(std::sqrt(r_sq));
    sums.weight += w;
    sums.velocity += w * v[f];
    // Adami et al. (2012): p_w = sum_f (p_f + rho_f g . r_wf) W_wf / sum_f W_wf.
    if constexpr (WithPressure)
      sums.pressure +=
          static_cast<double>(w) * carried_pressure(pressure(f), density(f), gravity,
                                                    Vec<Dim, double>(r_jf.template cast<double>()));
  });
  return sums;
}

template <int Dim, class... Policies>
requires SupportedDim<Dim>
void Solver<Dim, Policies...>::update_walls() {
  const auto& v = particles_.template get<field::Velocity>();
  const auto& kind = particles_.template get<field::ParticleKind>();
  auto& wall_v = particles_.template get<field::WallVelocity>();
  auto& rho = particles_.template get<field::Density>();
  auto& p = particles_.template get<field::Pressure>();
  auto& p_term = particles_.template get<field::PressureTerm>();
  const auto n = static_cast<std::int64_t>(particles_.size());
  // Reads only fluid particles' pressure and density, writes only boundary particles'.
#pragma omp parallel for schedule(static)
  for (std::int64_t jj = 0; jj < n; ++jj) {
    const auto j = static_cast<Index>(jj);
    if (kind[j] == field::Kind::fluid) continue;
    const WallSums sums = wall_sums<Boundary::extrapolated_pressure>(
        j, [&](Index f) { return static_cast<double>(p[f]); },
        [&](Index f) { return static_cast<double>(rho[f]); });
    wall_v[j] = sums.weight > 0
                    ? boundary_.wall_velocity(v[j], VecType(sums.velocity / sums.weight))
                    : v[j];
    if constexpr (Boundary::extrapolated_pressure) {
      const auto& state = eos(phase_of(j));
      const Scalar rest = state.template pressure<Scalar>(rest_density(phase_of(j)));
      const Scalar extrapolated =
          sums.weight > 0 ? static_cast<Scalar>(sums.pressure / static_cast<double>(sums.weight))
                          : rest;
      p[j] = std::max(extrapolated, rest);
      rho[j] = state.template density<Scalar>(p[j]);
      p_term[j] = p[j] / (rho[j] * rho[j]);
    }
  }
}

template <int Dim, class... Policies>
requires SupportedDim<Dim>
void Solver<Dim, Policies...>::update_velocity_gradient_terms() {
  const auto& x = particles_.template get<field::Position>();
  const auto& v = particles_.template get<field::Velocity>();
  const auto& rho = particles_.template get<field::Density>();
  const auto& m = particles_.template get<field::Mass>();
  const auto& kind = particles_.template get<field::ParticleKind>();
  const auto& p = particles_.template get<field::Pressure>();
  const std::span<const VecType> positions(x.data(), x.size());
  const auto spacing = static_cast<Scalar>(config_.particle_spacing);
  const VecType gravity = config_.gravity.template cast<Scalar>();
  const auto n = static_cast<std::int64_t>(particles_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<Index>(ii);
    const bool fluid_i = kind[i] == field::Kind::fluid;
    Mat<Dim, Scalar> grad_u = Mat<Dim, Scalar>::Zero();
    Scalar solid_weight = 0, fluid_weight = 0;  // sums of Eq. 18 (Owen), multi-phase only
    // Shepard sums of the pressure the rheology sees (Rheological::averaged_pressure).
    const Scalar self_weight = kernel_.value(Scalar(0)) * m[i] / rho[i];
    Scalar pressure_sum = self_weight * p[i], weight_sum = self_weight;
    if (fluid_i) {
      for_each_neighbour(i, positions, [&](Index j, const VecType& r_ij, Scalar r_sq) {
        if constexpr (!Boundary::in_sph_sums) {
          if (kind[j] != field::Kind::fluid) return;
        }
        const Scalar r = std::sqrt(r_sq);
        const VecType grad_w = kernel_.gradient_factor(r) * r_ij;
        const Scalar volume = m[j] / rho[j];
        grad_u.noalias() -= volume * (v[i] - viscous_velocity(j)) * grad_w.transpose();
        if constexpr (averaged_rheology_pressure) {
          const Scalar w = volume * kernel_.value(r);
          pressure_sum += w * carried_pressure(p[j], rho[j], gravity, r_ij);
          weight_sum += w;
        }
        if constexpr (multiphase) {
          if (kind[j] != field::Kind::fluid) return;
          const Scalar w = kernel_.value(r);
          fluid_weight += w;
          if (phase_of(j) == phase::sediment) solid_weight += w;
        }
      });
    } else if constexpr (stress_form_viscosity_v<Viscosity> && Boundary::in_sph_sums) {
      // A wall particle's stress for the stress-divergence form: the velocity gradient from its
      // fluid neighbours, renormalised (grad u L^-1, L = -sum_j V_j r_ij (x) grad W_ij) because
      // they fill only half of its kernel.
      Mat<Dim, Scalar> moment = Mat<Dim, Scalar>::Zero();
      for_each_neighbour(i, positions, [&](Index j, const VecType& r_ij, Scalar r_sq) {
        if (kind[j] != field::Kind::fluid) return;
        const VecType grad_w = kernel_.gradient_factor(std::sqrt(r_sq)) * r_ij;
        const Scalar volume = m[j] / rho[j];
        grad_u.noalias() -= volume * (viscous_velocity(i) - v[j]) * grad_w.transpose();
        moment.noalias() -= volume * r_ij * grad_w.transpose();
      });
      if (std::abs(moment.determinant()) > Scalar(1e-3)) grad_u = grad_u * moment.inverse();
    }
    if constexpr (Turbulence::enabled)
      particles_.template get<field::SpsStress>()[i] =
          turbulence_.stress_over_density(grad_u, spacing);
    if constexpr (multiphase) {
      auto& strain_rate = particles_.template get<field::StrainRate>()[i];
      auto& concentration = particles_.template get<field::SolidConcentration>()[i];
      strain_rate = strain_rate_magnitude(grad_u);
      concentration = fluid_weight > 0 ? solid_weight / fluid_weight : Scalar(0);
      particles_.template get<field::DynamicViscosity>()[i] =
          fluid_i ? phases_.viscosity(phase_of(i), {strain_rate, rheology_pressure(i), rho[i]},
                                      concentration)
                  : Scalar(0);
    } else if constexpr (per_particle_eta) {
      auto& strain_rate = particles_.template get<field::StrainRate>()[i];
      auto& eta = particles_.template get<field::DynamicViscosity>()[i];
      strain_rate = 0;
      Scalar pressure = rheology_pressure(i);
      if constexpr (averaged_rheology_pressure) {
        if (viscosity_.averaged_pressure) pressure = pressure_sum / weight_sum;
      }
      eta = fluid_i ? viscosity_.particle_viscosity(grad_u, pressure, rho[i], strain_rate)
                    : Scalar(0);
      if constexpr (stress_form_viscosity_v<Viscosity>) {
        Scalar wall_rate = 0;  // a wall particle's stress from its own gradient (see above)
        const Scalar eta_stress = fluid_i ? eta
                                          : viscosity_.particle_viscosity(
                                                grad_u, rheology_pressure(i), rho[i], wall_rate);
        particles_.template get<field::ViscousStress>()[i] = viscosity_.stress(grad_u, eta_stress);
      }
    }
  }
}

template <int Dim, class... Policies>
requires SupportedDim<Dim>
void Solver<Dim, Policies...>::add_pair_rates(Index i, Index j, bool fluid_i, bool fluid_j,
                                              const VecType& r_ij, Scalar r_sq,
                                              const VecType& grad_w,
                                              const PairConstants<Dim, Scalar>& k,
                                              PairRateSums& sums) const {
  const auto& x = particles_.template get<field::Position>();
  const auto& v = particles_.template get<field::Velocity>();
  const auto& rho = particles_.template get<field::Density>();
  const auto& p = particles_.template get<field::Pressure>();
  const auto& p_term = particles_.template get<field::PressureTerm>();
  const auto& m = particles_.template get<field::Mass>();
  const VecType v_ij = v[i] - v[j];
  if constexpr (!Boundary::in_sph_sums) {
    if (!fluid_i) return;  // a repulsive wall particle takes no part
    if (!fluid_j) {        // ... and gives its fluid neighbours a force only
      const Pair<Dim, Scalar> pair{i,    j,    r_ij, r_sq, VecType::Zero(), v_ij, rho[i], rho[j],
                                   p[i], p[j], m[j], k};
      sums.acc += boundary_.acceleration(pair, particles_.template get<field::WallNormal>()[j],
                                         x[i][Dim - 1]);
      return;
    }
  }
  // Continuity: paper Eq. 5; with phases its volume form (phase::WaterSediment).
  if constexpr (multiphase)
    sums.drho += rho[i] * (m[j] / rho[j]) * v_ij.dot(grad_w);
  else
    sums.drho += m[j] * v_ij.dot(grad_w);
  if (!fluid_i) return;  // a dynamic wall particle only integrates density
  const Pair<Dim, Scalar> pair{i,      j,      r_ij, r_sq, grad_w, v[i] - viscous_velocity(j),
                               rho[i], rho[j], p[i], p[j], m[j],   k};
  const std::uint8_t phase_i = phase_of(i);
  const bool same_phase = !fluid_j || phase_of(j) == phase_i;
  Scalar pressure_term;
  if constexpr (multiphase) {
    // Across a density jump Eq. 6's P/rho^2 form is unstable (a bed of rho_sat = 1890 under
    // water churns within 0.3 s); the form of Colagrossi & Landrini (2003) is not.
    pressure_term = (p[i] + p[j]) * pair.inverse_density_product();
    if (!same_phase) pressure_term += phases_.interface_term(p[i], p[j], rho[i], rho[j]);
  } else {
    pressure_term = p_term[i] + p_term[j];  // Eq. 6
  }
  sums.acc -= (m[j] * pressure_term) * grad_w;
  if constexpr (!implicit_viscosity) sums.acc += viscous_pair_acceleration(pair, fluid_j);
  if constexpr (Turbulence::enabled) {
    const auto& tau = particles_.template get<field::SpsStress>();
    sums.acc += turbulence_.acceleration(pair, tau[i], tau[j]);
  }
  if constexpr (Diffusion::enabled) {
    if (fluid_j && same_phase) sums.drho += diffusion_.density_rate(pair);
  }
  sums.max_mu = std::max(
      sums.max_mu, std::abs(k.smoothing_length * v_ij.dot(r_ij) * pair.inverse_distance_sq()));
}

template <int Dim, class... Policies>
requires SupportedDim<Dim>
auto Solver<Dim, Policies...>::force_pass() -> Scalar {
  const auto& x = particles_.template get<field::Position>();
  const auto& kind = particles_.template get<field::ParticleKind>();
  auto& a = particles_.template get<field::Acceleration>();
  auto& drho = particles_.template get<field::DensityRate>();
  const std::span<const VecType> positions(x.data(), x.size());
  const auto phase_constants = all_pair_constants();
  const Scalar h = kernel_.smoothing_length();
  const auto n = static_cast<std::int64_t>(particles_.size());
  const auto is_fluid = [&](Index i) { return kind[i] == field::Kind::fluid; };
  const auto gradient = [&](const VecType& r_ij, Scalar r_sq) SILT_ALWAYS_INLINE_LAMBDA -> VecType {
    return kernel_.gradient_factor(std::sqrt(r_sq)) * r_ij;
  };

  // Time-step bounds of Monaghan & Kos (1999) as in SPHysics (NOTES.md): min over fluid i of
  // sqrt(h / |a_i|) and h / (c_0 + max_j |mu_ij|).
  Scalar min_dt_force = std::numeric_limits<Scalar>::max();
  Scalar min_dt_acoustic = std::numeric_limits<Scalar>::max();
  // Fluid particle i's pair sums in a[i] made its acceleration (gravity added), and min_dt (a
  // thread's copy of min_dt_force) lowered to its force bound.
  const auto add_gravity = [&](Index i, const PairConstants<Dim, Scalar>& k, Scalar& min_dt) {
    a[i] += k.gravity;
    const Scalar acc_norm = a[i].norm();
    if (acc_norm > 0) min_dt = std::min(min_dt, std::sqrt(h / acc_norm));
  };
  if constexpr (symmetric_force_pass) {
    // Each pair once, its rates added to both particles (grad_j W_ji = -grad_i W_ij), slab
    // colour after colour (CellList::slab_colour): every particle's sums come in the same
    // order whatever the thread count.
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      a[i].setZero();
      drho[i] = 0;
    }
    const PairConstants<Dim, Scalar>& k = phase_constants[0];  // one phase
    const auto slabs = static_cast<std::int64_t>(cells_.slab_count());
    Scalar max_mu = 0;
    for (int colour = 0; colour < cells_.slab_colours; ++colour) {
#pragma omp parallel for schedule(dynamic, 1) reduction(max : max_mu)
      for (std::int64_t s = 0; s < slabs; ++s) {
        if (cells_.slab_colour(static_cast<Index>(s)) != colour) continue;
        const Index last = cells_.slab_begin(static_cast<Index>(s + 1));
        for (Index i = cells_.slab_begin(static_cast<Index>(s)); i < last; ++i) {
          const bool fluid_i = is_fluid(i);
          PairRateSums sums_i;
          cells_.for_each_later_neighbour(
              i, positions,
              [&](Index j, const VecType& r_ij, Scalar r_sq) SILT_ALWAYS_INLINE_LAMBDA {
                const bool fluid_j = is_fluid(j);
                if (!fluid_i && !fluid_j) return;  // wall-wall pairs carry no physics
                const VecType grad_w = gradient(r_ij, r_sq);
                PairRateSums sums_j;
                add_pair_rates(i, j, fluid_i, fluid_j, r_ij, r_sq, grad_w, k, sums_i);
                add_pair_rates(j, i, fluid_j, fluid_i, -r_ij, r_sq, -grad_w, k, sums_j);
                a[j] += sums_j.acc;
                drho[j] += sums_j.drho;
                max_mu = std::max(max_mu, sums_j.max_mu);
              });
          a[i] += sums_i.acc;
          drho[i] += sums_i.drho;
          max_mu = std::max(max_mu, sums_i.max_mu);
        }
      }
    }
#pragma omp parallel for schedule(static) reduction(min : min_dt_force)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<Index>(ii);
      if (!is_fluid(i)) {
        a[i].setZero();
        continue;
      }
      add_gravity(i, k, min_dt_force);
    }
    // The min over i of h / (c_0 + max_j |mu_ij|) as one: h / (c_0 + mu) falls with mu.
    min_dt_acoustic = h / (k.sound_speed + max_mu);
  } else {
#pragma omp parallel for schedule(static) reduction(min : min_dt_force, min_dt_acoustic)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<Index>(ii);
      const bool fluid_i = is_fluid(i);
      const PairConstants<Dim, Scalar>& k = phase_constants[phase_of(i)];
      if (!fluid_i && !Boundary::in_sph_sums) {
        a[i].setZero();
        drho[i] = 0;
        continue;
      }
      PairRateSums sums;
      for_each_neighbour(i, positions, [&](Index j, const VecType& r_ij, Scalar r_sq) {
        const bool fluid_j = is_fluid(j);
        if (!fluid_i && !fluid_j) return;  // wall-wall pairs carry no physics
        add_pair_rates(i, j, fluid_i, fluid_j, r_ij, r_sq, gradient(r_ij, r_sq), k, sums);
      });
      drho[i] = sums.drho;
      if (!fluid_i) {
        a[i].setZero();
        continue;
      }
      a[i] = sums.acc;
      add_gravity(i, k, min_dt_force);
      min_dt_acoustic = std::min(min_dt_acoustic, h / (k.sound_speed + sums.max_mu));
    }
  }

  Scalar dt = static_cast<Scalar>(config_.cfl) * std::min(min_dt_force, min_dt_acoustic);
  const double nu_max = implicit_viscosity ? 0.0 : max_kinematic_viscosity();
  if (nu_max > 0)
    dt = std::min(dt, static_cast<Scalar>(0.125 * static_cast<double>(h * h) / nu_max));
  return dt;
}

template <int Dim, class... Policies>
requires SupportedDim<Dim>
auto Solver<Dim, Policies...>::viscous_pair_acceleration(const Pair<Dim, Scalar>& pair,
                                                         bool fluid_j) const -> VecType {
  if constexpr (multiphase) {
    const auto& eta = particles_.template get<field::DynamicViscosity>();
    return phases_.viscous_acceleration(pair, eta[pair.i], fluid_j ? eta[pair.j] : eta[pair.i]);
  } else if constexpr (stress_form_viscosity_v<Viscosity>) {
    const auto& tau = particles_.template get<field::ViscousStress>();
    return viscosity_.acceleration(pair, tau[pair.i], tau[pair.j]);
  } else if constexpr (per_particle_eta) {
    const auto& eta = particles_.template get<field::DynamicViscosity>();
    return viscosity_.acceleration(pair, eta[pair.i], fluid_j ? eta[pair.j] : eta[pair.i]);
  } else {
    return viscosity_.acceleration(pair);
  }
}

}  // namespace silt

#include <silt/solver/detail/viscous_solve.hpp>
