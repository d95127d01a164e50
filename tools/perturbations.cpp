#include "perturbations.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace gancnmp::cli {

namespace {

struct Box {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  Point2 centre() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
};
Box box_of(const Drawing& drawing) {
  Box b;
  for (const Stroke& s : drawing)
    for (const StrokePoint& p : s) {
      b.x0 = std::min(b.x0, p.x), b.x1 = std::max(b.x1, p.x);
      b.y0 = std::min(b.y0, p.y), b.y1 = std::max(b.y1, p.y);
    }
  return b;
}

// Every point's position replaced by f(position); times kept.
Drawing mapped(const Drawing& drawing, const std::function<Point2(Point2)>& f) {
  Drawing out = drawing;
  for (Stroke& s : out)
    for (StrokePoint& p : s) {
      const Point2 q = f({p.x, p.y});
      p.x = q.x, p.y = q.y;
    }
  return out;
}

// Each segment of a stroke cut into pieces(its length) equal parts, times interpolated alike.
Stroke subdivided(const Stroke& s, const std::function<int(double)>& pieces) {
  Stroke out;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const StrokePoint& a = s[i];
    const StrokePoint& b = s[i + 1];
    const int n = std::max(1, pieces(std::hypot(b.x - a.x, b.y - a.y)));
    for (int k = 0; k < n; ++k) {
      const double f = static_cast<double>(k) / n;
      out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.t + f * (b.t - a.t)});
    }
  }
  if (!s.empty()) out.push_back(s.back());
  return out;
}

// Offsets of standard deviation `sd` added along each stroke, each step keeping `memory` of
// the last one (0: independent) and the sum staying at that deviation; a stroke starts afresh.
Drawing with_offsets(const Drawing& drawing, double sd, double memory, Rng& rng) {
  Drawing out = drawing;
  const double fresh = std::sqrt(1 - memory * memory);
  for (Stroke& s : out) {
    double ox = rng.normal(0, sd), oy = rng.normal(0, sd);
    for (StrokePoint& p : s) {
      p.x += ox, p.y += oy;
      ox = memory * ox + fresh * rng.normal(0, sd), oy = memory * oy + fresh * rng.normal(0, sd);
    }
  }
  return out;
}

constexpr double kTremorMemory = 0.8;  // correlated over about 1 / (1 - 0.8) = 5 points

}  // namespace

double drawing_extent(const Drawing& drawing) {
  const Box b = box_of(drawing);
  return std::max(b.x1 - b.x0, b.y1 - b.y0);
}

Drawing every_nth_point(const Drawing& drawing, int n) {
  Drawing out;
  for (const Stroke& s : drawing) {
    Stroke kept;
    for (std::size_t i = 0; i < s.size(); i += n) kept.push_back(s[i]);
    if (!s.empty() && (s.size() - 1) % n != 0) kept.push_back(s.back());
    out.push_back(kept);
  }
  return out;
}

Drawing subdivided(const Drawing& drawing, int pieces) {
  Drawing out;
  for (const Stroke& s : drawing) out.push_back(subdivided(s, [pieces](double) { return pieces; }));
  return out;
}

Drawing jittered(const Drawing& drawing, double share, Rng& rng) {
  return with_offsets(drawing, share * drawing_extent(drawing), 0, rng);
}

Drawing with_tremor(const Drawing& drawing, double share, Rng& rng) {
  return with_offsets(drawing, share * drawing_extent(drawing), kTremorMemory, rng);
}

Drawing on_integer_pixels(const Drawing& drawing, double size) {
  const double extent = drawing_extent(drawing);
  if (!(extent > 0)) return drawing;
  const double k = size / extent;
  Drawing out;
  for (const Stroke& s : mapped(drawing, [k](Point2 p) { return Point2{k * p.x, k * p.y}; })) {
    // Steps of at most a pixel: each coordinate moves by at most 1 a step, so by at most 1
    // rounded (round(x + 1) = round(x) + 1).
    Stroke pixels;
    for (StrokePoint p : subdivided(s, [](double length) { return static_cast<int>(std::ceil(length)); })) {
      p.x = std::round(p.x), p.y = std::round(p.y);
      if (pixels.empty() || p.x != pixels.back().x || p.y != pixels.back().y) pixels.push_back(p);
    }
    out.push_back(pixels);
  }
  return out;
}

Drawing squashed(const Drawing& drawing, double fx, double fy) {
  const Point2 c = box_of(drawing).centre();
  return mapped(drawing, [=](Point2 p) { return Point2{c.x + fx * (p.x - c.x), c.y + fy * (p.y - c.y)}; });
}

Drawing reversed(const Drawing& drawing) {
  double t0 = INFINITY, t1 = -INFINITY;
  for (const Stroke& s : drawing)
    for (const StrokePoint& p : s)
      if (std::isfinite(p.t)) t0 = std::min(t0, p.t), t1 = std::max(t1, p.t);
  Drawing out(drawing.rbegin(), drawing.rend());
  for (Stroke& s : out) {
    std::reverse(s.begin(), s.end());
    for (StrokePoint& p : s) p.t = t0 + t1 - p.t;  // unknown (NaN) stays unknown
  }
  return out;
}

Drawing mirrored(const Drawing& drawing) { return squashed(drawing, -1, 1); }
Drawing upside_down(const Drawing& drawing) { return squashed(drawing, 1, -1); }

Drawing scaled_and_moved(const Drawing& drawing, double factor, Point2 offset) {
  return mapped(drawing, [=](Point2 p) { return Point2{factor * p.x + offset.x, factor * p.y + offset.y}; });
}

const std::vector<Perturbation>& perturbations() {
  static const std::vector<Perturbation> table = {
      {"none", "as drawn", [](const Drawing& d, Rng&) { return d; }},
      {"every 3rd point", "a slower sampler: each stroke's first point, every 3rd and its last",
       [](const Drawing& d, Rng&) { return every_nth_point(d, 3); }},
      {"4x points", "a faster sampler: each segment cut in 4, linearly",
       [](const Drawing& d, Rng&) { return subdivided(d, 4); }},
      {"jitter 1%", "noise: every point off by a Gaussian of 1% of the drawing's size in x and y",
       [](const Drawing& d, Rng& r) { return jittered(d, 0.01, r); }},
      {"jitter 2%", "noise: every point off by a Gaussian of 2% of the drawing's size in x and y",
       [](const Drawing& d, Rng& r) { return jittered(d, 0.02, r); }},
      {"integer pixels 40 px", "a mouse: drawn 40 pixels in size, a point on each integer pixel crossed",
       [](const Drawing& d, Rng&) { return on_integer_pixels(d, 40); }},
      {"integer pixels 80 px", "a mouse: drawn 80 pixels in size, a point on each integer pixel crossed",
       [](const Drawing& d, Rng&) { return on_integer_pixels(d, 80); }},
      {"tremor 1%", "a shaking hand: a jitter of 1% correlated over about 5 points",
       [](const Drawing& d, Rng& r) { return with_tremor(d, 0.01, r); }},
      {"tremor 2%", "a shaking hand: a jitter of 2% correlated over about 5 points",
       [](const Drawing& d, Rng& r) { return with_tremor(d, 0.02, r); }},
      {"squashed x 0.6", "a squashed window: 0.6 of its width",
       [](const Drawing& d, Rng&) { return squashed(d, 0.6, 1); }},
      {"squashed y 0.6", "a squashed window: 0.6 of its height",
       [](const Drawing& d, Rng&) { return squashed(d, 1, 0.6); }},
      {"reversed", "drawn the other way round: strokes and points in reverse order",
       [](const Drawing& d, Rng&) { return reversed(d); }},
      {"mirrored", "mirrored left to right", [](const Drawing& d, Rng&) { return mirrored(d); }},
      {"upside down", "mirrored top to bottom: a collection that stores y upwards",
       [](const Drawing& d, Rng&) { return upside_down(d); }},
      {"tiny", "a hundredth of the size", [](const Drawing& d, Rng&) { return scaled_and_moved(d, 0.01, {0, 0}); }},
      {"huge", "a thousand times the size, 10^6 away",
       [](const Drawing& d, Rng&) { return scaled_and_moved(d, 1000, {3e6, -2e6}); }},
  };
  return table;
}

}  // namespace gancnmp::cli
