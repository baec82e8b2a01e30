// SPDX-License-Identifier: MIT
// Must NOT compile: an enabled density-diffusion policy without its pair term density_rate().
// Expected diagnostic: "the density-diffusion policy does not satisfy silt::DiffusionPolicy".
#include <silt/silt.hpp>

struct NoTerm {
  using family = silt::family::density_diffusion;
  static constexpr bool enabled = true;
  void validate() const {}
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, NoTerm>::field_bytes_per_particle();
