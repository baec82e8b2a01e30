// SPDX-License-Identifier: MIT
// Time per step of the MARIN 3D dam break (examples/dam_break_3d) shared among MPI processes by
// distributed::Mpi: the measurements of docs/scaling.md.
//
//   mpirun -np P distributed_steps DX STEPS [THREADS]
//
// Runs 10 steps untimed, then STEPS timed, with THREADS threads per process (default 1), and
// prints one line from rank 0: processes, threads, particles, the largest and mean particles
// per process, the mean halo per process and the bytes each halo update sends from it, and the
// median and mean wall time per step.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <silt/distributed/mpi.hpp>
#include <silt/silt.hpp>
#include <string>
#include <vector>

#include "dam_break_3d/dam_break_3d.hpp"

int main(int argc, char** argv) {
  silt::distributed::Session session(argc, argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: mpirun -np P %s DX STEPS [THREADS]\n", argv[0]);
    return 2;
  }
  silt::examples::MarinDamBreak setup;
  setup.dx = std::atof(argv[1]);
  const int steps = std::atoi(argv[2]);
  silt::parallel::set_thread_count(argc > 3 ? std::atoi(argv[3]) : 1);
  using Shared = silt::Solver<3, silt::diffusion::DeltaSph, silt::distributed::Mpi>;
  auto solver = setup.make_solver<Shared>(silt::distributed::Mpi());
  const auto& d = solver.decomposition();
  for (int s = 0; s < 10; ++s) solver.step();
  std::vector<double> wall;
  std::uint64_t halo = 0;
  for (int s = 0; s < steps; ++s) {
    MPI_Barrier(d.communicator());
    const auto start = std::chrono::steady_clock::now();
    solver.step();
    MPI_Barrier(d.communicator());
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    halo += d.halo_size();
  }
  const auto local = static_cast<std::uint64_t>(solver.size());
  const std::uint64_t total = d.sum(local), most = d.max(local);
  const double mean_halo = static_cast<double>(d.sum(halo)) / steps / d.size();
  std::vector<double> sorted = wall;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0;
  for (const double w : wall) sum += w;
  if (d.rank() == 0)
    std::printf(
        "processes %d threads %d particles %llu most_per_process %llu mean_per_process %.0f "
        "halo_per_process %.0f halo_update_bytes %.0f median_step_s %.5f mean_step_s %.5f\n",
        d.size(), silt::parallel::thread_count(), static_cast<unsigned long long>(total),
        static_cast<unsigned long long>(most), static_cast<double>(total) / d.size(), mean_halo,
        mean_halo * Shared::Particles::bytes_per_particle(), sorted[sorted.size() / 2],
        sum / steps);
  return 0;
}
