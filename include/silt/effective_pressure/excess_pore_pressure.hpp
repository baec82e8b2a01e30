// SPDX-License-Identifier: MIT
/// @file
/// Dilatancy and pore-pressure feedback: the drained effective pressure less the excess pore
/// pressure of the Darcy flow that the grain skeleton's volume change drives.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/family.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/integrated.hpp>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <silt/decomposition/single_process.hpp>
#include <silt/effective_pressure/concept.hpp>
#include <silt/effective_pressure/darcy.hpp>
#include <silt/effective_pressure/terzaghi_column.hpp>
#include <silt/rheology/concept.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace silt::effective_pressure {

/// A rheology with a critical-state dilatancy (rheology::MuJ): the skeleton's rate of volume
/// change div u_s = |gamma_dot| tan(psi) and its derivative with respect to the pressure.
template <class R, class Scalar>
concept DilatantRheology = requires(const R& r, const rheology::State<Scalar>& state) {
  { r.dilation_rate(state) } -> std::same_as<Scalar>;
  { r.dilation_rate_pressure_derivative(state) } -> std::same_as<Scalar>;
  { r.fluid_viscosity } -> std::convertible_to<double>;
};

/// The pore-pressure feedback of a saturated granular skeleton (Pailha & Pouliquen 2009,
/// J. Fluid Mech. 633, 115-135; Iverson et al. 2000, Science 290, for landslides), on top of a
/// drained model `Base` (TerzaghiColumn or FourtakasRogers), for the sediment rheology's
/// critical-state dilatancy (DilatantRheology):
/// - each sediment particle carries its grain volume fraction phi (field::SolidFraction, set per
///   block by Scene::set_solid_fraction), advected with it and evolving as
///     D phi / Dt = -phi div u_s,   div u_s = |gamma_dot| tan(psi(phi, J));
/// - the grains and the fluid being incompressible, the skeleton's volume change is met by
///   Darcy flow through it, div((k / eta_f) grad p_e) = div u_s, with the permeability k(phi)
///   of `Permeability` (CarmanKozeny) and p_e = 0 where the sediment meets clear water or air,
///   no flux through walls (DarcySolve); div u_s depends on p_e through J = eta_f |gamma_dot| /
///   P_eff, and is solved with it;
/// - the effective pressure is P_eff = max(P_drained - p_e, 0): a loose packing contracts, p_e
///   rises and unloads the grains (liquefaction at 0, where J -> infinity turns contraction into
///   dilation); a dense one dilates, p_e falls and presses them together.
///
/// Each force evaluation, update() (the prepare pass) subtracts the p_e of the previous
/// evaluation from the drained P_eff, so the rheology of the gradient pass sees it; rates(),
/// after the gradient pass, solves for the new p_e from that pass's |gamma_dot| and gives
/// D phi / Dt. The mixture density of a sediment particle stays that of its phase: the change
/// (rho_s - rho_f) delta phi is left out of its weight (4% for delta phi = 0.05 in glass beads
/// and water).
///
/// P_drained is raised to P_min where `minimum_confinement` P_min > 0 (0 by default: off): a
/// particle stands for a layer of grains one spacing dx thick, so even at the skeleton's surface
/// its centre carries the buoyant weight of the half layer above it, (rho_sat - rho_f) g dx / 2,
/// which vanishes as dx -> 0. Without the floor the weakly compressible pressure, whose noise
/// there exceeds that weight, clips the surface grains' drained P_eff to 0, and p_e, which
/// vanishes at the skeleton's surface (DarcySolve), cannot raise it; then J = eta_f |gamma_dot| /
/// P_eff is unbounded, phi_eq(J) -> 0, and the surface grains dilate without bound and flow at
/// the fluid's viscosity (docs/validation.md, the dense submerged collapse). The floor is on the
/// drained part only, so p_e can still liquefy a packing.
template <class Base = TerzaghiColumn, class Permeability = CarmanKozeny>
class ExcessPorePressure {
 public:
  using family = silt::family::effective_pressure;
  using fields = detail::unique_concat_t<
      typename Base::fields,
      detail::TypeList<field::SolidFraction, field::SolidFractionRate, field::ExcessPorePressure,
                       field::DrainedEffectivePressure>>;
  using integrated = detail::TypeList<Integrated<field::SolidFraction, field::SolidFractionRate>>;
  static constexpr bool enabled = true;
  static constexpr bool neighbour_pass = true;  // rates(): the Darcy assembly
  /// Under a distributed decomposition where the drained model is (DarcySolve runs on it).
  static constexpr bool distributes = requires { requires Base::distributes; };

  Base drained{};                    ///< the drained model: P_t less the hydrostatic pore pressure
  Permeability permeability{};       ///< k(phi); CarmanKozeny needs the grain diameter
  double pressure_tolerance = 1e-3;  ///< Pa, DarcySolve's Newton tolerance
  double minimum_confinement = 0;    ///< P_min, Pa: lower bound of P_drained (above), >= 0

  /// The drained P_eff (at least P_min at the skeleton's particles), then P_eff =
  /// max(P_drained - p_e, 0) at the skeleton's fluid particles.
  /// `group`: the decomposition, for a drained model that reduces over the particles.
  template <class Particles, class Materials, int Dim, class Scalar,
            class Group = decomposition::SingleProcess>
  void update(Particles& particles, const Materials& materials, const Box<Dim, Scalar>& domain,
              Scalar spacing, Scalar gravity, const Group& group = {}) {
    update_model(drained, particles, materials, domain, spacing, gravity, group);
    auto& p_eff = particles.template get<field::EffectivePressure>();
    auto& p_drained = particles.template get<field::DrainedEffectivePressure>();
    const auto& p_e = particles.template get<field::ExcessPorePressure>();
    const auto n = static_cast<std::int64_t>(particles.size());
    parallel::for_each(n, [&](std::int64_t ii) {
      const auto i = static_cast<std::size_t>(ii);
      p_drained[i] = p_eff[i];
      if (is_skeleton(static_cast<Index>(i), particles, materials)) {
        if (minimum_confinement > 0)
          p_drained[i] = std::max(p_drained[i], static_cast<Scalar>(minimum_confinement));
        p_eff[i] = std::max(p_drained[i] - p_e[i], Scalar(0));
      }
    });
  }

  /// After the gradient pass: p_e from the Darcy problem with this pass's |gamma_dot|, and
  /// D phi / Dt.
  template <class System>
  void rates(System& system) {
    using Scalar = typename System::scalar_type;
    auto& particles = system.particles();
    const auto& materials = system.phases();
    const auto& rheology = materials.sediment_rheology;
    static_assert(DilatantRheology<std::decay_t<decltype(rheology)>, Scalar>,
                  "silt::effective_pressure::ExcessPorePressure: the sediment rheology has no "
                  "critical-state dilatancy (use silt::rheology::MuJ)");
    const auto& strain_rate = particles.template get<field::StrainRate>();
    const auto& rho = particles.template get<field::Density>();
    const auto& phi = particles.template get<field::SolidFraction>();
    const auto& p_drained = particles.template get<field::DrainedEffectivePressure>();
    auto& p_e = particles.template get<field::ExcessPorePressure>();
    auto& p_eff = particles.template get<field::EffectivePressure>();
    auto& rate = particles.template get<field::SolidFractionRate>();
    const std::size_t n = particles.size();
    const auto skeleton = [&](Index i) { return is_skeleton(i, particles, materials); };
    check_solid_fractions(particles, skeleton, system.decomposition());
    conductivity_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      if (skeleton(static_cast<Index>(i)))
        conductivity_[i] = permeability.permeability(static_cast<double>(phi[i])) /
                           static_cast<double>(rheology.fluid_viscosity);
    const auto state = [&](Index i, Scalar p) {
      return rheology::State<Scalar>{strain_rate[i], std::max(p_drained[i] - p, Scalar(0)), rho[i],
                                     phi[i]};
    };
    const auto& kind = particles.template get<field::ParticleKind>();
    solve_.pressure_tolerance = pressure_tolerance;
    solve_.solve(
        system, skeleton, [&](Index j) { return kind[j] == field::Kind::fluid && !skeleton(j); },
        std::span<const double>(conductivity_),
        [&](Index i, Scalar p) {
          const auto s = state(i, p);
          // d s / d p_e = -d s / d P_eff where P_eff > 0; 0 where the packing is liquefied.
          const double ds =
              s.pressure > Scalar(0)
                  ? -static_cast<double>(rheology.dilation_rate_pressure_derivative(s))
                  : 0.0;
          return std::pair<double, double>{static_cast<double>(rheology.dilation_rate(s)), ds};
        },
        std::span<Scalar>(p_e.data(), p_e.size()));
    record_.add(solve_.last());
    const auto count = static_cast<std::int64_t>(n);
    parallel::for_each(count, [&](std::int64_t ii) {
      const auto i = static_cast<Index>(ii);
      if (!skeleton(i)) {
        rate[i] = Scalar(0);
        return;
      }
      const auto s = state(i, p_e[i]);
      rate[i] = -phi[i] * rheology.dilation_rate(s);
      p_eff[i] = s.pressure;
    });
  }

  /// The last Darcy solve's report.
  [[nodiscard]] const DarcyReport& last_solve() const { return solve_.last(); }
  /// The Darcy solves of this run (since the solver was built or restored): how many, how
  /// many stopped at DarcySolve::max_newton_iterations before the pressure tolerance, and the
  /// largest last change of those, Pa. A solve that stops there leaves p_e that far from the
  /// solution, and the run goes on with it.
  struct SolveRecord {
    std::size_t solves = 0;
    std::size_t unconverged = 0;
    double largest_unconverged_change = 0;
    int most_newton_iterations = 0;     ///< of any one solve
    std::size_t newton_iterations = 0;  ///< over all solves
    std::size_t cg_iterations = 0;      ///< over all solves
    void add(const DarcyReport& report) {
      ++solves;
      newton_iterations += static_cast<std::size_t>(report.newton_iterations);
      cg_iterations += static_cast<std::size_t>(report.cg_iterations);
      most_newton_iterations = std::max(most_newton_iterations, report.newton_iterations);
      if (report.converged) return;
      ++unconverged;
      largest_unconverged_change = std::max(largest_unconverged_change, report.change);
    }
    [[nodiscard]] double newton_iterations_mean() const { return per_solve(newton_iterations); }
    [[nodiscard]] double cg_iterations_mean() const { return per_solve(cg_iterations); }

   private:
    [[nodiscard]] double per_solve(std::size_t total) const {
      return solves > 0 ? static_cast<double>(total) / static_cast<double>(solves) : 0.0;
    }
  };
  [[nodiscard]] const SolveRecord& solve_record() const { return record_; }

  void validate() const {
    drained.validate();
    permeability.validate();
    require_positive("ExcessPorePressure.pressure_tolerance", pressure_tolerance);
    require_non_negative("ExcessPorePressure.minimum_confinement", minimum_confinement);
  }

 private:
  template <class Particles, class Materials>
  [[nodiscard]] static bool is_skeleton(Index i, const Particles& particles,
                                        const Materials& materials) {
    return particles.template get<field::ParticleKind>()[i] == field::Kind::fluid &&
           materials.phase_of(i, particles) == Materials::skeleton_phase;
  }

  /// Throws std::invalid_argument if a skeleton particle's phi is not in (0, 1), on every
  /// process of `group` (the decomposition) if on any.
  template <class Particles, class Skeleton, class Group>
  static void check_solid_fractions(const Particles& particles, const Skeleton& skeleton,
                                    const Group& group) {
    const auto& phi = particles.template get<field::SolidFraction>();
    const auto& id = particles.template get<field::Id>();
    std::string message;
    for (std::size_t i = 0; i < particles.size() && message.empty(); ++i) {
      if (!skeleton(static_cast<Index>(i)) || (phi[i] > 0 && phi[i] < 1)) continue;
      message = "sediment particle " + std::to_string(id[i]) + " has solid fraction " +
                std::to_string(static_cast<double>(phi[i]));
    }
    if (group.max(message.empty() ? 0 : 1) == 0) return;
    if (message.empty()) message = "a sediment particle of another process has a solid fraction";
    throw std::invalid_argument("ExcessPorePressure: " + message +
                                ", outside (0, 1): set it with Scene::set_solid_fraction");
  }

  DarcySolve solve_;
  SolveRecord record_;
  std::vector<double> conductivity_;
};

}  // namespace silt::effective_pressure
