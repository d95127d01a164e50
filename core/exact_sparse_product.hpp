// Y = X W + 1 b^T (then ReLU if asked) for a float X with many zeros, bit for bit what
// Eigen's AVX-512 product in dense_forward (layers.hpp) gives, without its zero terms.
//
// Why: natively, Eigen's blocked GEMM of the network's 128-wide ReLU layers was half of
// the auto-correct latency, and half or more of those layers' inputs are exactly zero (the
// WASM build skips them too, sparse_product.hpp, but there the answers may move by float
// rounding; natively they must not move at all).
// Why it is exact: in Eigen 3.4's float kernel for AVX-512 with FMA (GeneralBlockPanelKernel.h)
// every Y(r, j) is one chain of fused multiply-adds over k in ascending order, from +0,
// except in the rows its kernel takes 16, 8 or 4 at a time (the last rows of each row
// block, after its blocks of 48 and 32 rows), where the even and the odd k (below
// depth & ~7) are two chains, summed at the end, the other k chained after that. Then
// Y = 0 + 1 * chain (the product is added to a zeroed Y) and Y += b. A zero x_k adds
// x_k * w = +-0 to a chain, which leaves it as it was (a chain is +0 or nonzero): skipping
// it changes no bit, and neither does taking it. So rows are summed 4 at a time over the k
// where any of the 4 has a nonzero input (neighbouring rows have their zeros in nearly the
// same units: as many k as one row's), each load of W's row serving 4 rows.
// The rows Eigen takes one at a time (a row count not a multiple of 4) it sums across k in
// vector lanes, another order: no plan is made for those shapes. Assumes finite weights
// (0 * inf would be NaN in Eigen's sum).
#pragma once

#include <cstddef>
#include <vector>

namespace gancnmp {

// Whether this build has the product (AVX-512 and FMA, Eigen's AVX-512 packets).
bool exact_sparse_product_available();

// Which rows of a [rows x depth] * [depth x cols] product Eigen sums in two chains, if its
// order is one this file reproduces (exact false otherwise: the caller uses Eigen).
struct ProductPlan {
  bool exact = false;
  int depth = 0;
  int paired_depth = 0;              // k below this run in the even/odd chains of a split row
  std::vector<unsigned char> split;  // per row: 1 where Eigen sums even and odd k apart
};
ProductPlan eigen_product_plan(int rows, int depth, int cols);

// W [depth x cols] laid out for the product: its columns in tiles of tile_width(cols), each
// tile's rows contiguous (row k of tile t at (t * depth + k) * width). Why tiles: a row of 64
// columns (256 bytes) per input, the whole tile (32 KB for depth 128) stays in the L1 cache;
// rows of the plain row-major W, 512 bytes apart, fell in half of its sets and thrashed.
// 64, 16 or 4: the widest that divides cols.
inline int tile_width(int cols) { return cols % 64 == 0 ? 64 : cols % 16 == 0 ? 16 : 4; }
inline std::size_t tiled_index(int k, int j, int depth, int cols) {
  const int w = tile_width(cols);
  return (static_cast<std::size_t>(j / w) * depth + k) * w + j % w;
}
// W(k, j) at W[j * depth + k] (column-major, as a network stores it) into tiled[tiled_index].
void tile_weights(const float* W, int depth, int cols, float* tiled);

// Y(r, j) at Y[r * row_step + j * col_step] = (XW + b)(r, j), ReLU'd if relu, as Eigen's
// product then `Y.rowwise() += b` (then `cwiseMax(0)`) would give it. X [rows x plan.depth]
// row-major; W_tiled: W as tile_weights lays it out; cols a multiple of 4; plan exact.
void exact_sparse_product(const float* X, int rows, const ProductPlan& plan, const float* W_tiled, const float* b,
                          int cols, bool relu, float* Y, std::ptrdiff_t row_step, std::ptrdiff_t col_step);

}  // namespace gancnmp
