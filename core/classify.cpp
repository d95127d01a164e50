#include "classify.hpp"

#include <algorithm>
#include <cmath>

#include "canonical.hpp"
#include "model.hpp"

namespace gancnmp {

OutlineFit classify_outline(const Polyline& outline, bool y_down) {
  constexpr int M = 100;
  // People tilt their shapes a little: try small rotations and keep each class's best fit.
  std::vector<Polyline> loops;
  const Point2 c0 = outline[0];
  for (double deg : {-12.0, -6.0, 0.0, 6.0, 12.0}) {
    const double a = deg * 3.14159265358979 / 180, ca = std::cos(a), sa = std::sin(a);
    Polyline turned;
    for (const Point2& p : outline)
      turned.push_back({c0.x + ca * (p.x - c0.x) - sa * (p.y - c0.y), c0.y + sa * (p.x - c0.x) + ca * (p.y - c0.y)});
    loops.push_back(canonicalise_closed(turned, M, y_down).points);
  }
  OutlineFit fit;
  double best = INFINITY, second = INFINITY;
  for (ShapeClass c : kAllShapes) {
    const Polyline ideal = canonical_target(c, M);
    double d = INFINITY;
    for (const Polyline& loop : loops)
      d = std::min(d, 0.5 * (mean_distance_to_curve(loop, ideal) + mean_distance_to_curve(ideal, loop)));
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
