// SPDX-License-Identifier: MIT
/// @file
/// A sparse matrix over particle vectors, stored by blocks of consecutive rows so that one pass
/// over the particles fills it in parallel without knowing the row lengths beforehand.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <silt/core/parallel.hpp>
#include <silt/core/types.hpp>
#include <span>
#include <vector>

namespace silt::linear {

/// A = D - W: D diagonal, W the off-diagonal weights, applied to one Dim-vector per particle.
/// The rows come in blocks of `rows_per_block`; each block holds its own entries, in row order,
/// so a thread that fills a block appends as it goes and touches no other block. A refill keeps
/// every buffer, so once warm it does not allocate. Use:
/// ```cpp
/// matrix.reset(n);
/// parallel::for_each(matrix.block_count(), [&](std::int64_t b) {  // silt/core/parallel.hpp
///   auto& block = matrix.block(b);
///   for (std::size_t i = block.first; i < block.last; ++i) {
///     matrix.diagonal[i] = d_i;
///     block.add(j, w_ij);  // for each entry of row i, in any fixed order
///     block.end_row();
///   }
/// });
/// matrix.multiply(in, out);
/// ```
template <int Dim, class Scalar>
class RowBlocks {
 public:
  using VecType = Vec<Dim, Scalar>;
  static constexpr std::size_t rows_per_block = 256;

  /// Rows [first, last) and their entries: row first + r holds [row_start[r], row_start[r + 1]).
  struct Block {
    std::size_t first = 0, last = 0;
    std::vector<std::size_t> row_start;
    std::vector<Index> column;
    std::vector<Scalar> weight;

    void add(Index j, Scalar w) {
      column.push_back(j);
      weight.push_back(w);
    }
    void end_row() { row_start.push_back(column.size()); }
  };

  std::vector<Scalar> diagonal;  ///< D

  /// n rows, every block emptied.
  void reset(std::size_t n) {
    diagonal.resize(n);
    blocks_.resize((n + rows_per_block - 1) / rows_per_block);
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      Block& block = blocks_[b];
      block.first = b * rows_per_block;
      block.last = std::min(n, block.first + rows_per_block);
      block.row_start.assign(1, 0);
      block.column.clear();
      block.weight.clear();
    }
  }

  [[nodiscard]] std::int64_t block_count() const {
    return static_cast<std::int64_t>(blocks_.size());
  }
  [[nodiscard]] Block& block(std::int64_t b) { return blocks_[static_cast<std::size_t>(b)]; }

  /// out = A in: out_i = D_i in_i - sum over row i's entries of w_ij in_j, in parallel over
  /// the blocks.
  void multiply(std::span<const VecType> in, std::span<VecType> out) const {
    parallel::for_each(block_count(), [&](std::int64_t b) {
      const Block& block = blocks_[static_cast<std::size_t>(b)];
      multiply_rows(block, in, out, block.first, block.last);
    });
  }
  /// The rows [first, last) of out = A in, on the calling thread.
  void multiply(std::span<const VecType> in, std::span<VecType> out, std::size_t first,
                std::size_t last) const {
    while (first < last) {
      const Block& block = blocks_[first / rows_per_block];
      const std::size_t end = std::min(last, block.last);
      multiply_rows(block, in, out, first, end);
      first = end;
    }
  }

 private:
  /// Rows [first, last) of `block`. The row sum runs in four interleaved partial sums (entries
  /// e, e + 4, ...; then (s0 + s1) + (s2 + s3)): one running sum waits on its own last addition
  /// at every entry, and this product is most of the CG's time.
  void multiply_rows(const Block& block, std::span<const VecType> in, std::span<VecType> out,
                     std::size_t first, std::size_t last) const {
    const Index* column = block.column.data();
    const Scalar* weight = block.weight.data();
    for (std::size_t i = first; i < last; ++i) {
      const std::size_t r = i - block.first;
      std::size_t e = block.row_start[r];
      const std::size_t end = block.row_start[r + 1];
      std::array<VecType, 4> sum{VecType::Zero(), VecType::Zero(), VecType::Zero(),
                                 VecType::Zero()};
      for (; e + 4 <= end; e += 4)
        for (int k = 0; k < 4; ++k) sum[k] += weight[e + k] * in[column[e + k]];
      for (int k = 0; e < end; ++e, ++k) sum[k] += weight[e] * in[column[e]];
      out[i] = diagonal[i] * in[i] - ((sum[0] + sum[1]) + (sum[2] + sum[3]));
    }
  }

  std::vector<Block> blocks_;
};

}  // namespace silt::linear
