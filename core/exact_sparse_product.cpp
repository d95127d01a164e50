#include "exact_sparse_product.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "layers.hpp"
#include "tensor.hpp"

#if defined(__AVX512F__) && defined(__FMA__) && defined(EIGEN_VECTORIZE_AVX512) && !defined(__EMSCRIPTEN__)
#define GANCNMP_EXACT_SPARSE 1
#include <immintrin.h>
#else
#define GANCNMP_EXACT_SPARSE 0
#endif

namespace gancnmp {

bool exact_sparse_product_available() { return GANCNMP_EXACT_SPARSE != 0; }

void tile_weights(const float* W, int depth, int cols, float* tiled) {
  for (int j = 0; j < cols; ++j)
    for (int k = 0; k < depth; ++k) tiled[tiled_index(k, j, depth, cols)] = W[static_cast<std::size_t>(j) * depth + k];
}

ProductPlan eigen_product_plan(int rows, int depth, int cols) {
  ProductPlan plan;
  plan.depth = depth;
#if GANCNMP_EXACT_SPARSE
  using Traits = Eigen::internal::gebp_traits<float, float>;
  constexpr Eigen::Index P = Traits::LhsProgress;
  // The kernel read for the order above: 16 floats a packet, blocks of 48 rows, 4 columns.
  if (P != 16 || Traits::mr != 3 * P || Traits::nr != 4) return plan;
  if (rows < 1 || cols < 4 || cols % 4 != 0) return plan;
  if (depth <= kDirectProductDepth) return plan;  // dense_forward sums those as a lazy product
  // Eigen's own blocking for this product (GeneralMatrixMatrix.h, one thread): the depth in
  // one pass, or the chains would be cut; the rows in blocks of mc, each split as below.
  Eigen::Index kc = depth, mc = rows, nc = cols;
  Eigen::internal::computeProductBlockingSizes<float, float, 1, Eigen::Index>(kc, mc, nc, 1);
  if (kc < depth || mc < 1) return plan;
  plan.split.assign(static_cast<std::size_t>(rows), 0);
  for (Eigen::Index i2 = 0; i2 < rows; i2 += mc) {
    const Eigen::Index R = std::min<Eigen::Index>(mc, rows - i2);
    // gebp_kernel's peeled_mc3, _mc2, _mc1, _mc_half, _mc_quarter for a block of R rows.
    const Eigen::Index mc3 = R / (3 * P) * (3 * P);
    const Eigen::Index mc2 = mc3 + (R - mc3) / (2 * P) * (2 * P);
    const Eigen::Index mc1 = mc2 + (R - mc2) / P * P;
    const Eigen::Index half = mc1 + (R - mc1) / (P / 2) * (P / 2);
    const Eigen::Index quarter = half + (R - half) / (P / 4) * (P / 4);
    if (quarter < R) return ProductPlan{false, depth, 0, {}};  // rows taken one at a time
    for (Eigen::Index i = mc2; i < quarter; ++i) plan.split[static_cast<std::size_t>(i2 + i)] = 1;
  }
  plan.paired_depth = depth & ~7;  // gebp's peeled_kc (pk = 8)
  plan.exact = true;
#else
  (void)rows, (void)cols;
#endif
  return plan;
}

#if GANCNMP_EXACT_SPARSE

namespace {

// Rows summed side by side (blocked_rows' R): 16 accumulators over a 64-column tile, one
// load of W's row for 4 rows' multiply-adds. Measured (the untrained network's forward, 100
// observations): R = 2, 3, 4, 6, 8 gave 63.1, 53.9, 50.8, 50.2, 53.6 us.
constexpr int kBlockRows = 4;

// Per thread: the inputs some rows of a block share, and a split row's three lists.
struct Scratch {
  std::vector<int> k, part_k[3];
  std::vector<float> part_x[3];
};
Scratch& scratch(int depth) {
  static thread_local Scratch s;
  if (static_cast<int>(s.k.size()) < depth + 16) {
    s.k.resize(depth + 16);
    for (int p = 0; p < 3; ++p) s.part_k[p].resize(depth), s.part_x[p].resize(depth);
  }
  return s;
}

// The k at which any of the rows has a nonzero input, ascending, into k; returns how many.
// Not equal or unordered: -0 is a zero (it adds nothing), a NaN is kept (it would reach Y).
template <int R>
int nonzero_inputs(const float* const* x, int depth, int* k) {
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  int n = 0, c = 0;
  for (; c + 16 <= depth; c += 16) {
    __mmask16 m = 0;
    for (int q = 0; q < R; ++q) m |= _mm512_cmp_ps_mask(_mm512_loadu_ps(x[q] + c), _mm512_setzero_ps(), _CMP_NEQ_UQ);
    _mm512_storeu_si512(k + n, _mm512_maskz_compress_epi32(m, _mm512_add_epi32(lanes, _mm512_set1_epi32(c))));
    n += __builtin_popcount(m);
  }
  for (; c < depth; ++c) {
    bool any = false;
    for (int q = 0; q < R; ++q) {
      std::uint32_t bits;
      std::memcpy(&bits, x[q] + c, sizeof bits);
      any |= (bits << 1) != 0;
    }
    k[n] = c;
    n += any;
  }
  return n;
}

// Y = 0 + chain, then + b, then max(0, Y): Eigen's steps after the product, in its order.
inline __m512 finish(__m512 acc, const float* b, bool relu) {
  __m512 y = _mm512_add_ps(_mm512_add_ps(acc, _mm512_setzero_ps()), _mm512_loadu_ps(b));
  return relu ? _mm512_max_ps(_mm512_setzero_ps(), y) : y;
}
inline __m128 finish(__m128 acc, const float* b, bool relu) {
  __m128 y = _mm_add_ps(_mm_add_ps(acc, _mm_setzero_ps()), _mm_loadu_ps(b));
  return relu ? _mm_max_ps(_mm_setzero_ps(), y) : y;
}

inline void store(float* y, std::ptrdiff_t col_step, __m512 v) {
  if (col_step == 1) {
    _mm512_storeu_ps(y, v);
    return;
  }
  alignas(64) float lanes[16];
  _mm512_store_ps(lanes, v);
  for (int l = 0; l < 16; ++l) y[l * col_step] = lanes[l];
}
inline void store(float* y, std::ptrdiff_t col_step, __m128 v) {
  alignas(16) float lanes[4];
  _mm_store_ps(lanes, v);
  for (int l = 0; l < 4; ++l) y[l * col_step] = lanes[l];
}

// A tile's accumulators: V registers of 16 columns, or (V = 0) one of the 4 columns of a
// narrow tile.
template <int V> struct Acc {
  __m512 v[V];
  static constexpr int width = 16 * V;
  void zero() {
    for (int i = 0; i < V; ++i) v[i] = _mm512_setzero_ps();
  }
  // v += x * w, lane by lane: one fused multiply-add, Eigen's step.
  void fma(float x, const float* w) {
    const __m512 xs = _mm512_set1_ps(x);
    for (int i = 0; i < V; ++i) v[i] = _mm512_fmadd_ps(xs, _mm512_loadu_ps(w + 16 * i), v[i]);
  }
  void add(const Acc& o) {
    for (int i = 0; i < V; ++i) v[i] = _mm512_add_ps(v[i], o.v[i]);
  }
  void write(float* y, std::ptrdiff_t col_step, const float* b, bool relu) const {
    for (int i = 0; i < V; ++i) store(y + 16 * i * col_step, col_step, finish(v[i], b + 16 * i, relu));
  }
};
template <> struct Acc<0> {
  __m128 v;
  static constexpr int width = 4;
  void zero() { v = _mm_setzero_ps(); }
  void fma(float x, const float* w) { v = _mm_fmadd_ps(_mm_set1_ps(x), _mm_loadu_ps(w), v); }
  void add(const Acc& o) { v = _mm_add_ps(v, o.v); }
  void write(float* y, std::ptrdiff_t col_step, const float* b, bool relu) const {
    store(y, col_step, finish(v, b, relu));
  }
};

// R rows at once over the k where any of them has a nonzero input: each row's chain
// takes a k where its own input is zero too, which leaves it as it was (fma(+-0, w, acc)
// is acc), so every row's sum is its own chain of nonzero terms. Neighbouring rows (points
// along a stroke, times along an outline) have their zeros in nearly the same units, so
// the k shared are hardly more than each row's, and one load of W's row serves R rows.
template <int V, int R>
void blocked_rows(const float* const* x, int depth, const float* W, Acc<V> (&acc)[R], int* k) {
  const int n = nonzero_inputs<R>(x, depth, k);
  for (int q = 0; q < R; ++q) acc[q].zero();
  for (int t = 0; t < n; ++t) {
    const float* w = W + static_cast<std::ptrdiff_t>(k[t]) * Acc<V>::width;
    for (int q = 0; q < R; ++q) acc[q].fma(x[q][k[t]], w);
  }
}

// Eigen's split row: the even and the odd k below paired_depth in two chains, summed, then
// the rest chained on.
template <int V>
void split_row(const float* x, const ProductPlan& plan, const float* W, Acc<V>& acc, Scratch& s) {
  int count[3] = {0, 0, 0};
  for (int k = 0; k < plan.depth; ++k) {
    std::uint32_t bits;
    std::memcpy(&bits, x + k, sizeof bits);
    if ((bits << 1) == 0) continue;
    const int part = k >= plan.paired_depth ? 2 : k & 1;
    s.part_k[part][count[part]] = k;
    s.part_x[part][count[part]++] = x[k];
  }
  Acc<V> odd;
  acc.zero();
  odd.zero();
  for (int t = 0; t < count[0]; ++t) acc.fma(s.part_x[0][t], W + static_cast<std::ptrdiff_t>(s.part_k[0][t]) * Acc<V>::width);
  for (int t = 0; t < count[1]; ++t) odd.fma(s.part_x[1][t], W + static_cast<std::ptrdiff_t>(s.part_k[1][t]) * Acc<V>::width);
  acc.add(odd);
  for (int t = 0; t < count[2]; ++t) acc.fma(s.part_x[2][t], W + static_cast<std::ptrdiff_t>(s.part_k[2][t]) * Acc<V>::width);
}

// One tile of columns [j0, j0 + width), every row.
template <int V>
void tile(const float* X, int rows, const ProductPlan& plan, const float* W_tiled, const float* b, int j0, bool relu,
          float* Y, std::ptrdiff_t row_step, std::ptrdiff_t col_step) {
  const int depth = plan.depth;
  const float* W = W_tiled + static_cast<std::size_t>(j0) * depth;
  Scratch& s = scratch(depth);
  auto out = [&](int r) { return Y + r * row_step + j0 * col_step; };
  auto input = [&](int r) { return X + static_cast<std::ptrdiff_t>(r) * depth; };
  int block[kBlockRows];
  int filled = 0;
  auto run_block = [&] {
    // A short last block repeats its last row (the same sum, written twice).
    for (int q = filled; q < kBlockRows; ++q) block[q] = block[filled - 1];
    const float* x[kBlockRows];
    for (int q = 0; q < kBlockRows; ++q) x[q] = input(block[q]);
    Acc<V> acc[kBlockRows];
    blocked_rows<V, kBlockRows>(x, depth, W, acc, s.k.data());
    for (int q = 0; q < kBlockRows; ++q) acc[q].write(out(block[q]), col_step, b + j0, relu);
    filled = 0;
  };
  for (int r = 0; r < rows; ++r) {
    if (plan.split[r]) {
      Acc<V> acc;
      split_row<V>(input(r), plan, W, acc, s);
      acc.write(out(r), col_step, b + j0, relu);
      continue;
    }
    block[filled++] = r;
    if (filled == kBlockRows) run_block();
  }
  if (filled > 0) run_block();
}

}  // namespace

void exact_sparse_product(const float* X, int rows, const ProductPlan& plan, const float* W_tiled, const float* b,
                          int cols, bool relu, float* Y, std::ptrdiff_t row_step, std::ptrdiff_t col_step) {
  if (!plan.exact || static_cast<int>(plan.split.size()) != rows)
    throw std::logic_error("exact_sparse_product: no exact plan for this product");
  if (cols % 4 != 0) throw std::logic_error("exact_sparse_product: columns not a multiple of 4");
  const int width = tile_width(cols);
  for (int j = 0; j < cols; j += width) {
    if (width == 64) tile<4>(X, rows, plan, W_tiled, b, j, relu, Y, row_step, col_step);
    else if (width == 16) tile<1>(X, rows, plan, W_tiled, b, j, relu, Y, row_step, col_step);
    else tile<0>(X, rows, plan, W_tiled, b, j, relu, Y, row_step, col_step);
  }
}

#else  // no AVX-512: eigen_product_plan never says exact, and nothing below is reached

void exact_sparse_product(const float*, int, const ProductPlan&, const float*, const float*, int, bool, float*,
                          std::ptrdiff_t, std::ptrdiff_t) {
  throw std::logic_error("exact_sparse_product: this build has no exact sparse product (AVX-512 and FMA)");
}

#endif

}  // namespace gancnmp
