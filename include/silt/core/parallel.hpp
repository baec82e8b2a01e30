// SPDX-License-Identifier: MIT
/// @file
/// silt's thread team: the parallel loops over particles, blocks and slabs, run on a pool of
/// std::threads that shares the cores with other programs.
///
/// A team member that waits (for work, or for the others to finish) spins for about 60 us,
/// then keeps spinning but yields its core to any other runnable thread every 8 us, for up to
/// `yield_seconds`, then sleeps until woken. On an idle machine a step's many short loops so
/// start and end within microseconds; where other programs (or other silt runs) want the
/// cores, a waiting member hands its core over. Where the workers keep starting late (they
/// have no core), the caller runs the loops alone for a while (Pool::note_starts). Measured
/// against OpenMP's spinning barriers in docs/throughput.md, "Sharing the machine".
///
/// The team size is set_thread_count(n), by default SILT_NUM_THREADS, else OMP_NUM_THREADS,
/// else the hardware threads. The calling thread is member 0. A loop started from inside a
/// loop body, or while another thread's loop runs, runs serially on the calling thread. An
/// exception thrown by a loop body is rethrown on the calling thread once every member has
/// stopped (the first one, if several throw).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace silt::parallel {

namespace detail {

/// Seconds a waiting member yields before it sleeps: long enough to span the serial work
/// between two loops of a step, short enough not to hold a core through a frame write.
inline constexpr double yield_seconds = 2e-3;

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

/// Spins of the pause instruction (about 30 ns each on x86) between two looks at the clock,
/// and between two yields once the spinning budget is spent.
inline constexpr int spins_per_round = 256;
/// Rounds of spinning (about 8 us each) before a waiting member starts to yield.
inline constexpr int spin_rounds = 8;

/// Waits until done(word) holds: spins for about 60 us, then spins with a yield every
/// spins_per_round for up to yield_seconds, then sleeps on `word` (std::atomic::wait),
/// counted in `sleepers` so that whoever changes `word` knows to notify.
template <class Done>
void wait(const std::atomic<std::uint32_t>& word, std::atomic<int>& sleepers, Done done) {
  const auto spin = [&] {  // true once done
    for (int k = 0; k < spins_per_round; ++k) {
      if (done(word.load(std::memory_order_acquire))) return true;
      pause();
    }
    return false;
  };
  for (int round = 0; round < spin_rounds; ++round)
    if (spin()) return;
  const auto start = std::chrono::steady_clock::now();
  const auto budget = std::chrono::duration<double>(yield_seconds);
  do {
    std::this_thread::yield();  // another thread that wants this core gets it now
    if (spin()) return;
  } while (std::chrono::steady_clock::now() - start < budget);
  sleepers.fetch_add(1);  // seq_cst: ordered before the load below, as the notifier's are
  for (std::uint32_t seen = word.load(); !done(seen); seen = word.load()) word.wait(seen);
  sleepers.fetch_sub(1);
}

/// After changing `word`: wakes its sleepers, if any.
inline void notify(std::atomic<std::uint32_t>& word, const std::atomic<int>& sleepers) {
  if (sleepers.load() > 0) word.notify_all();
}

/// The team size when set_thread_count was not called.
inline int default_thread_count() {
  for (const char* name : {"SILT_NUM_THREADS", "OMP_NUM_THREADS"})
    if (const char* value = std::getenv(name)) {
      const long n = std::strtol(value, nullptr, 10);
      if (n >= 1) return static_cast<int>(std::min(n, 1024L));
    }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

/// The workers (members 1 ... size - 1) and the one job they run at a time.
class Pool {
 public:
  static Pool& instance() {
    static Pool pool;
    return pool;
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  ~Pool() { stop(); }

  [[nodiscard]] int size() const { return size_; }
  void set_benching(bool on) {
    const std::lock_guard lock(run_mutex_);
    benching_ = on;
  }

  void resize(int threads) {
    const std::lock_guard lock(run_mutex_);
    if (threads == size_) return;
    stop();
    size_ = threads;
    window_count_ = late_count_ = 0;
    bench_ = bench_first;
    solo_until_ = {};
  }

  /// Calls job(member, size) on every member, the caller as member 0, and returns when all
  /// have returned; rethrows the first exception a member threw. Runs job(0, 1) on the caller
  /// alone when nested, concurrent, serial, or while the team is benched (note_starts).
  template <class Job>
  void run(const Job& job) {
    std::unique_lock lock(run_mutex_, std::try_to_lock);
    if (!lock.owns_lock() || inside_ || size_ == 1 || (benching_ && Clock::now() < solo_until_)) {
      job(0, 1);
      return;
    }
    if (workers_.empty()) start();
    error_ = nullptr;
    posted_ = Clock::now();
    job_ = {
        [](const void* f, int member, int size) { (*static_cast<const Job*>(f))(member, size); },
        &job};
    pending_.store(static_cast<std::uint32_t>(size_ - 1));
    generation_.fetch_add(1);  // seq_cst: publishes job_ and pending_
    notify(generation_, worker_sleepers_);
    execute(0);
    wait(pending_, caller_sleepers_, [](std::uint32_t left) { return left == 0; });
    note_starts();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  struct Job {
    void (*call)(const void*, int, int) = nullptr;
    const void* context = nullptr;
  };

  using Clock = std::chrono::steady_clock;
  /// A worker that starts a job this long after it was posted had no core to run on.
  static constexpr auto late_start = std::chrono::microseconds(200);
  /// Jobs per window, and late starts in a window that bench the team.
  static constexpr int window_jobs = 64, late_limit = 2;
  /// How long the team is benched the first time, and at most (each bench in a row doubles it).
  static constexpr auto bench_first = std::chrono::milliseconds(50);
  static constexpr auto bench_longest = std::chrono::milliseconds(1600);

  Pool() : size_(default_thread_count()) {}

  /// Degrading gracefully where the cores are taken (other programs, other runs): when the
  /// workers keep starting late, a step's hundreds of short loops each wait for a thread that
  /// has no core, and one thread alone runs faster. So after late_limit late starts within
  /// window_jobs jobs the caller runs every job alone (the same results: they do not depend
  /// on the team size) for bench_first, doubled at each bench in a row up to bench_longest,
  /// then tries the team again.
  void note_starts() {
    bool late = false;
    for (int member = 1; member < size_; ++member)
      late = late || starts_[static_cast<std::size_t>(member)] - posted_ > late_start;
    ++window_count_;
    late_count_ += late ? 1 : 0;
    if (late_count_ >= late_limit) {
      solo_until_ = Clock::now() + bench_;
      bench_ = std::min<Clock::duration>(2 * bench_, bench_longest);
    } else if (window_count_ < window_jobs) {
      return;
    } else if (late_count_ == 0) {
      bench_ = bench_first;
    }
    window_count_ = late_count_ = 0;
  }

  void start() {
    starts_.assign(static_cast<std::size_t>(size_), Clock::time_point{});
    const std::uint32_t generation = generation_.load();
    for (int member = 1; member < size_; ++member)
      workers_.emplace_back([this, member, generation] { work(member, generation); });
  }

  void stop() {
    if (workers_.empty()) return;
    stopping_ = true;
    generation_.fetch_add(1);
    generation_.notify_all();
    for (std::thread& worker : workers_) worker.join();
    workers_.clear();
    stopping_ = false;
  }

  void work(int member, std::uint32_t seen) {
    while (true) {
      wait(generation_, worker_sleepers_, [seen](std::uint32_t now) { return now != seen; });
      seen = generation_.load(std::memory_order_acquire);
      if (stopping_) return;
      starts_[static_cast<std::size_t>(member)] = Clock::now();
      execute(member);
      if (pending_.fetch_sub(1) == 1) notify(pending_, caller_sleepers_);
    }
  }

  void execute(int member) {
    inside_ = true;
    try {
      job_.call(job_.context, member, size_);
    } catch (...) {
      const std::lock_guard lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
    inside_ = false;
  }

  static inline thread_local bool inside_ = false;  ///< this thread runs a member's share
  std::mutex run_mutex_;                            ///< one job at a time; resize waits for it
  std::vector<std::thread> workers_;
  // The two words the members wait on, each on its own cache line.
  alignas(64) std::atomic<std::uint32_t> generation_{0};  ///< bumped for each job (and to stop)
  std::atomic<int> worker_sleepers_{0};
  alignas(64) std::atomic<std::uint32_t> pending_{0};  ///< workers still running the current job
  std::atomic<int> caller_sleepers_{0};
  alignas(64) int size_ = 1;
  Job job_{};
  bool stopping_ = false;
  std::mutex error_mutex_;
  std::exception_ptr error_;
  // note_starts' record: when the job was posted, when each worker started it (written before
  // the worker's pending_ decrement, read after the caller saw it), the window's counts.
  Clock::time_point posted_{};
  std::vector<Clock::time_point> starts_;
  int window_count_ = 0, late_count_ = 0;
  Clock::duration bench_ = bench_first;
  Clock::time_point solo_until_{};
  bool benching_ = true;
};

/// Member `member` of `size`'s share [first, last) of [0, n): consecutive, in member order,
/// sizes differing by at most one, the larger ones first. Member 0, the caller, starts at once
/// while the others are still being woken, so it takes the larger share when n is uneven (a
/// loop over 7 blocks of rows on 2 threads: 4 and 3).
struct Range {
  std::int64_t first, last;
};
[[nodiscard]] inline Range share(std::int64_t n, int member, int size) {
  const std::int64_t base = n / size, extra = n % size;
  const std::int64_t first = member * base + std::min<std::int64_t>(member, extra);
  return {first, first + base + (member < extra ? 1 : 0)};
}

}  // namespace detail

/// The team size loops run on (>= 1).
[[nodiscard]] inline int thread_count() { return detail::Pool::instance().size(); }

/// Sets the team size (>= 1; 1 runs every loop on the calling thread). Waits for a running
/// loop to end; the workers start at the next loop.
inline void set_thread_count(int threads) {
  if (threads < 1) throw std::invalid_argument("silt::parallel: thread count must be >= 1");
  detail::Pool::instance().resize(threads);
}

/// Whether the caller may bench a team whose workers keep starting late (default true; see
/// Pool::note_starts). Off, every loop runs on the whole team: for tests that must exercise
/// it, and timings on a machine known to be idle.
inline void set_benching(bool on) { detail::Pool::instance().set_benching(on); }

/// Calls f(first, last, member) for [0, n) split into consecutive shares in member order: once
/// on each member of the team (empty shares included), or, where the caller runs the loop
/// alone (nested, concurrent, a team of 1, or benched), once with [0, n) as member 0. For
/// loops that keep per-member state, indexed by `member` (< thread_count()).
template <class F>
void for_each_share(std::int64_t n, const F& f) {
  detail::Pool::instance().run([&](int member, int size) {
    const auto [first, last] = detail::share(n, member, size);
    f(first, last, member);
  });
}

/// Calls f(i) for every i in [0, n), the range split into one consecutive share per member.
template <class F>
void for_each(std::int64_t n, const F& f) {
  for_each_share(n, [&](std::int64_t first, std::int64_t last, int) {
    for (std::int64_t i = first; i < last; ++i) f(i);
  });
}

/// Particles per chunk where a pass over the particles is shared dynamically: small enough to
/// even out uneven particles, large enough that taking one costs nothing beside its pairs.
inline constexpr std::int64_t pass_chunk = 64;

/// Calls f(i, member) for every i in [0, n), each member taking the next `chunk` consecutive
/// indices (>= 1) as it finishes the last: for iterations of uneven cost.
template <class F>
void for_each_dynamic(std::int64_t n, const F& f, std::int64_t chunk = 1) {
  std::atomic<std::int64_t> next{0};
  detail::Pool::instance().run([&](int member, int) {
    for (std::int64_t first = next.fetch_add(chunk, std::memory_order_relaxed); first < n;
         first = next.fetch_add(chunk, std::memory_order_relaxed))
      for (std::int64_t i = first; i < std::min(n, first + chunk); ++i) f(i, member);
  });
}

/// Folds f(i, value) over [0, n): each member starts from `identity` on its share, and the
/// members' values are combined in member order, combine(a, b) -> T. With an associative and
/// commutative combine (min, max) the result does not depend on the team size.
template <class T, class F, class Combine>
[[nodiscard]] T reduce(std::int64_t n, const T& identity, const F& f, const Combine& combine) {
  std::vector<T> values(static_cast<std::size_t>(thread_count()), identity);
  for_each_share(n, [&](std::int64_t first, std::int64_t last, int member) {
    T value = identity;
    for (std::int64_t i = first; i < last; ++i) f(i, value);
    values[static_cast<std::size_t>(member)] = value;
  });
  T total = identity;
  for (const T& value : values) total = combine(total, value);
  return total;
}

/// reduce over chunks taken as in for_each_dynamic: for iterations of uneven cost. The members'
/// indices depend on timing, so only an associative and commutative combine gives a result
/// that does not depend on the team size.
template <class T, class F, class Combine>
[[nodiscard]] T reduce_dynamic(std::int64_t n, std::int64_t chunk, const T& identity, const F& f,
                               const Combine& combine) {
  std::vector<T> values(static_cast<std::size_t>(thread_count()), identity);
  std::atomic<std::int64_t> next{0};
  detail::Pool::instance().run([&](int member, int) {
    T value = identity;
    for (std::int64_t first = next.fetch_add(chunk, std::memory_order_relaxed); first < n;
         first = next.fetch_add(chunk, std::memory_order_relaxed))
      for (std::int64_t i = first; i < std::min(n, first + chunk); ++i) f(i, value);
    values[static_cast<std::size_t>(member)] = value;
  });
  T total = identity;
  for (const T& value : values) total = combine(total, value);
  return total;
}

}  // namespace silt::parallel
