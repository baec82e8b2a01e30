// SPDX-License-Identifier: MIT
// silt::parallel, the thread team every loop runs on: each index visited exactly once for team
// sizes 1-4 and ranges shorter than the team (also when taken dynamically in chunks), shares
// consecutive and in member order, reductions (static and dynamic) equal to the serial fold,
// an exception rethrown on the caller with the team still usable, nested and concurrent loops
// run serially and correctly (a nested share loop as one share), bad thread counts refused.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>
#include <numeric>
#include <silt/core/parallel.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

/// Sets the team size for one scope, the whole team on every loop (no benching: ctest runs
/// tests side by side, and a loaded machine could otherwise bench the team).
class TeamSize {
 public:
  explicit TeamSize(int threads) : previous_(silt::parallel::thread_count()) {
    silt::parallel::set_thread_count(threads);
    silt::parallel::set_benching(false);
  }
  ~TeamSize() {
    silt::parallel::set_benching(true);
    silt::parallel::set_thread_count(previous_);
  }
  TeamSize(const TeamSize&) = delete;
  TeamSize& operator=(const TeamSize&) = delete;

 private:
  int previous_;
};

}  // namespace

TEST_CASE("parallel loops visit every index once", "[parallel]") {
  const int threads = GENERATE(1, 2, 3, 4);
  const std::int64_t n = GENERATE(0, 1, 3, 1000, 100003);
  const TeamSize team(threads);
  REQUIRE(silt::parallel::thread_count() == threads);
  CAPTURE(threads, n);

  std::vector<int> hits(static_cast<std::size_t>(n), 0);
  silt::parallel::for_each(n, [&](std::int64_t i) { ++hits[static_cast<std::size_t>(i)]; });
  CHECK(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));

  std::vector<std::atomic<int>> dynamic_hits(static_cast<std::size_t>(n));
  silt::parallel::for_each_dynamic(n, [&](std::int64_t i, int member) {
    CHECK(member >= 0);
    CHECK(member < threads);
    dynamic_hits[static_cast<std::size_t>(i)].fetch_add(1);
  });
  CHECK(std::all_of(dynamic_hits.begin(), dynamic_hits.end(),
                    [](const std::atomic<int>& h) { return h.load() == 1; }));

  // In chunks of 64 (the pair passes'), the last one partial.
  std::vector<std::atomic<int>> chunk_hits(static_cast<std::size_t>(n));
  silt::parallel::for_each_dynamic(
      n, [&](std::int64_t i, int) { chunk_hits[static_cast<std::size_t>(i)].fetch_add(1); },
      silt::parallel::pass_chunk);
  CHECK(std::all_of(chunk_hits.begin(), chunk_hits.end(),
                    [](const std::atomic<int>& h) { return h.load() == 1; }));

  // Shares: one call per member, consecutive, in member order, covering [0, n).
  std::vector<std::int64_t> first(static_cast<std::size_t>(threads), -1),
      last(static_cast<std::size_t>(threads), -1);
  silt::parallel::for_each_share(n, [&](std::int64_t a, std::int64_t b, int member) {
    first[static_cast<std::size_t>(member)] = a;
    last[static_cast<std::size_t>(member)] = b;
  });
  CHECK(first.front() == 0);
  CHECK(last.back() == n);
  for (std::size_t m = 1; m < first.size(); ++m) CHECK(first[m] == last[m - 1]);
}

TEST_CASE("parallel reductions equal the serial fold", "[parallel]") {
  const int threads = GENERATE(1, 2, 3);
  const TeamSize team(threads);
  const std::int64_t n = 54321;
  const auto value = [](std::int64_t i) { return (i * 7919) % 10007; };
  const std::int64_t min_serial = [&] {
    std::int64_t m = std::numeric_limits<std::int64_t>::max();
    for (std::int64_t i = 0; i < n; ++i) m = std::min(m, value(i) + (i == 40000 ? -20000 : 0));
    return m;
  }();
  const std::int64_t min_parallel = silt::parallel::reduce(
      n, std::numeric_limits<std::int64_t>::max(),
      [&](std::int64_t i, std::int64_t& m) {
        m = std::min(m, value(i) + (i == 40000 ? -20000 : 0));
      },
      [](std::int64_t a, std::int64_t b) { return std::min(a, b); });
  CHECK(min_parallel == min_serial);
  CHECK(min_parallel < 0);  // the planted minimum, in the second share
  const std::int64_t sum = silt::parallel::reduce(
      n, std::int64_t{0}, [&](std::int64_t i, std::int64_t& s) { s += value(i); },
      [](std::int64_t a, std::int64_t b) { return a + b; });
  std::int64_t sum_serial = 0;
  for (std::int64_t i = 0; i < n; ++i) sum_serial += value(i);
  CHECK(sum == sum_serial);

  // The same over dynamically taken chunks of 100 (54321 = 543 chunks and 21).
  const std::int64_t min_dynamic = silt::parallel::reduce_dynamic(
      n, 100, std::numeric_limits<std::int64_t>::max(),
      [&](std::int64_t i, std::int64_t& m) {
        m = std::min(m, value(i) + (i == 40000 ? -20000 : 0));
      },
      [](std::int64_t a, std::int64_t b) { return std::min(a, b); });
  CHECK(min_dynamic == min_serial);
  const std::int64_t sum_dynamic = silt::parallel::reduce_dynamic(
      n, 100, std::int64_t{0}, [&](std::int64_t i, std::int64_t& s) { s += value(i); },
      [](std::int64_t a, std::int64_t b) { return a + b; });
  CHECK(sum_dynamic == sum_serial);
}

TEST_CASE("an exception in a loop body reaches the caller and the team goes on", "[parallel]") {
  const TeamSize team(2);
  const std::int64_t n = 10000;
  CHECK_THROWS_AS(silt::parallel::for_each(n,
                                           [&](std::int64_t i) {
                                             if (i == n - 1)  // in the last member's share
                                               throw std::runtime_error("bad particle");
                                           }),
                  std::runtime_error);
  std::atomic<std::int64_t> count{0};
  silt::parallel::for_each(n, [&](std::int64_t) { count.fetch_add(1); });
  CHECK(count.load() == n);
}

TEST_CASE("nested and concurrent loops run serially, and correctly", "[parallel]") {
  const TeamSize team(2);
  const std::int64_t n = 200;
  std::vector<std::int64_t> row_sums(static_cast<std::size_t>(n), 0);
  silt::parallel::for_each(n, [&](std::int64_t i) {
    // Nested: runs on this member alone.
    silt::parallel::for_each(n,
                             [&](std::int64_t j) { row_sums[static_cast<std::size_t>(i)] += j; });
  });
  CHECK(std::all_of(row_sums.begin(), row_sums.end(),
                    [&](std::int64_t s) { return s == n * (n - 1) / 2; }));
  // A nested share loop runs on its caller alone: one share, all of [0, n), as member 0.
  silt::parallel::for_each(2, [&](std::int64_t) {
    int calls = 0;
    silt::parallel::for_each_share(n, [&](std::int64_t first, std::int64_t last, int member) {
      ++calls;
      CHECK(first == 0);
      CHECK(last == n);
      CHECK(member == 0);
    });
    CHECK(calls == 1);
  });

  // Two threads of the user's program, each running loops: one gets the team, the other runs
  // its loops itself; both finish with every index visited.
  const auto work = [&](std::vector<int>& hits) {
    for (int repeat = 0; repeat < 200; ++repeat)
      silt::parallel::for_each(n, [&](std::int64_t i) { ++hits[static_cast<std::size_t>(i)]; });
  };
  std::vector<int> a(static_cast<std::size_t>(n), 0), b(static_cast<std::size_t>(n), 0);
  std::thread other([&] { work(b); });
  work(a);
  other.join();
  CHECK(std::all_of(a.begin(), a.end(), [](int h) { return h == 200; }));
  CHECK(std::all_of(b.begin(), b.end(), [](int h) { return h == 200; }));
}

TEST_CASE("thread counts below 1 are refused", "[parallel][validate]") {
  const int before = silt::parallel::thread_count();
  CHECK_THROWS_AS(silt::parallel::set_thread_count(0), std::invalid_argument);
  CHECK(silt::parallel::thread_count() == before);
}
