// Helpers shared by `gancnmp measure` and `gancnmp report`: statistics, the model-frame
// decode of a stroke, the ideal shape at a stroke's place and size.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "gancnmp.hpp"
#include "svg.hpp"

namespace gancnmp::cli {

inline double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
inline double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}
inline double stddev(const std::vector<double>& v) {  // sample sd (n - 1)
  if (v.size() < 2) return 0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1)))];
}

// The turning of an outline at a fixed scale (total_turning_deg, outline_turning_deg,
// open_turning_deg): core/smoothness.hpp.

// What the network sees and says for a whole stroke, in the model frame (before the result is
// mapped back and its ends are made to meet): the canonical loop and the network's mean at all
// M timesteps.
struct ModelFrameOutput {
  CanonicalLoop loop;
  Polyline mu, sigma;
};
inline ModelFrameOutput decode_all(const Model& model, const Stroke& stroke, bool y_down) {
  validate_stroke(stroke);
  const int M = model.config.timesteps;
  ModelFrameOutput o;
  const StrokePoser poser(positions(stroke), y_down);
  const Pose best = poser.fit(model.vocabulary, model.targets, M).front();
  o.loop = poser.snapped(best, model.vocabulary.shapes[best.shape], model.targets[best.shape][best.outline]).loop;
  decode_network(model, model_times(M), o.loop.points, o.mu, o.sigma);
  return o;
}

// The CNMP latent (mean encoder output) of a stroke's canonical loop at its best pose.
inline std::vector<float> stroke_latent(const Model& model, const Stroke& stroke, bool y_down) {
  ShapeOptions o;
  o.y_down = y_down;
  return latent(model, stroke, o);
}

// The clean shape `shape` of a vocabulary at a stroke's place, size and turn: its best-fitting
// clean outline in its canonical frame, at the turn that fits the stroke best (not snapped),
// mapped back into the stroke's frame (after overshoot and hooks are trimmed); an open mark's
// outline bent onto the stroke as auto-correct bends it (an arrow's head where it was drawn).
// With the centre it turns about and its turn as seen (counter-clockwise; an open mark's axis
// from east), which the product snaps.
struct PlacedIdeal {
  Polyline points;
  Point2 centre;
  double turn_deg = 0;
  int outline = 0;  // which of the shape's outlines
};
inline PlacedIdeal placed_ideal(const Vocabulary& vocabulary, const Polyline& stroke, int shape, bool y_down) {
  const Targets targets = canonical_targets(vocabulary, 100);
  const StrokePoser poser(stroke, y_down);
  for (const Pose& p : poser.fit(vocabulary, targets, 100))
    if (p.shape == shape) {
      // A closed outline as the model frames it; an open mark as its clean path.
      const ShapeSpec& spec = vocabulary.shapes[shape];
      PlacedIdeal out;
      out.outline = p.outline;
      if (spec.closed) {
        for (const Point2& q : canonical_target(spec, p.outline, 400)) out.points.push_back(from_model(p.loop.frame, q));
        out.centre = from_model(p.loop.frame, {0, 0});
        out.turn_deg = p.turn_deg;
      } else {  // bent onto the stroke (if the shape bends) and made symmetric, as auto-correct
                // does (open_fit.hpp), not snapped
        Polyline placed;
        for (const Point2& q : spec.outlines[p.outline]) placed.push_back({q.x / 2, q.y / 2});
        const Polyline stroke_in_frame = poser.open_points_in(p.loop.frame);
        const OpenFit fit = fit_open_outline(placed, stroke_in_frame, spec.bends);
        for (const Point2& q : resample_open(fit.clean, 400)) out.points.push_back(from_model(p.loop.frame, q));
        const Point2 from = from_model(p.loop.frame, fit.axis_from), to = from_model(p.loop.frame, fit.axis_to);
        out.centre = {0.5 * (from.x + to.x), 0.5 * (from.y + to.y)};
        out.turn_deg = std::atan2((y_down ? -1 : 1) * (to.y - from.y), to.x - from.x) * 180 / M_PI;
      }
      return out;
    }
  return {};
}
inline Polyline ideal_at_stroke(const Vocabulary& vocabulary, const Polyline& stroke, int shape, bool y_down) {
  return placed_ideal(vocabulary, stroke, shape, y_down).points;
}

// The first `share` of a stroke by arc length.
inline Stroke head_of_stroke(const Stroke& s, double share) {
  const Polyline p = positions(s);
  const double total = path_length(p);
  Stroke out{s[0]};
  double acc = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    acc += std::hypot(s[i].x - s[i - 1].x, s[i].y - s[i - 1].y);
    if (acc > share * total) break;
    out.push_back(s[i]);
  }
  return out;
}

}  // namespace gancnmp::cli
