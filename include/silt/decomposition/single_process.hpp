// SPDX-License-Identifier: MIT
/// @file
/// One process holds every particle (the default decomposition): no halo, no communication.
#pragma once

#include <silt/core/family.hpp>
#include <silt/core/types.hpp>
#include <vector>

namespace silt::decomposition {

/// Every particle on this process: each step only sorts the particles into cells, where they
/// have moved far enough (neighbour::Neighbours::sort_if_moved).
struct SingleProcess {
  using family = silt::family::decomposition;
  static constexpr bool distributed = false;
  void validate() const {}
  template <class Particles, class Neighbours>
  void adopt(Particles& /*particles*/, Neighbours& /*neighbours*/) {}
  template <class Particles, class Neighbours>
  void distribute(Particles& particles, Neighbours& neighbours) {
    neighbours.sort_if_moved(particles);
  }
  template <class Particles>
  void update_halo(Particles& /*particles*/) {}
  template <class Particles>
  void drop_halo(Particles& /*particles*/) {}
  [[nodiscard]] static constexpr bool owns(Index /*i*/) { return true; }
  // The process group: this one alone.
  [[nodiscard]] static constexpr int rank() { return 0; }
  [[nodiscard]] static constexpr int size() { return 1; }
  template <class T>
  [[nodiscard]] static constexpr T min(T value) {
    return value;
  }
  template <class T>
  [[nodiscard]] static constexpr T max(T value) {
    return value;
  }
  template <class T>
  [[nodiscard]] static constexpr T sum(T value) {
    return value;
  }
  template <class T>
  static void sum_each(std::vector<T>& /*values*/) {}
  template <class T>
  static void max_each(std::vector<T>& /*values*/) {}
  /// After restore_state: nothing to hand out.
  template <class Particles, class Neighbours>
  void readopt(Particles& particles, Neighbours& neighbours) {
    neighbours.resume(particles);
  }
  template <class F>
  void agree(F&& check) {
    check();
  }
};

}  // namespace silt::decomposition
