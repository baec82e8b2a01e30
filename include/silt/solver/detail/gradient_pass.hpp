// SPDX-License-Identifier: MIT
/// @file
/// The gradient pass: each particle's velocity gradient, and the sums policies add to it.
#pragma once

#include <cmath>
#include <cstdint>
#include <silt/core/fields.hpp>
#include <silt/core/gradient_term.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <span>

namespace silt::detail {

/// For every fluid particle i (and, where the materials ask for wall_gradient and boundary
/// particles are in the SPH sums, every boundary particle from its fluid neighbours):
///   grad u_i = -sum_j V_j (v~_i - v~_j) (x) grad_i W_ij,
/// v~ the velocity a particle shows to the viscous terms (Boundary::viscous_velocity), beside
/// the materials' own neighbour sums (start_gradient, add_gradient per GradientTerm); then
/// correct_gradient, the turbulence policy's finish_gradient and the materials'.
template <class System>
void gradient_pass(System& system) {
  using Scalar = typename System::scalar_type;
  using VecType = typename System::VecType;
  using Materials = typename System::Materials;
  using Boundary = typename System::Boundary;
  constexpr int dim = System::dimension;
  constexpr bool wall_gradient = Materials::wall_gradient && Boundary::in_sph_sums;
  auto& particles = system.particles();
  const auto& x = particles.template get<field::Position>();
  const auto& rho = particles.template get<field::Density>();
  const auto& m = particles.template get<field::Mass>();
  const auto& kind = particles.template get<field::ParticleKind>();
  const auto& kernel = system.kernel();
  const auto& neighbours = system.neighbours();
  const auto& boundary = system.boundary();
  const auto& materials = system.materials();
  const auto& turbulence = system.turbulence();
  const std::span<const VecType> positions(x.data(), x.size());
  const auto spacing = static_cast<Scalar>(system.config().particle_spacing);
  const VecType gravity = system.config().gravity.template cast<Scalar>();
  const auto n = static_cast<std::int64_t>(particles.size());
  const auto particle_gradient = [&](std::int64_t ii, int) {
    const auto i = static_cast<Index>(ii);
    const bool fluid_i = kind[i] == field::Kind::fluid;
    Mat<dim, Scalar> grad_u = Mat<dim, Scalar>::Zero();
    [[maybe_unused]] auto sums = [&] {
      if constexpr (Materials::gradient_pass)
        return materials.template start_gradient<dim, Scalar>(i, particles, kernel);
      else
        return 0;
    }();
    if (fluid_i || wall_gradient) {
      const VecType& shown_i = boundary.viscous_velocity(i, fluid_i, particles);
      neighbours.for_each_neighbour(i, positions, [&](Index j, const VecType& r_ij, Scalar r_sq) {
        const bool fluid_j = kind[j] == field::Kind::fluid;
        if (!fluid_j && (!fluid_i || !Boundary::in_sph_sums)) return;
        const Scalar r = std::sqrt(r_sq);
        const VecType grad_w = kernel.gradient_factor(r) * r_ij;
        const Scalar volume = m[j] / rho[j];
        grad_u.noalias() -= volume * (shown_i - boundary.viscous_velocity(j, fluid_j, particles)) *
                            grad_w.transpose();
        if constexpr (Materials::gradient_pass)
          materials.add_gradient(
              sums,
              GradientTerm<dim, Scalar, std::decay_t<decltype(kernel)>>{
                  i, j, fluid_i, fluid_j, r_ij, r, volume, grad_w, kernel, gravity},
              particles);
      });
    }
    if constexpr (Materials::gradient_pass) materials.correct_gradient(fluid_i, grad_u, sums);
    if constexpr (System::Turbulence::enabled)
      turbulence.finish_gradient(i, grad_u, spacing, particles);
    if constexpr (Materials::gradient_pass)
      materials.finish_gradient(i, fluid_i, grad_u, sums, particles);
  };
  // Shared in chunks: boundary particles, which most rows of the floor are, cost little.
  parallel::for_each_dynamic(n, particle_gradient, parallel::pass_chunk);
}

}  // namespace silt::detail
