// Adam (Kingma & Ba) over one flat parameter buffer, with bias correction, as torch.optim.Adam.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace gancnmp {

template <class S> struct Adam {
  double lr = 1e-4;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  long long t = 0;       // steps taken
  std::vector<S> m, v;   // first and second moment estimates

  void step(std::vector<S>& params, const std::vector<S>& grads) {
    if (m.size() != params.size()) {
      m.assign(params.size(), S(0));
      v.assign(params.size(), S(0));
    }
    ++t;
    const double c1 = 1.0 - std::pow(beta1, static_cast<double>(t));
    const double c2 = 1.0 - std::pow(beta2, static_cast<double>(t));
    const S step_size = static_cast<S>(lr / c1);
    const S inv_sqrt_c2 = static_cast<S>(1.0 / std::sqrt(c2));
    const S b1 = static_cast<S>(beta1), b2 = static_cast<S>(beta2), e = static_cast<S>(eps);
    for (std::size_t i = 0; i < params.size(); ++i) {
      const S g = grads[i];
      m[i] = b1 * m[i] + (S(1) - b1) * g;
      v[i] = b2 * v[i] + (S(1) - b2) * g * g;
      // theta -= lr * m_hat / (sqrt(v_hat) + eps)
      params[i] -= step_size * m[i] / (std::sqrt(v[i]) * inv_sqrt_c2 + e);
    }
  }
};

}  // namespace gancnmp
