// The native inference that skips zero inputs (core/exact_sparse_product.hpp,
// core/cnmp_exact_inference.hpp) against Eigen itself, bit for bit: the product against
// dense_forward on every path (rows in Eigen's blocks of 48 and 32 and its split rows, tiles
// of 64, 16 and 4 columns, depths that are not a multiple of 8 or 16, rows all zero, -0,
// NaN), and the forward pass against cnmp_forward on the shipped model and random networks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "cnmp_exact_inference.hpp"
#include "exact_sparse_product.hpp"
#include "rng.hpp"
#include "shape_ops.hpp"
#include "test_support.hpp"

namespace gancnmp {
namespace {

using testing_support::shipped_model;

// Same bits (a NaN the same NaN), entry by entry; the first few that differ named.
template <class A, class B> int bit_differences(const A& want, const B& got, const std::string& what) {
  int differ = 0;
  for (Eigen::Index i = 0; i < want.rows(); ++i)
    for (Eigen::Index j = 0; j < want.cols(); ++j)
      if (std::memcmp(&want(i, j), &got(i, j), sizeof(float)) != 0 && ++differ <= 3)
        ADD_FAILURE() << what << ": (" << i << ", " << j << ") Eigen " << want(i, j) << ", here " << got(i, j);
  return differ;
}

TEST(ExactInference, TheProductIsEigensBitForBit) {
  if (!exact_sparse_product_available()) GTEST_SKIP() << "this build has no AVX-512 (native arch off)";
  Rng rng(21);
  int exact_shapes = 0, split_rows = 0;
  for (int rows : {4, 8, 12, 16, 28, 48, 52, 80, 96, 100, 104, 200})
    for (int depth : {128, 40, 130, 33})
      for (int cols : {128, 4, 16, 36})
        for (bool relu : {true, false}) {
          SCOPED_TRACE(std::to_string(rows) + " x " + std::to_string(depth) + " x " + std::to_string(cols) +
                       (relu ? ", relu" : ""));
          const ProductPlan plan = eigen_product_plan(rows, depth, cols);
          if (!plan.exact) continue;
          ++exact_shapes;
          for (unsigned char s : plan.split) split_rows += s;
          // Inputs as a ReLU layer leaves them: some units dead in every row, the others
          // zero at random; row 2 all zero; some -0; in one case a NaN.
          Mat<float> X(rows, depth);
          std::vector<bool> dead(depth);
          for (int k = 0; k < depth; ++k) dead[k] = rng.uniform() < 0.4;
          for (int r = 0; r < rows; ++r)
            for (int k = 0; k < depth; ++k) {
              const double u = rng.uniform();
              X(r, k) = r == 2 || dead[k] || u < 0.3 ? 0.f : u < 0.35 ? -0.f : static_cast<float>(rng.uniform(0, 2));
            }
          if (rows == 100 && depth == 128 && cols == 4) X(97, 5) = std::numeric_limits<float>::quiet_NaN();
          std::vector<float> params(static_cast<std::size_t>(depth) * cols + cols);
          for (float& p : params) p = static_cast<float>(rng.uniform(-0.3, 0.3));
          const ConstDenseRef<float> layer = dense_view(std::as_const(params), DenseLayout{depth, cols, 0});
          Mat<float> want;
          dense_forward(want, X, layer);
          if (relu) want = want.cwiseMax(0.f);

          std::vector<float> tiled(static_cast<std::size_t>(depth) * cols);
          tile_weights(params.data(), depth, cols, tiled.data());
          const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> X_rows = X;
          // Into a row-major Y and into a column-major one (both ways the forward pass writes).
          Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> by_rows(rows, cols);
          Mat<float> by_cols(rows, cols);
          const float* b = params.data() + static_cast<std::size_t>(depth) * cols;
          exact_sparse_product(X_rows.data(), rows, plan, tiled.data(), b, cols, relu, by_rows.data(), cols, 1);
          exact_sparse_product(X_rows.data(), rows, plan, tiled.data(), b, cols, relu, by_cols.data(), 1, rows);
          EXPECT_EQ(bit_differences(want, by_rows, "row-major"), 0);
          EXPECT_EQ(bit_differences(want, by_cols, "column-major"), 0);
        }
  EXPECT_GT(exact_shapes, 300);
  EXPECT_GT(split_rows, 1000);  // Eigen's rows of two chains are met, not only its blocks
}

TEST(ExactInference, RowCountsEigenTakesOneRowAtATimeGetNoPlan) {
  if (!exact_sparse_product_available()) GTEST_SKIP() << "this build has no AVX-512 (native arch off)";
  for (int rows : {1, 3, 5, 99, 101}) EXPECT_FALSE(eigen_product_plan(rows, 128, 128).exact) << rows;
  EXPECT_FALSE(eigen_product_plan(100, 128, 6).exact);  // columns not in Eigen's fours
  EXPECT_FALSE(eigen_product_plan(100, 32, 128).exact);  // dense_forward's lazy product
  EXPECT_TRUE(eigen_product_plan(100, 128, 128).exact);
}

// Observations and queries as decode_network makes them (shape_ops.cpp), for a loop.
CnmpBatch<float> loop_batch(const Polyline& loop, int queries) {
  const std::vector<float> t = model_times(static_cast<int>(loop.size()));
  CnmpBatch<float> batch;
  batch.obs.resize(static_cast<Eigen::Index>(loop.size()), 3);
  for (std::size_t i = 0; i < loop.size(); ++i)
    batch.obs.row(static_cast<Eigen::Index>(i)) << t[i], static_cast<float>(loop[i].x), static_cast<float>(loop[i].y);
  batch.obs_count = {static_cast<int>(loop.size())};
  batch.queries_per_drawing = queries;
  batch.query_t.resize(queries, 1);
  for (int j = 0; j < queries; ++j) batch.query_t(j, 0) = static_cast<float>(j) / (queries - 1);
  return batch;
}

void expect_forward_as_cnmp_forward(const Cnmp<float>& net, const CnmpBatch<float>& batch, bool exact_path) {
  EXPECT_EQ(exact_inference_applies(net, batch), exact_path && exact_sparse_product_available());
  CnmpCache<float> eigen, here;
  cnmp_forward(net, batch, eigen);
  cnmp_forward_exact(net, exact_inference_weights(net), batch, here);
  EXPECT_EQ(bit_differences(eigen.r, here.r, "r"), 0);
  EXPECT_EQ(bit_differences(eigen.mu, here.mu, "mu"), 0);
  EXPECT_EQ(bit_differences(eigen.sigma, here.sigma, "sigma"), 0);
  EXPECT_GT(eigen.mu.cwiseAbs().maxCoeff(), 1e-3);  // not two zeros agreeing
}

TEST(ExactInference, TheShippedModelsForwardIsCnmpForwardBitForBit) {
  const Model& m = shipped_model("gan-cnmp.json");
  if (kExactInference) ASSERT_EQ(m.cnmp_rows, exact_inference_weights(m.cnmp)) << "prepare() lays the weights out for it";
  for (std::size_t s = 0; s < m.targets.size(); ++s) {
    SCOPED_TRACE(m.vocabulary.shapes[s].name);
    const Polyline& outline = m.targets[s][0];
    expect_forward_as_cnmp_forward(m.cnmp, loop_batch(outline, m.config.timesteps), true);
  }
  // The loop turned and squashed, as a sloppy stroke's pose would give it.
  Polyline bent = m.targets[0][0];
  for (Point2& p : bent) p = {0.9 * p.x + 0.2 * p.y * p.y, 0.7 * p.y - 0.1 * p.x};
  expect_forward_as_cnmp_forward(m.cnmp, loop_batch(bent, m.config.timesteps), true);
}

TEST(ExactInference, RandomNetworksForwardIsCnmpForwardOrIsIt) {
  Rng rng(22);
  for (int seed = 0; seed < 3; ++seed) {
    Cnmp<float> net;
    net.init(rng);
    // One drawing of 100 observations; two of 5 and 99 (104 rows, Eigen's split rows).
    CnmpBatch<float> batch = testing_support::random_batch(rng, {5, 99}, 100);
    expect_forward_as_cnmp_forward(net, batch, true);
    CnmpBatch<float> one = batch;
    one.obs_count = {100};
    one.obs.conservativeResize(100, 3);
    one.query_t.conservativeResize(100, 1);
    expect_forward_as_cnmp_forward(net, one, true);
    // 101 observations: a row Eigen takes alone, so cnmp_forward itself.
    CnmpBatch<float> odd = batch;
    odd.obs_count = {101};
    odd.obs.conservativeResize(101, 3);
    odd.query_t.conservativeResize(100, 1);
    expect_forward_as_cnmp_forward(net, odd, false);
  }
  // Another activation or time features: cnmp_forward itself.
  for (const auto& [activation, K] : {std::pair{Activation::tanh, 0}, std::pair{Activation::relu, 3}}) {
    CnmpShape shape;
    shape.activation = activation;
    shape.time_features = K;
    Cnmp<float> net(shape);
    net.init(rng);
    CnmpBatch<float> batch = loop_batch(shipped_model("gan-cnmp.json").targets[1][0], 100);
    expect_forward_as_cnmp_forward(net, batch, false);
  }
}

TEST(ExactInference, WeightsOfAnotherNetworkAreRefused) {
  Cnmp<float> net, small(CnmpShape{16});
  CnmpBatch<float> batch = loop_batch(shipped_model("gan-cnmp.json").targets[0][0], 100);
  CnmpCache<float> cache;
  EXPECT_THROW(cnmp_forward_exact(net, exact_inference_weights(small), batch, cache), std::logic_error);
}

}  // namespace
}  // namespace gancnmp
