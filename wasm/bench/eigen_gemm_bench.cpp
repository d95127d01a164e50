// Micro-benchmark of Eigen float GEMM at the GAN-CNMP layer sizes, used to pick the
// WASM SIMD configuration (see wasm/bench/README.md), and of the WASM build's product that
// skips zero inputs (core/sparse_product.cpp) at the zero shares of the shipped networks'
// ReLU layers. Build natively or with emcc, with core/sparse_product.cpp (run_simd_bench.sh).
#include <Eigen/Dense>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "sparse_product.hpp"

using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;

static double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

volatile float g_sink;

// Returns GFLOP/s for C = A(m x k) * B(k x n), best of 5 timing rounds.
static double bench_gemm(int m, int k, int n) {
  Mat A = Mat::Random(m, k), B = Mat::Random(k, n), C(m, n);
  const double flops = 2.0 * m * n * k;
  long iters = 1;
  // Calibrate to ~50 ms per round.
  for (;;) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) { C.noalias() = A * B; A(0, 0) += C(0, 0) * 1e-30f; }
    double dt = now_s() - t0;
    if (dt > 0.05) break;
    iters *= 2;
  }
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) { C.noalias() = A * B; A(0, 0) += C(0, 0) * 1e-30f; }
    double dt = (now_s() - t0) / iters;
    if (dt < best) best = dt;
  }
  g_sink = C.sum();
  return flops / best * 1e-9;
}

// Fused MLP layer as the model uses it: Y = relu(X*W + b) (rowwise bias).
static double bench_layer(int m, int k, int n) {
  Mat X = Mat::Random(m, k), W = Mat::Random(k, n), Y(m, n);
  Eigen::RowVectorXf b = Eigen::RowVectorXf::Random(n);
  const double flops = 2.0 * m * n * k + 2.0 * m * n;
  long iters = 1;
  for (;;) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) {
      Y.noalias() = X * W; Y.rowwise() += b; Y = Y.cwiseMax(0.f); X(0, 0) += Y(0, 0) * 1e-30f;
    }
    if (now_s() - t0 > 0.05) break;
    iters *= 2;
  }
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) {
      Y.noalias() = X * W; Y.rowwise() += b; Y = Y.cwiseMax(0.f); X(0, 0) += Y(0, 0) * 1e-30f;
    }
    double dt = (now_s() - t0) / iters;
    if (dt < best) best = dt;
  }
  g_sink = Y.sum();
  return flops / best * 1e-9;
}

// ReLU on a 100x128 activation: returns G elements/s.
static double bench_relu(int m, int n) {
  Mat X = Mat::Random(m, n), Y(m, n);
  long iters = 1;
  for (;;) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) { Y = X.cwiseMax(0.f); X(0, 0) += Y(1, 1) * 1e-30f; }
    if (now_s() - t0 > 0.05) break;
    iters *= 2;
  }
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) { Y = X.cwiseMax(0.f); X(0, 0) += Y(1, 1) * 1e-30f; }
    double dt = (now_s() - t0) / iters;
    if (dt < best) best = dt;
  }
  g_sink = Y.sum();
  return double(m) * n / best * 1e-9;
}

// Elementwise transcendental on a 100x128 activation (tanh / exp as used by
// activations and the sigma head): returns G elements/s.
template <class F>
static double bench_unary(int m, int n, F f) {
  Mat X = Mat::Random(m, n), Y(m, n);
  long iters = 1;
  for (;;) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) { f(X, Y); X(0, 0) += Y(1, 1) * 1e-30f; }
    if (now_s() - t0 > 0.05) break;
    iters *= 2;
  }
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) { f(X, Y); X(0, 0) += Y(1, 1) * 1e-30f; }
    double dt = (now_s() - t0) / iters;
    if (dt < best) best = dt;
  }
  g_sink = Y.sum();
  return double(m) * n / best * 1e-9;
}

// relu(X W + b), 100x128x128, through sparse_input_product with the given share of X zero:
// GFLOP/s counted as the dense product's (so that it compares with bench_layer's).
static double bench_sparse_layer(double zero_share) {
  const int m = 100, k = 128, n = 128;
  Mat X = Mat::Random(m, k).cwiseAbs();
  for (int i = 0; i < m * k; ++i)
    if ((std::rand() % 1000) < zero_share * 1000) X.data()[i] = 0.f;
  std::vector<float> row_major(X.data(), X.data() + m * k), params(k * n + n), Y(m * n);
  for (int r = 0; r < m; ++r) for (int c = 0; c < k; ++c) row_major[r * k + c] = X(r, c);
  for (float& p : params) p = static_cast<float>(std::rand()) / static_cast<float>(RAND_MAX) - 0.5f;
  const std::vector<float> rows = gancnmp::transposed_weights(params, {gancnmp::DenseLayout{k, n, 0}});
  const float* b = params.data() + k * n;
  const double flops = 2.0 * m * n * k + 2.0 * m * n;
  auto once = [&] {
    gancnmp::sparse_input_product(Y.data(), row_major.data(), m, k, rows.data(), b, n, true);
    row_major[0] += Y[0] * 1e-30f;
  };
  long iters = 1;
  for (;;) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) once();
    if (now_s() - t0 > 0.05) break;
    iters *= 2;
  }
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    double t0 = now_s();
    for (long i = 0; i < iters; ++i) once();
    double dt = (now_s() - t0) / iters;
    if (dt < best) best = dt;
  }
  g_sink = Y[0];
  return flops / best * 1e-9;
}

int main(int argc, char** argv) {
  const char* label = argc > 1 ? argv[1] : "";
#if defined(EIGEN_VECTORIZE)
  const char* vec = Eigen::SimdInstructionSetsInUse();
#else
  const char* vec = "none";
#endif
  std::printf("config=%s eigen_simd=%s\n", label, vec);
  std::printf("  gemm 100x3  * 3x128   : %6.2f GFLOP/s\n", bench_gemm(100, 3, 128));
  std::printf("  gemm 100x128* 128x128 : %6.2f GFLOP/s\n", bench_gemm(100, 128, 128));
  std::printf("  gemm 1x128  * 128x128 : %6.2f GFLOP/s\n", bench_gemm(1, 128, 128));
  std::printf("  gemm 100x128* 128x4   : %6.2f GFLOP/s\n", bench_gemm(100, 128, 4));
  std::printf("  relu 100x128          : %6.2f Gelem/s\n", bench_relu(100, 128));
  std::printf("  tanh 100x128          : %6.2f Gelem/s\n",
              bench_unary(100, 128, [](const Mat& X, Mat& Y) { Y = X.array().tanh().matrix(); }));
  std::printf("  exp  100x128          : %6.2f Gelem/s\n",
              bench_unary(100, 128, [](const Mat& X, Mat& Y) { Y = X.array().exp().matrix(); }));
  std::printf("  layer relu(100x128*128x128+b): %6.2f GFLOP/s\n", bench_layer(100, 128, 128));
  for (double zeros : {0.0, 0.56, 0.70})
    std::printf("  sparse layer, %2.0f%% zeros     : %6.2f GFLOP/s\n", 100 * zeros, bench_sparse_layer(zeros));
  return 0;
}
