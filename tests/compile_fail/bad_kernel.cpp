// SPDX-License-Identifier: MIT
// Must NOT compile: a kernel policy whose support radius is not a compile-time constant > 0.
// Expected diagnostic: "the kernel policy does not satisfy silt::KernelPolicy".
#include <silt/silt.hpp>

struct ZeroSupport : silt::kernel::WendlandC2 {
  static constexpr double support_in_h = 0.0;
};
[[maybe_unused]] constexpr auto bytes = silt::Solver<2, ZeroSupport>::field_bytes_per_particle();
