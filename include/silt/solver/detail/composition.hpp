// SPDX-License-Identifier: MIT
/// @file
/// Sorting `Solver<Dim, Policies...>`'s policies into families and checking each contract.
#pragma once

#include <concepts>
#include <silt/boundary/concept.hpp>
#include <silt/boundary/dynamic.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/integrated.hpp>
#include <silt/core/particle_set.hpp>
#include <silt/core/policy.hpp>
#include <silt/core/precision.hpp>
#include <silt/decomposition/concept.hpp>
#include <silt/decomposition/single_process.hpp>
#include <silt/diffusion/concept.hpp>
#include <silt/diffusion/none.hpp>
#include <silt/effective_pressure/concept.hpp>
#include <silt/effective_pressure/total.hpp>
#include <silt/eos/concept.hpp>
#include <silt/eos/tait.hpp>
#include <silt/integrator/concept.hpp>
#include <silt/integrator/predictor_corrector.hpp>
#include <silt/kernel/concept.hpp>
#include <silt/kernel/wendland_c2.hpp>
#include <silt/phase/concept.hpp>
#include <silt/phase/single.hpp>
#include <silt/rheology/concept.hpp>
#include <silt/solver/detail/rates_pass.hpp>
#include <silt/transport/concept.hpp>
#include <silt/transport/none.hpp>
#include <silt/turbulence/concept.hpp>
#include <silt/turbulence/none.hpp>
#include <silt/viscosity/artificial.hpp>
#include <silt/viscosity/concept.hpp>
#include <silt/viscous_stage/concept.hpp>
#include <silt/viscous_stage/explicit.hpp>
#include <type_traits>

namespace silt::detail {

template <class>
inline constexpr bool always_false = false;

/// P's family, or void when P names none (so the checks below can say so readably).
template <class P>
struct family_of {
  using type = void;
};
template <Policy P>
struct family_of<P> {
  using type = typename P::family;
};
template <class P>
using family_of_t = typename family_of<P>::type;

template <class F>
inline constexpr bool known_family_v =
    contains_v<F, family::precision, family::kernel, family::equation_of_state, family::viscosity,
               family::turbulence, family::boundary, family::density_diffusion, family::integrator,
               family::phases, family::effective_pressure, family::viscous_stage, family::transport,
               family::decomposition>;

/// Whether policy P works under a distributed decomposition (`static constexpr bool
/// distributes = true;`): it is per particle, or reduces through the decomposition.
template <class P>
inline constexpr bool distributes_v = requires {
  requires P::distributes;
};

template <class F, class... Ps>
inline constexpr int count_family_v = (0 + ... + (std::is_same_v<family_of_t<Ps>, F> ? 1 : 0));

template <class F, class Default, class... Ps>
struct Pick {
  using type = Default;
};
template <class F, class Default, class P, class... Ps>
struct Pick<F, Default, P, Ps...> {
  using type = std::conditional_t<std::is_same_v<family_of_t<P>, F>, P,
                                  typename Pick<F, Default, Ps...>::type>;
};
template <class F, class Default, class... Ps>
using pick_t = typename Pick<F, Default, Ps...>::type;

/// Whether G is the materials' equation of state, viscosity, or the rheology of that viscosity
/// (phase::Single binds the solver's policies of those families), so that a constructor
/// argument of that type sets it.
template <class G, class Materials>
inline constexpr bool eos_of_v = requires(Materials& m) {
  requires std::is_same_v<G, decltype(m.equation_of_state)>;
};
template <class G, class Materials>
inline constexpr bool viscosity_of_v = requires(Materials& m) {
  requires std::is_same_v<G, decltype(m.viscosity)>;
};
template <class G, class Materials>
inline constexpr bool rheology_of_v = requires(Materials& m) {
  requires std::is_same_v<G, decltype(m.viscosity.rheology)>;
};

/// field::Start<F> of every integrated field F.
template <class List>
struct StartFields;
template <class... Fs>
struct StartFields<TypeList<Fs...>> {
  using type = TypeList<field::Start<typename Fs::field>...>;
};
template <class List>
using start_fields_t = typename StartFields<List>::type;

template <int Dim, class... Ps>
struct Composition {
  static_assert((Policy<Ps> && ...),
                "silt::Solver: every policy must name its family, e.g. "
                "`using family = silt::family::kernel;` (see silt/core/family.hpp)");
  static_assert((known_family_v<family_of_t<Ps>> && ...),
                "silt::Solver: a policy names a family that silt does not know");
  static_assert(((count_family_v<family_of_t<Ps>, Ps...> == 1) && ...),
                "silt::Solver: two policies of the same family were given");

  using precision = pick_t<family::precision, Precision<double>, Ps...>;
  using scalar_type = typename precision::scalar;
  using kernel = pick_t<family::kernel, silt::kernel::WendlandC2, Ps...>;
  using equation_of_state = pick_t<family::equation_of_state, eos::Tait, Ps...>;
  using viscosity = pick_t<family::viscosity, silt::viscosity::Artificial, Ps...>;
  using turbulence = pick_t<family::turbulence, silt::turbulence::None, Ps...>;
  using boundary = pick_t<family::boundary, silt::boundary::Dynamic, Ps...>;
  using density_diffusion = pick_t<family::density_diffusion, diffusion::None, Ps...>;
  using integrator = pick_t<family::integrator, silt::integrator::PredictorCorrector, Ps...>;
  using phases = pick_t<family::phases, silt::phase::Single, Ps...>;
  /// The materials the solver asks for per-material physics (phase/concept.hpp).
  using materials = phase::bind_t<phases, equation_of_state, viscosity>;
  using effective_pressure =
      pick_t<family::effective_pressure, silt::effective_pressure::Total, Ps...>;
  using viscous_stage = pick_t<family::viscous_stage, silt::viscous_stage::Explicit, Ps...>;
  using transport = pick_t<family::transport, silt::transport::None, Ps...>;
  using decomposition = pick_t<family::decomposition, silt::decomposition::SingleProcess, Ps...>;
  static constexpr bool multiphase = materials::count > 1;

  static_assert(!multiphase || (count_family_v<family::equation_of_state, Ps...> == 0 &&
                                count_family_v<family::viscosity, Ps...> == 0),
                "silt::Solver: a multi-phase policy carries each phase's equation of state and "
                "rheology; name no equation_of_state or viscosity policy beside it");
  static_assert(!effective_pressure::enabled || SaturatedMaterials<materials>,
                "silt::Solver: an effective-pressure model needs a water phase "
                "(silt::phase::WaterSediment); dry granular flow uses the default "
                "effective_pressure::Total");

  static_assert(KernelPolicy<kernel, Dim, scalar_type>,
                "silt::Solver: the kernel policy does not satisfy silt::KernelPolicy "
                "(see silt/kernel/concept.hpp)");
  static_assert(EquationOfState<equation_of_state, scalar_type>,
                "silt::Solver: the equation-of-state policy does not satisfy "
                "silt::EquationOfState (see silt/eos/concept.hpp)");
  static_assert(ViscosityPolicy<viscosity, Dim, scalar_type>,
                "silt::Solver: the viscosity policy does not satisfy silt::ViscosityPolicy "
                "(see silt/viscosity/concept.hpp)");
  static_assert(TurbulencePolicy<turbulence>,
                "silt::Solver: the turbulence policy does not satisfy silt::TurbulencePolicy "
                "(see silt/turbulence/concept.hpp)");
  static_assert(DiffusionPolicy<density_diffusion, Dim, scalar_type>,
                "silt::Solver: the density-diffusion policy does not satisfy "
                "silt::DiffusionPolicy (see silt/diffusion/concept.hpp)");
  static_assert(EffectivePressurePolicy<effective_pressure>,
                "silt::Solver: the effective-pressure policy does not satisfy "
                "silt::EffectivePressurePolicy (see silt/effective_pressure/concept.hpp)");
  static_assert(ViscousStagePolicy<viscous_stage>,
                "silt::Solver: the viscous-stage policy does not satisfy "
                "silt::ViscousStagePolicy (see silt/viscous_stage/concept.hpp)");
  static_assert(IntegratorPolicy<integrator>,
                "silt::Solver: the integrator policy does not satisfy silt::IntegratorPolicy "
                "(see silt/integrator/concept.hpp)");
  static_assert(TransportPolicy<transport>,
                "silt::Solver: the transport policy does not satisfy silt::TransportPolicy "
                "(see silt/transport/concept.hpp)");
  static_assert(!viscous_stage::implicit || materials::linear_viscous_term,
                "silt::Solver: an implicit viscous stage needs a viscosity linear in the pair's "
                "relative velocity: viscosity::Laminar, viscosity::Rheological<R> or a phase "
                "policy (not Artificial, not StressDivergence)");

  /// Every field the time integrator advances from its rate (core/integrated.hpp).
  using integrated = unique_concat_t<core_integrated, typename policy_integrated<turbulence>::type,
                                     typename policy_integrated<boundary>::type,
                                     typename policy_integrated<density_diffusion>::type,
                                     typename policy_integrated<materials>::type,
                                     typename policy_integrated<effective_pressure>::type,
                                     typename policy_integrated<viscous_stage>::type,
                                     typename policy_integrated<transport>::type>;

  /// Whether the gradient pass runs (a per-particle viscosity, or turbulence). (Read so that a
  /// phase policy without gradient_pass still reaches the PhasePolicy check below.)
  static constexpr bool gradient_pass = turbulence::enabled || requires {
    requires bool(materials::gradient_pass);
  };
  /// Passes over the neighbours per force evaluation.
  static constexpr int neighbour_passes =
      1 + int{gradient_pass} + int{wall_pass_v<boundary>} + int{viscous_stage::implicit} +
      rates_passes_v<turbulence, boundary, density_diffusion, materials, effective_pressure,
                     viscous_stage, transport>;
  /// Whether the passes scan a neighbour list (Solver::neighbour_list).
  static constexpr bool neighbour_list = neighbour_passes > 2;
  /// Whether the list is kept from step to step, the particles sorted again only once one has
  /// moved far enough (neighbour::Neighbours::sort_if_moved): on one process. A distributed
  /// decomposition sorts at every step, as it exchanges particles.
  static constexpr bool list_kept_between_steps = neighbour_list && !decomposition::distributed;

  using core_fields =
      TypeList<field::Id, field::Position, field::Velocity, field::Density, field::Pressure,
               field::Mass, field::ParticleKind, field::Acceleration, field::DensityRate>;
  using sort_fields =
      std::conditional_t<list_kept_between_steps, TypeList<field::SortPosition>, TypeList<>>;
  using field_list = unique_concat_t<
      core_fields, sort_fields, typename policy_fields<turbulence>::type,
      typename policy_fields<boundary>::type, typename policy_fields<density_diffusion>::type,
      typename policy_fields<integrator>::type, typename policy_fields<materials>::type,
      typename policy_fields<effective_pressure>::type, typename policy_fields<viscous_stage>::type,
      typename policy_fields<transport>::type, start_fields_t<integrated>>;
  using particles = ParticleSet<Dim, scalar_type, field_list>;

  static_assert(BoundaryPolicy<boundary, particles>,
                "silt::Solver: the boundary policy does not satisfy silt::BoundaryPolicy "
                "(see silt/boundary/concept.hpp)");
  static_assert(PhasePolicy<materials, Dim, scalar_type, particles>,
                "silt::Solver: the phase policy does not satisfy silt::PhasePolicy "
                "(see silt/phase/concept.hpp)");
  static_assert(DecompositionPolicy<decomposition, particles>,
                "silt::Solver: the decomposition policy does not satisfy "
                "silt::DecompositionPolicy (see silt/decomposition/concept.hpp)");
  // An effective-pressure model that reaches beyond a process's neighbours must say it
  // distributes (it reduces through the decomposition).
  static_assert(!decomposition::distributed || !effective_pressure::enabled ||
                    distributes_v<effective_pressure>,
                "silt::Solver: a distributed decomposition does not yet support this "
                "effective-pressure model");
};

}  // namespace silt::detail
