#include "smoothness.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gancnmp {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The unsigned turn at each point of a polyline as given, repeated points skipped; a closed
// one's last point may repeat its first.
std::vector<double> turns_deg(const Polyline& in, bool closed) {
  Polyline p;
  const double eps = 1e-9 * std::max(extent(in), 1e-12);
  for (const Point2& q : in)
    if (p.empty() || distance(p.back(), q) > eps) p.push_back(q);
  if (closed && p.size() > 1 && distance(p.front(), p.back()) <= eps) p.pop_back();
  const std::size_t n = p.size();
  std::vector<double> turns;
  if (n < 3) return turns;
  for (std::size_t i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
    const Point2 a = p[(i + n - 1) % n], b = p[i], c = p[(i + 1) % n];
    double d = std::atan2(c.y - b.y, c.x - b.x) - std::atan2(b.y - a.y, b.x - a.x);
    while (d > kPi) d -= 2 * kPi;
    while (d < -kPi) d += 2 * kPi;
    turns.push_back(std::fabs(d) * 180 / kPi);
  }
  return turns;
}

Polyline at_steps(const Polyline& line, bool closed, int steps = kSmoothnessSteps) {
  return closed ? resample_closed(line, steps + 1) : resample_open(line, steps + 1);
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

// The point p in a frame turned by -theta: (along, across) its axes.
Point2 turned_back(Point2 p, double c, double s) { return {c * p.x + s * p.y, -s * p.x + c * p.y}; }

struct Box {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
};
Box box_at(const Polyline& pts, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Box b;
  for (const Point2& p : pts) {
    const Point2 q = turned_back(p, c, s);
    b.x0 = std::min(b.x0, q.x), b.x1 = std::max(b.x1, q.x), b.y0 = std::min(b.y0, q.y), b.y1 = std::max(b.y1, q.y);
  }
  return b;
}

// The turn of a four-cornered outline's sides, in [0, pi/2): a quarter of the angle of the
// length-weighted sum of e^{4 i phi} over its segments' directions phi. Its four sides' directions
// are the same modulo 90 degrees at any aspect; a bow or a corner cut round turns either way
// about a side's direction alike and cancels (a smallest-area box does not: a bowed square's
// is a degree or so off its sides).
double sides_turn(const Polyline& loop) {
  double re = 0, im = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point2 a = loop[i], b = loop[(i + 1) % loop.size()];
    const double len = distance(a, b), phi = std::atan2(b.y - a.y, b.x - a.x);
    re += len * std::cos(4 * phi), im += len * std::sin(4 * phi);
  }
  double theta = std::atan2(im, re) / 4;
  if (theta < 0) theta += kPi / 2;
  return theta;
}

}  // namespace

double total_turning_deg(const Polyline& line, bool closed) { return sum(turns_deg(line, closed)); }

std::vector<double> step_turns_deg(const Polyline& line, bool closed) { return turns_deg(at_steps(line, closed), closed); }

double outline_turning_deg(const Polyline& line) { return sum(step_turns_deg(line, true)); }
double open_turning_deg(const Polyline& line) { return sum(step_turns_deg(line, false)); }

double sharpest_step_turn_deg(const Polyline& line, bool closed) {
  const std::vector<double> t = step_turns_deg(line, closed);
  return t.empty() ? 0.0 : *std::max_element(t.begin(), t.end());
}

double rectangle_side_bow(const Polyline& outline) {
  // Finer steps than the other measures: a corner is found to within 0.1% of the perimeter,
  // so that a corner between two steps does not read as a bow of the side next to it.
  constexpr int kFine = 1000;
  Polyline pts = resample_closed(outline, kFine + 1);
  pts.pop_back();
  if (pts.size() < 8) return 0;
  const double theta = sides_turn(pts), c = std::cos(theta), s = std::sin(theta);
  const Box b = box_at(pts, theta);
  // Its size as its own sides see it: the longer side of its box turned with it.
  const double size = std::max(b.x1 - b.x0, b.y1 - b.y0);
  if (!(size > 0)) return 0;
  const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
  const double hx = std::max(0.5 * (b.x1 - b.x0), 1e-12), hy = std::max(0.5 * (b.y1 - b.y0), 1e-12);
  // Each corner: the point farthest out along one diagonal of the box (scaled to a square, so
  // that a long rectangle's corners are found as a square's are).
  std::array<int, 4> corner{};
  const std::array<Point2, 4> diagonals{{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}};
  for (int k = 0; k < 4; ++k) {
    double best = -INFINITY;
    for (int i = 0; i < kFine; ++i) {
      const Point2 q = turned_back(pts[i], c, s);
      const double along = diagonals[k].x * (q.x - cx) / hx + diagonals[k].y * (q.y - cy) / hy;
      if (along > best) best = along, corner[k] = i;
    }
  }
  std::sort(corner.begin(), corner.end());
  double worst = 0;
  for (int k = 0; k < 4; ++k) {
    const int from = corner[k], len = (k < 3 ? corner[k + 1] : corner[0] + kFine) - from;
    const int trim = len / 10, a = from + trim, e = from + len - trim;
    if (e - a < 2) continue;
    const Polyline chord{pts[a % kFine], pts[e % kFine]};
    for (int i = a + 1; i < e; ++i) worst = std::max(worst, distance_to_polyline(pts[i % kFine], chord));
  }
  return worst / size;
}

bool is_rectangle(const Polyline& outline) {
  Polyline p = outline;
  if (p.size() > 1 && distance(p.front(), p.back()) <= 1e-12 * std::max(extent(p), 1e-12)) p.pop_back();
  if (p.size() != 4) return false;
  for (int i = 0; i < 4; ++i) {
    const Point2 a = p[i], b = p[(i + 1) % 4], q = p[(i + 2) % 4];
    const double ux = b.x - a.x, uy = b.y - a.y, vx = q.x - b.x, vy = q.y - b.y;
    const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
    if (!(lu > 0 && lv > 0) || std::fabs(ux * vx + uy * vy) > 1e-9 * lu * lv) return false;
  }
  return true;
}

double longest_straight_share(const Polyline& loop, int steps, double reach) {
  const Polyline r = resample_closed(loop, steps + 1);  // (its last point repeats the first)
  const int n = static_cast<int>(r.size()) - 1;
  // Only a run longer than the longest so far matters: from each point, the next length up and
  // on while every point between lies within reach of the chord (the middle one first: a curve
  // strays farthest there, so a run too long fails at once). A run is at most half the loop
  // (beyond, the chord would cut across it).
  int longest = 0;
  for (int i = 0; i < n; ++i)
    for (int len = longest + 1; len <= n / 2; ++len) {
      const Point2 a = r[i], b = r[(i + len) % n];
      const double dx = b.x - a.x, dy = b.y - a.y, allowed = reach * reach * (dx * dx + dy * dy);
      bool straight = allowed > 0;
      for (int m = 1; straight && m < len; ++m) {  // k = len / 2, on to len - 1, then 1 on
        const Point2 p = r[(i + (len / 2 + m - 1) % (len - 1) + 1) % n];
        const double cross = (p.x - a.x) * dy - (p.y - a.y) * dx;
        straight = cross * cross <= allowed;
      }
      if (!straight) break;
      longest = len;
    }
  return n > 0 ? static_cast<double>(longest) / n : 0.0;
}

double straight_side_factor(double stroke_share, double outline_share) {
  if (!(outline_share < kSmoothSide)) return 1.0;  // a polygon's own sides are long
  const double excess = stroke_share - outline_share - kMaxExtraStraight;
  return excess > 0 ? std::exp(-(excess / kExtraStraightScale) * (excess / kExtraStraightScale)) : 1.0;
}

}  // namespace gancnmp
