// SPDX-License-Identifier: MIT
/// @file
/// The MPI calls silt makes (MPI 3.1 standard): start and stop, reductions, and every process
/// sending bytes to every other.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace silt::distributed {

/// Starts MPI for main() and ends it on leaving: `silt::distributed::Session session(argc, argv);`.
/// Does nothing where MPI runs already. silt calls MPI from the thread that started it only
/// (MPI_THREAD_FUNNELED), while its thread team (core/parallel.hpp) runs the passes.
class Session {
 public:
  Session(int& argc, char**& argv) {
    int running = 0;
    MPI_Initialized(&running);
    if (running) return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    started_ = true;
    if (provided < MPI_THREAD_FUNNELED)
      throw std::runtime_error("silt::distributed::Session: MPI gives no MPI_THREAD_FUNNELED");
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  ~Session() {
    if (started_) MPI_Finalize();
  }

 private:
  bool started_ = false;
};

/// The MPI datatype of T.
template <class T>
[[nodiscard]] MPI_Datatype mpi_type() {
  if constexpr (std::is_same_v<T, double>)
    return MPI_DOUBLE;
  else if constexpr (std::is_same_v<T, float>)
    return MPI_FLOAT;
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return MPI_UINT64_T;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return MPI_INT64_T;
  else if constexpr (std::is_same_v<T, int>)
    return MPI_INT;
  else
    static_assert(!sizeof(T), "silt::distributed::mpi_type: no MPI datatype for this type");
}

/// The rank and the number of processes of `comm`.
[[nodiscard]] inline int rank_of(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}
[[nodiscard]] inline int size_of(MPI_Comm comm) {
  int size = 0;
  MPI_Comm_size(comm, &size);
  return size;
}

/// `value` combined over every process of `comm` by `op` (MPI_MIN, MPI_MAX, MPI_SUM).
template <class T>
[[nodiscard]] T all_reduce(MPI_Comm comm, T value, MPI_Op op) {
  T result{};
  MPI_Allreduce(&value, &result, 1, mpi_type<T>(), op, comm);
  return result;
}
/// `values`, element by element, combined over every process of `comm` by `op`.
template <class T>
void all_reduce_in_place(MPI_Comm comm, std::vector<T>& values, MPI_Op op) {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), mpi_type<T>(), op,
                comm);
}

/// Bytes from every process to every process: `send` holds, rank after rank, send_counts[r]
/// bytes for rank r; returns what the others sent, rank after rank, recv_counts[r] bytes from
/// rank r. With `recv_counts` empty the counts are exchanged first (MPI_Alltoall) and stored.
inline std::vector<std::byte> exchange(MPI_Comm comm, const std::vector<std::byte>& send,
                                       const std::vector<int>& send_counts,
                                       std::vector<int>& recv_counts) {
  const auto ranks = static_cast<std::size_t>(size_of(comm));
  if (recv_counts.empty()) {
    recv_counts.assign(ranks, 0);
    MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
  }
  std::vector<int> send_at(ranks, 0);
  std::vector<int> recv_at(ranks, 0);
  std::exclusive_scan(send_counts.begin(), send_counts.end(), send_at.begin(), 0);
  std::exclusive_scan(recv_counts.begin(), recv_counts.end(), recv_at.begin(), 0);
  const std::int64_t total =
      std::accumulate(recv_counts.begin(), recv_counts.end(), std::int64_t{0});
  if (total > std::int64_t{std::numeric_limits<int>::max()})
    throw std::runtime_error("silt::distributed::exchange: more than 2^31 bytes in one exchange");
  std::vector<std::byte> received(static_cast<std::size_t>(total));
  MPI_Alltoallv(send.data(), send_counts.data(), send_at.data(), MPI_BYTE, received.data(),
                recv_counts.data(), recv_at.data(), MPI_BYTE, comm);
  return received;
}

/// `text` of rank `root`, on every process of `comm`.
[[nodiscard]] inline std::string broadcast(MPI_Comm comm, std::string text, int root) {
  auto length = static_cast<std::int64_t>(text.size());
  MPI_Bcast(&length, 1, MPI_INT64_T, root, comm);
  text.resize(static_cast<std::size_t>(length));
  MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, root, comm);
  return text;
}

}  // namespace silt::distributed
