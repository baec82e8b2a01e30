// SPDX-License-Identifier: MIT
// Must NOT compile: an integrator without validate().
// Expected diagnostic: "the integrator policy does not satisfy silt::IntegratorPolicy".
#include <silt/silt.hpp>

struct Unchecked {
  using family = silt::family::integrator;
  template <class System>
  auto advance(System& system) const {
    return system.evaluate_rates();
  }
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, Unchecked>::field_bytes_per_particle();
