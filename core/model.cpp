#include "model.hpp"

#include "canonical.hpp"
#include "shape_ops.hpp"

namespace gancnmp {

Polyline canonical_target(ShapeClass c, int M) {
  return canonicalise_closed(ideal_shape(c, 1.0, 4 * M), M, /*y_down=*/false).points;
}

void prepare(Model& model) {
  const int M = model.config.timesteps;
  for (ShapeClass c : kAllShapes) {
    const Polyline& target = model.targets[static_cast<int>(c)] = canonical_target(c, M);
    Polyline sigma;
    decode(model, model_times(M), target, model.templates[static_cast<int>(c)], sigma);
    model.templates_by_arc[static_cast<int>(c)] = resample_closed(model.templates[static_cast<int>(c)], M);
  }
}

}  // namespace gancnmp
