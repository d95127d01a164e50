// The three losses of GAN-CNMP, each returning its value and its gradient.
//   L_rec = Gaussian negative log-likelihood, summed over x and y, averaged over rows
//   L_D   = -log(1 - D(fake)) - log D(real)   (as two binary cross-entropies on logits)
//   L_G   = -log D(fake)                       (the non-saturating generator loss)
// and a curvature term (curvature_loss) measured as an addition to L_rec.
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

// How a generated window bends against how its clean target bends: the second differences
// d2 p_j = p_{j-1} - 2 p_j + p_{j+1} of each window of T consecutive rows (drawing-major, as
// the target windows), inner steps only, compared in units of `scale`:
//   L_curv = mean over windows and inner steps of sum over x, y of ((d2 mu_j - d2 y_j) / scale)^2
// Zero for a window that bends as the target does: smooth where the shape is smooth, sharp at
// its corners (a target's corner is in d2 y), unlike a plain penalty on d2 mu. Adds its
// gradient to *d_mu (which must be sized as mu) when given. Not in the shipped models: at the
// weights tried it took the wiggles out of the network's outlines but bowed their sides and
// cost shape accuracy (docs/RESULTS.md, "Clean shapes"); `gancnmp train --curvature-weight W`.
template <class S>
S curvature_loss(const Mat<S>& y, const Mat<S>& mu, int T, typename NoDeduce<S>::type::Scalar scale, GradOut<S> d_mu) {
  const Eigen::Index windows = mu.rows() / T, inner = T - 2;
  if (inner <= 0 || windows == 0) return S(0);
  const S n = static_cast<S>(windows * inner), inv2 = S(1) / (scale * scale);
  S value = 0;
  for (Eigen::Index w = 0; w < windows; ++w)
    for (Eigen::Index j = w * T + 1; j < w * T + T - 1; ++j)
      for (Eigen::Index c = 0; c < 2; ++c) {
        const S e = (mu(j - 1, c) - 2 * mu(j, c) + mu(j + 1, c)) - (y(j - 1, c) - 2 * y(j, c) + y(j + 1, c));
        value += e * e * inv2;
        if (d_mu) {
          const S g = 2 * e * inv2 / n;
          (*d_mu)(j - 1, c) += g, (*d_mu)(j, c) -= 2 * g, (*d_mu)(j + 1, c) += g;
        }
      }
  return value / n;
}

}  // namespace gancnmp
