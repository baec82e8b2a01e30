// SPDX-License-Identifier: MIT
// Must NOT compile: a transport policy without validate().
// Expected diagnostic: "the transport policy does not satisfy silt::TransportPolicy".
#include <silt/silt.hpp>

struct Unvalidated {
  using family = silt::family::transport;
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, Unvalidated>::field_bytes_per_particle();
