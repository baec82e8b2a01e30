// SPDX-License-Identifier: MIT
/// @file
/// The error a simulation throws when its state can no longer be trusted.
#pragma once

#include <stdexcept>

namespace silt {

/// Thrown when a simulation can no longer be trusted: a non-finite value, a time step that
/// collapsed below the floor, an implicit solve that did not converge. The message names the
/// step and the time, and where it applies the particle (its id and kind) and the field.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace silt
