// SPDX-License-Identifier: MIT
// The conjugate-gradient solver of the implicit viscous stage on a system with a known
// solution: the 1D Dirichlet Laplacian plus a mass term, (m I + k L) x = b, L = tridiag(-1, 2,
// -1), solved to 1e-12 and checked against a direct (Thomas) solve to 1e-9 relative (the
// error is at most the condition number, about 200, times the residual); a solve capped below
// the iterations it needs reports failure; a zero right-hand side gives zero; and the blocked
// sums give the same bits on 1 and 2 threads where a plain per-thread reduction does not.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <silt/core/parallel.hpp>
#include <silt/linear/conjugate_gradient.hpp>
#include <span>
#include <vector>

namespace {

using Vec2 = silt::Vec<2, double>;

struct Laplacian {
  double mass = 1.0, stiffness = 50.0;
  std::size_t n = 600;  // three blocks of the CG's sums, the last one partial

  [[nodiscard]] std::vector<double> diagonal() const {
    return std::vector<double>(n, mass + 2 * stiffness);
  }
  void apply(std::span<const Vec2> in, std::span<Vec2> out, std::size_t first,
             std::size_t last) const {
    for (std::size_t i = first; i < last; ++i) {
      Vec2 sum = (mass + 2 * stiffness) * in[i];
      if (i > 0) sum -= stiffness * in[i - 1];
      if (i + 1 < n) sum -= stiffness * in[i + 1];
      out[i] = sum;
    }
  }
  /// Thomas algorithm for one component.
  [[nodiscard]] std::vector<double> direct(const std::vector<double>& b) const {
    std::vector<double> c(n), d(n), x(n);
    const double a = -stiffness, diag = mass + 2 * stiffness;
    c[0] = a / diag;
    d[0] = b[0] / diag;
    for (std::size_t i = 1; i < n; ++i) {
      const double denom = diag - a * c[i - 1];
      c[i] = a / denom;
      d[i] = (b[i] - a * d[i - 1]) / denom;
    }
    x[n - 1] = d[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) x[i] = d[i] - c[i] * x[i + 1];
    return x;
  }
};

}  // namespace

TEST_CASE("Conjugate gradient solves an SPD system to its tolerance", "[viscous_stage]") {
  const Laplacian system;
  const auto diagonal = system.diagonal();
  std::vector<Vec2> b(system.n), x(system.n, Vec2::Zero());
  std::vector<double> bx(system.n), by(system.n);
  for (std::size_t i = 0; i < system.n; ++i) {
    b[i] = Vec2(std::sin(0.1 * static_cast<double>(i)), 1.0);
    bx[i] = b[i][0];
    by[i] = b[i][1];
  }
  silt::linear::CgWorkspace<2, double> work;
  const auto apply = [&](std::span<const Vec2> in, std::span<Vec2> out, std::int64_t first,
                         std::int64_t last) {
    system.apply(in, out, static_cast<std::size_t>(first), static_cast<std::size_t>(last));
  };
  const auto report = silt::linear::conjugate_gradient<2, double>(
      apply, std::span<const double>(diagonal), std::span<const Vec2>(b), std::span<Vec2>(x), 1e-12,
      1000, work);
  INFO(report.iterations << " iterations, residual " << report.residual);
  CHECK(report.converged);
  CHECK(report.residual <= 1e-12);
  CHECK(report.iterations > 1);
  const auto exact_x = system.direct(bx), exact_y = system.direct(by);
  double error = 0, norm = 0;
  for (std::size_t i = 0; i < system.n; ++i) {
    error += std::pow(x[i][0] - exact_x[i], 2) + std::pow(x[i][1] - exact_y[i], 2);
    norm += exact_x[i] * exact_x[i] + exact_y[i] * exact_y[i];
  }
  CHECK(std::sqrt(error / norm) < 1e-9);

  std::vector<Vec2> starved(system.n, Vec2::Zero());
  const auto failed = silt::linear::conjugate_gradient<2, double>(
      apply, std::span<const double>(diagonal), std::span<const Vec2>(b), std::span<Vec2>(starved),
      1e-12, 3, work);
  CHECK_FALSE(failed.converged);
  CHECK(failed.iterations == 3);
  CHECK(failed.residual > 1e-12);

  std::vector<Vec2> zero_b(system.n, Vec2::Zero()), guess(system.n, Vec2(1.0, 2.0));
  const auto zero = silt::linear::conjugate_gradient<2, double>(
      apply, std::span<const double>(diagonal), std::span<const Vec2>(zero_b),
      std::span<Vec2>(guess), 1e-12, 10, work);
  CHECK(zero.converged);
  CHECK(guess[7] == Vec2::Zero());
}

TEST_CASE("Blocked sums do not depend on the thread count", "[viscous_stage][parallel]") {
  const std::int64_t n = 100000;
  const auto term = [](std::int64_t i) {
    const double t = static_cast<double>(i);
    return Eigen::Array<double, 1, 1>(std::sin(t) * 1e3 + 1.0 / (1.0 + t));
  };
  using Sum = Eigen::Array<double, 1, 1>;
  std::vector<Sum> partial;
  const auto blocked = [&] {
    return silt::detail::blocked_sum(n, partial,
                                     [&](std::int64_t first, std::int64_t last, Sum& sum) {
                                       for (std::int64_t i = first; i < last; ++i) sum += term(i);
                                     })[0];
  };
  const int previous = silt::parallel::thread_count();
  const auto plain = [&] {  // one running sum per thread, the threads' sums then added
    return silt::parallel::reduce(
        n, 0.0, [&](std::int64_t i, double& sum) { sum += term(i)[0]; },
        [](double a, double b) { return a + b; });
  };
  silt::parallel::set_thread_count(1);
  const double blocked_one = blocked();
  const double plain_one = plain();
  silt::parallel::set_thread_count(2);
  silt::parallel::set_benching(false);  // both threads on every loop, even on a loaded machine
  REQUIRE(silt::parallel::thread_count() == 2);
  const double blocked_two = blocked();
  const double plain_two = plain();
  silt::parallel::set_benching(true);
  silt::parallel::set_thread_count(previous);
  INFO("blocked " << blocked_one << " / " << blocked_two << ", plain reduction " << plain_one
                  << " / " << plain_two);
  CHECK(blocked_one == blocked_two);  // bitwise
  CHECK(plain_one != plain_two);      // the control: order matters for these terms
}

// A solve over linear::RowSubset: the chain Laplacian of the first test over the rows with
// (i / 37) % 3 != 1 (runs that cross the blocks of the sums), the other rows a diagonal alone
// with a zero right-hand side, as a wall's in the viscous stage. Over the subset the CG must not
// touch the other rows (they hold NaN, which would spread into every sum) and must give the
// full solve's coupled rows to the bit, since the rows left out add exact zeros there.
TEST_CASE("Conjugate gradient over a row subset is the full solve on those rows",
          "[viscous_stage]") {
  const std::size_t n = 600;
  const double mass = 1.0, stiffness = 50.0;
  std::vector<bool> coupled(n);
  std::vector<std::size_t> previous(n, n), next(n, n);
  std::size_t last = n;
  for (std::size_t i = 0; i < n; ++i) {
    coupled[i] = (i / 37) % 3 != 1;
    if (!coupled[i]) continue;
    if (last < n) {
      previous[i] = last;
      next[last] = i;
    }
    last = i;
  }
  std::vector<double> diagonal(n);
  std::vector<Vec2> b(n);
  for (std::size_t i = 0; i < n; ++i) {
    diagonal[i] = coupled[i] ? mass + 2 * stiffness : 1.0;
    b[i] = coupled[i] ? Vec2(std::sin(0.1 * static_cast<double>(i)), 1.0) : Vec2::Zero();
  }
  const auto apply = [&](std::span<const Vec2> in, std::span<Vec2> out, std::int64_t first,
                         std::int64_t end) {
    for (auto i = static_cast<std::size_t>(first); i < static_cast<std::size_t>(end); ++i) {
      Vec2 sum = diagonal[i] * in[i];
      if (previous[i] < n) sum -= stiffness * in[previous[i]];
      if (next[i] < n) sum -= stiffness * in[next[i]];
      out[i] = sum;
    }
  };
  silt::linear::CgWorkspace<2, double> work;
  std::vector<Vec2> full(n, Vec2::Zero());
  const auto full_report = silt::linear::conjugate_gradient<2, double>(
      apply, std::span<const double>(diagonal), std::span<const Vec2>(b), std::span<Vec2>(full),
      1e-12, 1000, work);
  REQUIRE(full_report.converged);

  silt::linear::RowSubset rows;
  rows.assign(static_cast<std::int64_t>(n), [&](std::int64_t i) { return coupled[i]; });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Vec2> subset(n);
  for (std::size_t i = 0; i < n; ++i) subset[i] = coupled[i] ? Vec2::Zero() : Vec2(nan, nan);
  silt::linear::CgWorkspace<2, double> subset_work;
  const auto report = silt::linear::conjugate_gradient<2, double>(
      apply, std::span<const double>(diagonal), std::span<const Vec2>(b), std::span<Vec2>(subset),
      1e-12, 1000, subset_work, rows);
  INFO(report.iterations << " iterations against " << full_report.iterations << " in full");
  CHECK(report.converged);
  CHECK(report.iterations == full_report.iterations);
  std::size_t same = 0, untouched = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (coupled[i])
      same += subset[i] == full[i];
    else
      untouched += std::isnan(subset[i][0]) && std::isnan(subset[i][1]);
  }
  const auto coupled_count =
      static_cast<std::size_t>(std::count(coupled.begin(), coupled.end(), true));
  CHECK(same == coupled_count);
  CHECK(untouched == n - coupled_count);
}
