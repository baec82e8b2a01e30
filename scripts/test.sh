#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The test command (also what CI runs): installs missing Debian build and test dependencies (as
# root; python3-vtk9 for the VTK reader test, OpenMPI for the distributed tests), configures a
# Release build with warnings as errors and silt::distributed (SILT_WITH_MPI), builds the
# tests, examples and benchmarks, and runs ctest (the distributed tests under mpirun). Exits
# with ctest's status.
# Works from any current folder.
#
# Usage: bash scripts/test.sh
# Environment: SILT_BUILD_DIR   build folder, relative to the repository root (default: build)
#              SILT_JOBS        parallel build and test jobs (default: nproc)
#              SILT_TEST_TIMEOUT  seconds per test before ctest kills it (default: 600)
#              SILT_DATA_DIR    measured data (default: the CMake cache default, ../shared/data)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source-path=SCRIPTDIR/..
source scripts/lib/deps.sh

build_dir="${SILT_BUILD_DIR:-build}"
jobs="${SILT_JOBS:-$(nproc)}"
test_timeout="${SILT_TEST_TIMEOUT:-600}"

silt_deps+=("${silt_test_deps[@]}" "${silt_mpi_deps[@]}")
silt_ensure_deps

silt_phase "Configuring (Release, warnings as errors) in $build_dir"
configure_args=(-S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSILT_WARNINGS_AS_ERRORS=ON
  -DSILT_BUILD_TESTS=ON -DSILT_BUILD_EXAMPLES=ON -DSILT_BUILD_BENCHMARKS=ON -DSILT_WITH_MPI=ON)
if [[ -n "${SILT_DATA_DIR:-}" ]]; then
  configure_args+=("-DSILT_DATA_DIR=$SILT_DATA_DIR")
fi
cmake "${configure_args[@]}"

silt_phase "Building with $jobs jobs"
cmake --build "$build_dir" -j "$jobs"

silt_phase "Running the tests ($jobs jobs, ${test_timeout} s per test)"
status=0
ctest --test-dir "$build_dir" --output-on-failure --no-tests=error -j "$jobs" \
  --timeout "$test_timeout" || status=$?

silt_phase "ctest exit status: $status"
exit "$status"
