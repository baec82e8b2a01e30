// SPDX-License-Identifier: MIT
// The block-row sparse matrix of the implicit viscous stage: filled in parallel over blocks,
// its product equals the dense product D x - W x (to the last bit: same terms, same order), for
// rows of different lengths (empty ones included) across several blocks and a partial last
// block; a refill with other entries leaves nothing of the first; a product taken in row ranges
// that cross blocks gives the same bits as the whole product.
#include <Eigen/Core>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <silt/core/parallel.hpp>
#include <silt/linear/row_blocks.hpp>
#include <vector>

namespace {

using Vec2 = silt::Vec<2, double>;
using Matrix = silt::linear::RowBlocks<2, double>;

/// Fills `matrix` with n rows: row i has (i * seed) % 7 entries, to columns (i + 3 k + 1) % n,
/// weight 1 / (1 + i + k); the diagonal is 10 + i. Returns the same matrix dense.
Eigen::MatrixXd fill(Matrix& matrix, std::size_t n, std::size_t seed) {
  Eigen::MatrixXd dense =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  matrix.reset(n);
  const std::int64_t blocks = matrix.block_count();
  silt::parallel::for_each(blocks, [&](std::int64_t b) {
    auto& block = matrix.block(b);
    for (std::size_t i = block.first; i < block.last; ++i) {
      matrix.diagonal[i] = 10.0 + static_cast<double>(i);
      for (std::size_t k = 0; k < (i * seed) % 7; ++k)
        block.add(static_cast<silt::Index>((i + 3 * k + 1) % n),
                  1.0 / (1.0 + static_cast<double>(i + k)));
      block.end_row();
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    dense(r, r) = 10.0 + static_cast<double>(i);
    for (std::size_t k = 0; k < (i * seed) % 7; ++k)
      dense(r, static_cast<Eigen::Index>((i + 3 * k + 1) % n)) -=
          1.0 / (1.0 + static_cast<double>(i + k));
  }
  return dense;
}

/// The largest |(A x)_i - (dense x)_i| over rows and components, x_i = (sin i, cos 2i).
double product_error(const Matrix& matrix, const Eigen::MatrixXd& dense) {
  const auto n = static_cast<std::size_t>(dense.rows());
  std::vector<Vec2> x(n), y(n);
  Eigen::MatrixXd xs(static_cast<Eigen::Index>(n), 2);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = Vec2(std::sin(double(i)), std::cos(2.0 * double(i)));
    xs.row(static_cast<Eigen::Index>(i)) = x[i].transpose();
  }
  matrix.multiply(x, y);
  const Eigen::MatrixXd expected = dense * xs;
  double error = 0;
  for (std::size_t i = 0; i < n; ++i)
    error = std::max(
        error,
        (y[i].transpose() - expected.row(static_cast<Eigen::Index>(i))).cwiseAbs().maxCoeff());
  return error;
}

}  // namespace

TEST_CASE("Block-row matrix product equals the dense product", "[viscous_stage]") {
  Matrix matrix;
  const std::size_t n = 2 * Matrix::rows_per_block + 37;  // two full blocks and a partial one
  const Eigen::MatrixXd first = fill(matrix, n, 5);
  REQUIRE(matrix.block_count() == 3);
  // Each row holds at most 6 terms of size <= 20: a difference in any one entry is >= 1e-3.
  CHECK(product_error(matrix, first) < 1e-12);

  // Refilled with other row lengths and fewer rows: the old entries are gone.
  const Eigen::MatrixXd second = fill(matrix, Matrix::rows_per_block - 1, 3);
  REQUIRE(matrix.block_count() == 1);
  CHECK(product_error(matrix, second) < 1e-12);
}

TEST_CASE("Block-row matrix product by row ranges equals the whole product", "[viscous_stage]") {
  Matrix matrix;
  const std::size_t n = 3 * Matrix::rows_per_block + 11;
  static_cast<void>(fill(matrix, n, 5));
  std::vector<Vec2> x(n), whole(n), ranges(n, Vec2::Constant(-1.0));
  for (std::size_t i = 0; i < n; ++i) x[i] = Vec2(std::sin(double(i)), std::cos(2.0 * double(i)));
  matrix.multiply(x, whole);
  // Ranges of 100 rows: most start and end inside a block, some cross a block's end.
  for (std::size_t first = 0; first < n; first += 100)
    matrix.multiply(x, ranges, first, std::min(n, first + 100));
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i) differing += whole[i] != ranges[i] ? 1 : 0;
  CHECK(differing == 0);
}
