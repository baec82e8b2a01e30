// SPDX-License-Identifier: MIT
/// @file
/// Tutorial 02: a policy of your own, with a particle field the integrator advances for you.
///
/// The policy below is a passive dye: each particle carries a concentration C, the particles
/// carry it with the flow, and it diffuses between neighbours with diffusivity kappa,
///   D C_i / Dt = kappa sum_j m_j (rho_i + rho_j) / (rho_i rho_j) (C_i - C_j)
///                (r_ij . grad_i W_ij) / r_ij^2,
/// the SPH diffusion term of Tartakovsky & Meakin (2005, J. Comput. Phys. 207) for a uniform
/// diffusivity (for equal densities, Brookshaw's 1985 Laplacian). With grad_i W_ij = F(r) r_ij,
/// (r_ij . grad_i W_ij) / r_ij^2 is the kernel's gradient factor F(r), finite at r = 0, so the
/// term needs no regulariser (with silt's 0.01 h^2 of the other pair terms it would decay 1.4%
/// too slowly at any resolution: tests/examples/write_a_policy.test.cpp). Its pair weight is
/// symmetric, so sum_i m_i C_i is kept to round-off; walls let no dye through (only fluid
/// neighbours count).
///
/// Nothing in silt's solver or integrators changes for it: the policy states its fields, which
/// of them the integrator advances from which rate, and a rates() hook that the solver calls
/// after every force pass.
#pragma once

#include <cmath>
#include <cstdint>
#include <silt/silt.hpp>
#include <span>

namespace tutorial {

// Step 1: name the particle fields. A field tag gives the element type, a name for the frames
// and checkpoints, whether ParaView frames show it, and whether it is transient (recomputed at
// every force evaluation, so that the neighbour sort need not carry it and checkpoints skip it).
struct DyeConcentration {
  template <int Dim, class Scalar>
  using type = Scalar;
  static constexpr const char* name = "dye_concentration";
  static constexpr bool output = true;
  static constexpr bool transient = false;  // state: carried, checkpointed, hashed
};
struct DyeRate {
  template <int Dim, class Scalar>
  using type = Scalar;
  static constexpr const char* name = "dye_rate";
  static constexpr bool output = false;
  static constexpr bool transient = true;  // D C / Dt, set by rates() at every evaluation
};

// Step 2: the policy. It belongs to the transport family (scalars the flow carries), lists its
// fields, says that DyeConcentration is integrated from DyeRate, and gives the hooks.
struct Dye {
  using family = silt::family::transport;
  using fields = silt::detail::TypeList<DyeConcentration, DyeRate>;
  using integrated = silt::detail::TypeList<silt::Integrated<DyeConcentration, DyeRate>>;
  static constexpr bool neighbour_pass = true;  // rates() below visits the neighbours

  double diffusivity = 1e-3;  ///< kappa, m^2/s

  /// Called after every force pass: D C_i / Dt of every particle (0 for boundary particles).
  template <class System>
  void rates(System& system) const {
    using Scalar = typename System::scalar_type;
    using VecType = typename System::VecType;
    auto& particles = system.particles();
    const auto& x = particles.template get<silt::field::Position>();
    const auto& rho = particles.template get<silt::field::Density>();
    const auto& m = particles.template get<silt::field::Mass>();
    const auto& kind = particles.template get<silt::field::ParticleKind>();
    const auto& c = particles.template get<DyeConcentration>();
    auto& rate = particles.template get<DyeRate>();
    const auto& kernel = system.kernel();
    const auto kappa = static_cast<Scalar>(diffusivity);
    const std::span<const VecType> positions(x.data(), x.size());
    const auto n = static_cast<std::int64_t>(particles.size());
    silt::parallel::for_each(n, [&](std::int64_t ii) {
      const auto i = static_cast<silt::Index>(ii);
      rate[i] = 0;
      if (kind[i] != silt::field::Kind::fluid) return;
      Scalar sum = 0;
      system.neighbours().for_each_neighbour(
          i, positions, [&](silt::Index j, const VecType& /*r_ij*/, Scalar r_sq) {
            if (kind[j] != silt::field::Kind::fluid) return;  // no dye through walls
            sum += m[j] * (rho[i] + rho[j]) / (rho[i] * rho[j]) * (c[i] - c[j]) *
                   kernel.gradient_factor(std::sqrt(r_sq));
          });
      rate[i] = kappa * sum;
    });
  }

  /// Explicit diffusion is stable for dt <= 0.125 h^2 / kappa (the bound silt's explicit
  /// viscosity obeys too): the solver takes the smallest of every policy's bound.
  template <class System>
  [[nodiscard]] double time_step_bound(const System& system) const {
    const double h = system.smoothing_length();
    return diffusivity > 0 ? 0.125 * h * h / diffusivity : 1e300;
  }

  void validate() const { silt::require_non_negative("Dye.diffusivity", diffusivity); }
};

/// The dye sum_i m_i C_i over the fluid particles, kg (of dye at unit concentration).
template <class Solver>
[[nodiscard]] double dye_mass(const Solver& solver) {
  const auto& p = solver.particles();
  double total = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.template get<silt::field::ParticleKind>()[i] == silt::field::Kind::fluid)
      total += static_cast<double>(p.template get<silt::field::Mass>()[i]) *
               static_cast<double>(p.template get<DyeConcentration>()[i]);
  return total;
}

}  // namespace tutorial
