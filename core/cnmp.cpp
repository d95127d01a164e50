#include "cnmp.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace gancnmp {

template <class S>
void fourier_time_features(const Mat<S>& src, Eigen::Index t_col, int K, Mat<S>& out, Eigen::Index out_col) {
  constexpr double kTwoPi = 6.283185307179586;
  for (Eigen::Index i = 0; i < src.rows(); ++i) {
    const double a = kTwoPi * static_cast<double>(src(i, t_col));
    const double s1 = std::sin(a), c1 = std::cos(a);
    // sin((k+1)a) = sin(ka) cos a + cos(ka) sin a, cos((k+1)a) = cos(ka) cos a - sin(ka) sin a,
    // in double: for K <= kMaxTimeFeatures its rounding stays far below float's.
    double sk = s1, ck = c1;
    for (int k = 0; k < K; ++k) {
      out(i, out_col + 2 * k) = static_cast<S>(sk);
      out(i, out_col + 2 * k + 1) = static_cast<S>(ck);
      const double next_s = sk * c1 + ck * s1;
      ck = ck * c1 - sk * s1;
      sk = next_s;
    }
  }
}

template <class S> Cnmp<S>::Cnmp(CnmpShape s) : shape(s) {
  const int H = s.hidden;
  const int F = s.time_width();
  std::size_t n = layout_dense_stack({F + 2, H, H, H}, encoder);
  n = layout_dense_stack({H + F, H, H, H, 4}, decoder, n);
  encoder_hidden.assign(encoder.begin(), encoder.begin() + 2);
  decoder_rest.assign(decoder.begin() + 1, decoder.end());
  params.assign(n, S(0));
  grads.assign(n, S(0));
}

template <class S> void Cnmp<S>::init(Rng& rng) {
  for (const auto* stack : {&encoder, &decoder})
    for (const DenseLayout& l : *stack) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(l.in));
      for (std::size_t i = 0; i < l.size(); ++i) params[l.offset + i] = static_cast<S>(rng.uniform(-bound, bound));
    }
}

template <class S> void Cnmp<S>::zero_grad() { std::fill(grads.begin(), grads.end(), S(0)); }

namespace {
// The encoder's input: the observations (t, x, y) themselves, or (f(t), x, y) with time features.
template <class S> const Mat<S>& encoder_input(const Cnmp<S>& net, const CnmpBatch<S>& batch, CnmpCache<S>& cache) {
  const int K = net.shape.time_features;
  if (K == 0) return batch.obs;
  cache.enc_in.resize(batch.obs.rows(), 2 * K + 2);
  fourier_time_features(batch.obs, 0, K, cache.enc_in, 0);
  cache.enc_in.rightCols(2) = batch.obs.rightCols(2);
  return cache.enc_in;
}
// The decoder's time input of every query: t itself [B*T, 1], or f(t) [B*T, 2K].
template <class S> const Mat<S>& decoder_time(const Cnmp<S>& net, const CnmpBatch<S>& batch, CnmpCache<S>& cache) {
  if (net.shape.time_features == 0) return batch.query_t;
  cache.query_f.resize(batch.query_t.rows(), net.shape.time_width());
  fourier_time_features(batch.query_t, 0, net.shape.time_features, cache.query_f, 0);
  return cache.query_f;
}
}  // namespace

template <class S> void cnmp_encode(const Cnmp<S>& net, const CnmpBatch<S>& batch, CnmpCache<S>& cache) {
  const int B = batch.drawings();
  const int H = net.shape.hidden;
  // Layers 1-2 on every observation: h2 [sum n_b, H]
  mlp_forward(net.params, net.encoder_hidden, encoder_input(net, batch, cache), cache.enc, /*act_on_last=*/true,
              net.shape.activation);
  const Mat<S>& h2 = cache.enc.acts[1];
  // Mean per drawing, then the linear third layer once per drawing.
  cache.h_mean.resize(B, H);
  int row = 0;
  for (int b = 0; b < B; ++b) {
    const int n = batch.obs_count[b];
    cache.h_mean.row(b) = h2.middleRows(row, n).colwise().sum() / static_cast<S>(n);
    row += n;
  }
  dense_forward(cache.r, cache.h_mean, dense_view(net.params, net.encoder[2]));
}

template <class S> void cnmp_forward(const Cnmp<S>& net, const CnmpBatch<S>& batch, CnmpCache<S>& cache) {
  const int B = batch.drawings();
  const int T = batch.queries_per_drawing;
  const int H = net.shape.hidden;
  if (batch.query_t.rows() != B * T) throw std::logic_error("cnmp_forward: query_t must have B*T rows");
  cnmp_encode(net, batch, cache);

  // Decoder layer 1: d1 = act(r W1[0:H] + f(t) W1[H:] + b1), the r part once per drawing.
  const auto L1 = dense_view(net.params, net.decoder[0]);
  cache.shared.noalias() = cache.r * L1.W.topRows(H);  // [B, H]
  cache.shared.rowwise() += L1.b.transpose();
  cache.d1.resize(B * T, H);
  if (net.shape.time_features == 0) {
    const auto w_t = L1.W.row(H);  // [1, H]: an outer product per drawing
    for (int b = 0; b < B; ++b)
      cache.d1.middleRows(b * T, T).noalias() =
          (batch.query_t.middleRows(b * T, T) * w_t).rowwise() + cache.shared.row(b);
  } else {
    const Mat<S>& f = decoder_time(net, batch, cache);
    // [F, H]. Eigen's blocked product: its lazy one was half the cost of the whole forward here.
    const auto W_f = L1.W.bottomRows(f.cols());
    for (int b = 0; b < B; ++b)
      cache.d1.middleRows(b * T, T).noalias() =
          (f.middleRows(b * T, T) * W_f).rowwise() + cache.shared.row(b);
  }
  activation_forward(net.shape.activation, cache.d1);

  mlp_forward(net.params, net.decoder_rest, cache.d1, cache.dec, /*act_on_last=*/false, net.shape.activation);
  const Mat<S>& out = cache.dec.acts.back();
  cache.mu = out.leftCols(2);
  cache.sigma = out.rightCols(2).unaryExpr([&](S x) { return softplus(x) + static_cast<S>(net.shape.sigma_floor); });
}

template <class S>
void cnmp_backward(Cnmp<S>& net, const CnmpBatch<S>& batch, CnmpCache<S>& cache, const Mat<S>& d_mu,
                   const Mat<S>& d_sigma) {
  const int B = batch.drawings();
  const int T = batch.queries_per_drawing;
  const int H = net.shape.hidden;
  const Mat<S>& out = cache.dec.acts.back();

  // d out: mu passes through; sigma = softplus(s) + floor, so dL/ds = dL/dsigma * sigmoid(s).
  Mat<S>& d_out = cache.d_out;
  d_out.resize(out.rows(), 4);
  d_out.leftCols(2) = d_mu;
  d_out.rightCols(2) = d_sigma.cwiseProduct(out.rightCols(2).unaryExpr([](S x) { return sigmoid(x); }));

  Mat<S>& d_d1 = cache.d_d1;
  mlp_backward(net.params, net.grads, net.decoder_rest, cache.d1, cache.dec, d_out, &d_d1, /*act_on_last=*/false,
               net.shape.activation);
  activation_backward(net.shape.activation, d_d1, cache.d1);  // now dL/dz1 [B*T, H]

  // Decoder layer 1 (split form): dW1[0:H] += r^T dShared, dW1[H:] += f(t)^T dz1, db1 += sum dShared.
  Mat<S>& d_shared = cache.d_shared;
  d_shared.resize(B, H);
  for (int b = 0; b < B; ++b) d_shared.row(b) = d_d1.middleRows(b * T, T).colwise().sum();
  const auto L1 = dense_view(std::as_const(net.params), net.decoder[0]);
  auto G1 = dense_view(net.grads, net.decoder[0]);
  G1.W.topRows(H).noalias() += cache.r.transpose() * d_shared;
  if (net.shape.time_features == 0) G1.W.row(H).noalias() += batch.query_t.transpose() * d_d1;
  else G1.W.bottomRows(cache.query_f.cols()).noalias() += cache.query_f.transpose() * d_d1;
  G1.b += d_shared.colwise().sum().transpose();
  cache.d_r.noalias() = d_shared * L1.W.topRows(H).transpose();  // [B, H]

  // Encoder layer 3 on the means, then spread dL/dh_mean back over each drawing's rows.
  dense_backward(&cache.d_hmean, dense_view(net.grads, net.encoder[2]), cache.d_r, cache.h_mean,
                 dense_view(std::as_const(net.params), net.encoder[2]));
  Mat<S>& d_h2 = cache.d_h2;
  d_h2.resize(batch.obs.rows(), H);
  int row = 0;
  for (int b = 0; b < B; ++b) {
    const int n = batch.obs_count[b];
    d_h2.middleRows(row, n) = (cache.d_hmean.row(b) / static_cast<S>(n)).replicate(n, 1);
    row += n;
  }
  const Mat<S>& enc_in = net.shape.time_features == 0 ? batch.obs : cache.enc_in;
  mlp_backward(net.params, net.grads, net.encoder_hidden, enc_in, cache.enc, d_h2, static_cast<Mat<S>*>(nullptr),
               /*act_on_last=*/true, net.shape.activation);
}

template void fourier_time_features(const Mat<float>&, Eigen::Index, int, Mat<float>&, Eigen::Index);
template void fourier_time_features(const Mat<double>&, Eigen::Index, int, Mat<double>&, Eigen::Index);
template struct Cnmp<float>;
template struct Cnmp<double>;
template void cnmp_encode(const Cnmp<float>&, const CnmpBatch<float>&, CnmpCache<float>&);
template void cnmp_encode(const Cnmp<double>&, const CnmpBatch<double>&, CnmpCache<double>&);
template void cnmp_forward(const Cnmp<float>&, const CnmpBatch<float>&, CnmpCache<float>&);
template void cnmp_forward(const Cnmp<double>&, const CnmpBatch<double>&, CnmpCache<double>&);
template void cnmp_backward(Cnmp<float>&, const CnmpBatch<float>&, CnmpCache<float>&, const Mat<float>&,
                            const Mat<float>&);
template void cnmp_backward(Cnmp<double>&, const CnmpBatch<double>&, CnmpCache<double>&, const Mat<double>&,
                            const Mat<double>&);

}  // namespace gancnmp
