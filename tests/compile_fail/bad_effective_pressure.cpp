// SPDX-License-Identifier: MIT
// Must NOT compile: an effective-pressure policy that does not say whether it runs (`enabled`).
// Expected diagnostic: "the effective-pressure policy does not satisfy
// silt::EffectivePressurePolicy".
#include <silt/silt.hpp>

struct Unsaid {
  using family = silt::family::effective_pressure;
  void validate() const {}
};
[[maybe_unused]] constexpr auto bytes =
    silt::Solver<2, silt::phase::WaterSediment<silt::rheology::MuI>,
                 Unsaid>::field_bytes_per_particle();
