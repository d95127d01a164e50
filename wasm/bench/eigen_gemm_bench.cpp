// Micro-benchmark of Eigen float GEMM at the GAN-CNMP layer sizes, used to pick the
// WASM SIMD configuration (see wasm/bench/README.md). Build natively or with emcc.
#include <Eigen/Dense>
#include <chrono>
#include <cstdio>
#include <cstring>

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
  return 0;
}
