#include "classify.hpp"

#include <algorithm>
#include <cmath>

#include "pose.hpp"

namespace gancnmp {

OutlineFit classify_outline(const Vocabulary& vocabulary, const Polyline& outline, bool y_down) {
  constexpr int M = 100;
  // The targets depend on the vocabulary only: compute them once per vocabulary in a row.
  static thread_local std::vector<std::string> cached_names;
  static thread_local Targets targets;
  std::vector<std::string> names;
  for (const ShapeSpec& s : vocabulary.shapes) names.push_back(s.name);
  if (names != cached_names) targets = canonical_targets(vocabulary, M), cached_names = names;

  const StrokePoser poser(outline, y_down);
  OutlineFit fit;
  double best = INFINITY, second = INFINITY;
  for (const Pose& p : poser.fit(vocabulary, targets, M)) {
    const ShapeSpec& spec = vocabulary.shapes[p.shape];
    const Pose q = poser.snapped(p, spec, targets[p.shape][p.outline]);
    const Polyline& ideal = targets[p.shape][p.outline];
    const double d = 0.5 * (mean_distance_to_curve(q.loop.points, ideal) + mean_distance_to_curve(ideal, q.loop.points)) +
                     closure_prior(spec, poser.closure_gap_for(spec, ideal, q.loop));
    if (d < best) {
      if (fit.shape != p.shape) second = best;
      best = d, fit.shape = p.shape, fit.name = spec.name, fit.turn_deg = q.turn_deg;
    } else if (p.shape != fit.shape) {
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
