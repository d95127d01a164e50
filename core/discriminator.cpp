#include "discriminator.hpp"

#include <algorithm>
#include <cmath>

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

template struct Discriminator<float>;
template struct Discriminator<double>;
template void discriminator_forward(const Discriminator<float>&, const Mat<float>&, DiscriminatorCache<float>&);
template void discriminator_forward(const Discriminator<double>&, const Mat<double>&, DiscriminatorCache<double>&);
template void discriminator_backward(Discriminator<float>&, const Mat<float>&, DiscriminatorCache<float>&,
                                     const Mat<float>&, Mat<float>*);
template void discriminator_backward(Discriminator<double>&, const Mat<double>&, DiscriminatorCache<double>&,
                                     const Mat<double>&, Mat<double>*);

}  // namespace gancnmp
