// The $1 unistroke recogniser (Wobbrock, Wilson & Li, "Gestures without libraries, toolkits or
// training", UIST 2007), as the paper gives it: the baseline of the few-shot results. A stroke
// is resampled to 64 points, turned so that its indicative angle (centroid to first point) is
// zero, scaled to a 250 x 250 square (per axis) and moved to its centroid; a candidate gets the
// name of the template nearest at the best turn within +-45 degrees (golden-section search to
// 2 degrees) by the mean distance of corresponding points.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gancnmp.hpp"

namespace gancnmp::cli {

class DollarOne {
 public:
  static constexpr int kPoints = 64;
  static constexpr double kSquare = 250;

  void add_template(const std::string& name, const Polyline& stroke) { templates_.push_back({name, normalise(stroke)}); }
  bool empty() const { return templates_.empty(); }

  struct Match {
    std::string name;
    double score = 0;  // 1 - distance / (half the square's diagonal)
  };
  Match recognise(const Polyline& stroke) const {
    const Polyline c = normalise(stroke);
    double best = std::numeric_limits<double>::infinity();
    Match m;
    for (const Template& t : templates_) {
      const double d = distance_at_best_angle(c, t.points);
      if (d < best) best = d, m.name = t.name;
    }
    m.score = 1 - best / (0.5 * std::sqrt(2 * kSquare * kSquare));
    return m;
  }

 private:
  struct Template {
    std::string name;
    Polyline points;
  };
  std::vector<Template> templates_;

  static Point2 centroid(const Polyline& p) {
    Point2 c{0, 0};
    for (const Point2& q : p) c.x += q.x / p.size(), c.y += q.y / p.size();
    return c;
  }
  static Polyline rotate_by(const Polyline& p, double a) {
    const Point2 c = centroid(p);
    const double cs = std::cos(a), sn = std::sin(a);
    Polyline out;
    for (const Point2& q : p)
      out.push_back({(q.x - c.x) * cs - (q.y - c.y) * sn + c.x, (q.x - c.x) * sn + (q.y - c.y) * cs + c.y});
    return out;
  }
  static Polyline normalise(const Polyline& stroke) {
    Polyline p = resample_open(stroke, kPoints);
    const Point2 c = centroid(p);
    p = rotate_by(p, -std::atan2(c.y - p[0].y, c.x - p[0].x));  // indicative angle to zero
    double x0 = p[0].x, x1 = x0, y0 = p[0].y, y1 = y0;
    for (const Point2& q : p) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
    const double w = std::max(x1 - x0, 1e-9), h = std::max(y1 - y0, 1e-9);
    for (Point2& q : p) q = {q.x * kSquare / w, q.y * kSquare / h};
    const Point2 m = centroid(p);
    for (Point2& q : p) q = {q.x - m.x, q.y - m.y};
    return p;
  }
  static double path_distance(const Polyline& a, const Polyline& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d += distance(a[i], b[i]);
    return d / a.size();
  }
  static double distance_at_best_angle(const Polyline& c, const Polyline& t) {
    constexpr double kPhi = 0.6180339887498949, kDeg = 3.14159265358979323846 / 180;
    double lo = -45 * kDeg, hi = 45 * kDeg;
    double x1 = kPhi * lo + (1 - kPhi) * hi, x2 = (1 - kPhi) * lo + kPhi * hi;
    double f1 = path_distance(rotate_by(c, x1), t), f2 = path_distance(rotate_by(c, x2), t);
    while (std::fabs(hi - lo) > 2 * kDeg) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = kPhi * lo + (1 - kPhi) * hi, f1 = path_distance(rotate_by(c, x1), t);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = (1 - kPhi) * lo + kPhi * hi, f2 = path_distance(rotate_by(c, x2), t);
      }
    }
    return std::min(f1, f2);
  }
};

}  // namespace gancnmp::cli
