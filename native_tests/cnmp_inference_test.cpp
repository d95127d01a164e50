// The WASM build's inference (core/cnmp_inference.hpp, core/sparse_product.hpp), run
// natively: the product that skips zero inputs against a plain double one, and the whole
// forward pass against cnmp_forward / cnmp_encode (Eigen), for every activation and time input.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "cnmp_inference.hpp"
#include "rng.hpp"
#include "sparse_product.hpp"
#include "test_support.hpp"

namespace gancnmp {
namespace {

TEST(CnmpInference, TheProductSkippingZerosIsTheDenseProduct) {
  Rng rng(11);
  // Widths that take every path: blocks of 32 outputs, of 4, single ones; rows all zero, a -0.
  for (int out : {1, 3, 4, 6, 32, 37, 128})
    for (int in : {1, 3, 9, 128})
      for (bool relu : {false, true}) {
        SCOPED_TRACE("in " + std::to_string(in) + ", out " + std::to_string(out) + (relu ? ", relu" : ""));
        const int n = 7;
        std::vector<float> X(n * in), W(in * out), b(out);
        for (int r = 0; r < n; ++r)
          for (int k = 0; k < in; ++k) {
            const double u = rng.uniform();
            X[r * in + k] = r == 2 || u < 0.5 ? 0.f : u < 0.55 ? -0.f : static_cast<float>(rng.uniform(-1, 1));
          }
        for (float& w : W) w = static_cast<float>(rng.uniform(-1, 1));
        for (float& v : b) v = static_cast<float>(rng.uniform(-1, 1));
        // W as the network stores it (in x out, column-major), and its rows for the product.
        std::vector<float> params(W.begin(), W.end());
        params.insert(params.end(), b.begin(), b.end());
        const std::vector<float> rows = transposed_weights(params, {DenseLayout{in, out, 0}});
        std::vector<float> Y(n * out, -7.f);
        sparse_input_product(Y.data(), X.data(), n, in, rows.data(), b.data(), out, relu);
        for (int r = 0; r < n; ++r)
          for (int j = 0; j < out; ++j) {
            double want = b[j];
            for (int k = 0; k < in; ++k) want += double(X[r * in + k]) * W[j * in + k];
            if (relu) want = std::max(want, 0.0);
            EXPECT_NEAR(Y[r * out + j], want, 1e-5 * (1 + in)) << "row " << r << ", output " << j;
          }
      }
}

TEST(CnmpInference, TheForwardPassIsCnmpForwardForEveryActivationAndTimeInput) {
  const struct {
    Activation activation;
    int time_features;
  } variants[] = {{Activation::relu, 0}, {Activation::tanh, 0}, {Activation::softplus, 0}, {Activation::relu, 3}};
  for (const auto& v : variants) {
    SCOPED_TRACE(std::string(activation_name(v.activation)) + ", time features " + std::to_string(v.time_features));
    CnmpShape shape;  // the shipped width, 128: the product's blocks of 32 outputs
    shape.activation = v.activation;
    shape.time_features = v.time_features;
    Cnmp<float> net(shape);
    Rng rng(12);
    net.init(rng);
    // Two drawings (5 and 100 observations), 100 queries each.
    CnmpBatch<float> batch = testing_support::random_batch(rng, {5, 100}, 100);

    CnmpCache<float> dense, sparse, encoded;
    cnmp_forward(net, batch, dense);
    const std::vector<float> rows = sparse_inference_weights(net);
    cnmp_forward_sparse(net, rows, batch, sparse);
    cnmp_encode_sparse(net, rows, batch, encoded);
    ASSERT_EQ(sparse.mu.rows(), 200);
    ASSERT_EQ(sparse.sigma.rows(), 200);
    EXPECT_LE((sparse.r - dense.r).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_EQ(encoded.r, sparse.r);
    EXPECT_LE((sparse.mu - dense.mu).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_LE((sparse.sigma - dense.sigma).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_GT(dense.mu.cwiseAbs().maxCoeff(), 1e-3);  // not two zeros agreeing
  }
}

TEST(CnmpInference, WeightsOfAnotherNetworkAreRefused) {
  Cnmp<float> net, small(CnmpShape{16});
  CnmpBatch<float> batch;
  batch.obs_count = {1};
  batch.queries_per_drawing = 1;
  batch.obs = Mat<float>::Zero(1, 3);
  batch.query_t = Mat<float>::Zero(1, 1);
  CnmpCache<float> cache;
  EXPECT_THROW(cnmp_forward_sparse(net, sparse_inference_weights(small), batch, cache), std::logic_error);
}

}  // namespace
}  // namespace gancnmp
