// SPDX-License-Identifier: MIT
/// @file
/// What an example needs to run under mpirun when built with SILT_WITH_MPI (CMake links it to
/// silt::distributed): its solver with distributed::Mpi added, and MPI started for main().
/// Without SILT_WITH_MPI both are the single-process ones.
#pragma once

#include <silt/solver/solver.hpp>

#ifdef SILT_WITH_MPI
#include <silt/distributed/mpi.hpp>
#endif

namespace silt::examples {

template <class S>
struct OnProcesses {
  using type = S;
};
#ifdef SILT_WITH_MPI
template <int Dim, class... Policies>
struct OnProcesses<silt::Solver<Dim, Policies...>> {
  using type = silt::Solver<Dim, Policies..., distributed::Mpi>;
};
#endif
/// Solver S, shared among the MPI processes where the example is built with SILT_WITH_MPI.
template <class S>
using on_processes_t = typename OnProcesses<S>::type;

/// MPI from construction to destruction where built with SILT_WITH_MPI; otherwise nothing.
class Processes {
 public:
  Processes([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv)
#ifdef SILT_WITH_MPI
      : session_(argc, argv)
#endif
  {
  }

 private:
#ifdef SILT_WITH_MPI
  distributed::Session session_;
#endif
};

}  // namespace silt::examples
