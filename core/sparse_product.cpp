#include "sparse_product.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace gancnmp {

namespace {

// Four floats as one SIMD register (GCC/Clang vector extensions: SSE/AVX natively, WASM
// SIMD's f32x4 with -msimd128), so that the very code the page runs is tested natively.
typedef float f32x4 __attribute__((vector_size(16)));
typedef int i32x4 __attribute__((vector_size(16)));

inline f32x4 load4(const float* p) {
  f32x4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, f32x4 v) { std::memcpy(p, &v, sizeof v); }

// Columns [j, j + 4V) of one row of Y: the sum over the row's nonzeros (k[t], x[t]) of
// x[t] * W(k[t], j..), plus the bias. V registers of accumulators: 8 fit in the 16 of
// x86-64's SSE/AVX (where V8 runs the WASM) with room for the row of W and x.
template <int V>
void row_block(float* y, const int* k, const float* x, int nonzeros, const float* W_rows, int out, const float* b,
               int j, bool relu) {
  f32x4 acc[V];
  for (int v = 0; v < V; ++v) acc[v] = f32x4{0.f, 0.f, 0.f, 0.f};
  const float* w = W_rows + j;
  for (int t = 0; t < nonzeros; ++t) {
    const float* row = w + static_cast<std::ptrdiff_t>(k[t]) * out;
    const f32x4 xt = f32x4{x[t], x[t], x[t], x[t]};
    for (int v = 0; v < V; ++v) acc[v] += xt * load4(row + 4 * v);
  }
  for (int v = 0; v < V; ++v) {
    f32x4 s = acc[v] + load4(b + j + 4 * v);
    if (relu) s = (f32x4)((i32x4)s & (s > 0.f));  // the lanes not above 0 become +0
    store4(y + j + 4 * v, s);
  }
}

// Lists the nonzeros of x[0..in) as (k, x_k) in ascending k; returns how many. Without a
// branch (a zero is written, then overwritten), four at a time; the test is on the bits, so
// that -0 is a zero too (it adds nothing to a sum).
int nonzeros_of(const float* xr, int in, int* k, float* x) {
  int nonzeros = 0, c = 0;
  for (; c + 4 <= in; c += 4) {
    std::uint32_t bits[4];
    std::memcpy(bits, xr + c, sizeof bits);
    for (int l = 0; l < 4; ++l) {
      k[nonzeros] = c + l;
      x[nonzeros] = xr[c + l];
      nonzeros += (bits[l] << 1) != 0;
    }
  }
  for (; c < in; ++c) {
    std::uint32_t bits;
    std::memcpy(&bits, xr + c, sizeof bits);
    k[nonzeros] = c;
    x[nonzeros] = xr[c];
    nonzeros += (bits << 1) != 0;
  }
  return nonzeros;
}

}  // namespace

void sparse_input_product(float* Y, const float* X, std::ptrdiff_t n, int in, const float* W_rows, const float* b,
                          int out, bool relu) {
  // One row's nonzeros, kept per thread (sized once).
  static thread_local std::vector<int> k;
  static thread_local std::vector<float> x;
  if (static_cast<int>(k.size()) < in) {
    k.resize(in);
    x.resize(in);
  }
  for (std::ptrdiff_t r = 0; r < n; ++r) {
    const float* xr = X + r * in;
    const int nonzeros = nonzeros_of(xr, in, k.data(), x.data());
    float* y = Y + r * out;
    int j = 0;
    for (; j + 32 <= out; j += 32) row_block<8>(y, k.data(), x.data(), nonzeros, W_rows, out, b, j, relu);
    for (; j + 4 <= out; j += 4) row_block<1>(y, k.data(), x.data(), nonzeros, W_rows, out, b, j, relu);
    for (; j < out; ++j) {
      float s = 0.f;
      for (int t = 0; t < nonzeros; ++t) s += x[t] * W_rows[static_cast<std::ptrdiff_t>(k[t]) * out + j];
      s += b[j];
      y[j] = relu && !(s > 0.f) ? 0.f : s;
    }
  }
}

std::vector<float> transposed_weights(const std::vector<float>& params, const std::vector<DenseLayout>& layers) {
  std::vector<float> rows = params;
  for (const DenseLayout& l : layers) {
    if (l.offset + l.size() > params.size()) throw std::logic_error("transposed_weights: a layer outside the buffer");
    const float* W = params.data() + l.offset;  // (k, j) at j * in + k
    float* R = rows.data() + l.offset;           // (k, j) at k * out + j
    for (int k = 0; k < l.in; ++k)
      for (int j = 0; j < l.out; ++j)
        R[static_cast<std::size_t>(k) * l.out + j] = W[static_cast<std::size_t>(j) * l.in + k];
  }
  return rows;
}

}  // namespace gancnmp
