// The three losses of GAN-CNMP, each returning its value and its gradient.
//   L_rec = Gaussian negative log-likelihood, summed over x and y, averaged over rows
//   L_D   = -log(1 - D(fake)) - log D(real)   (as two binary cross-entropies on logits)
//   L_G   = -log D(fake)                       (the non-saturating generator loss)
// D = sigmoid(logit); computing log(sigmoid) from the logit keeps it finite for any logit.
#pragma once

#include <cmath>

#include "layers.hpp"
#include "tensor.hpp"

namespace gancnmp {

// Gradient outputs are optional (nullptr); this keeps them out of template deduction.
template <class S> struct NoDeduce { using type = Mat<S>; };
template <class S> using GradOut = typename NoDeduce<S>::type*;

// mean over rows of sum over columns of  0.5 log(2 pi) + log s + 0.5 ((y - mu) / s)^2
template <class S>
S gaussian_nll(const Mat<S>& y, const Mat<S>& mu, const Mat<S>& sigma, GradOut<S> d_mu, GradOut<S> d_sigma) {
  const S rows = static_cast<S>(y.rows());
  const auto z = ((y - mu).array() / sigma.array()).eval();
  const S value = (S(0.5 * std::log(2.0 * 3.14159265358979323846)) * S(y.size()) + sigma.array().log().sum() +
                   S(0.5) * z.square().sum()) /
                  rows;
  // dL/dmu = -(y - mu) / s^2 / rows,  dL/ds = (1/s - (y - mu)^2 / s^3) / rows
  if (d_mu) *d_mu = (-z / sigma.array() / rows).matrix();
  if (d_sigma) *d_sigma = ((S(1) - z.square()) / sigma.array() / rows).matrix();
  return value;
}

// Binary cross-entropy of logits against a fixed label (0 or 1), averaged over rows:
//   label 1: softplus(-z) = -log sigmoid(z);   label 0: softplus(z) = -log(1 - sigmoid(z))
// dL/dz = (sigmoid(z) - label) / rows
template <class S> S bce_with_logits(const Mat<S>& logits, typename NoDeduce<S>::type::Scalar label, GradOut<S> d_logits) {
  const S rows = static_cast<S>(logits.rows());
  S value = 0;
  if (d_logits) d_logits->resize(logits.rows(), logits.cols());
  for (Eigen::Index i = 0; i < logits.size(); ++i) {
    const S z = logits(i);
    value += label > S(0.5) ? softplus(-z) : softplus(z);
    if (d_logits) (*d_logits)(i) = (sigmoid(z) - label) / rows;
  }
  return value / rows;
}

}  // namespace gancnmp
