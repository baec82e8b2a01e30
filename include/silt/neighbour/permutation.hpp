// SPDX-License-Identifier: MIT
/// @file
/// Reordering particle fields by the slot order a CellList build returns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace silt::neighbour {

/// Scratch memory for apply_permutation, shared by fields of every element type and kept from
/// call to call (no allocation while N does not grow).
class PermutationBuffer {
 public:
  /// Storage for n elements of T.
  template <class T>
  [[nodiscard]] T* storage(std::size_t n) {
    static_assert(std::is_trivially_destructible_v<T> && alignof(T) <= alignof(Block));
    blocks_.resize((n * sizeof(T) + sizeof(Block) - 1) / sizeof(Block));
    return std::launder(reinterpret_cast<T*>(blocks_.data()));
  }
  [[nodiscard]] std::size_t capacity_bytes() const { return blocks_.capacity() * sizeof(Block); }

 private:
  struct alignas(64) Block {
    std::byte bytes[64];
  };
  std::vector<Block> blocks_;
};

/// Reorders `field` so that field_new[k] = field_old[order[k]], through `buffer`. Throws
/// std::invalid_argument if order.size() != field.size(); `order` must be a permutation of
/// 0..N-1 (as CellList::build writes it).
template <class T, class Allocator>
void apply_permutation(std::vector<T, Allocator>& field, std::span<const Index> order,
                       PermutationBuffer& buffer) {
  if (order.size() != field.size())
    throw std::invalid_argument(
        "silt::neighbour::apply_permutation: order.size() = " + std::to_string(order.size()) +
        " must equal field.size() = " + std::to_string(field.size()));
  T* scratch = buffer.storage<T>(order.size());
  const auto count = static_cast<std::int64_t>(order.size());
  parallel::for_each(count, [&](std::int64_t k) { new (scratch + k) T(field[order[k]]); });
  parallel::for_each(count, [&](std::int64_t k) { field[k] = scratch[k]; });
}

}  // namespace silt::neighbour
