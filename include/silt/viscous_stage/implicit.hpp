// SPDX-License-Identifier: MIT
/// @file
/// The viscous term integrated implicitly (backward Euler), solved by conjugate gradient.
#pragma once

#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/validate.hpp>
#include <type_traits>

namespace silt::viscous_stage {

/// Implicit viscosity: the viscous pair term leaves the force evaluation, and every stage of
/// the integrator that sets a velocity v* from the other forces then solves
///   (M + dt K) v = M v* + dt K_w v_w
/// for the fluid velocities, where M is the diagonal of particle masses and K the SPH viscous
/// operator of the pair form (NOTES.md; Morris et al. 1997 with the harmonic mean of Eq. 16):
///   K_ii = sum_j w_ij,  K_ij = -w_ij,
///   w_ij = -m_i m_j 2 eta_ij (r_ij . grad_i W_ij) / (rho_i rho_j (r_ij^2 + 0.01 h^2)) >= 0,
/// symmetric and positive semi-definite, so M + dt K is symmetric positive definite. Boundary
/// neighbours (policies whose particles enter the SPH sums) contribute w_ij to K_ii and their
/// prescribed velocity v_w to the right-hand side. With dt the stage's step this is backward
/// Euler for the viscous term, unconditionally stable: the time step is set by the CFL and
/// force bounds alone, whatever eta_max.
///
/// The operator uses the stage's positions and each particle's eta from the stage's velocity
/// gradient (lagged); `picard_iterations` > 0 recomputes eta from the solved velocity and solves
/// again that many times. CG starts from v* + dt a_v, a_v the viscous acceleration of the last
/// solve (field::ViscousAcceleration), preconditioned by the diagonal (Jacobi). A solve that
/// does not reach `tolerance` within `max_iterations` throws SimulationError.
///
/// Where it sits: PredictorCorrector solves after the predictor's velocity update (dt/2) and
/// after the corrector's (dt), each before positions move; positions then advance with the
/// mean of the start and solved velocities. Symplectic solves after each of its velocity
/// updates (dt/2, then dt), before the positions that use the new velocity.
struct Implicit {
  using family = silt::family::viscous_stage;
  using fields = detail::TypeList<field::ViscousAcceleration>;
  static constexpr bool implicit = true;

  double tolerance = 1e-8;    ///< ||b - A v|| / ||b|| at which CG stops, in (0, 0.1]
  int max_iterations = 2000;  ///< CG iterations before the solve counts as failed, >= 1
  int picard_iterations = 0;  ///< extra solves with eta from the solved velocity, in [0, 10]

  void validate() const {
    require_in_range("viscous_stage::Implicit.tolerance", tolerance, 0.0, 0.1, true);
    require_in_range("viscous_stage::Implicit.max_iterations", max_iterations, 1, 1e7);
    require_in_range("viscous_stage::Implicit.picard_iterations", picard_iterations, 0, 10);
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
