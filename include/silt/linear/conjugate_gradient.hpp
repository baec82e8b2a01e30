// SPDX-License-Identifier: MIT
/// @file
/// Jacobi-preconditioned conjugate gradient on particle vectors, with sums that do not depend
/// on the thread count.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <span>
#include <vector>

namespace silt::detail {

/// Sum over i in [0, n) of term(i) (an array of Dim doubles), accumulated in fixed blocks of
/// indices and the blocks added in order, so that the rounding does not depend on how many
/// threads share the loop.
template <int Dim, class Term>
[[nodiscard]] Eigen::Array<double, Dim, 1> blocked_sum(std::int64_t n, const Term& term) {
  using Sum = Eigen::Array<double, Dim, 1>;
  constexpr std::int64_t block = 256;
  const std::int64_t blocks = (n + block - 1) / block;
  std::vector<Sum> partial(static_cast<std::size_t>(blocks), Sum::Zero());
  parallel::for_each(blocks, [&](std::int64_t b) {
    Sum sum = Sum::Zero();
    for (std::int64_t i = b * block; i < std::min(n, (b + 1) * block); ++i) sum += term(i);
    partial[static_cast<std::size_t>(b)] = sum;
  });
  Sum total = Sum::Zero();
  for (const Sum& sum : partial) total += sum;
  return total;
}

}  // namespace silt::detail

namespace silt::linear {

/// How one linear solve ended.
struct SolveReport {
  int iterations = 0;      ///< CG iterations taken
  double residual = 0;     ///< ||b - A x|| / ||b|| at the end (CG's recursive residual)
  bool converged = false;  ///< residual <= tolerance
};

/// Work vectors of conjugate_gradient, kept between solves so that no step allocates.
template <int Dim, class Scalar>
struct CgWorkspace {
  std::vector<Vec<Dim, Scalar>> residual, preconditioned, direction, product;
};

/// Solves A x = b, A symmetric positive definite, for the Dim components of the particle
/// vectors x and b at once (Dim independent CG recurrences sharing each product with A).
/// `apply(in, out)` computes out = A in; `diagonal` holds A's diagonal (the Jacobi
/// preconditioner). x enters as the initial guess. Stops when ||b - A x|| <= tolerance ||b||
/// (norms over every particle and component), after max_iterations, or at a non-finite
/// residual.
template <int Dim, class Scalar, class Apply>
SolveReport conjugate_gradient(const Apply& apply, std::span<const Scalar> diagonal,
                               std::span<const Vec<Dim, Scalar>> b, std::span<Vec<Dim, Scalar>> x,
                               double tolerance, int max_iterations,
                               CgWorkspace<Dim, Scalar>& work) {
  using Sum = Eigen::Array<double, Dim, 1>;
  using VecType = Vec<Dim, Scalar>;
  const auto n = static_cast<std::int64_t>(b.size());
  auto& r = work.residual;
  auto& z = work.preconditioned;
  auto& p = work.direction;
  auto& q = work.product;
  r.resize(b.size());
  z.resize(b.size());
  p.resize(b.size());
  q.resize(b.size());
  // Per-component dot products sum_i u_i (*) w_i, in double whatever the Scalar.
  const auto dot = [n](const auto& u, const auto& w) {
    return silt::detail::blocked_sum<Dim>(n, [&](std::int64_t i) {
      return (u[i].template cast<double>().array() * w[i].template cast<double>().array()).eval();
    });
  };

  SolveReport report;
  const double b_norm = std::sqrt(dot(b, b).sum());
  if (b_norm == 0) {  // the solution is zero
    std::fill(x.begin(), x.end(), VecType::Zero());
    report.converged = true;
    return report;
  }
  apply(std::span<const VecType>(x.data(), x.size()), std::span<VecType>(q));
  parallel::for_each(n, [&](std::int64_t i) {
    r[i] = b[i] - q[i];
    z[i] = r[i] / diagonal[i];
    p[i] = z[i];
  });
  Sum rz = dot(r, z);
  while (true) {
    report.residual = std::sqrt(dot(r, r).sum()) / b_norm;
    report.converged = report.residual <= tolerance;
    if (report.converged || report.iterations >= max_iterations || !std::isfinite(report.residual))
      return report;
    ++report.iterations;
    apply(std::span<const VecType>(p), std::span<VecType>(q));
    const Sum pq = dot(p, q);
    const VecType alpha = (pq > 0).select(rz / pq, Sum::Zero()).template cast<Scalar>().matrix();
    parallel::for_each(n, [&](std::int64_t i) {
      x[i] += alpha.cwiseProduct(p[i]);
      r[i] -= alpha.cwiseProduct(q[i]);
      z[i] = r[i] / diagonal[i];
    });
    const Sum rz_next = dot(r, z);
    const VecType beta =
        (rz > 0).select(rz_next / rz, Sum::Zero()).template cast<Scalar>().matrix();
    rz = rz_next;
    parallel::for_each(n, [&](std::int64_t i) { p[i] = z[i] + beta.cwiseProduct(p[i]); });
  }
}

}  // namespace silt::linear
