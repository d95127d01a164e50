// Y = X W + 1 b^T for a float X with many zeros (the output of a ReLU layer), skipping them.
//
// Why: the shipped networks' hidden layers are ReLU, and 56-73% of the inputs of their
// 128-wide products are exactly zero (measured on 100-point strokes of six shapes: the input
// of the encoder's second layer 56%, of the decoder's second, third and output layers 61%,
// 70%, 73%). A dense product pays for every one of them. Here each row of X is first listed
// as its nonzero (k, x_k), then the row of Y is the sum of x_k times row k of W (ascending k,
// then the bias): the dense sum without its zero terms, so that the results differ from
// Eigen's product only by float rounding (Eigen sums in its own blocked order).
// Row-major X and Y (a row's inputs and outputs contiguous) and W transposed
// (transposed_weights below: row k of W contiguous), so that nothing is strided.
// Used by the WASM build's inference (cnmp_inference.hpp), where Eigen runs over an SSE
// emulation; natively exact_sparse_product.hpp skips the zeros in Eigen's own order.
#pragma once

#include <cstddef>
#include <vector>

#include "layers.hpp"

namespace gancnmp {

// X [n x in] row-major, W_rows [in x out] row-major (W(k, j) at W_rows[k * out + j]), b [out],
// Y [n x out] row-major (not X). With relu, Y = max(X W + b, 0).
void sparse_input_product(float* Y, const float* X, std::ptrdiff_t n, int in, const float* W_rows, const float* b,
                          int out, bool relu);

// A copy of a network's flat parameter buffer with each dense layer's W transposed in place
// (biases as they are): layer l's W_rows at the same offset as its W in params.
std::vector<float> transposed_weights(const std::vector<float>& params, const std::vector<DenseLayout>& layers);

}  // namespace gancnmp
