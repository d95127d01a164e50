#include "cnmp_exact_inference.hpp"

#include <algorithm>
#include <stdexcept>

#include "exact_sparse_product.hpp"

#if defined(__AVX512F__) && defined(__FMA__) && !defined(__EMSCRIPTEN__)
#include <immintrin.h>
#define GANCNMP_EXACT_INFERENCE 1
#else
#define GANCNMP_EXACT_INFERENCE 0
#endif
static_assert(gancnmp::kExactInference == (GANCNMP_EXACT_INFERENCE != 0), "cnmp_exact_inference: one condition");

namespace gancnmp {

namespace {

// The plans of the three kinds of product, for the observation rows and the query rows.
struct Plans {
  ProductPlan hidden_obs, hidden_queries, output_queries;
  bool exact() const { return hidden_obs.exact && hidden_queries.exact && output_queries.exact; }
};
Plans plans_for(const Cnmp<float>& net, const CnmpBatch<float>& batch) {
  const int H = net.shape.hidden;
  const int queries = static_cast<int>(batch.query_t.rows());
  return {eigen_product_plan(static_cast<int>(batch.obs.rows()), H, H), eigen_product_plan(queries, H, H),
          eigen_product_plan(queries, H, net.decoder.back().out)};
}

bool shape_applies(const Cnmp<float>& net) {
  return GANCNMP_EXACT_INFERENCE && exact_sparse_product_available() && net.shape.activation == Activation::relu &&
         net.shape.time_features == 0 && net.shape.hidden % 16 == 0 && net.encoder.size() == 3 &&
         net.decoder.size() == 4;
}

}  // namespace

std::vector<float> exact_inference_weights(const Cnmp<float>& net) {
  std::vector<float> tiled = net.params;
  for (const auto* stack : {&net.encoder, &net.decoder})
    for (const DenseLayout& l : *stack) {
      if (l.offset + l.size() > net.params.size()) throw std::logic_error("exact_inference_weights: a layer outside the buffer");
      tile_weights(net.params.data() + l.offset, l.in, l.out, tiled.data() + l.offset);
    }
  return tiled;
}

bool exact_inference_applies(const Cnmp<float>& net, const CnmpBatch<float>& batch) {
  return shape_applies(net) && batch.obs.rows() > 0 && batch.query_t.rows() > 0 && plans_for(net, batch).exact();
}

#if GANCNMP_EXACT_INFERENCE

namespace {

// The working rows, kept per thread (each written in full before it is read).
struct Work {
  std::vector<float> h1, d1, d2, d3;  // row-major activations
  Mat<float> h2, out;  // column-major, for Eigen's mean and for mu / sigma
};
Work& work() {
  static thread_local Work w;
  return w;
}

const float* weights_of(const std::vector<float>& rows, const DenseLayout& l) { return rows.data() + l.offset; }
const float* bias_of(const Cnmp<float>& net, const DenseLayout& l) {
  return net.params.data() + l.offset + static_cast<std::size_t>(l.in) * l.out;
}

// Which rows of each column of a column-major [rows x cols] Mat Eigen's assignment loop writes
// a packet at a time (SliceVectorizedTraversal, AssignEvaluator.h): [start, end) of column j,
// the rest one coefficient at a time. A lazy product sums the two ways differently.
struct PacketRows {
  std::vector<int> start, end;
};
PacketRows packet_rows(int rows, int cols) {
  constexpr int P = 16;  // floats in an AVX-512 packet; the Mat itself 64-byte aligned
  const int step = (P - rows % P) % P;
  PacketRows pr;
  pr.start.resize(cols);
  pr.end.resize(cols);
  int start = 0;
  for (int j = 0; j < cols; ++j) {
    pr.start[j] = start;
    pr.end[j] = start + ((rows - start) & ~(P - 1));
    start = std::min((start + step) % P, rows);
  }
  return pr;
}

// The encoder's first layer, row-major: max(0, lazy(X W) + b) as dense_forward computes it.
// Its lazy product into column-major Y sums a coefficient written in a packet as fused
// multiply-adds from +0 (etor_product_packet_impl), one written alone as the rounded
// products added in order (a redux): both are computed, and each lane takes its own.
void first_encoder_layer(const Cnmp<float>& net, const std::vector<float>& rows, const Mat<float>& obs, float* h1) {
  const DenseLayout& l = net.encoder[0];
  const float* W = weights_of(rows, l);  // tiled: 16 columns from W(k, j) on at tiled_index(k, j)
  const float* b = bias_of(net, l);
  const int H = l.out;
  const int N = static_cast<int>(obs.rows());
  const PacketRows pr = packet_rows(N, H);
  constexpr int kRound = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  for (int r = 0; r < N; ++r)
    for (int j = 0; j < H; j += 16) {
      const __m512i row = _mm512_set1_epi32(r);
      const __mmask16 in_packet =
          _mm512_cmple_epi32_mask(_mm512_loadu_si512(pr.start.data() + j), row) &
          _mm512_cmplt_epi32_mask(row, _mm512_loadu_si512(pr.end.data() + j));
      __m512 fused = _mm512_setzero_ps(), added = _mm512_setzero_ps();
      for (int k = 0; k < l.in; ++k) {
        const __m512 x = _mm512_set1_ps(obs(r, k)), w = _mm512_loadu_ps(W + tiled_index(k, j, l.in, H));
        fused = _mm512_fmadd_ps(x, w, fused);
        const __m512 p = _mm512_mul_round_ps(x, w, kRound);
        added = k == 0 ? p : _mm512_add_ps(added, p);
      }
      const __m512 y = _mm512_add_ps(_mm512_mask_blend_ps(in_packet, added, fused), _mm512_loadu_ps(b + j));
      _mm512_storeu_ps(h1 + static_cast<std::ptrdiff_t>(r) * H + j, _mm512_max_ps(_mm512_setzero_ps(), y));
    }
}

// The decoder's first layer, row-major: max(0, (t w_t) + shared) as cnmp_forward computes it
// (the outer product rounded, then the sum rounded: the product through a rounding builtin,
// never fused into the sum).
void first_decoder_layer(const Cnmp<float>& net, const std::vector<float>& rows, const CnmpBatch<float>& batch,
                         const Mat<float>& shared, float* d1) {
  const int H = net.shape.hidden;
  const DenseLayout& l = net.decoder[0];
  const float* W = weights_of(rows, l);  // W1's row H (the time's) at tiled_index(H, j)
  const int T = batch.queries_per_drawing;
  std::vector<float> s(static_cast<std::size_t>(H));
  for (int b = 0; b < batch.drawings(); ++b) {
    for (int k = 0; k < H; ++k) s[k] = shared(b, k);
    for (int q = b * T; q < (b + 1) * T; ++q) {
      const __m512 t = _mm512_set1_ps(batch.query_t(q, 0));
      for (int k = 0; k < H; k += 16) {
        const __m512 p = _mm512_mul_round_ps(t, _mm512_loadu_ps(W + tiled_index(H, k, l.in, l.out)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
        const __m512 y = _mm512_add_ps(p, _mm512_loadu_ps(s.data() + k));
        _mm512_storeu_ps(d1 + static_cast<std::ptrdiff_t>(q) * H + k, _mm512_max_ps(_mm512_setzero_ps(), y));
      }
    }
  }
}

}  // namespace

void cnmp_forward_exact(const Cnmp<float>& net, const std::vector<float>& rows, const CnmpBatch<float>& batch,
                        CnmpCache<float>& cache) {
  if (rows.size() != net.params.size()) throw std::logic_error("cnmp_forward_exact: the weights of another network");
  const Plans plans = shape_applies(net) ? plans_for(net, batch) : Plans{};
  if (!plans.exact() || batch.obs.rows() == 0 || batch.query_t.rows() == 0) {
    cnmp_forward(net, batch, cache);
    return;
  }
  const int B = batch.drawings();
  const int T = batch.queries_per_drawing;
  const int H = net.shape.hidden;
  const int N = static_cast<int>(batch.obs.rows());
  const int Q = static_cast<int>(batch.query_t.rows());
  if (Q != B * T) throw std::logic_error("cnmp_forward_exact: query_t must have B*T rows");
  Work& w = work();

  // Encoder: layers 1-2 on every observation, h2 column-major as cnmp_encode holds it.
  w.h1.resize(static_cast<std::size_t>(N) * H);
  first_encoder_layer(net, rows, batch.obs, w.h1.data());
  w.h2.resize(N, H);
  exact_sparse_product(w.h1.data(), N, plans.hidden_obs, weights_of(rows, net.encoder[1]), bias_of(net, net.encoder[1]), H, /*relu=*/true,
                       w.h2.data(), /*row_step=*/1, /*col_step=*/N);
  // Mean per drawing, then the linear third layer once per drawing: cnmp_encode's code.
  cache.h_mean.resize(B, H);
  int row = 0;
  for (int b = 0; b < B; ++b) {
    const int n = batch.obs_count[b];
    cache.h_mean.row(b) = w.h2.middleRows(row, n).colwise().sum() / static_cast<float>(n);
    row += n;
  }
  dense_forward(cache.r, cache.h_mean, dense_view(net.params, net.encoder[2]));

  // Decoder layer 1: the r part once per drawing (cnmp_forward's code), then each query's.
  const auto L1 = dense_view(net.params, net.decoder[0]);
  cache.shared.noalias() = cache.r * L1.W.topRows(H);
  cache.shared.rowwise() += L1.b.transpose();
  w.d1.resize(static_cast<std::size_t>(Q) * H);
  first_decoder_layer(net, rows, batch, cache.shared, w.d1.data());

  // Decoder layers 2-4, the last one (linear) into column-major out.
  w.d2.resize(w.d1.size());
  w.d3.resize(w.d1.size());
  exact_sparse_product(w.d1.data(), Q, plans.hidden_queries, weights_of(rows, net.decoder[1]), bias_of(net, net.decoder[1]), H, true, w.d2.data(), H, 1);
  exact_sparse_product(w.d2.data(), Q, plans.hidden_queries, weights_of(rows, net.decoder[2]), bias_of(net, net.decoder[2]), H, true, w.d3.data(), H, 1);
  const DenseLayout& last = net.decoder[3];
  w.out.resize(Q, last.out);
  exact_sparse_product(w.d3.data(), Q, plans.output_queries, weights_of(rows, last), bias_of(net, last), last.out, false, w.out.data(), 1, Q);
  cache.mu = w.out.leftCols(2);
  cache.sigma = w.out.rightCols(2).unaryExpr([&](float x) { return softplus(x) + static_cast<float>(net.shape.sigma_floor); });
}

#else  // no AVX-512: always cnmp_forward

void cnmp_forward_exact(const Cnmp<float>& net, const std::vector<float>& rows, const CnmpBatch<float>& batch,
                        CnmpCache<float>& cache) {
  if (rows.size() != net.params.size()) throw std::logic_error("cnmp_forward_exact: the weights of another network");
  cnmp_forward(net, batch, cache);
}

#endif

}  // namespace gancnmp
