// The discriminator D_c of GAN-CNMP: judges an 11-step window of (x, y) points.
//   input  : [x0, y0, x1, y1, ..., x10, y10] (22 values)
//   layers : 22 -> 16 -> ReLU -> 16 -> ReLU -> 4 -> ReLU -> 1 (a logit; D = sigmoid(logit))
#pragma once

#include <vector>

#include "layers.hpp"
#include "rng.hpp"
#include "tensor.hpp"

namespace gancnmp {

template <class S> struct Discriminator {
  int window_points = 11;
  std::vector<DenseLayout> layers;
  std::vector<S> params;
  std::vector<S> grads;

  explicit Discriminator(int window_points = 11);
  void init(Rng& rng);  // PyTorch nn.Linear default init
  void zero_grad();
};

template <class S> struct DiscriminatorCache {
  MlpCache<S> mlp;  // last activation is the logits [N, 1]
  Mat<S> d_logits;  // the backward pass's copy of dL/dlogits (it is overwritten on the way)
  const Mat<S>& logits() const { return mlp.acts.back(); }
};

// windows [N, 22] -> cache.logits() [N, 1]
template <class S>
void discriminator_forward(const Discriminator<S>& d, const Mat<S>& windows, DiscriminatorCache<S>& cache);
// Adds dL/dparams to d.grads; writes dL/dwindows into d_windows if given.
template <class S>
void discriminator_backward(Discriminator<S>& d, const Mat<S>& windows, DiscriminatorCache<S>& cache,
                            const Mat<S>& d_logits, Mat<S>* d_windows);

extern template struct Discriminator<float>;
extern template struct Discriminator<double>;

}  // namespace gancnmp
