#include "model.hpp"

#include "cnmp_exact_inference.hpp"
#include "cnmp_inference.hpp"
#include "shape_ops.hpp"

namespace gancnmp {

void prepare(Model& model) {
  const int M = model.config.timesteps;
  // First: the templates below are the network's outputs, as decode_network computes them.
  if constexpr (kSparseInference) model.cnmp_rows = sparse_inference_weights(model.cnmp);
  else if constexpr (kExactInference) model.cnmp_rows = exact_inference_weights(model.cnmp);
  model.targets = canonical_targets(model.vocabulary, M);
  model.templates = model.templates_by_arc = model.targets;
  for (std::size_t s = 0; s < model.targets.size(); ++s)
    for (std::size_t k = 0; k < model.targets[s].size(); ++k) {
      Polyline sigma;
      decode(model, model_times(M), model.targets[s][k], model.templates[s][k], sigma);
      model.templates_by_arc[s][k] = resample_closed(model.templates[s][k], M);
    }
  model.ordered_templates = ordered_templates(model.vocabulary);
}

}  // namespace gancnmp
