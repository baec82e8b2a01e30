// SPDX-License-Identifier: MIT
/// @file
/// Sorting `Solver<Dim, Policies...>`'s policies into families and checking each contract.
#pragma once

#include <concepts>
#include <silt/boundary/dynamic.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/policy.hpp>
#include <silt/core/precision.hpp>
#include <silt/diffusion/none.hpp>
#include <silt/effective_pressure/total.hpp>
#include <silt/eos/concept.hpp>
#include <silt/eos/tait.hpp>
#include <silt/integrator/predictor_corrector.hpp>
#include <silt/kernel/concept.hpp>
#include <silt/kernel/wendland_c2.hpp>
#include <silt/phase/single.hpp>
#include <silt/turbulence/none.hpp>
#include <silt/viscosity/artificial.hpp>
#include <silt/viscosity/concept.hpp>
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
               family::phases, family::effective_pressure, family::viscous_stage>;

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

/// A boundary policy states whether its particles enter the SPH sums.
template <class B>
concept BoundaryPolicy = std::is_same_v<typename B::family, family::boundary> &&
    requires(const B& b) {
  { B::in_sph_sums } -> std::convertible_to<bool>;
  { B::no_slip } -> std::convertible_to<bool>;
  { B::extrapolated_pressure } -> std::convertible_to<bool>;
  b.validate();
};

/// Turbulence and diffusion policies say whether they run at all.
template <class P, class F>
concept SwitchablePolicy = std::is_same_v<typename P::family, F> && requires(const P& p) {
  { P::enabled } -> std::convertible_to<bool>;
  p.validate();
};

/// A viscous-stage policy says whether the viscous term is solved implicitly.
template <class S>
concept ViscousStagePolicy = std::is_same_v<typename S::family, family::viscous_stage> &&
    requires(const S& s) {
  { S::implicit } -> std::convertible_to<bool>;
  s.validate();
};

template <class I>
concept IntegratorPolicy = std::is_same_v<typename I::family, family::integrator> &&
    requires(const I& i) {
  i.validate();
};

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
  using effective_pressure =
      pick_t<family::effective_pressure, silt::effective_pressure::Total, Ps...>;
  using viscous_stage = pick_t<family::viscous_stage, silt::viscous_stage::Explicit, Ps...>;
  static constexpr bool multiphase = phases::count > 1;

  static_assert(!multiphase || (count_family_v<family::equation_of_state, Ps...> == 0 &&
                                count_family_v<family::viscosity, Ps...> == 0),
                "silt::Solver: a multi-phase policy carries each phase's equation of state and "
                "rheology; name no equation_of_state or viscosity policy beside it");
  static_assert(multiphase || !effective_pressure::enabled,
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
  static_assert(SwitchablePolicy<turbulence, family::turbulence>,
                "silt::Solver: the turbulence policy needs `static constexpr bool enabled` and "
                "validate()");
  static_assert(BoundaryPolicy<boundary>,
                "silt::Solver: the boundary policy needs `static constexpr bool in_sph_sums`, "
                "`static constexpr bool no_slip`, `static constexpr bool extrapolated_pressure` "
                "and validate()");
  static_assert(!boundary::extrapolated_pressure || boundary::no_slip,
                "silt::Solver: a boundary policy with extrapolated_pressure must also be no_slip: "
                "the wall update that extrapolates the pressure runs only for no-slip walls");
  static_assert(SwitchablePolicy<density_diffusion, family::density_diffusion>,
                "silt::Solver: the density-diffusion policy needs `static constexpr bool enabled` "
                "and validate()");
  static_assert(ViscousStagePolicy<viscous_stage>,
                "silt::Solver: the viscous-stage policy needs `static constexpr bool implicit` "
                "and validate()");
  static_assert(!viscous_stage::implicit || multiphase || linear_viscosity_v<viscosity>,
                "silt::Solver: an implicit viscous stage needs a viscosity linear in the pair's "
                "relative velocity: viscosity::Laminar, viscosity::Rheological<R> or a phase "
                "policy (not Artificial, not StressDivergence)");
  static_assert(IntegratorPolicy<integrator>,
                "silt::Solver: the integrator policy needs advance(system) and validate()");

  using core_fields = TypeList<field::Id, field::Position, field::Velocity, field::Density,
                               field::Pressure, field::PressureTerm, field::Mass,
                               field::ParticleKind, field::Acceleration, field::DensityRate>;
  using field_list = unique_concat_t<
      core_fields, typename policy_fields<equation_of_state>::type,
      typename policy_fields<viscosity>::type, typename policy_fields<turbulence>::type,
      typename policy_fields<boundary>::type, typename policy_fields<density_diffusion>::type,
      typename policy_fields<integrator>::type, typename policy_fields<phases>::type,
      typename policy_fields<effective_pressure>::type,
      typename policy_fields<viscous_stage>::type>;
};

}  // namespace silt::detail
