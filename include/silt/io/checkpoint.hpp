// SPDX-License-Identifier: MIT
/// @file
/// Checkpoints: the persistent particle state of a solver, versioned and checksummed, so that a
/// resumed run ends bit-identical to an uninterrupted one.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <silt/core/fields.hpp>
#include <silt/io/atomic_file.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace silt::io {

/// Version of the checkpoint layout; a reader refuses any other.
inline constexpr std::uint32_t checkpoint_version = 1;

/// 64-bit FNV-1a hash (Fowler, Noll & Vo), continued from `hash`.
[[nodiscard]] inline std::uint64_t fnv1a(const void* data, std::size_t size,
                                         std::uint64_t hash = 14695981039346656037ull) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211ull;
  }
  return hash;
}

namespace detail {

inline constexpr char checkpoint_magic[8] = {'S', 'I', 'L', 'T', 'C', 'K', 'P', 'T'};

template <class T>
void append_raw(std::string& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

/// Reads from a byte buffer, throwing a clear error at the first byte past its end.
class Reader {
 public:
  Reader(std::string_view bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}
  template <class T>
  T read() {
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  const char* take(std::size_t size) {
    if (size > bytes_.size() - offset_)
      throw std::invalid_argument("checkpoint " + source_ + " is truncated");
    const char* at = bytes_.data() + offset_;
    offset_ += size;
    return at;
  }
  [[nodiscard]] std::size_t offset() const { return offset_; }

 private:
  std::string_view bytes_;
  std::string source_;
  std::size_t offset_ = 0;
};

}  // namespace detail

/// Hash of the persistent state (time, steps and every persistent field: Solver::persistent),
/// for summary.json:
/// two runs with equal hashes ended in bit-identical states. With a distributed decomposition
/// it is the sum over the particles of each one's hash (combined over the processes), so that
/// it depends on neither the storage order nor the number of processes.
template <class Solver>
[[nodiscard]] std::uint64_t state_hash(const Solver& solver) {
  const double time = solver.time();
  const auto steps = static_cast<std::uint64_t>(solver.steps());
  std::uint64_t hash = fnv1a(&time, sizeof time);
  hash = fnv1a(&steps, sizeof steps, hash);
  const auto& particles = solver.particles();
  if constexpr (Solver::distributed) {
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      std::uint64_t one = hash;
      particles.for_each_field([&](auto tag, const auto& column) {
        if constexpr (Solver::template persistent<decltype(tag)>)
          one = fnv1a(&column[i], sizeof(column[i]), one);
      });
      sum += one;
    }
    return solver.decomposition().sum(sum);
  } else {
    particles.for_each_field([&](auto tag, const auto& column) {
      if constexpr (Solver::template persistent<decltype(tag)>)
        hash = fnv1a(column.data(), column.size() * sizeof(column[0]), hash);
    });
    return hash;
  }
}

namespace detail {
/// The file of piece k of a distributed checkpoint at `path`: "<path>.<k>".
[[nodiscard]] inline std::filesystem::path piece_path(const std::filesystem::path& path, int k) {
  return std::filesystem::path(path.string() + "." + std::to_string(k));
}
inline constexpr std::string_view pieces_header = "silt checkpoint pieces ";
}  // namespace detail

/// Writes the solver's persistent state to `path` atomically: magic, version, dimension,
/// scalar size, particle count, time, steps, where the integrator carries the rates from step
/// to step (Solver::carries_rates) the step they bound, then each persistent field
/// (Solver::persistent: name, element size, bytes), then an FNV-1a checksum of everything
/// before it.
template <class Solver>
void write_checkpoint_file(const Solver& solver, const std::filesystem::path& path) {
  std::string out(detail::checkpoint_magic, sizeof detail::checkpoint_magic);
  detail::append_raw(out, checkpoint_version);
  detail::append_raw(out, static_cast<std::uint32_t>(Solver::dimension));
  detail::append_raw(out, static_cast<std::uint32_t>(sizeof(typename Solver::scalar_type)));
  detail::append_raw(out, static_cast<std::uint64_t>(solver.size()));
  detail::append_raw(out, solver.time());
  detail::append_raw(out, static_cast<std::uint64_t>(solver.steps()));
  if constexpr (Solver::carries_rates)
    detail::append_raw(out, solver.rates_current() ? double(solver.rates_time_step()) : 0.0);
  solver.particles().for_each_field([&](auto tag, const auto& column) {
    using Tag = decltype(tag);
    if constexpr (Solver::template persistent<Tag>) {
      const std::string_view name = Tag::name;
      detail::append_raw(out, static_cast<std::uint32_t>(name.size()));
      out.append(name);
      detail::append_raw(out, static_cast<std::uint32_t>(sizeof(column[0])));
      out.append(reinterpret_cast<const char*>(column.data()), column.size() * sizeof(column[0]));
    }
  });
  detail::append_raw(out, fnv1a(out.data(), out.size()));
  write_file_atomically(path, out);
}

/// Writes the solver's persistent state to `path` (write_checkpoint_file). With a distributed
/// decomposition every process writes its particles to piece "<path>.<rank>", and then the
/// first process writes `path` itself, one line naming the number of pieces; every process
/// must call it.
template <class Solver>
void write_checkpoint(const Solver& solver, const std::filesystem::path& path) {
  if constexpr (Solver::distributed) {
    const auto& group = solver.decomposition();
    write_checkpoint_file(solver, detail::piece_path(path, group.rank()));
    static_cast<void>(group.sum(1));  // every piece written before the list of them
    if (group.rank() == 0)
      write_file_atomically(
          path, std::string(detail::pieces_header) + std::to_string(group.size()) + "\n");
  } else {
    write_checkpoint_file(solver, path);
  }
}

namespace detail {
/// What one checkpoint file holds.
template <class Particles>
struct CheckpointState {
  Particles particles;
  double time = 0;
  std::uint64_t steps = 0;
  double carried_step = 0;  ///< the step the carried rates bound (0: none)
};

/// Reads one checkpoint file of `solver`'s composition; with `whole`, one holding the scene's
/// particles (fewer only where open faces removed some).
template <class Solver>
CheckpointState<typename Solver::Particles> read_checkpoint_file(const Solver& solver,
                                                                 const std::filesystem::path& path,
                                                                 bool whole) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot open checkpoint " + path.string());
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string source = path.string();
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("checkpoint " + source + " " + why);
  };
  if (bytes.size() < sizeof detail::checkpoint_magic + sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), detail::checkpoint_magic, sizeof detail::checkpoint_magic) != 0)
    fail("is not a silt checkpoint (or is truncated)");
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (stored != fnv1a(bytes.data(), body)) fail("is corrupted or truncated (checksum mismatch)");

  detail::Reader reader(std::string_view(bytes.data(), body), source);
  reader.take(sizeof detail::checkpoint_magic);
  if (const auto version = reader.read<std::uint32_t>(); version != checkpoint_version)
    fail("has format version " + std::to_string(version) + "; this build reads version " +
         std::to_string(checkpoint_version));
  if (reader.read<std::uint32_t>() != static_cast<std::uint32_t>(Solver::dimension) ||
      reader.read<std::uint32_t>() != sizeof(typename Solver::scalar_type))
    fail("was written by a solver of another dimension or precision");
  const auto count = reader.read<std::uint64_t>();
  if (count > solver.scene_count() ||
      (whole && count != solver.scene_count() && !solver.config().has_open_faces()))
    fail("holds another number of particles than this scene");
  const auto time = reader.read<double>();
  const auto steps = reader.read<std::uint64_t>();
  double carried_step = 0;
  if constexpr (Solver::carries_rates) carried_step = reader.read<double>();

  auto restored = solver.particles();  // a copy: the solver changes only if everything reads
  restored.resize(static_cast<std::size_t>(count));  // fewer where open faces removed some
  restored.for_each_field([&](auto tag, auto& column) {
    using Tag = decltype(tag);
    if constexpr (Solver::template persistent<Tag>) {
      const auto name_size = reader.read<std::uint32_t>();
      if (std::string_view(reader.take(name_size), name_size) != Tag::name ||
          reader.read<std::uint32_t>() != sizeof(column[0]))
        fail(std::string("does not match this solver's fields (expected '") + Tag::name + "')");
      std::memcpy(static_cast<void*>(column.data()), reader.take(column.size() * sizeof(column[0])),
                  column.size() * sizeof(column[0]));
    }
  });
  if (reader.offset() != body) fail("has data past its last field");
  return {std::move(restored), time, steps, carried_step};
}

/// The number of pieces a distributed checkpoint's list at `path` names.
inline int checkpoint_pieces(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line) || !line.starts_with(pieces_header))
    throw std::invalid_argument("checkpoint " + path.string() +
                                " is not the list of a distributed checkpoint's pieces (write "
                                "it with a distributed solver)");
  const int pieces = std::atoi(line.c_str() + pieces_header.size());
  if (pieces < 1) throw std::invalid_argument("checkpoint " + path.string() + " names no pieces");
  return pieces;
}
}  // namespace detail

/// Restores a checkpoint written by write_checkpoint into `solver`, which must have the same
/// composition (dimension, precision, fields) and scene (the checkpoint may hold fewer particles
/// where open faces of the domain removed some). Throws std::invalid_argument
/// (bad input: the examples exit with code 2) naming the file for a missing, truncated or
/// corrupted file, another format version, or a checkpoint of another composition; the solver
/// is left untouched then.
/// With a distributed decomposition, process r reads pieces r, r + P, r + 2P, ... of the
/// checkpoint (P processes), so that it restarts on any number of processes; an error on any
/// process is thrown on all, and the solver is then left untouched. Every process must call it.
template <class Solver>
void read_checkpoint(Solver& solver, const std::filesystem::path& path) {
  if constexpr (Solver::distributed) {
    const auto& group = solver.decomposition();
    std::string error;
    detail::CheckpointState<typename Solver::Particles> state;
    try {
      const int pieces = detail::checkpoint_pieces(path);
      bool first = true;
      for (int k = group.rank(); k < pieces; k += group.size()) {
        auto piece = detail::read_checkpoint_file(solver, detail::piece_path(path, k), false);
        if (first) {
          state.time = piece.time;
          state.steps = piece.steps;
          state.carried_step = piece.carried_step;
          state.particles.resize(0);
          first = false;
        } else if (piece.time != state.time || piece.steps != state.steps) {
          throw std::invalid_argument("checkpoint " + path.string() +
                                      ": its pieces are of different steps");
        }
        state.particles.append(piece.particles);
      }
    } catch (const std::invalid_argument& failure) {
      error = failure.what();
    }
    if (group.sum(error.empty() ? 0 : 1) > 0)
      throw std::invalid_argument(error.empty() ? "checkpoint " + path.string() +
                                                      ": another process could not read it"
                                                : error);
    // Processes that read no piece take the time and step of the others.
    state.time = group.max(state.time);
    state.steps = group.max(state.steps);
    state.carried_step = group.max(state.carried_step);
    solver.restore_state(std::move(state.particles), state.time,
                         static_cast<std::size_t>(state.steps), state.carried_step);
  } else {
    auto state = detail::read_checkpoint_file(solver, path, true);
    solver.restore_state(std::move(state.particles), state.time,
                         static_cast<std::size_t>(state.steps), state.carried_step);
  }
}

}  // namespace silt::io
