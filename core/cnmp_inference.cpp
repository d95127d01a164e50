#include "cnmp_inference.hpp"

#include <stdexcept>

#include "sparse_product.hpp"

namespace gancnmp {

namespace {

// The working activations, kept per thread (each one written in full before it is read).
// Each is row-major [rows x width], held as a column-major [width x rows] Mat: the same
// memory, and activation_forward (elementwise) applies to it as it is.
struct Activations {
  Mat<float> enc_in, h1, h2, time_in, d1, d2, d3, out;
  Mat<float> time_features, h_mean;
  std::vector<float> bias;
};
Activations& activations() {
  static thread_local Activations a;
  return a;
}

// Y = X W' + b for the rows [row0, row0 + in) of the layer l's W (W' of them), then ReLU if
// asked; X [n x in] and Y [n x l.out] row-major. b defaults to the layer's own bias.
void product(float* Y, const float* X, Eigen::Index n, int in, const Cnmp<float>& net, const std::vector<float>& rows,
             const DenseLayout& l, bool relu, const float* b = nullptr, int row0 = 0) {
  if (row0 + in > l.in) throw std::logic_error("cnmp_inference: an input wider than its layer");
  if (!b) b = net.params.data() + l.offset + static_cast<std::size_t>(l.in) * l.out;
  sparse_input_product(Y, X, n, in, rows.data() + l.offset + static_cast<std::size_t>(row0) * l.out, b, l.out, relu);
}

// Y = act(X W + b) of the layer l (linear without act), X [n x l.in] row-major. ReLU is
// applied inside the product, the others after it.
void layer(Mat<float>& Y, const Mat<float>& X, const Cnmp<float>& net, const std::vector<float>& rows,
           const DenseLayout& l, bool act) {
  if (X.rows() != l.in) throw std::logic_error("cnmp_inference: a layer's input has the wrong width");
  Y.resize(l.out, X.cols());
  const bool relu = act && net.shape.activation == Activation::relu;
  product(Y.data(), X.data(), X.cols(), l.in, net, rows, l, relu);
  if (act && !relu) activation_forward(net.shape.activation, Y);
}

// Y [B x out] = X [B x in] W + 1 b^T one row (one drawing) at a time: each row's product is a
// vector times a matrix, which Eigen sums as a matrix-vector product. As one matrix product
// (B drawings at once) it went through Eigen's blocked GEMM, whose code was 15 KB of the page's
// module for the once-per-drawing latent and decoder start, where B is 1 or 2.
template <class DerivedW, class DerivedB>
void rows_times(Mat<float>& Y, const Mat<float>& X, const Eigen::MatrixBase<DerivedW>& W,
                const Eigen::MatrixBase<DerivedB>& b) {
  Y.resize(X.rows(), W.cols());
  for (Eigen::Index r = 0; r < X.rows(); ++r) Y.row(r).noalias() = X.row(r) * W + b.transpose();
}

void check(const Cnmp<float>& net, const std::vector<float>& rows) {
  if (rows.size() != net.params.size()) throw std::logic_error("cnmp_inference: the weights of another network");
}

}  // namespace

std::vector<float> sparse_inference_weights(const Cnmp<float>& net) {
  std::vector<DenseLayout> layers = net.encoder;
  layers.insert(layers.end(), net.decoder.begin(), net.decoder.end());
  return transposed_weights(net.params, layers);
}

void cnmp_encode_sparse(const Cnmp<float>& net, const std::vector<float>& rows, const CnmpBatch<float>& batch,
                        CnmpCache<float>& cache) {
  check(net, rows);
  const int B = batch.drawings();
  const int H = net.shape.hidden;
  const int K = net.shape.time_features;
  Activations& a = activations();
  // The encoder's input (t, x, y) or (f(t), x, y), one row per observation.
  if (K == 0) {
    a.enc_in = batch.obs.transpose();
  } else {
    a.time_features.resize(batch.obs.rows(), 2 * K + 2);
    fourier_time_features(batch.obs, 0, K, a.time_features, 0);
    a.time_features.rightCols(2) = batch.obs.rightCols(2);
    a.enc_in = a.time_features.transpose();
  }
  layer(a.h1, a.enc_in, net, rows, net.encoder[0], /*act=*/true);
  layer(a.h2, a.h1, net, rows, net.encoder[1], /*act=*/true);
  // Mean per drawing, then the linear third layer once per drawing (as cnmp_encode).
  a.h_mean.resize(B, H);
  int row = 0;
  for (int b = 0; b < B; ++b) {
    const int n = batch.obs_count[b];
    a.h_mean.row(b) = a.h2.middleCols(row, n).rowwise().sum().transpose() / static_cast<float>(n);
    row += n;
  }
  const auto E3 = dense_view(net.params, net.encoder[2]);
  rows_times(cache.r, a.h_mean, E3.W, E3.b);
}

void cnmp_forward_sparse(const Cnmp<float>& net, const std::vector<float>& rows, const CnmpBatch<float>& batch,
                         CnmpCache<float>& cache) {
  const int B = batch.drawings();
  const int T = batch.queries_per_drawing;
  const int H = net.shape.hidden;
  const int K = net.shape.time_features;
  if (batch.query_t.rows() != B * T) throw std::logic_error("cnmp_forward_sparse: query_t must have B*T rows");
  cnmp_encode_sparse(net, rows, batch, cache);
  Activations& a = activations();

  // Decoder layer 1: act(f(t) W1[H:] + (r W1[0:H] + b1)), the r part once per drawing and the
  // bias of the f(t) part's product.
  const DenseLayout& first = net.decoder[0];
  const auto D1 = dense_view(net.params, first);
  rows_times(cache.shared, cache.r, D1.W.topRows(H), D1.b);
  if (K == 0) {
    a.time_in = batch.query_t.transpose();
  } else {
    a.time_features.resize(B * T, 2 * K);
    fourier_time_features(batch.query_t, 0, K, a.time_features, 0);
    a.time_in = a.time_features.transpose();
  }
  a.d1.resize(H, B * T);
  const bool relu = net.shape.activation == Activation::relu;
  const int F = static_cast<int>(a.time_in.rows());
  for (int b = 0; b < B; ++b) {
    a.bias.resize(H);
    for (int j = 0; j < H; ++j) a.bias[j] = cache.shared(b, j);
    product(a.d1.data() + static_cast<std::size_t>(b) * T * H, a.time_in.data() + static_cast<std::size_t>(b) * T * F,
            T, F, net, rows, first, relu, a.bias.data(), /*row0=*/H);
  }
  if (!relu) activation_forward(net.shape.activation, a.d1);
  layer(a.d2, a.d1, net, rows, net.decoder[1], /*act=*/true);
  layer(a.d3, a.d2, net, rows, net.decoder[2], /*act=*/true);
  layer(a.out, a.d3, net, rows, net.decoder[3], /*act=*/false);
  cache.mu = a.out.topRows(2).transpose();
  cache.sigma = a.out.bottomRows(2).transpose().unaryExpr(
      [&](float x) { return softplus(x) + static_cast<float>(net.shape.sigma_floor); });
}

}  // namespace gancnmp
