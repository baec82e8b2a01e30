// SPDX-License-Identifier: MIT
/// @file
/// What an example needs to run under mpirun when built with SILT_WITH_MPI (CMake links it to
/// silt::distributed): its solver with distributed::Mpi added, and MPI started for main().
/// Without SILT_WITH_MPI both are the single-process ones.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <silt/app/command_line.hpp>
#include <silt/solver/solver.hpp>
#include <vector>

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

/// Whether this process writes the example's outputs and reports (the first, or the only
/// one); every other process is made quiet.
template <class S>
[[nodiscard]] bool reporting_process(const S& solver, app::RunOptions& options) {
  const bool first = solver.decomposition().rank() == 0;
  if (!first) options.quiet = true;
  return first;
}

/// Each entry of `values` the largest over the processes of `group` (a solver's
/// decomposition), NaN (nothing there) counting as less than any number.
template <class Group>
void max_over_processes(std::vector<double>& values, const Group& group) {
  constexpr double none = -std::numeric_limits<double>::infinity();
  for (double& value : values)
    if (std::isnan(value)) value = none;
  group.max_each(values);
  for (double& value : values)
    if (value == none) value = std::numeric_limits<double>::quiet_NaN();
}

/// The largest `value` over the processes of `group`; nullopt where no process has one.
template <class Group>
[[nodiscard]] std::optional<double> max_over_processes(std::optional<double> value,
                                                       const Group& group) {
  constexpr double none = -std::numeric_limits<double>::infinity();
  const double largest = group.max(value.value_or(none));
  if (largest == none) return std::nullopt;
  return largest;
}

}  // namespace silt::examples
