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

/// Appends values[i] for each i of `which`, in order, as their bytes, to `bytes`. The values are
/// plain: scalars, enums and fixed-size Eigen types (not trivially copyable by the letter of the
/// standard, but a fixed-size array of scalars), copied as their bytes, as io/checkpoint.hpp
/// writes them.
template <class Values>
void append_values(const Values& values, std::span<const Index> which,
                   std::vector<std::byte>& bytes) {
  using T = std::remove_cvref_t<decltype(values[0])>;
  std::size_t at = bytes.size();
  bytes.resize(at + which.size() * sizeof(T));
  for (const Index i : which) {
    std::memcpy(bytes.data() + at, &values[i], sizeof(T));
    at += sizeof(T);
  }
}

/// Writes values[slots[0]], values[slots[1]], ... from `bytes` as append_values wrote them;
/// returns the bytes read.
template <class Values>
std::size_t read_values(Values& values, std::span<const std::byte> bytes,
                        std::span<const Index> slots) {
  using T = std::remove_cvref_t<decltype(values[0])>;
  std::size_t at = 0;
  for (const Index i : slots) {
    std::memcpy(static_cast<void*>(&values[i]), bytes.data() + at, sizeof(T));
    at += sizeof(T);
  }
  return at;
}

/// Appends every field (in the set's declaration order, each field's values for `which` in
/// order) of particles `which` to `bytes`: ParticleSet::bytes_per_particle() bytes a particle.
template <class Particles>
void pack(const Particles& particles, std::span<const Index> which, std::vector<std::byte>& bytes) {
  particles.for_each_field(
      [&](auto /*tag*/, const auto& column) { append_values(column, which, bytes); });
}

/// Writes the particles `bytes` holds (as pack wrote them, slots.size() particles) into
/// particles slots[0], slots[1], ..., which exist already.
template <class Particles>
void unpack(Particles& particles, std::span<const std::byte> bytes, std::span<const Index> slots) {
  std::size_t at = 0;
  particles.for_each_field(
      [&](auto /*tag*/, auto& column) { at += read_values(column, bytes.subspan(at), slots); });
}

}  // namespace silt::distributed
