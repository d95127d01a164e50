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
  // On an arc-length copy (so that 100k-point strokes cost the same as short ones), find where
  // the stroke closes: the closest pair of a point in its first 20% and one in its last 30%.
  // Everything outside that pair is overshoot or a hook at the pen's landing or lifting.
  constexpr int n = 200;
  const Polyline r = resample_open(line, n);
  const double size = extent(r);
  const double end_gap = distance(r.front(), r.back());
  double best = INFINITY;
  int best_i = 0, best_j = n - 1;
  for (int i = 0; i < n / 5; ++i)
    for (int j = n - 1; j >= 7 * n / 10; --j) {
      // A small price for every point cut, so that a closed stroke is left whole.
      const double price = 0.02 * size * (i + (n - 1 - j)) / n;
      if (price >= best) break;  // the price only grows as j goes down
      const double dx = r[i].x - r[j].x, dy = r[i].y - r[j].y, room = best - price;
      if (dx * dx + dy * dy < room * room) best = std::sqrt(dx * dx + dy * dy) + price, best_i = i, best_j = j;
    }
  if ((best_i > 0 || best_j < n - 1) && distance(r[best_i], r[best_j]) < 0.15 * size &&
      distance(r[best_i], r[best_j]) < end_gap)
    return Polyline(r.begin() + best_i, r.begin() + best_j + 1);
  return line;
}

namespace {
constexpr double kTwoPi = 6.283185307179586;

// Clockwise angle from straight up around the origin, in [0, 2 pi).
double clock_angle(Point2 p) {
  const double a = std::atan2(p.x, p.y);  // 0 at the top, growing clockwise
  return a < 0 ? a + kTwoPi : a;
}

// Where the ray from the origin in direction d (a unit vector) meets segment a-b.
Point2 ray_hit(Point2 a, Point2 b, Point2 d) {
  const double denom = d.x * (b.y - a.y) - d.y * (b.x - a.x);
  double s = std::fabs(denom) > 1e-15 ? -(d.x * a.y - d.y * a.x) / denom : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
}
}  // namespace

double clock_time(Point2 p) { return clock_angle(p) / kTwoPi; }

Polyline resample_by_angle(const Polyline& loop, int M, double* start_time) {
  const std::size_t K = loop.size();
  if (start_time) *start_time = clock_angle(loop[0]) / kTwoPi;
  // For every ray, the FARTHEST point where the loop crosses it: the outline. Strokes inside
  // the shape (facets of a gem, a hook, a letter in a box) and loops that double back are
  // ignored. Each segment is visited once and only tried against the rays it spans.
  const int rays = M - 1;
  const double step = kTwoPi / rays;
  std::vector<double> best_r2(rays, -1.0);  // squared radius of the farthest crossing so far
  Polyline out(M), direction(rays);
  for (int j = 0; j < rays; ++j) direction[j] = {std::sin(j * step), std::cos(j * step)};
  std::vector<double> angle(K);
  for (std::size_t i = 0; i < K; ++i) angle[i] = clock_angle(loop[i]);
  for (std::size_t i = 0; i + 1 < K; ++i) {
    const Point2 a = loop[i], b = loop[i + 1];
    double a0 = angle[i], span = angle[i + 1] - a0;
    span -= kTwoPi * std::round(span / kTwoPi);  // the short way round, in [-pi, pi]
    if (span < 0) a0 += span, span = -span;      // now [a0, a0 + span] clockwise
    const long first = static_cast<long>(std::ceil(a0 / step - 1e-12));
    const long last = static_cast<long>(std::floor((a0 + span) / step + 1e-12));
    for (long k = first; k <= last; ++k) {
      const int ray = static_cast<int>(((k % rays) + rays) % rays);
      const Point2 hit = ray_hit(a, b, direction[ray]);
      const double r2 = hit.x * hit.x + hit.y * hit.y;
      if (r2 > best_r2[ray]) best_r2[ray] = r2, out[ray] = hit;
    }
  }
  // A ray that nothing crossed (a loop that does not go round the centre): take the
  // neighbours' radius, so that the result is still a finite closed outline.
  for (int j = 0; j < rays; ++j)
    if (best_r2[j] < 0) {
      double r = 0;
      int found = 0;
      for (int d = 1; d < rays && !found; ++d)
        for (int k : {j - d, j + d}) {
          const double rk2 = best_r2[((k % rays) + rays) % rays];
          if (rk2 >= 0) r += std::sqrt(rk2), ++found;
        }
      r /= std::max(found, 1);
      out[j] = {r * direction[j].x, r * direction[j].y};
    }
  out[M - 1] = out[0];
  return out;
}

namespace {
constexpr double kDegree = 3.14159265358979323846 / 180;

double box_area_turned(const Polyline& loop, double deg, std::size_t stride) {
  const double c = std::cos(deg * kDegree), s = std::sin(deg * kDegree);
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  for (std::size_t i = 0; i < loop.size(); i += stride) {
    const double x = c * loop[i].x - s * loop[i].y, y = s * loop[i].x + c * loop[i].y;
    min_x = std::min(min_x, x), max_x = std::max(max_x, x);
    min_y = std::min(min_y, y), max_y = std::max(max_y, y);
  }
  return (max_x - min_x) * (max_y - min_y);
}

Polyline turned(const Polyline& loop, double deg, Point2 about) {
  const double c = std::cos(deg * kDegree), s = std::sin(deg * kDegree);
  Polyline out(loop.size());
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const double x = loop[i].x - about.x, y = loop[i].y - about.y;
    out[i] = {about.x + c * x - s * y, about.y + s * x + c * y};
  }
  return out;
}
}  // namespace

double upright_tilt_deg(const Polyline& loop) {
  if (loop.empty()) return 0;
  const std::size_t stride = std::max<std::size_t>(1, loop.size() / 100);  // 100 points are plenty
  const double flat = box_area_turned(loop, 0, stride);
  double best = flat, best_deg = 0;
  for (int deg = -static_cast<int>(kMaxTilt); deg <= static_cast<int>(kMaxTilt); ++deg) {
    const double a = box_area_turned(loop, deg, stride);
    if (a < best) best = a, best_deg = deg;
  }
  if (std::fabs(best_deg) >= kMaxTilt || best > 0.99 * flat) return 0;
  return best_deg;
}

CanonicalLoop canonicalise_closed(const Polyline& line, int M, bool y_down) {
  CanonicalLoop c;
  const Polyline trimmed = trim_overshoot(line);
  const double size = extent(trimmed);
  c.closure_gap = size > 0 ? distance(trimmed.front(), trimmed.back()) / size : 0;

  constexpr int kDense = 400;
  Polyline dense = resample_closed(trimmed, kDense);  // dense[0] is the user's first point
  c.box = bounding_frame(dense, y_down);
  // The model sees the stroke turned upright, and the result is the upright shape at the
  // turned stroke's size (a tilted square's side, not its wider box), centred on the box.
  c.tilt_deg = upright_tilt_deg(dense);
  if (c.tilt_deg != 0) dense = turned(dense, c.tilt_deg, {c.box.cx, c.box.cy});
  const Frame upright = c.tilt_deg != 0 ? bounding_frame(dense, y_down) : c.box;
  c.frame = c.box;
  c.frame.hx = upright.hx, c.frame.hy = upright.hy;
  Polyline loop(dense.size());
  for (std::size_t i = 0; i < dense.size(); ++i) loop[i] = to_model(upright, dense[i]);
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
  c.points = resample_by_angle(loop, M, &c.user_start);
  return c;
}

}  // namespace gancnmp
