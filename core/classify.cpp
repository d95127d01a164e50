#include "classify.hpp"

#include <algorithm>
#include <cmath>

#include "canonical.hpp"
#include "model.hpp"

namespace gancnmp {

OutlineFit classify_outline(const Polyline& outline, bool y_down) {
  constexpr int M = 100;
  const Polyline loop = canonicalise_closed(outline, M, y_down).points;
  OutlineFit fit;
  double best = INFINITY, second = INFINITY;
  for (ShapeClass c : kAllShapes) {
    const Polyline ideal = canonical_target(c, M);
    const double d = 0.5 * (mean_distance_to_curve(loop, ideal) + mean_distance_to_curve(ideal, loop));
    if (d < best) {
      second = best;
      best = d;
      fit.shape = c;
    } else {
      second = std::min(second, d);
    }
  }
  fit.distance = best;
  fit.second = second;
  return fit;
}

double shape_error(const Polyline& output, const Polyline& truth) {
  return 0.5 * (mean_distance_to_curve(output, truth) + mean_distance_to_curve(truth, output)) /
         std::max(extent(truth), 1e-12);
}

}  // namespace gancnmp
