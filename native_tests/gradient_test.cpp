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
double rel_err(double a, double b, double floor = 1e-6) {
  return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), floor});
}

// Checks d loss / d x[i] for every entry of x by central differences. `floor`: gradients below
// it are judged against it (whole networks: their losses' rounding through many layers gives
// central differences an absolute noise near 1e-10, a relative 1e-4 of a 1e-6 gradient).
void expect_gradient(const std::function<double()>& loss, double* x, std::size_t n, const std::vector<double>& analytic,
                     double tol = 1e-5, const char* what = "", double floor = 1e-6) {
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
    ASSERT_LT(rel_err(analytic[i], numeric, floor), tol) << what << " entry " << i << ": analytic " << analytic[i]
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

TEST(Gradients, EveryActivationMatchesFiniteDifferencesAndHandValues) {
  MatD x(1, 3);
  x << -1.0, 0.0, 2.0;
  const struct {
    Activation act;
    double at[3];
  } cases[] = {{Activation::relu, {0.0, 0.0, 2.0}},
               {Activation::tanh, {std::tanh(-1.0), 0.0, std::tanh(2.0)}},
               {Activation::softplus, {std::log1p(std::exp(-1.0)), std::log(2.0), 2.0 + std::log1p(std::exp(-2.0))}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(activation_name(c.act));
    MatD y = x;
    activation_forward(c.act, y);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(y(0, i), c.at[i], 1e-15);
    // Away from ReLU's kink at 0 (it has no derivative there) and including softplus's far
    // tails, where 1 - e^-y must not lose the gradient.
    MatD X = MatD::Random(4, 5) * 3, R = MatD::Random(4, 5);
    X(0, 0) = -30, X(0, 1) = 30;
    X = (X.array().abs() < 1e-3).select(0.5, X);
    auto loss = [&] {
      MatD Y = X;
      activation_forward(c.act, Y);
      return (Y.array() * R.array()).sum();
    };
    MatD Y = X, dX = R;
    activation_forward(c.act, Y);
    activation_backward(c.act, dX, Y);
    expect_gradient(loss, X.data(), X.size(), std::vector<double>(dX.data(), dX.data() + dX.size()), 1e-6,
                    activation_name(c.act));
  }
  // softplus far out: finite, and never overflows.
  MatD far(1, 2);
  far << -800.0, 800.0;
  activation_forward(Activation::softplus, far);
  EXPECT_EQ(far(0, 0), 0.0);
  EXPECT_EQ(far(0, 1), 800.0);
}

TEST(Gradients, ActivationNamesReadBack) {
  for (Activation a : {Activation::relu, Activation::tanh, Activation::softplus})
    EXPECT_EQ(activation_from_name(activation_name(a)), a);
  EXPECT_FALSE(activation_from_name("ReLU").has_value());
  EXPECT_FALSE(activation_from_name("silu").has_value());
  EXPECT_FALSE(activation_from_name("").has_value());
}

TEST(Gradients, MlpWithEveryActivationMatchesFiniteDifferences) {
  std::vector<DenseLayout> layers;
  const std::size_t n = layout_dense_stack({3, 6, 6, 2}, layers);
  std::vector<double> params(n), grads(n, 0.0);
  Rng rng(2);
  for (double& p : params) p = rng.normal();
  MatD X = MatD::Random(5, 3), R = MatD::Random(5, 2);
  for (Activation act : {Activation::relu, Activation::tanh, Activation::softplus})
    for (bool act_last : {false, true}) {
      SCOPED_TRACE(activation_name(act));
      std::fill(grads.begin(), grads.end(), 0.0);
      MlpCache<double> cache;
      auto loss = [&] {
        MlpCache<double> c;
        mlp_forward(params, layers, X, c, act_last, act);
        return (c.acts.back().array() * R.array()).sum();
      };
      mlp_forward(params, layers, X, cache, act_last, act);
      MatD dOut = R, dX;
      mlp_backward(params, grads, layers, X, cache, dOut, &dX, act_last, act);
      expect_gradient(loss, params.data(), n, grads, 1e-5, "mlp params");
      expect_gradient(loss, X.data(), X.size(), std::vector<double>(dX.data(), dX.data() + dX.size()), 1e-5,
                      "mlp input");
    }
}

TEST(Gradients, FourierTimeFeaturesAreSinCosPairsThatMeetAtTheLoopsEnds) {
  MatD t(4, 1);
  t << 0.0, 0.1, 0.37, 1.0;
  const int K = kMaxTimeFeatures;  // the recurrence's rounding grows with k: check the largest
  MatD f = MatD::Constant(4, 2 * K + 1, 7.0);
  fourier_time_features(t, 0, K, f, 1);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(f(i, 0), 7.0) << "columns before out_col are left alone";
    for (int k = 1; k <= K; ++k) {
      EXPECT_NEAR(f(i, 2 * k - 1), std::sin(2 * M_PI * k * t(i, 0)), 1e-12) << "k " << k;
      EXPECT_NEAR(f(i, 2 * k), std::cos(2 * M_PI * k * t(i, 0)), 1e-12) << "k " << k;
    }
  }
  for (int c = 1; c <= 2 * K; ++c) EXPECT_NEAR(f(0, c), f(3, c), 1e-12) << "t = 0 and t = 1 are one point";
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

// Every activation with t itself and with time features.
const struct CnmpVariant {
  Activation activation;
  int time_features;
} kCnmpVariants[] = {{Activation::relu, 0},     {Activation::tanh, 0}, {Activation::softplus, 0},
                     {Activation::relu, 3},     {Activation::tanh, 3}, {Activation::softplus, 2}};

TEST(Gradients, WholeCnmpMatchesFiniteDifferences) {
  for (const CnmpVariant& v : kCnmpVariants) {
    SCOPED_TRACE(std::string(activation_name(v.activation)) + ", time features " + std::to_string(v.time_features));
    CnmpShape shape;
    shape.hidden = 8;  // small, so that every parameter can be checked
    shape.activation = v.activation;
    shape.time_features = v.time_features;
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
    expect_gradient(loss, net.params.data(), net.params.size(), net.grads, 1e-4, "cnmp", 1e-5);
  }
}

// The time input of one row as the plain network sees it: t, or its sin/cos pairs written out.
MatD time_input(double t, int K) {
  if (K == 0) return MatD::Constant(1, 1, t);
  MatD f(1, 2 * K);
  for (int k = 1; k <= K; ++k) f(0, 2 * k - 2) = std::sin(2 * M_PI * k * t), f(0, 2 * k - 1) = std::cos(2 * M_PI * k * t);
  return f;
}

TEST(Gradients, CnmpSplitLayersEqualTheUnsplitNetwork) {
  // The two rewrites (mean before the encoder's linear last layer, the decoder's first layer
  // split into a shared r part and a time part) must equal the plain formulation, whatever
  // the activation and the time input.
  for (const CnmpVariant& v : kCnmpVariants) {
    SCOPED_TRACE(std::string(activation_name(v.activation)) + ", time features " + std::to_string(v.time_features));
    CnmpShape shape;
    shape.hidden = 16;
    shape.activation = v.activation;
    shape.time_features = v.time_features;
    const int F = shape.time_width();
    Cnmp<double> net(shape);
    Rng rng(4);
    net.init(rng);
    const CnmpBatch<double> batch = small_batch(rng, 2, 3);
    CnmpCache<double> cache;
    cnmp_forward(net, batch, cache);
    int row = 0;
    for (int b = 0; b < 2; ++b) {
      const int n = batch.obs_count[b];
      MatD obs(n, F + 2);
      for (int i = 0; i < n; ++i) obs.row(i) << time_input(batch.obs(row + i, 0), v.time_features), batch.obs(row + i, 1),
                                      batch.obs(row + i, 2);
      MlpCache<double> enc;
      mlp_forward(net.params, net.encoder, obs, enc, false, v.activation);
      const MatD r = enc.acts.back().colwise().mean();
      row += n;
      for (int j = 0; j < 3; ++j) {
        MatD in(1, 16 + F);
        in << r, time_input(batch.query_t(b * 3 + j, 0), v.time_features);
        MlpCache<double> dec;
        mlp_forward(net.params, net.decoder, in, dec, false, v.activation);
        EXPECT_NEAR(dec.acts.back()(0, 0), cache.mu(b * 3 + j, 0), 1e-12);
        EXPECT_NEAR(dec.acts.back()(0, 1), cache.mu(b * 3 + j, 1), 1e-12);
        EXPECT_NEAR(softplus(dec.acts.back()(0, 2)) + shape.sigma_floor, cache.sigma(b * 3 + j, 0), 1e-12);
      }
    }
  }
}

TEST(Gradients, TimeFeaturesMakeTheDecodedLoopMeetItself) {
  // With time features t = 0 and t = 1 are one input, so the output is exactly the same point
  // there (with t itself it is not, which decode() has to smooth over).
  CnmpShape shape;
  shape.hidden = 16;
  shape.activation = Activation::tanh;
  shape.time_features = 4;
  Cnmp<double> net(shape);
  Rng rng(6);
  net.init(rng);
  CnmpBatch<double> batch = small_batch(rng, 1, 2);
  batch.query_t << 0.0, 1.0;
  CnmpCache<double> cache;
  cnmp_forward(net, batch, cache);
  EXPECT_NEAR(cache.mu(0, 0), cache.mu(1, 0), 1e-12);
  EXPECT_NEAR(cache.mu(0, 1), cache.mu(1, 1), 1e-12);
  EXPECT_EQ(net.encoder.front().in, 10);
  EXPECT_EQ(net.decoder.front().in, 24);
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

TEST(Gradients, OutlineDiscriminatorGivenItsClassMatchesFiniteDifferences) {
  // 4 points and 3 classes: input [x0, y0, ..., x3, y3, one-hot of 3].
  Discriminator<double> d(DiscriminatorShape{DiscriminatorInput::outline, 4, 3});
  EXPECT_EQ(d.layers.front().in, 11);
  Rng rng(8);
  d.init(rng);
  // (its own numbers, not MatD::Random's: those follow every earlier test in the process, and
  // some draws put a gradient entry near 1e-6, where central differences' rounding is 1e-4 of it)
  MatD w(5, 11);
  for (double& v : w.reshaped()) v = rng.uniform(-1, 1);
  for (int b = 0; b < 5; ++b)
    for (int c = 0; c < 3; ++c) w(b, 8 + c) = (b % 3 == c) ? 1.0 : 0.0;
  for (const double label : {0.0, 1.0}) {  // L_D's fake and real terms, and L_G
    auto loss = [&] {
      DiscriminatorCache<double> c;
      discriminator_forward(d, w, c);
      return bce_with_logits(c.logits(), label, nullptr);
    };
    DiscriminatorCache<double> cache;
    discriminator_forward(d, w, cache);
    MatD dz, dw;
    bce_with_logits(cache.logits(), label, &dz);
    d.zero_grad();
    discriminator_backward(d, w, cache, dz, &dw);
    expect_gradient(loss, d.params.data(), d.params.size(), d.grads, 1e-4, "outline discriminator params");
    expect_gradient(loss, w.data(), w.size(), std::vector<double>(dw.data(), dw.data() + dw.size()), 1e-4,
                    "outline discriminator input");
  }
}

// The R1 penalty on a D whose one live path is logit = c relu(relu(relu(a x + b y + k u))) with
// u an outline's class one-hot column: where a x + b y + k u > 0 its input gradient over the
// points is c (a, b), elsewhere 0; the class's column k is left out of ||g||^2.
TEST(Gradients, GradientPenaltyIsHalfGammaTimesTheMeanSquaredSlopeOverThePointsByHand) {
  Discriminator<double> d(DiscriminatorShape{DiscriminatorInput::outline, 1, 1});  // input [x, y, u]
  ASSERT_EQ(d.layers.size(), 4u);
  std::fill(d.params.begin(), d.params.end(), 0.0);
  const double a = 3, b = 4, c = 0.5, k = 7;
  auto W = [&](int l) { return dense_view(d.params, d.layers[l]).W; };
  W(0)(0, 0) = a, W(0)(1, 0) = b, W(0)(2, 0) = k;
  W(1)(0, 0) = 1, W(2)(0, 0) = 1, W(3)(0, 0) = c;
  MatD in(3, 3);
  in << 0.1, 0.2, 0,  // 1.1 > 0: slope c (a, b), ||g||^2 = c^2 (a^2 + b^2) = 6.25
      -0.4, -0.3, 0,  // < 0: no slope
      -0.4, -0.3, 1;  // the class lifts it above 0: the slope over the points is c (a, b) again
  GradientPenaltyCache<double> cache;
  const double gamma = 2;
  EXPECT_NEAR(gradient_penalty_forward(d, in, 2, gamma, cache), gamma / 2 * (6.25 + 0 + 6.25) / 3, 1e-12);
  EXPECT_NEAR(cache.norms2(0), 6.25, 1e-12);
  EXPECT_EQ(cache.norms2(1), 0.0);
  EXPECT_NEAR(cache.g(2, 0), c * a, 1e-12);
  EXPECT_NEAR(cache.g(2, 1), c * b, 1e-12);
  EXPECT_EQ(cache.g.cols(), 2);
  // dP/dc = gamma / 2 * mean 2 c (a^2 + b^2) over the live rows; no bias, nor the class's weight k, moves it.
  d.zero_grad();
  gradient_penalty_backward(d, 2, gamma, cache);
  EXPECT_NEAR(dense_view(d.grads, d.layers[3]).W(0, 0), gamma / 2 * 2 * (2 * c * 25) / 3, 1e-12);
  EXPECT_NEAR(dense_view(d.grads, d.layers[0]).W(0, 0), gamma / 2 * 2 * (2 * c * c * a) / 3, 1e-12);
  EXPECT_EQ(dense_view(d.grads, d.layers[0]).W(2, 0), 0.0);
  for (const DenseLayout& l : d.layers) EXPECT_EQ(dense_view(d.grads, l).b.squaredNorm(), 0.0);
}

// Double backprop by hand, against central differences of the penalty itself, for the window D
// and for an outline D given its class (whose one-hot columns are no part of the slope).
TEST(Gradients, GradientPenaltyMatchesFiniteDifferencesForBothDiscriminators) {
  for (const DiscriminatorShape& shape :
       {DiscriminatorShape{DiscriminatorInput::window, 3, 0}, DiscriminatorShape{DiscriminatorInput::outline, 4, 3}}) {
    Discriminator<double> d(shape);
    Rng rng(11);
    d.init(rng);
    const int points = 2 * shape.points;
    MatD in = MatD::Random(6, shape.input_width());
    for (int r = 0; r < in.rows(); ++r)
      for (int c = 0; c < shape.classes; ++c) in(r, points + c) = r % shape.classes == c ? 1.0 : 0.0;
    const double gamma = 10;
    auto loss = [&] {
      GradientPenaltyCache<double> c;
      return gradient_penalty_forward(d, in, points, gamma, c);
    };
    GradientPenaltyCache<double> cache;
    ASSERT_GT(gradient_penalty_forward(d, in, points, gamma, cache), 0.0);
    d.zero_grad();
    gradient_penalty_backward(d, points, gamma, cache);
    expect_gradient(loss, d.params.data(), d.params.size(), d.grads, 1e-4, discriminator_input_name(shape.input));
  }
}

}  // namespace
}  // namespace gancnmp
