// SPDX-License-Identifier: MIT
/// @file
/// Policy family tags. Every policy names its family with `using family = silt::family::<tag>;`
/// so that `Solver<Dim, Policies...>` can sort policies given in any order.
#pragma once

namespace silt::family {

struct precision {};           ///< Scalar type: float or double.
struct kernel {};              ///< Smoothing kernel W(r, h).
struct equation_of_state {};   ///< Pressure from density.
struct viscosity {};           ///< Viscous momentum term.
struct turbulence {};          ///< Sub-particle-scale stress (none by default).
struct boundary {};            ///< Wall model.
struct density_diffusion {};   ///< Diffusive term in the continuity equation (none by default).
struct integrator {};          ///< Time integration scheme.
struct rheology {};            ///< Apparent viscosity eta(|gamma_dot|, p) of one material.
struct phases {};              ///< Materials in the flow: one fluid, or water and sediment.
struct effective_pressure {};  ///< Pressure that drives the sediment rheology.
struct viscous_stage {};       ///< How the viscous term is integrated: explicit or implicit.
struct transport {};           ///< Scalars carried by the flow with rates of their own (none).
struct decomposition {};       ///< How the particles are shared among processes (one by default).

}  // namespace silt::family
