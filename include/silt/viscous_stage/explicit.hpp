// SPDX-License-Identifier: MIT
/// @file
/// The viscous term integrated explicitly with the other forces (the default).
#pragma once

#include <silt/core/family.hpp>

namespace silt::viscous_stage {

/// The viscous pair term is part of every force evaluation, and the time step obeys the
/// viscous bound dt <= 0.125 h^2 / nu_max (NOTES.md) besides the CFL and force bounds.
struct Explicit {
  using family = silt::family::viscous_stage;
  static constexpr bool implicit = false;
  template <int Dim, class Scalar>
  struct Workspace {};

  /// Nothing to solve.
  template <class System, class Workspace, class Scalar>
  void solve(System&, Workspace&, Scalar) const {}

  void validate() const {}
};

}  // namespace silt::viscous_stage
