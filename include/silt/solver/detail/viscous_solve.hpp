// SPDX-License-Identifier: MIT
/// @file
/// The implicit viscous stage (viscous_stage::Implicit). Included at the end of solver.hpp;
/// not for direct use.
#pragma once

#include <silt/solver/solver.hpp>
#include <sstream>

namespace silt {

template <int Dim, class... Policies>
requires SupportedDim<Dim>
void Solver<Dim, Policies...>::solve_viscosity(Scalar dt) {
  if constexpr (implicit_viscosity) {
    auto& system = viscous_system_;
    auto& v = particles_.template get<field::Velocity>();
    auto& a_viscous = particles_.template get<field::ViscousAcceleration>();
    const auto& kind = particles_.template get<field::ParticleKind>();
    const auto n = static_cast<std::int64_t>(particles_.size());
    system.predicted = v;
    for (int pass = 0; pass <= viscous_stage_.picard_iterations; ++pass) {
      if (pass > 0) update_velocity_gradient_terms();  // eta from the solved velocity
      assemble_viscous_system(dt);
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) {  // warm start: the last solve's viscous acceleration
        if (kind[i] == field::Kind::fluid)
          v[i] = system.predicted[i] + dt * a_viscous[i];
        else
          v[i].setZero();  // boundary rows are the identity with a zero right-hand side
      }
      const auto report = viscous_stage::conjugate_gradient<Dim, Scalar>(
          [&](std::span<const VecType> in, std::span<VecType> out) {
            system.matrix.multiply(in, out);
          },
          std::span<const Scalar>(system.matrix.diagonal), std::span<const VecType>(system.rhs),
          std::span<VecType>(v), viscous_stage_.tolerance, viscous_stage_.max_iterations,
          system.work);
#pragma omp parallel for schedule(static)
      for (std::int64_t i = 0; i < n; ++i)  // boundary particles keep their prescribed velocity
        if (kind[i] != field::Kind::fluid) v[i] = system.predicted[i];
      auto& statistics = system.statistics;
      ++statistics.solves;
      statistics.iterations += static_cast<std::size_t>(report.iterations);
      statistics.max_iterations = std::max(statistics.max_iterations, report.iterations);
      statistics.last = report;
      if (!report.converged) {
        v = system.predicted;
        std::ostringstream message;
        message << "the implicit viscous solve did not converge at step " << steps_ + 1
                << ", t = " << time_ << " s: relative residual " << report.residual << " after "
                << report.iterations << " iterations, above tolerance " << viscous_stage_.tolerance
                << " (raise viscous_stage::Implicit.max_iterations, or check eta_max)";
        throw SimulationError(message.str());
      }
    }
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
      if (kind[i] == field::Kind::fluid) a_viscous[i] = (v[i] - system.predicted[i]) / dt;
  }
}

template <int Dim, class... Policies>
requires SupportedDim<Dim>
void Solver<Dim, Policies...>::assemble_viscous_system(Scalar dt) {
  auto& system = viscous_system_;
  const auto& x = particles_.template get<field::Position>();
  const auto& rho = particles_.template get<field::Density>();
  const auto& p = particles_.template get<field::Pressure>();
  const auto& m = particles_.template get<field::Mass>();
  const auto& kind = particles_.template get<field::ParticleKind>();
  const std::span<const VecType> positions(x.data(), x.size());
  const std::size_t count = particles_.size();
  const auto is_fluid = [&](Index j) { return kind[j] == field::Kind::fluid; };
  const auto phase_constants = all_pair_constants();
  const VecType unit = VecType::UnitX();
  auto& matrix = system.matrix;
  matrix.reset(count);
  system.rhs.resize(count);
  // One pass: each block of rows gets the fluid neighbours of its fluid particles (boundary
  // rows are the identity and have none).
  const std::int64_t blocks = matrix.block_count();
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    auto& block = matrix.block(b);
    for (auto i = static_cast<Index>(block.first); i < block.last; ++i) {
      if (!is_fluid(i)) {
        matrix.diagonal[i] = 1;
        system.rhs[i].setZero();
        block.end_row();
        continue;
      }
      const auto& k = phase_constants[phase_of(i)];
      Scalar diagonal = m[i];
      VecType rhs = m[i] * system.predicted[i];
      for_each_neighbour(i, positions, [&](Index j, const VecType& r_ij, Scalar r_sq) {
        const bool fluid_j = is_fluid(j);
        if constexpr (!Boundary::in_sph_sums) {
          if (!fluid_j) return;  // repulsive walls carry no viscous term
        }
        const VecType grad_w = kernel_.gradient_factor(std::sqrt(r_sq)) * r_ij;
        // The pair term is c_ij v_ij: its value for v_ij = e_x gives c_ij (<= 0).
        const Pair<Dim, Scalar> pair{i,      j,      r_ij, r_sq, grad_w, unit,
                                     rho[i], rho[j], p[i], p[j], m[j],   k};
        const Scalar w = -dt * m[i] * viscous_pair_acceleration(pair, fluid_j)[0];
        diagonal += w;
        if (fluid_j)
          block.add(j, w);
        else
          rhs += w * viscous_velocity(j);
      });
      block.end_row();
      matrix.diagonal[i] = diagonal;
      system.rhs[i] = rhs;
    }
  }
}

}  // namespace silt
