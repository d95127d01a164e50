// The building blocks of every network: a dense layer, the activations (ReLU, tanh, softplus),
// and a plain MLP.
// Forward and backward sit side by side; backward ADDS into parameter gradients (llm.c style)
// so one zero_grad clears them and a GAN generator can collect gradients through the
// discriminator. All functions are templates on the scalar so that the unit tests can run
// the very same code in double for finite-difference checks.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "tensor.hpp"

namespace gancnmp {

// Where one dense layer's parameters live inside a network's flat parameter buffer:
// W is in x out (column-major), followed by b (out).
struct DenseLayout {
  int in = 0;
  int out = 0;
  std::size_t offset = 0;
  std::size_t size() const { return static_cast<std::size_t>(in) * out + out; }
};

template <class S> struct DenseRef {
  Eigen::Map<Mat<S>> W;  // in x out
  Eigen::Map<Vec<S>> b;  // out
};
template <class S> struct ConstDenseRef {
  Eigen::Map<const Mat<S>> W;  // in x out
  Eigen::Map<const Vec<S>> b;  // out
};

template <class S> DenseRef<S> dense_view(std::vector<S>& buffer, const DenseLayout& l) {
  S* base = buffer.data() + l.offset;
  return {Eigen::Map<Mat<S>>(base, l.in, l.out), Eigen::Map<Vec<S>>(base + std::size_t(l.in) * l.out, l.out)};
}
template <class S> ConstDenseRef<S> dense_view(const std::vector<S>& buffer, const DenseLayout& l) {
  const S* base = buffer.data() + l.offset;
  return {Eigen::Map<const Mat<S>>(base, l.in, l.out),
          Eigen::Map<const Vec<S>>(base + std::size_t(l.in) * l.out, l.out)};
}

// Lays out consecutive dense layers of the given widths; returns the total parameter count.
inline std::size_t layout_dense_stack(const std::vector<int>& widths, std::vector<DenseLayout>& layers,
                                      std::size_t offset = 0) {
  layers.clear();
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
    DenseLayout l{widths[i], widths[i + 1], offset};
    offset += l.size();
    layers.push_back(l);
  }
  return offset;
}

// A product whose inner dimension is short (the encoder's 3 inputs, the discriminator's
// layers, the gradient through a 4-unit output) is cheaper summed directly than through
// Eigen's blocked GEMM, whose packing of both operands costs more than the arithmetic there.
constexpr Eigen::Index kDirectProductDepth = 32;

// Y [N x out] = X [N x in] * W + 1 b^T
template <class S, class DerivedX>
void dense_forward(Mat<S>& Y, const Eigen::MatrixBase<DerivedX>& X, const ConstDenseRef<S>& p) {
  if (p.W.rows() <= kDirectProductDepth) Y.noalias() = X.lazyProduct(p.W);
  else Y.noalias() = X * p.W;
  Y.rowwise() += p.b.transpose();
}

// Given dL/dY [N x out]:  dL/dW += X^T dY,  dL/db += sum_rows dY,  dL/dX = dY W^T (if dX).
template <class S, class DerivedX>
void dense_backward(Mat<S>* dX, DenseRef<S> grad, const Mat<S>& dY, const Eigen::MatrixBase<DerivedX>& X,
                    const ConstDenseRef<S>& p) {
  if (X.rows() <= kDirectProductDepth) grad.W.noalias() += X.transpose().lazyProduct(dY);
  else grad.W.noalias() += X.transpose() * dY;
  grad.b += dY.colwise().sum().transpose();
  if (!dX) return;
  if (p.W.cols() <= kDirectProductDepth) dX->noalias() = dY.lazyProduct(p.W.transpose());
  else dX->noalias() = dY * p.W.transpose();
}

// softplus(x) = log(1 + e^x), written so that it never overflows.
template <class S> S softplus(S x) {
  using std::exp;
  using std::log1p;
  return x > S(0) ? x + log1p(exp(-x)) : log1p(exp(x));
}
template <class S> S sigmoid(S x) {
  using std::exp;
  return x >= S(0) ? S(1) / (S(1) + exp(-x)) : exp(x) / (S(1) + exp(x));
}

// The hidden layers' nonlinearity. ReLU is the paper's (and the PyTorch reference's); its
// networks are piecewise linear in their inputs, so a decoder's outline is a polygon in t
// whose kinks show when it is decoded finely. tanh and softplus are smooth. Each one's
// derivative is written in terms of its OUTPUT, so the backward pass needs only the
// activations the forward pass keeps anyway (no pre-activation cache):
//   relu     y = max(x, 0)          dy/dx = [y > 0]
//   tanh     y = tanh(x)            dy/dx = 1 - y^2
//   softplus y = log(1 + e^x)       dy/dx = sigmoid(x) = 1 - e^-y   (as e^y = 1 + e^x)
enum class Activation { relu, tanh, softplus };

// The name a model file stores ("relu", "tanh", "softplus").
inline const char* activation_name(Activation a) {
  switch (a) {
    case Activation::tanh: return "tanh";
    case Activation::softplus: return "softplus";
    case Activation::relu: break;
  }
  return "relu";
}
// The activation of that name, if it is one.
inline std::optional<Activation> activation_from_name(std::string_view name) {
  for (Activation a : {Activation::relu, Activation::tanh, Activation::softplus})
    if (name == activation_name(a)) return a;
  return std::nullopt;
}
// For messages: the names a file or a flag may give.
constexpr const char* kActivationNames = "\"relu\", \"tanh\" or \"softplus\"";

// In place: Y = act(Y).
template <class S> void activation_forward(Activation a, Mat<S>& Y) {
  switch (a) {
    case Activation::relu: Y = Y.cwiseMax(S(0)); return;
    case Activation::tanh: Y = Y.array().tanh().matrix(); return;
    // max(x, 0) + log(1 + e^-|x|): never overflows.
    case Activation::softplus:
      Y = (Y.array().max(S(0)) + (-Y.array().abs()).exp().log1p()).matrix();
      return;
  }
}
// dL/dX = dL/dY * act'(x), written through the output Y = act(X), in place on dY.
template <class S> void activation_backward(Activation a, Mat<S>& dY, const Mat<S>& Y) {
  switch (a) {
    case Activation::relu: dY = (Y.array() > S(0)).select(dY, S(0)); return;
    case Activation::tanh: dY.array() *= S(1) - Y.array().square(); return;
    // 1 - e^-y as -expm1(-y): exact where y is tiny (x very negative).
    case Activation::softplus: dY.array() *= -((-Y.array()).expm1()); return;
  }
}

// A stack of dense layers with the activation after each one except (optionally) the last.
// acts[i] holds the output of layer i (after its activation, if any): the backward pass needs them.
template <class S> struct MlpCache {
  std::vector<Mat<S>> acts;
  // dL/d(acts[i]) for i < last, written by the backward pass: kept here so that training,
  // once the sizes are set, allocates nothing per step.
  std::vector<Mat<S>> d_acts;
};

template <class S>
void mlp_forward(const std::vector<S>& params, const std::vector<DenseLayout>& layers, const Mat<S>& X,
                 MlpCache<S>& cache, bool act_on_last, Activation act = Activation::relu) {
  cache.acts.resize(layers.size());
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const Mat<S>& in = i == 0 ? X : cache.acts[i - 1];
    dense_forward(cache.acts[i], in, dense_view(params, layers[i]));
    if (i + 1 < layers.size() || act_on_last) activation_forward(act, cache.acts[i]);
  }
}

// dOut is dL/d(last activation output); it is overwritten (used as the last layer's buffer).
// dX receives dL/dX if given.
template <class S>
void mlp_backward(const std::vector<S>& params, std::vector<S>& grads, const std::vector<DenseLayout>& layers,
                  const Mat<S>& X, MlpCache<S>& cache, Mat<S>& dOut, Mat<S>* dX, bool act_on_last,
                  Activation act = Activation::relu) {
  cache.d_acts.resize(layers.size());
  for (std::size_t k = layers.size(); k-- > 0;) {
    Mat<S>& dY = k + 1 == layers.size() ? dOut : cache.d_acts[k];
    if (k + 1 < layers.size() || act_on_last) activation_backward(act, dY, cache.acts[k]);
    const Mat<S>& in = k == 0 ? X : cache.acts[k - 1];
    dense_backward(k > 0 ? &cache.d_acts[k - 1] : dX, dense_view(grads, layers[k]), dY, in, dense_view(params, layers[k]));
  }
}

}  // namespace gancnmp
