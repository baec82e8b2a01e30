// SPDX-License-Identifier: MIT
// Must NOT compile: a decomposition policy that cannot say which particles it owns.
// Expected diagnostic: "the decomposition policy does not satisfy silt::DecompositionPolicy".
#include <silt/silt.hpp>

struct Ownerless {
  using family = silt::family::decomposition;
  static constexpr bool distributed = false;
  void validate() const {}
  template <class T>
  T min(T value) const {
    return value;
  }
  template <class Particles>
  void update_halo(Particles&) {}
  template <class Particles>
  void drop_halo(Particles&) {}
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, Ownerless>::field_bytes_per_particle();
