// SPDX-License-Identifier: MIT
/// @file
/// Particles as bytes: every field of chosen particles packed for another process, and back.
#pragma once

#include <cstddef>
#include <cstring>
#include <silt/core/types.hpp>
#include <span>
#include <type_traits>
#include <vector>

namespace silt::distributed {

/// Appends every field (in the set's declaration order, each field's values for `which` in
/// order) of particles `which` to `bytes`: ParticleSet::bytes_per_particle() bytes a particle.
/// The fields' element types are plain values: scalars, enums and fixed-size Eigen types (not
/// trivially copyable by the letter of the standard, but a fixed-size array of scalars), copied
/// as their bytes, as io/checkpoint.hpp writes them.
template <class Particles>
void pack(const Particles& particles, std::span<const Index> which, std::vector<std::byte>& bytes) {
  std::size_t at = bytes.size();
  bytes.resize(at + which.size() * Particles::bytes_per_particle());
  particles.for_each_field([&](auto /*tag*/, const auto& column) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    for (const Index i : which) {
      std::memcpy(bytes.data() + at, &column[i], sizeof(T));
      at += sizeof(T);
    }
  });
}

/// Writes the particles `bytes` holds (as pack wrote them, slots.size() particles) into
/// particles slots[0], slots[1], ..., which exist already.
template <class Particles>
void unpack(Particles& particles, std::span<const std::byte> bytes, std::span<const Index> slots) {
  std::size_t at = 0;
  particles.for_each_field([&](auto /*tag*/, auto& column) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    for (const Index i : slots) {
      std::memcpy(static_cast<void*>(&column[i]), bytes.data() + at, sizeof(T));
      at += sizeof(T);
    }
  });
}

}  // namespace silt::distributed
