// SPDX-License-Identifier: MIT
/// @file
/// No transported scalar (the default): no field, no pass.
#pragma once

#include <silt/core/family.hpp>

namespace silt::transport {

/// The flow carries nothing but its own state.
struct None {
  using family = silt::family::transport;
  void validate() const {}
};

}  // namespace silt::transport
