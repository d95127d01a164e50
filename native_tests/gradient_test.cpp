// Every layer, each loss and both whole networks against central finite differences in double.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "cnmp.hpp"
#include "discriminator.hpp"
#include "losses.hpp"
#include "training.hpp"

namespace gancnmp {
namespace {

using MatD = Mat<double>;

// Relative error between analytic and numeric gradients, with a floor for tiny values.
double rel_err(double a, double b) { return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-6}); }

// Checks d loss / d x[i] for every entry of x by central differences.
void expect_gradient(const std::function<double()>& loss, double* x, std::size_t n, const std::vector<double>& analytic,
                     double tol = 1e-5, const char* what = "") {
  ASSERT_EQ(analytic.size(), n);
  const double h = 1e-6;
  for (std::size_t i = 0; i < n; ++i) {
    const double keep = x[i];
    x[i] = keep + h;
    const double up = loss();
    x[i] = keep - h;
    const double down = loss();
    x[i] = keep;
    const double numeric = (up - down) / (2 * h);
    ASSERT_LT(rel_err(analytic[i], numeric), tol) << what << " entry " << i << ": analytic " << analytic[i]
                                                   << " numeric " << numeric;
  }
}

TEST(Gradients, DenseLayerMatchesFiniteDifferences) {
  std::vector<DenseLayout> layers;
  const std::size_t n = layout_dense_stack({5, 3}, layers);
  std::vector<double> params(n), grads(n, 0.0);
  Rng rng(1);
  for (double& p : params) p = rng.normal();
  MatD X = MatD::Random(4, 5), R = MatD::Random(4, 3);
  auto loss = [&] {
    MatD Y;
    dense_forward(Y, X, dense_view(std::as_const(params), layers[0]));
    return (Y.array() * R.array()).sum();  // L = sum(Y .* R): dL/dY = R
  };
  MatD dX;
  dense_backward(&dX, dense_view(grads, layers[0]), R, X, dense_view(std::as_const(params), layers[0]));
  expect_gradient(loss, params.data(), n, grads, 1e-6, "dense params");
  expect_gradient(loss, X.data(), X.size(), std::vector<double>(dX.data(), dX.data() + dX.size()), 1e-6, "dense input");
}

TEST(Gradients, MlpWithReluMatchesFiniteDifferences) {
  std::vector<DenseLayout> layers;
  const std::size_t n = layout_dense_stack({3, 6, 6, 2}, layers);
  std::vector<double> params(n), grads(n, 0.0);
  Rng rng(2);
  for (double& p : params) p = rng.normal();
  MatD X = MatD::Random(5, 3), R = MatD::Random(5, 2);
  for (bool relu_last : {false, true}) {
    std::fill(grads.begin(), grads.end(), 0.0);
    MlpCache<double> cache;
    auto loss = [&] {
      MlpCache<double> c;
      mlp_forward(params, layers, X, c, relu_last);
      return (c.acts.back().array() * R.array()).sum();
    };
    mlp_forward(params, layers, X, cache, relu_last);
    MatD dOut = R, dX;
    mlp_backward(params, grads, layers, X, cache, dOut, &dX, relu_last);
    expect_gradient(loss, params.data(), n, grads, 1e-5, "mlp params");
    expect_gradient(loss, X.data(), X.size(), std::vector<double>(dX.data(), dX.data() + dX.size()), 1e-5, "mlp input");
  }
}

TEST(Gradients, GaussianNllMatchesFiniteDifferencesAndHandValue) {
  MatD y(1, 2), mu(1, 2), sigma(1, 2);
  y << 1.0, -1.0;
  mu << 0.5, -1.0;
  sigma << 0.5, 2.0;
  // By hand: 2 * 0.5 log(2 pi) + log 0.5 + log 2 + 0.5 * (0.5/0.5)^2 + 0 = log(2 pi) + 0.5
  EXPECT_NEAR(gaussian_nll(y, mu, sigma, nullptr, nullptr), std::log(2 * M_PI) + 0.5, 1e-12);

  y = MatD::Random(6, 2), mu = MatD::Random(6, 2), sigma = MatD::Random(6, 2).array().abs() + 0.3;
  MatD d_mu, d_sigma;
  gaussian_nll(y, mu, sigma, &d_mu, &d_sigma);
  auto loss = [&] { return gaussian_nll(y, mu, sigma, nullptr, nullptr); };
  expect_gradient(loss, mu.data(), mu.size(), std::vector<double>(d_mu.data(), d_mu.data() + d_mu.size()), 1e-6, "mu");
  expect_gradient(loss, sigma.data(), sigma.size(),
                  std::vector<double>(d_sigma.data(), d_sigma.data() + d_sigma.size()), 1e-6, "sigma");
}

TEST(Gradients, CurvatureLossMatchesFiniteDifferencesAndHandValue) {
  // One window of 3 rows: its one inner step. mu bends by (0, 1) - 2 (1, 0) + (2, 1) = (0, 2),
  // the target not at all (a straight line): ((0 - 0)^2 + (2 - 0)^2) / 0.5^2 = 16.
  MatD y(3, 2), mu(3, 2);
  y << 0, 0, 1, 0, 2, 0;
  mu << 0, 1, 1, 0, 2, 1;
  EXPECT_NEAR(curvature_loss(y, mu, 3, 0.5, nullptr), 16.0, 1e-12);
  // Bending as the target bends costs nothing, wherever both are.
  EXPECT_NEAR(curvature_loss(mu, MatD(mu.array() + 3.0), 3, 0.5, nullptr), 0.0, 1e-12);

  y = MatD::Random(12, 2), mu = MatD::Random(12, 2);  // two windows of 6 rows
  MatD d_mu = MatD::Zero(12, 2);
  curvature_loss(y, mu, 6, 0.3, &d_mu);
  auto loss = [&] { return curvature_loss(y, mu, 6, 0.3, nullptr); };
  expect_gradient(loss, mu.data(), mu.size(), std::vector<double>(d_mu.data(), d_mu.data() + d_mu.size()), 1e-6, "mu");
  // The gradient is added, not assigned (training adds it to L_rec's): a second call doubles it.
  curvature_loss(y, mu, 6, 0.3, &d_mu);
  MatD once = MatD::Zero(12, 2);
  curvature_loss(y, mu, 6, 0.3, &once);
  EXPECT_TRUE(d_mu.isApprox(2 * once));
  // Windows are separate: a jump between the last row of one and the first of the next is no bend.
  MatD flat = MatD::Zero(12, 2), jump = MatD::Zero(12, 2);
  jump.bottomRows(6).setConstant(1.0);
  EXPECT_NEAR(curvature_loss(flat, jump, 6, 0.3, nullptr), 0.0, 1e-12);
}

TEST(Gradients, BceWithLogitsMatchesFiniteDifferencesAndHandValue) {
  MatD z(2, 1);
  z << 0.0, 2.0;
  // label 1: (log 2 + log(1 + e^-2)) / 2
  EXPECT_NEAR(bce_with_logits(z, 1.0, nullptr), (std::log(2.0) + std::log1p(std::exp(-2.0))) / 2, 1e-12);
  // label 0: (log 2 + log(1 + e^2)) / 2
  EXPECT_NEAR(bce_with_logits(z, 0.0, nullptr), (std::log(2.0) + std::log1p(std::exp(2.0))) / 2, 1e-12);
  // Huge logits stay finite.
  MatD big(1, 1);
  big << 1e4;
  EXPECT_NEAR(bce_with_logits(big, 0.0, nullptr), 1e4, 1e-6);
  for (double label : {0.0, 1.0}) {
    z = MatD::Random(5, 1) * 3;
    MatD dz;
    bce_with_logits(z, label, &dz);
    auto loss = [&] { return bce_with_logits(z, label, nullptr); };
    expect_gradient(loss, z.data(), z.size(), std::vector<double>(dz.data(), dz.data() + dz.size()), 1e-6, "bce");
  }
}

CnmpBatch<double> small_batch(Rng& rng, int B, int T) {
  CnmpBatch<double> b;
  b.queries_per_drawing = T;
  int total = 0;
  for (int i = 0; i < B; ++i) b.obs_count.push_back(1 + i % 3), total += b.obs_count.back();
  b.obs.resize(total, 3);
  for (int i = 0; i < total; ++i) b.obs.row(i) << rng.uniform(), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5);
  b.query_t.resize(B * T, 1);
  for (int i = 0; i < B * T; ++i) b.query_t(i, 0) = rng.uniform();
  return b;
}

TEST(Gradients, WholeCnmpMatchesFiniteDifferences) {
  CnmpShape shape;
  shape.hidden = 8;  // small, so that every parameter can be checked
  Cnmp<double> net(shape);
  Rng rng(3);
  net.init(rng);
  const CnmpBatch<double> batch = small_batch(rng, 3, 4);
  const MatD y = MatD::Random(12, 2) * 0.5;
  auto loss = [&] {
    CnmpCache<double> c;
    cnmp_forward(net, batch, c);
    return gaussian_nll(y, c.mu, c.sigma, nullptr, nullptr);
  };
  CnmpCache<double> cache;
  cnmp_forward(net, batch, cache);
  MatD d_mu, d_sigma;
  gaussian_nll(y, cache.mu, cache.sigma, &d_mu, &d_sigma);
  net.zero_grad();
  cnmp_backward(net, batch, cache, d_mu, d_sigma);
  expect_gradient(loss, net.params.data(), net.params.size(), net.grads, 1e-4, "cnmp");
}

TEST(Gradients, CnmpSplitLayersEqualTheUnsplitNetwork) {
  // The two rewrites (mean before the encoder's linear last layer, the decoder's first layer
  // split into a shared r part and a t part) must equal the plain formulation.
  CnmpShape shape;
  shape.hidden = 16;
  Cnmp<double> net(shape);
  Rng rng(4);
  net.init(rng);
  const CnmpBatch<double> batch = small_batch(rng, 2, 3);
  CnmpCache<double> cache;
  cnmp_forward(net, batch, cache);
  int row = 0;
  for (int b = 0; b < 2; ++b) {
    MlpCache<double> enc;
    mlp_forward(net.params, net.encoder, MatD(batch.obs.middleRows(row, batch.obs_count[b])), enc, false);
    const MatD r = enc.acts.back().colwise().mean();
    row += batch.obs_count[b];
    for (int j = 0; j < 3; ++j) {
      MatD in(1, 17);
      in << r, batch.query_t(b * 3 + j, 0);
      MlpCache<double> dec;
      mlp_forward(net.params, net.decoder, in, dec, false);
      EXPECT_NEAR(dec.acts.back()(0, 0), cache.mu(b * 3 + j, 0), 1e-12);
      EXPECT_NEAR(dec.acts.back()(0, 1), cache.mu(b * 3 + j, 1), 1e-12);
      EXPECT_NEAR(softplus(dec.acts.back()(0, 2)) + shape.sigma_floor, cache.sigma(b * 3 + j, 0), 1e-12);
    }
  }
}

TEST(Gradients, DiscriminatorAndGeneratorLossThroughItMatchFiniteDifferences) {
  Discriminator<double> d(3);
  Rng rng(5);
  d.init(rng);
  MatD w = MatD::Random(4, 6);
  auto loss = [&] {
    DiscriminatorCache<double> c;
    discriminator_forward(d, w, c);
    return bce_with_logits(c.logits(), 1.0, nullptr);  // L_G
  };
  DiscriminatorCache<double> cache;
  discriminator_forward(d, w, cache);
  MatD dz, dw;
  bce_with_logits(cache.logits(), 1.0, &dz);
  d.zero_grad();
  discriminator_backward(d, w, cache, dz, &dw);
  expect_gradient(loss, d.params.data(), d.params.size(), d.grads, 1e-4, "discriminator params");
  expect_gradient(loss, w.data(), w.size(), std::vector<double>(dw.data(), dw.data() + dw.size()), 1e-4,
                  "discriminator input");
}

}  // namespace
}  // namespace gancnmp
