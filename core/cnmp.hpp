// The conditional generator of GAN-CNMP: a Conditional Neural Movement Primitive.
//
//   encoder h : (f(t), x, y) -> 128 -> act -> 128 -> act -> 128      one row per observation
//   aggregate : r = mean of h over the observations of a drawing
//   decoder g : (r, f(t_q)) -> 128 -> act -> 128 -> act -> 128 -> act -> 4
//   output    : mu = out[0:2], sigma = softplus(out[2:4]) + sigma_floor
//
// The paper's network (and the default) has act = ReLU and f(t) = t: 3 encoder inputs and
// 129 decoder inputs. Two choices are data of the model file (CnmpShape):
//  * act (layers.hpp): ReLU makes the output piecewise linear in t, a polygon whose kinks
//    show when it is decoded at more query times; tanh or softplus make it smooth;
//  * f(t) = the time as K Fourier pairs (sin 2 pi k t, cos 2 pi k t), k = 1..K, instead of t:
//    every outline is a closed loop with t = 0 and t = 1 the same point, and these features
//    are the same there by construction (a raw t has to learn that the ends meet).
//
// Two exact rewrites make it cheap without changing the maths:
//  * the encoder's last layer is linear, so mean(h2 W3 + b3) = mean(h2) W3 + b3: it runs once
//    per drawing instead of once per observation;
//  * the decoder's first layer splits as [r, f(t)] W1 = r W1[0:H] + f(t) W1[H:]: the r part is
//    shared by all queries of a drawing and computed once.
#pragma once

#include <cstddef>
#include <vector>

#include "layers.hpp"
#include "rng.hpp"
#include "tensor.hpp"

namespace gancnmp {

struct CnmpShape {
  int hidden = 128;          // width of every hidden layer and of the latent r
  double sigma_floor = 1e-3;  // sigma never goes below this (in the model frame)
  Activation activation = Activation::relu;  // of every hidden layer, encoder and decoder
  int time_features = 0;     // K: t fed as K (sin, cos) pairs; 0: t itself (the paper's)
  // Inputs that carry the time: 1 for t itself, 2K for the Fourier pairs.
  int time_width() const { return time_features == 0 ? 1 : 2 * time_features; }
};

// Largest K a model may have: past the 100 timesteps' Nyquist frequency (50) they alias.
constexpr int kMaxTimeFeatures = 32;

// The time features f(t) of t = src(i, t_col) for every row i, into out's columns
// [out_col, out_col + 2K) (out sized by the caller): sin 2 pi k t, cos 2 pi k t for k = 1..K,
// from one sin and cos per row by the angle-addition recurrence.
template <class S>
void fourier_time_features(const Mat<S>& src, Eigen::Index t_col, int K, Mat<S>& out, Eigen::Index out_col);

template <class S> struct Cnmp {
  CnmpShape shape;
  std::vector<DenseLayout> encoder;  // (F+2)->H, H->H, H->H with F = shape.time_width()
  std::vector<DenseLayout> decoder;  // (H+F)->H, H->H, H->H, H->4
  std::vector<DenseLayout> encoder_hidden;  // encoder[0..1]: run on every observation
  std::vector<DenseLayout> decoder_rest;    // decoder[1..3]: after the split first layer
  std::vector<S> params;             // every weight, one flat buffer
  std::vector<S> grads;              // same layout as params

  explicit Cnmp(CnmpShape s = {});
  // PyTorch's nn.Linear default: U(-1/sqrt(in), 1/sqrt(in)) for W and b.
  void init(Rng& rng);
  void zero_grad();
  std::size_t param_count() const { return params.size(); }
};

// A batch of B drawings: each has its own observations and T query times.
template <class S> struct CnmpBatch {
  Mat<S> obs;                   // [sum_b n_b, 3] rows (t, x, y), drawing by drawing
  std::vector<int> obs_count;   // n_b >= 1 for each drawing
  Mat<S> query_t;               // [B*T, 1], drawing-major
  int queries_per_drawing = 0;  // T
  int drawings() const { return static_cast<int>(obs_count.size()); }
};

// Everything the backward pass needs from the forward pass.
template <class S> struct CnmpCache {
  Mat<S> enc_in;    // [sum n_b, F+2] the encoder's input (f(t), x, y); only with time features
  Mat<S> query_f;   // [B*T, F] f(t) of every query; only with time features
  MlpCache<S> enc;  // h1, h2 for every observation
  Mat<S> h_mean;    // [B, H] mean of h2 per drawing
  Mat<S> r;         // [B, H] latent per drawing
  Mat<S> d1;        // [B*T, H] decoder first hidden layer (after its activation)
  MlpCache<S> dec;  // the remaining decoder layers: d2, d3, out [B*T, 4]
  Mat<S> mu;        // [B*T, 2]
  Mat<S> sigma;     // [B*T, 2]
  // Buffers of the forward and backward passes, kept so that a training step allocates nothing.
  Mat<S> shared;                            // [B, H] the r part of the decoder's first layer
  Mat<S> d_out, d_d1, d_shared, d_r, d_hmean, d_h2;  // gradients, as named in cnmp_backward
};

// Latent r [B, H] only (the encoder half).
template <class S> void cnmp_encode(const Cnmp<S>& net, const CnmpBatch<S>& batch, CnmpCache<S>& cache);
// Full forward: fills cache.mu and cache.sigma.
template <class S> void cnmp_forward(const Cnmp<S>& net, const CnmpBatch<S>& batch, CnmpCache<S>& cache);
// Adds dL/dparams to net.grads, given dL/dmu and dL/dsigma [B*T, 2] (cache: the forward
// pass's, also holding the backward pass's buffers).
template <class S>
void cnmp_backward(Cnmp<S>& net, const CnmpBatch<S>& batch, CnmpCache<S>& cache, const Mat<S>& d_mu,
                   const Mat<S>& d_sigma);

extern template struct Cnmp<float>;
extern template struct Cnmp<double>;

}  // namespace gancnmp
