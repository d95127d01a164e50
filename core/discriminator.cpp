#include "discriminator.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace gancnmp {

template <class S>
Discriminator<S>::Discriminator(int window_points)
    : Discriminator(DiscriminatorShape{DiscriminatorInput::window, window_points, 0}) {}

template <class S> Discriminator<S>::Discriminator(const DiscriminatorShape& s) : shape(s) {
  // The outline's input is ten times the window's and a facet can sit anywhere along it: wider
  // layers than the window's 16, still a small part of a step beside the generator's decoder.
  const std::vector<int> widths = s.input == DiscriminatorInput::outline
                                      ? std::vector<int>{s.input_width(), 128, 64, 16, 1}
                                      : std::vector<int>{s.input_width(), 16, 16, 4, 1};
  const std::size_t n = layout_dense_stack(widths, layers);
  params.assign(n, S(0));
  grads.assign(n, S(0));
}

template <class S> void Discriminator<S>::init(Rng& rng) {
  for (const DenseLayout& l : layers) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(l.in));
    for (std::size_t i = 0; i < l.size(); ++i) params[l.offset + i] = static_cast<S>(rng.uniform(-bound, bound));
  }
}

template <class S> void Discriminator<S>::zero_grad() { std::fill(grads.begin(), grads.end(), S(0)); }

template <class S>
void discriminator_forward(const Discriminator<S>& d, const Mat<S>& inputs, DiscriminatorCache<S>& cache) {
  mlp_forward(d.params, d.layers, inputs, cache.mlp, /*act_on_last=*/false);
}

template <class S>
void discriminator_backward(Discriminator<S>& d, const Mat<S>& inputs, DiscriminatorCache<S>& cache,
                            const Mat<S>& d_logits, Mat<S>* d_inputs) {
  cache.d_logits = d_logits;
  mlp_backward(d.params, d.grads, d.layers, inputs, cache.mlp, cache.d_logits, d_inputs, /*act_on_last=*/false);
}

template <class S>
S gradient_penalty_forward(const Discriminator<S>& d, const Mat<S>& inputs, int point_columns, S gamma,
                           GradientPenaltyCache<S>& cache) {
  discriminator_forward(d, inputs, cache.d);
  const std::size_t L = d.layers.size();
  const std::vector<Mat<S>>& acts = cache.d.mlp.acts;
  cache.deltas.resize(L);
  cache.deltas[L - 1] = Mat<S>::Ones(inputs.rows(), 1);  // d logit / d logit
  for (std::size_t k = L - 1; k-- > 0;) {
    // delta_k = (delta_{k+1} W_{k+1}^T) . [a_k > 0]
    cache.deltas[k].noalias() = cache.deltas[k + 1] * dense_view(d.params, d.layers[k + 1]).W.transpose();
    cache.deltas[k] = (acts[k].array() > S(0)).select(cache.deltas[k], S(0));
  }
  // g = delta_0 W_0^T, the points' rows of W_0 only
  cache.g.noalias() = cache.deltas[0] * dense_view(d.params, d.layers[0]).W.topRows(point_columns).transpose();
  cache.norms2 = cache.g.rowwise().squaredNorm();
  return gamma / S(2) * cache.norms2.mean();
}

template <class S>
void gradient_penalty_backward(Discriminator<S>& d, int point_columns, S gamma, GradientPenaltyCache<S>& cache) {
  const std::size_t L = d.layers.size();
  const std::vector<Mat<S>>& acts = cache.d.mlp.acts;
  // eps_{-1} = dP/dg = gamma / N * g; the class's columns have none, so W_0's rows for them get none
  cache.eps = cache.g * (gamma / static_cast<S>(cache.g.rows()));
  for (std::size_t k = 0; k < L; ++k) {
    const ConstDenseRef<S> p = dense_view(std::as_const(d.params), d.layers[k]);
    DenseRef<S> grad = dense_view(d.grads, d.layers[k]);
    // dP/dW_k = eps_{k-1}^T delta_k
    if (k == 0) grad.W.topRows(point_columns).noalias() += cache.eps.transpose() * cache.deltas[0];
    else grad.W.noalias() += cache.eps.transpose() * cache.deltas[k];
    if (k + 1 == L) break;
    // eps_k = (eps_{k-1} W_k) . [a_k > 0]
    if (k == 0) cache.eps_next.noalias() = cache.eps * p.W.topRows(point_columns);
    else cache.eps_next.noalias() = cache.eps * p.W;
    cache.eps = (acts[k].array() > S(0)).select(cache.eps_next, S(0));
  }
}

template struct Discriminator<float>;
template struct Discriminator<double>;
template void discriminator_forward(const Discriminator<float>&, const Mat<float>&, DiscriminatorCache<float>&);
template void discriminator_forward(const Discriminator<double>&, const Mat<double>&, DiscriminatorCache<double>&);
template void discriminator_backward(Discriminator<float>&, const Mat<float>&, DiscriminatorCache<float>&,
                                     const Mat<float>&, Mat<float>*);
template void discriminator_backward(Discriminator<double>&, const Mat<double>&, DiscriminatorCache<double>&,
                                     const Mat<double>&, Mat<double>*);

template float gradient_penalty_forward(const Discriminator<float>&, const Mat<float>&, int, float,
                                        GradientPenaltyCache<float>&);
template double gradient_penalty_forward(const Discriminator<double>&, const Mat<double>&, int, double,
                                         GradientPenaltyCache<double>&);
template void gradient_penalty_backward(Discriminator<float>&, int, float, GradientPenaltyCache<float>&);
template void gradient_penalty_backward(Discriminator<double>&, int, double, GradientPenaltyCache<double>&);

}  // namespace gancnmp
