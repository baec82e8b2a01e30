// SPDX-License-Identifier: MIT
/// @file
/// The viscous term integrated implicitly (backward Euler), solved by conjugate gradient.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/pair.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/simulation_error.hpp>
#include <silt/core/validate.hpp>
#include <silt/linear/conjugate_gradient.hpp>
#include <silt/linear/row_blocks.hpp>
#include <span>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace silt::viscous_stage {

/// Implicit viscosity: the viscous pair term leaves the force evaluation, and every stage of
/// the integrator that sets a velocity v* from the other forces then solves
///   (M + dt K) v = M v* + dt K_w v_w
/// for the fluid velocities, where M is the diagonal of particle masses and K the SPH viscous
/// operator of the pair form (NOTES.md; Morris et al. 1997 with the harmonic mean of Eq. 16):
///   K_ii = sum_j w_ij,  K_ij = -w_ij,
///   w_ij = -m_i m_j 2 eta_ij F_ij / (rho_i rho_j) >= 0,  F_ij = (r_ij . grad_i W_ij) / r_ij^2,
/// symmetric and positive semi-definite, so M + dt K is symmetric positive definite. Boundary
/// neighbours (policies whose particles enter the SPH sums) contribute w_ij to K_ii and their
/// prescribed velocity v_w to the right-hand side. With dt the stage's step this is backward
/// Euler for the viscous term, unconditionally stable: the time step is set by the CFL and
/// force bounds alone, whatever eta_max.
///
/// The operator uses the stage's positions and each particle's eta from the stage's velocity
/// gradient (lagged); `picard_iterations` > 0 recomputes eta from the solved velocity and solves
/// again that many times. CG starts from v* + dt a_v, a_v the viscous acceleration of the last
/// solve (field::ViscousAcceleration), preconditioned by the diagonal (Jacobi); a row that is
/// its diagonal alone (a boundary particle's, an explicit row's) is set to its solution, and on
/// one process the CG leaves it out (linear::RowSubset). A solve that does not reach `tolerance`
/// (||b - A v|| / ||b||, over every row) within `max_iterations` throws SimulationError.
///
/// Where it sits: PredictorCorrector solves after the predictor's velocity update (dt/2) and
/// after the corrector's (dt), each before positions move; positions then advance with the
/// mean of the start and solved velocities. Symplectic solves after each of its velocity
/// updates (dt/2, then dt), before the positions that use the new velocity. Leapfrog solves
/// once per step (dt), on its predicted velocity, before positions move.
///
/// `explicit_below` > 0 splits the pairs (for per-particle viscosities, a rheology: the
/// field::DynamicViscosity the gradient pass sets): a pair whose smaller viscosity
/// min(eta_i, eta_j) lies below it (a boundary neighbour shows eta_i) is left to the force
/// pass, explicit, and the solve covers the others; a particle below it has no entries and
/// keeps v*. A water phase beside a stiff sediment then costs the solve nothing. The step
/// keeps the explicit bound of those pairs, 0.125 h^2 rho_min / (2 explicit_below) (their
/// harmonic-mean eta is below twice the smaller), rho_min the least rest density of the
/// materials (explicit_kinematic_viscosity, for the force pass). With it, picard_iterations must be
/// 0: the split follows eta.
///
/// The system it solves on gives particles(), kernel(), neighbours() (for_each_neighbour),
/// materials() (viscous_acceleration: the pair term whose value for v_ij = e_x is c_ij e_x),
/// boundary() (viscous_velocity), pair_constants(), evaluate_gradients(), steps() and time().
struct Implicit {
  using family = silt::family::viscous_stage;
  using fields = detail::TypeList<field::ViscousAcceleration>;
  static constexpr bool implicit = true;

  double tolerance = 1e-8;    ///< ||b - A v|| / ||b|| at which CG stops, in (0, 0.1]
  int max_iterations = 2000;  ///< CG iterations before the solve counts as failed, >= 1
  int picard_iterations = 0;  ///< extra solves with eta from the solved velocity, in [0, 10]
  double explicit_below = 0;  ///< Pa s: pairs of smaller eta are explicit (above), >= 0

  /// The matrix, right-hand side, CG work vectors and statistics, kept from solve to solve.
  template <int Dim, class Scalar>
  struct Workspace {
    /// M + dt K: diagonal m_i + dt sum_j w_ij (1 for boundary rows), and an entry dt w_ij for
    /// each fluid neighbour j of a fluid particle i (the matrix holds -dt w_ij)
    linear::RowBlocks<Dim, Scalar> matrix;
    std::vector<Vec<Dim, Scalar>> rhs;        ///< m_i v*_i + dt sum_walls w_ij v_w (0 for walls)
    std::vector<Vec<Dim, Scalar>> predicted;  ///< v*, the velocities before the solve
    linear::CgWorkspace<Dim, Scalar> work;
    linear::RowSubset coupled;                 ///< the rows the CG covers on one process (solve)
    std::vector<Eigen::Array2d> norm_partial;  ///< per-block sums of ||b||^2
    struct Statistics {
      std::size_t solves = 0;      ///< CG solves so far
      std::size_t iterations = 0;  ///< their iterations, in all
      int max_iterations = 0;      ///< the most any one took
      linear::SolveReport last{};  ///< the last solve
    } statistics;
  };

  /// Solves (M + dt K) v = M v* + dt K_w v_w for the fluid velocities v* now in the particle
  /// arrays; throws SimulationError (the velocities back at v*) if CG does not converge.
  template <class System, int Dim, class Scalar>
  void solve(System& system, Workspace<Dim, Scalar>& workspace, Scalar dt) const {
    auto& particles = system.particles();
    auto& v = particles.template get<field::Velocity>();
    auto& a_viscous = particles.template get<field::ViscousAcceleration>();
    const auto& kind = particles.template get<field::ParticleKind>();
    const auto n = static_cast<std::int64_t>(particles.size());
    workspace.predicted = v;
    // With a distributed decomposition: the halo's copies of v*, rho, ... from their owners
    // before the matrix reads them, and the solve's rows and sums (linear::rows_of).
    for (int pass = 0; pass <= picard_iterations; ++pass) {
      system.update_halo();
      if (pass > 0) {  // eta from the solved velocity
        system.evaluate_gradients();
        system.update_halo();
      }
      assemble(system, workspace, dt);
      // The rows the solve couples: fluid, not explicit. The others are a diagonal alone, and
      // no row refers to them: a boundary particle's (the identity, a zero right-hand side) and
      // an explicit row's (m_i, m_i v*_i); they get their solution here, exactly.
      const auto coupled = [&](std::int64_t i) {
        return kind[i] == field::Kind::fluid && !explicit_row(system, static_cast<Index>(i));
      };
      // Warm start: the last solve's viscous acceleration.
      parallel::for_each(n, [&](std::int64_t i) {
        if (coupled(i))
          v[i] = workspace.predicted[i] + dt * a_viscous[i];
        else if (kind[i] == field::Kind::fluid)
          v[i] = workspace.predicted[i];
        else
          v[i].setZero();
      });
      const auto conjugate_gradient = [&](const auto& cg_rows, double cg_tolerance) {
        return linear::conjugate_gradient<Dim, Scalar>(
            [&](std::span<const Vec<Dim, Scalar>> in, std::span<Vec<Dim, Scalar>> out,
                std::int64_t first, std::int64_t last) {
              workspace.matrix.multiply(in, out, static_cast<std::size_t>(first),
                                        static_cast<std::size_t>(last));
            },
            std::span<const Scalar>(workspace.matrix.diagonal),
            std::span<const Vec<Dim, Scalar>>(workspace.rhs), std::span<Vec<Dim, Scalar>>(v),
            cg_tolerance, max_iterations, workspace.work, cg_rows);
      };
      // On one process the CG leaves out the rows that hold their solution (linear::RowSubset:
      // the walls and the water beside a sediment bed are most rows), its tolerance scaled so
      // that it still stops at ||b - A v|| <= tolerance ||b|| over every row.
      linear::SolveReport report;
      if constexpr (System::distributed) {
        report = conjugate_gradient(linear::rows_of(system), tolerance);
      } else {
        workspace.coupled.assign(n, coupled);
        const Eigen::Array2d b_squared = detail::blocked_sum(
            n, workspace.norm_partial,
            [&](std::int64_t first, std::int64_t last, Eigen::Array2d& sums) {
              for (std::int64_t i = first; i < last; ++i) {
                const double b_sq = workspace.rhs[i].template cast<double>().squaredNorm();
                sums[0] += b_sq;
                if (coupled(i)) sums[1] += b_sq;
              }
            });
        const double scale = b_squared[1] > 0 ? std::sqrt(b_squared[0] / b_squared[1]) : 1.0;
        report = conjugate_gradient(workspace.coupled, tolerance * scale);
        report.residual /= scale;
      }
      // Boundary particles keep their prescribed velocity.
      parallel::for_each(n, [&](std::int64_t i) {
        if (kind[i] != field::Kind::fluid) v[i] = workspace.predicted[i];
      });
      auto& statistics = workspace.statistics;
      ++statistics.solves;
      statistics.iterations += static_cast<std::size_t>(report.iterations);
      statistics.max_iterations = std::max(statistics.max_iterations, report.iterations);
      statistics.last = report;
      if (!report.converged) {
        v = workspace.predicted;
        std::ostringstream message;
        message << "the implicit viscous solve did not converge at step " << system.steps() + 1
                << ", t = " << system.time() << " s: relative residual " << report.residual
                << " after " << report.iterations << " iterations, above tolerance " << tolerance
                << " (raise viscous_stage::Implicit.max_iterations, or check eta_max)";
        throw SimulationError(message.str());
      }
    }
    parallel::for_each(n, [&](std::int64_t i) {
      if (kind[i] == field::Kind::fluid) a_viscous[i] = (v[i] - workspace.predicted[i]) / dt;
    });
  }

  /// Whether the force pass takes pair (i, j) (i fluid) explicitly: its smaller viscosity is
  /// below explicit_below.
  template <class System>
  [[nodiscard]] bool explicit_pair(const System& system, Index i, Index j, bool fluid_j) const {
    return explicit_row(system, i) || (fluid_j && explicit_row(system, j));
  }
  /// Whether every pair of fluid particle i is explicit: eta_i below explicit_below (never
  /// without a split, or where the composition has no per-particle viscosity).
  template <class System>
  [[nodiscard]] bool explicit_row(const System& system, Index i) const {
    if constexpr (System::template has_field<field::DynamicViscosity>) {
      const auto& eta = system.particles().template get<field::DynamicViscosity>();
      return explicit_below > 0 &&
             eta[i] < static_cast<typename System::scalar_type>(explicit_below);
    } else {
      return false;
    }
  }
  /// The largest kinematic viscosity among the explicit pairs, m^2/s, for the force pass's
  /// explicit viscous bound: 2 explicit_below / rho_min (0 without a split).
  template <class System>
  [[nodiscard]] double explicit_kinematic_viscosity(const System& system) const {
    if (!(explicit_below > 0) || !System::template has_field<field::DynamicViscosity>) return 0;
    double rho_min = std::numeric_limits<double>::max();
    for (std::uint8_t phase = 0; phase < System::Materials::count; ++phase)
      rho_min = std::min(rho_min, static_cast<double>(system.rest_density(phase)));
    return 2 * explicit_below / rho_min;
  }

  void validate() const {
    require_in_range("viscous_stage::Implicit.tolerance", tolerance, 0.0, 0.1, true);
    require_in_range("viscous_stage::Implicit.max_iterations", max_iterations, 1, 1e7);
    require_in_range("viscous_stage::Implicit.picard_iterations", picard_iterations, 0, 10);
    require_non_negative("viscous_stage::Implicit.explicit_below", explicit_below);
    if (explicit_below > 0 && picard_iterations > 0)
      throw std::invalid_argument(
          "viscous_stage::Implicit: explicit_below > 0 needs picard_iterations = 0 (the split "
          "of the pairs follows eta, which a Picard iteration changes after the force pass)");
  }

 private:
  /// Fills the workspace with M + dt K, its diagonal and the right-hand side M v* + dt K_w v_w,
  /// in one pass: each block of rows gets the fluid neighbours of its fluid particles (boundary
  /// rows are the identity and have none), less the pairs left to the force pass. Each w_ij comes
  /// from the materials' viscous pair term, which is c_ij v_ij: its value for v_ij = e_x gives c_ij
  /// (<= 0).
  template <class System, int Dim, class Scalar>
  void assemble(const System& system, Workspace<Dim, Scalar>& workspace, Scalar dt) const {
    using VecType = Vec<Dim, Scalar>;
    const auto& particles = system.particles();
    const auto& x = particles.template get<field::Position>();
    const auto& rho = particles.template get<field::Density>();
    const auto& p = particles.template get<field::Pressure>();
    const auto& m = particles.template get<field::Mass>();
    const auto& kind = particles.template get<field::ParticleKind>();
    const auto& materials = system.materials();
    const auto& boundary = system.boundary();
    const auto& kernel = system.kernel();
    const auto& neighbours = system.neighbours();
    const std::span<const VecType> positions(x.data(), x.size());
    const auto is_fluid = [&](Index j) { return kind[j] == field::Kind::fluid; };
    const auto constants = system.pair_constants();
    const VecType unit = VecType::UnitX();
    auto& matrix = workspace.matrix;
    matrix.reset(particles.size());
    workspace.rhs.resize(particles.size());
    const std::int64_t blocks = matrix.block_count();
    parallel::for_each_dynamic(blocks, [&](std::int64_t b, int) {
      auto& block = matrix.block(b);
      for (auto i = static_cast<Index>(block.first); i < block.last; ++i) {
        if (!is_fluid(i)) {
          matrix.diagonal[i] = 1;
          workspace.rhs[i].setZero();
          block.end_row();
          continue;
        }
        if (explicit_row(system, i)) {  // v = v*
          matrix.diagonal[i] = m[i];
          workspace.rhs[i] = m[i] * workspace.predicted[i];
          block.end_row();
          continue;
        }
        const auto& k = constants[materials.phase_of(i, particles)];
        Scalar diagonal = m[i];
        VecType rhs = m[i] * workspace.predicted[i];
        neighbours.for_each_neighbour(i, positions, [&](Index j, const VecType& r_ij, Scalar r_sq) {
          const bool fluid_j = is_fluid(j);
          if constexpr (!System::Boundary::in_sph_sums) {
            if (!fluid_j) return;  // walls outside the sums carry no viscous term
          }
          if (explicit_pair(system, i, j, fluid_j)) return;  // the force pass's
          const VecType grad_w = kernel.gradient_factor(std::sqrt(r_sq)) * r_ij;
          const Pair<Dim, Scalar> pair{i,      j,      r_ij, r_sq, grad_w, unit,
                                       rho[i], rho[j], p[i], p[j], m[j],   k};
          const Scalar w = -dt * m[i] * materials.viscous_acceleration(pair, fluid_j, particles)[0];
          diagonal += w;
          if (fluid_j)
            block.add(j, w);
          else
            rhs += w * boundary.viscous_velocity(j, false, particles);
        });
        block.end_row();
        matrix.diagonal[i] = diagonal;
        workspace.rhs[i] = rhs;
      }
    });
  }
};

/// The policy object for a solver whose viscous stage is Stage, for code generic over it (the
/// examples): `implicit` if Stage is Implicit, Stage{} otherwise.
template <class Stage>
[[nodiscard]] Stage settings(const Implicit& implicit) {
  if constexpr (std::is_same_v<Stage, Implicit>)
    return implicit;
  else
    return Stage{};
}

}  // namespace silt::viscous_stage
