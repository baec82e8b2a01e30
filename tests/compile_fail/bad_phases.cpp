// SPDX-License-Identifier: MIT
// Must NOT compile: a two-material phase policy with equations of state but none of the pair
// forms (continuity, pressure and viscous terms) that the materials own.
// Expected diagnostic: "the phase policy does not satisfy silt::PhasePolicy".
#include <silt/silt.hpp>

struct TwoFluids {
  using family = silt::family::phases;
  static constexpr int count = 2;
  silt::eos::Tait light{}, heavy{};
  const silt::eos::Tait& eos(std::uint8_t phase) const { return phase == 0 ? light : heavy; }
  void validate() const {}
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, TwoFluids>::field_bytes_per_particle();
