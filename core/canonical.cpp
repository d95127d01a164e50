#include "canonical.hpp"

#include <algorithm>
#include <cmath>

namespace gancnmp {

Point2 to_model(const Frame& f, Point2 p) {
  return {(p.x - f.cx) / (2 * f.hx), f.y_sign * (p.y - f.cy) / (2 * f.hy)};
}
Point2 from_model(const Frame& f, Point2 p) { return {f.cx + 2 * f.hx * p.x, f.cy + f.y_sign * 2 * f.hy * p.y}; }

Frame bounding_frame(const Polyline& line, bool y_down) {
  double min_x = line[0].x, max_x = min_x, min_y = line[0].y, max_y = min_y;
  for (const Point2& p : line) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  Frame f;
  f.cx = 0.5 * (min_x + max_x);
  f.cy = 0.5 * (min_y + max_y);
  // A line has one side near zero: pad it so that the mapping stays finite.
  const double big = std::max(max_x - min_x, max_y - min_y);
  f.hx = 0.5 * std::max(max_x - min_x, kMinAspect * big);
  f.hy = 0.5 * std::max(max_y - min_y, kMinAspect * big);
  f.y_sign = y_down ? -1 : 1;
  return f;
}

Polyline trim_overshoot(const Polyline& line) {
  if (line.size() < 4) return line;
  const double total = path_length(line);
  const double size = extent(line);
  // Look for the closest return to the start in the last 40% of the stroke.
  double acc = 0, best = INFINITY;
  std::size_t best_i = line.size() - 1;
  for (std::size_t i = 1; i < line.size(); ++i) {
    acc += distance(line[i - 1], line[i]);
    if (acc < 0.6 * total) continue;
    const double d = distance(line[i], line[0]);
    if (d < best) best = d, best_i = i;
  }
  const double end_gap = distance(line.back(), line[0]);
  if (best_i + 1 < line.size() && best < 0.15 * size && best < end_gap)
    return Polyline(line.begin(), line.begin() + static_cast<long>(best_i) + 1);
  return line;
}

namespace {

// Arc fraction along a closed loop where the vertical line u = 0 meets it highest (v > 0).
double top_crossing(const Polyline& loop) {
  std::vector<double> cum(loop.size(), 0.0);
  for (std::size_t i = 1; i < loop.size(); ++i) cum[i] = cum[i - 1] + distance(loop[i - 1], loop[i]);
  const double total = cum.back();
  double best_v = -INFINITY, best_s = 0;
  for (std::size_t i = 1; i < loop.size(); ++i) {
    const Point2 a = loop[i - 1], b = loop[i];
    if ((a.x <= 0 && b.x > 0) || (a.x >= 0 && b.x < 0) || (a.x == 0 && b.x == 0)) {
      const double u = a.x == b.x ? 0.0 : -a.x / (b.x - a.x);
      const double v = a.y + u * (b.y - a.y);
      if (v > best_v) best_v = v, best_s = (cum[i - 1] + u * (cum[i] - cum[i - 1])) / total;
    }
  }
  if (best_v == -INFINITY) {  // no crossing (cannot happen for a loop round its centre): highest point
    std::size_t top = 0;
    for (std::size_t i = 0; i < loop.size(); ++i)
      if (loop[i].y > loop[top].y) top = i;
    best_s = cum[top] / total;
  }
  return best_s;
}

}  // namespace

CanonicalLoop canonicalise_closed(const Polyline& line, int M, bool y_down) {
  CanonicalLoop c;
  const Polyline trimmed = trim_overshoot(line);
  const double size = extent(trimmed);
  c.closure_gap = size > 0 ? distance(trimmed.front(), trimmed.back()) / size : 0;

  constexpr int kDense = 400;
  const Polyline dense = resample_closed(trimmed, kDense);  // dense[0] is the user's first point
  c.frame = bounding_frame(dense, y_down);
  Polyline loop(dense.size());
  for (std::size_t i = 0; i < dense.size(); ++i) loop[i] = to_model(c.frame, dense[i]);
  {
    double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
    for (const Point2& p : dense) {
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    const double w = max_x - min_x, h = max_y - min_y;
    c.aspect = std::max(w, h) > 0 ? std::min(w, h) / std::max(w, h) : 0;
  }

  // Clockwise in the y-up model frame means negative signed area.
  c.reversed = signed_area(loop) > 0;
  if (c.reversed) std::reverse(loop.begin(), loop.end());  // still starts and ends at the user's start

  const double start = top_crossing(loop);
  // The user's first point is at arc 0 of `loop`, which is arc (1 - start) once rotated.
  c.user_start = std::fmod(1.0 - start, 1.0);
  c.points = resample_closed(rotate_loop(loop, start), M);
  return c;
}

}  // namespace gancnmp
