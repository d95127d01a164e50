// The CNMP's forward pass for inference in the WASM build: the same network as cnmp_forward
// and cnmp_encode (cnmp.hpp), every product over the observations or the queries through
// sparse_input_product (sparse_product.hpp), which skips the inputs that are zero, on
// row-major activations (the once-per-drawing ones, r and its part of the decoder's first
// layer, stay Eigen's GEMV).
//
// Why only in the WASM build: there Eigen's dense products run over Emscripten's SSE
// emulation at about 30 GFLOP/s and are most of `correct()`, and more than half of the
// inputs of a ReLU network's hidden products are zero; natively the answers must stay byte
// for byte Eigen's, and the zeros are skipped in Eigen's own order instead
// (cnmp_exact_inference.hpp). The results here differ from
// cnmp_forward's by float rounding only (native_tests/test_cnmp_inference.cpp; wasm/tests
// compares native and WASM answers). The page's module then has no dense GEMM in it.
#pragma once

#include <vector>

#include "cnmp.hpp"

namespace gancnmp {

#if defined(__EMSCRIPTEN__)
inline constexpr bool kSparseInference = true;
#else
inline constexpr bool kSparseInference = false;
#endif

// The weights the functions below read: net.params with each dense layer's W transposed.
std::vector<float> sparse_inference_weights(const Cnmp<float>& net);

// As cnmp_encode: fills cache.r. `rows`: sparse_inference_weights(net), of the same weights.
void cnmp_encode_sparse(const Cnmp<float>& net, const std::vector<float>& rows, const CnmpBatch<float>& batch,
                        CnmpCache<float>& cache);
// As cnmp_forward: fills cache.r, cache.shared, cache.mu and cache.sigma (not the others).
void cnmp_forward_sparse(const Cnmp<float>& net, const std::vector<float>& rows, const CnmpBatch<float>& batch,
                         CnmpCache<float>& cache);

}  // namespace gancnmp
