// The discriminator D_c of GAN-CNMP, in one of two kinds (DiscriminatorShape, data of the model file):
//  * window (the paper's, and the default): judges an 11-step window of (x, y) points
//      input  : [x0, y0, x1, y1, ..., x10, y10] (22 values)
//      layers : 22 -> 16 -> ReLU -> 16 -> ReLU -> 4 -> ReLU -> 1
//    It sees a tenth of an outline at a time, so a side's bow or a facet pattern that spans
//    the loop is out of its sight.
//  * outline: judges a whole outline, all M timesteps, given the shape it should be
//      input  : [x0, y0, ..., x_{M-1}, y_{M-1}, one-hot class over the vocabulary's shapes]
//      layers : (2M + C) -> 128 -> ReLU -> 64 -> ReLU -> 16 -> ReLU -> 1
//    The class is a one-hot rather than a learned embedding: one-hot times the first layer's
//    weights is a row of them, so the first layer already holds a learned embedding of each
//    class (added to its units), and a separate one would be the same maths with one more matrix.
// Both output a logit (D = sigmoid(logit)).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "layers.hpp"
#include "rng.hpp"
#include "tensor.hpp"

namespace gancnmp {

enum class DiscriminatorInput { window, outline };

inline const char* discriminator_input_name(DiscriminatorInput i) {
  return i == DiscriminatorInput::outline ? "outline" : "window";
}
inline std::optional<DiscriminatorInput> discriminator_input_from_name(std::string_view name) {
  for (DiscriminatorInput i : {DiscriminatorInput::window, DiscriminatorInput::outline})
    if (name == discriminator_input_name(i)) return i;
  return std::nullopt;
}
constexpr const char* kDiscriminatorInputNames = "\"window\" or \"outline\"";

struct DiscriminatorShape {
  DiscriminatorInput input = DiscriminatorInput::window;
  int points = 11;  // window: 2 * half_window + 1; outline: the model's M timesteps
  int classes = 0;  // outline: the one-hot's width (the vocabulary's shapes); window: none
  int input_width() const { return 2 * points + classes; }
};

template <class S> struct Discriminator {
  DiscriminatorShape shape;
  std::vector<DenseLayout> layers;
  std::vector<S> params;
  std::vector<S> grads;

  explicit Discriminator(int window_points = 11);  // the paper's window discriminator
  explicit Discriminator(const DiscriminatorShape& shape);
  void init(Rng& rng);  // PyTorch nn.Linear default init
  void zero_grad();
};

template <class S> struct DiscriminatorCache {
  MlpCache<S> mlp;  // last activation is the logits [N, 1]
  Mat<S> d_logits;  // the backward pass's copy of dL/dlogits (it is overwritten on the way)
  const Mat<S>& logits() const { return mlp.acts.back(); }
};

// inputs [N, shape.input_width()] -> cache.logits() [N, 1]
template <class S>
void discriminator_forward(const Discriminator<S>& d, const Mat<S>& inputs, DiscriminatorCache<S>& cache);
// Adds dL/dparams to d.grads; writes dL/dinputs into d_inputs if given (the one-hot's
// columns included: the caller reads the points' columns only).
template <class S>
void discriminator_backward(Discriminator<S>& d, const Mat<S>& inputs, DiscriminatorCache<S>& cache,
                            const Mat<S>& d_logits, Mat<S>* d_inputs);

// The R1 gradient penalty (Mescheder et al. 2018) on D's real inputs: with g_n = d logit / d x_n,
// the gradient of D's logit for row n with respect to that row's points' columns (not an
// outline D's class one-hot, which is no direction the generator can move),
//   P = (gamma / 2) * mean_n ||g_n||^2.
// D is a ReLU MLP, so away from its kinks the masks m_k = [a_k > 0] are fixed and g is linear in
// each weight matrix. With z_k the pre-activation of layer k (k = 0 .. L-1, the last the logit):
//   forward   delta_{L-1} = 1                        [N, 1]     delta_k = d logit / d z_k
//             delta_k = (delta_{k+1} W_{k+1}^T) . m_k [N, out_k]
//             g = delta_0 W_0^T                      [N, in]    (the points' columns kept)
//   backward  (double backprop, the masks constant) with eps_{-1} = dP/dg = gamma / N * g
//             (0 in the class's columns), eps_k = (eps_{k-1} W_k) . m_k:
//             dP/dW_k = eps_{k-1}^T delta_k,  dP/db_k = 0 (a bias moves no slope)
// eps is the penalty's gradient pushed forward through D as an input would be, delta the logit's
// pulled back: each weight's gradient pairs the two, as a dense layer's pairs input and dY.
template <class S> struct GradientPenaltyCache {
  DiscriminatorCache<S> d;     // the forward's activations: their signs are the ReLU masks
  std::vector<Mat<S>> deltas;  // deltas[k] [N, out_k]
  Mat<S> g;                    // [N, point_columns]
  Vec<S> norms2;               // ||g_n||^2 [N]
  Mat<S> eps, eps_next;        // the backward's eps_{k-1}, eps_k
};

// inputs [N, shape.input_width()] -> P; fills the cache for the backward.
template <class S>
S gradient_penalty_forward(const Discriminator<S>& d, const Mat<S>& inputs, int point_columns, S gamma,
                           GradientPenaltyCache<S>& cache);
// Adds dP/dparams to d.grads.
template <class S>
void gradient_penalty_backward(Discriminator<S>& d, int point_columns, S gamma, GradientPenaltyCache<S>& cache);

extern template struct Discriminator<float>;
extern template struct Discriminator<double>;

}  // namespace gancnmp
