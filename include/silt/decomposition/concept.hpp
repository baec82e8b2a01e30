// SPDX-License-Identifier: MIT
/// @file
/// Contract of a decomposition policy: how the particles are shared among processes.
#pragma once

#include <concepts>
#include <silt/core/family.hpp>
#include <silt/core/types.hpp>
#include <type_traits>

namespace silt {

/// A decomposition policy decides which process owns which particle and keeps copies of the
/// neighbours other processes own (the halo) up to date. The solver calls, in this order:
/// ```cpp
/// struct MyDecomposition {
///   using family = silt::family::decomposition;
///   static constexpr bool distributed = ...;  // whether other processes take part
///   void validate() const;
///   // Once, on the whole scene the solver loaded (sorted into cells): keep this process's part.
///   template <class Particles, class Neighbours> void adopt(Particles&, Neighbours&);
///   // At the start of each step: hand particles to their new owners, gather the halo, sort
///   // into cells (Neighbours::sort_particles).
///   template <class Particles, class Neighbours> void distribute(Particles&, Neighbours&);
///   // Before each pass over the neighbours: the halo's copies of every field up to date.
///   template <class Particles> void update_halo(Particles&);
///   // After the step's last stage: the halo dropped, only owned particles left.
///   template <class Particles> void drop_halo(Particles&);
///   // Once after restore_state, on whatever part of the particles this process read.
///   template <class Particles, class Neighbours> void readopt(Particles&, Neighbours&);
///   bool owns(Index i) const;          // particle i is this process's, not a halo copy
///   int rank() const; int size() const;  // this process and the number of processes
///   T min(T), max(T), sum(T) const;    // over all processes
///   void sum_each(std::vector<T>&), max_each(...) const;  // element by element, over all
///   template <class F> void agree(F&& check);  // check() on every process; a SimulationError
///                                              // one of them throws, thrown on all
/// };
/// ```
/// silt::decomposition::SingleProcess is the default; silt::distributed::Mpi
/// (silt/distributed/mpi.hpp, CMake target silt::distributed) runs one box per MPI rank.
template <class D, class Particles>
concept DecompositionPolicy = std::is_same_v<typename D::family, family::decomposition> &&
    requires(D& d, const D& cd, Particles& particles) {
  { D::distributed } -> std::convertible_to<bool>;
  cd.validate();
  { cd.owns(Index{}) } -> std::convertible_to<bool>;
  { cd.min(double{}) } -> std::convertible_to<double>;
  d.update_halo(particles);
  d.drop_halo(particles);
};

}  // namespace silt
