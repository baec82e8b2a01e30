// SPDX-License-Identifier: MIT
/// @file
/// Integrated fields: a particle field that the time integrator advances from its rate field.
#pragma once

#include <silt/core/detail/type_list.hpp>
#include <silt/core/fields.hpp>

namespace silt {

/// How a scheme may advance an integrated field over a (sub)step dt from its rate.
namespace integrated_form {
/// f = f_0 + dt D f / Dt.
struct Linear {};
/// The rate is proportional to the field (D f / Dt = q f, as for density by continuity):
/// integrator::Symplectic uses f = f_0 (2 + q dt) / (2 - q dt) at its closing stage (Crespo et al.
/// 2015, DualSPHysics), every other stage f_0 + dt D f / Dt.
struct Relative {};
}  // namespace integrated_form

/// A field advanced in time from its rate: Field and Rate are field tags of the same element type
/// (Rate transient, recomputed by every force evaluation); Form an integrated_form. A policy
/// lists its integrated fields as `using integrated = silt::detail::TypeList<Integrated<...>>;`
/// (and the tags themselves in its `fields`); the integrator advances each, keeping its
/// start-of-step copy in field::Start<Field>. Position is not one of them: every scheme moves it
/// with the velocity in its own way.
template <class Field, class Rate, class Form = integrated_form::Linear>
struct Integrated {
  using field = Field;
  using rate = Rate;
  using form = Form;
};

/// The integrated fields every composition has: velocity from the acceleration, density from
/// the continuity equation.
using core_integrated =
    detail::TypeList<Integrated<field::Velocity, field::Acceleration>,
                     Integrated<field::Density, field::DensityRate, integrated_form::Relative>>;

/// The integrated fields a policy declares (an empty list when it declares none).
template <class P>
struct policy_integrated {
  using type = detail::TypeList<>;
};
template <class P>
requires requires { typename P::integrated; }
struct policy_integrated<P> {
  using type = typename P::integrated;
};

}  // namespace silt
