// The building blocks of every network: a dense layer, ReLU, softplus, and a plain MLP.
// Forward and backward sit side by side; backward ADDS into parameter gradients (llm.c style)
// so one zero_grad clears them and a GAN generator can collect gradients through the
// discriminator. All functions are templates on the scalar so that the unit tests can run
// the very same code in double for finite-difference checks.
#pragma once

#include <cstddef>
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

// ReLU in place: y = max(x, 0).
template <class S> void relu_forward(Mat<S>& Y) { Y = Y.cwiseMax(S(0)); }
// dL/dX = dL/dY where y > 0 (y is the ReLU output), in place on dY.
template <class S> void relu_backward(Mat<S>& dY, const Mat<S>& Y) {
  dY = (Y.array() > S(0)).select(dY, S(0));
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

// A stack of dense layers with ReLU after each one except (optionally) the last.
// acts[i] holds the output of layer i (after its ReLU, if any): the backward pass needs them.
template <class S> struct MlpCache {
  std::vector<Mat<S>> acts;
  // dL/d(acts[i]) for i < last, written by the backward pass: kept here so that training,
  // once the sizes are set, allocates nothing per step.
  std::vector<Mat<S>> d_acts;
};

template <class S>
void mlp_forward(const std::vector<S>& params, const std::vector<DenseLayout>& layers, const Mat<S>& X,
                 MlpCache<S>& cache, bool relu_on_last) {
  cache.acts.resize(layers.size());
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const Mat<S>& in = i == 0 ? X : cache.acts[i - 1];
    dense_forward(cache.acts[i], in, dense_view(params, layers[i]));
    if (i + 1 < layers.size() || relu_on_last) relu_forward(cache.acts[i]);
  }
}

// dOut is dL/d(last activation output); it is overwritten (used as the last layer's buffer).
// dX receives dL/dX if given.
template <class S>
void mlp_backward(const std::vector<S>& params, std::vector<S>& grads, const std::vector<DenseLayout>& layers,
                  const Mat<S>& X, MlpCache<S>& cache, Mat<S>& dOut, Mat<S>* dX, bool relu_on_last) {
  cache.d_acts.resize(layers.size());
  for (std::size_t k = layers.size(); k-- > 0;) {
    Mat<S>& dY = k + 1 == layers.size() ? dOut : cache.d_acts[k];
    if (k + 1 < layers.size() || relu_on_last) relu_backward(dY, cache.acts[k]);
    const Mat<S>& in = k == 0 ? X : cache.acts[k - 1];
    dense_backward(k > 0 ? &cache.d_acts[k - 1] : dX, dense_view(grads, layers[k]), dY, in, dense_view(params, layers[k]));
  }
}

}  // namespace gancnmp
