// The CNMP's forward pass for inference in native builds: cnmp_forward's every bit, its
// 128-wide ReLU products through exact_sparse_product (which skips the zero inputs and sums
// the rest in Eigen's own order), so that the answers are byte for byte Eigen's.
//
// Why: the dense products were about half of the auto-correct latency natively, and half or
// more of their inputs are zero. The steps other than those products are cnmp_forward's:
// the encoder's first layer and the decoder's time input (3 and 1 inputs a row) are summed
// as Eigen's lazy and outer products sum them (the same roundings, written out), the mean,
// the latent and the once-per-drawing part of the decoder's first layer are Eigen's code.
// Where the order cannot be reproduced (another activation, time features, no AVX-512, a
// row count Eigen takes one row at a time) it is cnmp_forward itself.
#pragma once

#include <vector>

#include "cnmp.hpp"

namespace gancnmp {

#if defined(__AVX512F__) && defined(__FMA__) && !defined(__EMSCRIPTEN__)
inline constexpr bool kExactInference = true;
#else
inline constexpr bool kExactInference = false;  // cnmp_forward_exact is cnmp_forward
#endif

// The weights cnmp_forward_exact reads: net.params with each dense layer's W laid out in
// tiles (exact_sparse_product.hpp, tile_weights), biases as they are.
std::vector<float> exact_inference_weights(const Cnmp<float>& net);

// Whether cnmp_forward_exact takes its own path (not cnmp_forward) for this network and batch.
bool exact_inference_applies(const Cnmp<float>& net, const CnmpBatch<float>& batch);

// As cnmp_forward, the same bits: fills cache.r, cache.shared, cache.mu and cache.sigma (the
// others only when it falls back to cnmp_forward). `rows`: exact_inference_weights(net).
void cnmp_forward_exact(const Cnmp<float>& net, const std::vector<float>& rows, const CnmpBatch<float>& batch,
                        CnmpCache<float>& cache);

}  // namespace gancnmp
