// SPDX-License-Identifier: MIT
// Viscosity kernels, single-threaded. BM_RheologyViscosity: apparent viscosity eta of N = 1e5
// particle states (|gamma_dot| log-uniform in [1e-6, 1e3] 1/s, p uniform in [0, 2000] Pa, fixed
// seed), written to an array; items = particles. BM_PairViscousTerm: the Morris viscous pair
// term of N = 1e5 prebuilt Pair<2, double> (jittered pairs inside the Wendland C2 support,
// dx = 0.01 m, h = 2 dx) written to an array; items = pairs. The per-pair eta_i and eta_j of the
// rheological term are stored beside the pairs, so both terms read contiguous data.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <silt/core/pair.hpp>
#include <silt/kernel/wendland_c2.hpp>
#include <silt/rheology/bingham.hpp>
#include <silt/rheology/mu_i.hpp>
#include <silt/rheology/newtonian.hpp>
#include <silt/viscosity/concept.hpp>
#include <silt/viscosity/laminar.hpp>
#include <silt/viscosity/rheological.hpp>
#include <vector>

namespace {

using silt::rheology::Bingham;
using silt::rheology::MuI;
using silt::rheology::Newtonian;
using silt::viscosity::Laminar;
template <class Rheology>
using Rheological = silt::viscosity::Rheological<Rheology>;

constexpr std::size_t state_count = 100000;
constexpr std::size_t pair_count = 100000;

double tan_degrees(double degrees) { return std::tan(degrees * std::numbers::pi / 180.0); }

/// Water at 20 C.
Newtonian make_rheology(Newtonian) { return {1.0e-3}; }

/// An illustrative mud (no paper values): tau_y = 10 Pa, mu_p = 0.1 Pa s, m = 1000 s, eta_max
/// as for mu(I).
Bingham make_rheology(Bingham) { return {10.0, 0.1, 1000.0, 1.0e3}; }

/// Glass beads of the granular dam break (NOTES.md, Lajeunesse et al. 2005).
MuI make_rheology(MuI) {
  MuI r;
  r.mu_s = tan_degrees(20.9);
  r.mu_2 = tan_degrees(32.76);
  r.inertial_number_scale = 0.279;
  r.grain_diameter = 1.15e-3;
  r.grain_density = 2500.0;
  r.regularisation_rate = 1.0e-6;
  r.eta_max = 1.0e3;
  return r;
}

/// n seeded states: |gamma_dot| = 10^U(-6, 3) 1/s, p = U(0, 2000) Pa, rho = 1000 kg/m^3.
template <class Scalar>
std::vector<silt::rheology::State<Scalar>> make_states(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> log_rate(-6.0, 3.0), pressure(0.0, 2000.0);
  std::vector<silt::rheology::State<Scalar>> states(n);
  for (auto& s : states) {
    s.strain_rate = static_cast<Scalar>(std::pow(10.0, log_rate(rng)));
    s.pressure = static_cast<Scalar>(pressure(rng));
    s.density = Scalar(1000);
  }
  return states;
}

template <class Rheology, class Scalar>
void BM_RheologyViscosity(benchmark::State& state) {
  const Rheology rheology = make_rheology(Rheology{});
  rheology.validate();
  const auto states = make_states<Scalar>(state_count, 12345);
  std::vector<Scalar> eta(state_count);
  for (auto _ : state) {
    for (std::size_t k = 0; k < state_count; ++k)
      eta[k] = rheology.template viscosity<Scalar>(states[k]);
    benchmark::DoNotOptimize(eta.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(state_count));
}

using Pair2 = silt::Pair<2, double>;
using Vec2 = silt::Vec<2, double>;

/// n pairs between particles of spacing dx, |r_ij| uniform in [0.1 dx, 2h) at a random angle,
/// grad_i W_ij from Wendland C2, |v_ij| components in [-1, 1] m/s, rho in [990, 1010] kg/m^3.
std::vector<Pair2> make_pairs(std::size_t n, const silt::PairConstants<2, double>& constants,
                              std::uint32_t seed) {
  const silt::kernel::WendlandC2::Bound<2, double> kernel(constants.smoothing_length);
  const double dx = constants.particle_spacing;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(0.1 * dx, kernel.support_radius());
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
  std::uniform_real_distribution<double> speed(-1.0, 1.0), density(990.0, 1010.0);
  std::uniform_int_distribution<silt::Index> index(0, static_cast<silt::Index>(n - 1));
  std::vector<Pair2> pairs;
  pairs.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = radius(rng), theta = angle(rng);
    const Vec2 r_ij(r * std::cos(theta), r * std::sin(theta));
    const Vec2 v_ij(speed(rng), speed(rng));
    const double rho_i = density(rng), rho_j = density(rng);
    pairs.push_back(Pair2{index(rng), index(rng), r_ij, r * r, kernel.gradient_factor(r) * r_ij,
                          v_ij, rho_i, rho_j, 0.0, 0.0, constants.rest_density * dx * dx,
                          constants});
  }
  return pairs;
}

template <class Viscosity>
void BM_PairViscousTerm(benchmark::State& state) {
  const double dx = 0.01, h = 2 * dx;
  const silt::PairConstants<2, double> constants{h, 0.01 * h * h, 20.0, 1000.0, dx, {0.0, -9.81}};
  const auto pairs = make_pairs(pair_count, constants, 2024);
  Viscosity viscosity{};
  std::vector<double> eta_i, eta_j;
  if constexpr (silt::per_particle_viscosity_v<Viscosity>) {
    viscosity.rheology = make_rheology(decltype(viscosity.rheology){});
    // eta of two independent seeded state sets, as the solver's per-particle pass gives them.
    for (const auto& s : make_states<double>(pair_count, 7))
      eta_i.push_back(viscosity.rheology.template viscosity<double>(s));
    for (const auto& s : make_states<double>(pair_count, 8))
      eta_j.push_back(viscosity.rheology.template viscosity<double>(s));
  }
  viscosity.validate();
  std::vector<Vec2> acceleration(pair_count);
  for (auto _ : state) {
    for (std::size_t k = 0; k < pair_count; ++k) {
      if constexpr (silt::per_particle_viscosity_v<Viscosity>)
        acceleration[k] = viscosity.acceleration(pairs[k], eta_i[k], eta_j[k]);
      else
        acceleration[k] = viscosity.acceleration(pairs[k]);
    }
    benchmark::DoNotOptimize(acceleration.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pair_count));
}

}  // namespace

BENCHMARK_TEMPLATE(BM_RheologyViscosity, Newtonian, double)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RheologyViscosity, Newtonian, float)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RheologyViscosity, Bingham, double)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RheologyViscosity, Bingham, float)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RheologyViscosity, MuI, double)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RheologyViscosity, MuI, float)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_PairViscousTerm, Laminar)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_PairViscousTerm, Rheological<MuI>)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
