#include "geometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "errors.hpp"
#include "vectorised.hpp"

namespace gancnmp {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

void validate_stroke(const Stroke& stroke, const char* what) {
  const std::string name(what);
  if (stroke.empty()) throw InputError(name + " is empty: it needs at least 2 points");
  if (stroke.size() == 1) throw InputError(name + " has only one point: it needs at least 2");
  if (stroke.size() > kMaxStrokePoints)
    throw InputError(name + " has " + std::to_string(stroke.size()) + " points; the limit is " +
                     std::to_string(kMaxStrokePoints));
  double last_t = -INFINITY;
  for (std::size_t i = 0; i < stroke.size(); ++i) {
    const StrokePoint& p = stroke[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw InputError(name + " point " + std::to_string(i) + " has a coordinate that is not a finite number");
    if (std::fabs(p.x) > kMaxCoordinate || std::fabs(p.y) > kMaxCoordinate)
      throw InputError(name + " point " + std::to_string(i) + " is out of range: coordinates must be within +-1e7");
    if (std::isinf(p.t)) throw InputError(name + " point " + std::to_string(i) + " has an infinite time");
    if (!std::isnan(p.t)) {
      if (p.t < last_t)
        throw InputError(name + " point " + std::to_string(i) + " has a time earlier than the point before it");
      last_t = p.t;
    }
  }
  double min_x = stroke[0].x, max_x = min_x, min_y = stroke[0].y, max_y = min_y;
  for (const StrokePoint& p : stroke) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  const double size = std::max(max_x - min_x, max_y - min_y);
  const double scale = std::max({std::fabs(min_x), std::fabs(max_x), std::fabs(min_y), std::fabs(max_y), 1.0});
  if (size <= 1e-9 * scale) throw InputError(name + " has zero size: all its points are at the same place");
}

Polyline positions(const Stroke& stroke) {
  Polyline out;
  out.reserve(stroke.size());
  for (const StrokePoint& p : stroke)
    if (out.empty() || p.x != out.back().x || p.y != out.back().y) out.push_back({p.x, p.y});
  return out;
}

// sqrt of the sum of squares, not std::hypot: coordinates are limited to 1e7, so nothing can
// overflow, and hypot's care for that is most of the cost of auto-correct outside the network.
double turn_deg(Point2 a, Point2 b, Point2 c) {
  const double t1 = std::atan2(b.y - a.y, b.x - a.x), t2 = std::atan2(c.y - b.y, c.x - b.x);
  return std::fabs(std::remainder(t2 - t1, 2 * kPi)) * 180 / kPi;
}

double signed_turn_deg(Point2 a, Point2 b, Point2 c) {
  const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
  const double dot = (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y);
  return std::atan2(cross, dot) * 180 / kPi;
}

Point2 turned(Point2 p, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

Point2 turned_about(Point2 p, Point2 centre, double radians) {
  const Point2 q = turned({p.x - centre.x, p.y - centre.y}, radians);
  return {centre.x + q.x, centre.y + q.y};
}

double distance(Point2 a, Point2 b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

double path_length(const Polyline& line) {
  double len = 0;
  for (std::size_t i = 1; i < line.size(); ++i) len += distance(line[i - 1], line[i]);
  return len;
}

double extent(const Polyline& line) {
  if (line.empty()) return 0;
  double min_x = line[0].x, max_x = min_x, min_y = line[0].y, max_y = min_y;
  for (const Point2& p : line) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  return std::max(max_x - min_x, max_y - min_y);
}

double Spread::main_axis() const { return 0.5 * std::atan2(2 * sxy, sxx - syy); }

double Spread::main_axis_towards(Point2 towards) const {
  const double axis = main_axis();
  return towards.x * std::cos(axis) + towards.y * std::sin(axis) < 0 ? axis + kPi : axis;
}

Polyline resample_open(const Polyline& line, int n) {
  Polyline out;
  if (line.empty() || n <= 0) return out;
  // The arc length at each point, summed in a local: summed in the array, each step waited for
  // the last one's store (the array might have been the line's, for all the compiler knew),
  // about a third of this function's time. Kept per thread: written in full below.
  static thread_local std::vector<double> cum;
  cum.resize(line.size());
  cum[0] = 0.0;
  double total = 0;
  for (std::size_t i = 1; i < line.size(); ++i) cum[i] = total += distance(line[i - 1], line[i]);
  if (total <= 0 || n == 1) {
    out.assign(n, line[0]);
    return out;
  }
  out.resize(n);  // (written by index: a push_back stored the vector's end at every step)
  std::size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double s = total * k / (n - 1);
    while (seg + 2 < line.size() && cum[seg + 1] < s) ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double a = len > 0 ? std::clamp((s - cum[seg]) / len, 0.0, 1.0) : 0.0;
    out[k] = {line[seg].x + a * (line[seg + 1].x - line[seg].x), line[seg].y + a * (line[seg + 1].y - line[seg].y)};
  }
  out.back() = line.back();
  return out;
}

double sharpest_mid_turn_deg(const Polyline& path, double reach, double margin) {
  constexpr int kSteps = 100;
  const Polyline p = resample_open(path, kSteps + 1);
  const int r = std::max(3, static_cast<int>(std::lround(reach * kSteps))), third = r / 3;
  auto mean = [&](int a, int b) {  // of p[a..b]
    Point2 m{0, 0};
    for (int i = a; i <= b; ++i) m.x += p[i].x, m.y += p[i].y;
    return Point2{m.x / (b - a + 1), m.y / (b - a + 1)};
  };
  const int from = r + static_cast<int>(std::ceil(margin * kSteps));
  double sharpest = 0;
  for (int i = from; i <= kSteps - from && static_cast<std::size_t>(i + r) < p.size(); ++i)
    sharpest = std::max(sharpest, turn_deg(mean(i - r, i - r + third), mean(i - third / 2, i + third / 2),
                                           mean(i + r - third, i + r)));
  return sharpest;
}

Polyline resample_closed(const Polyline& line, int n) {
  static thread_local Polyline loop;  // (a copy of line, closed: kept, as resample_open's sums)
  loop.assign(line.begin(), line.end());
  if (!loop.empty() && (loop.back().x != loop.front().x || loop.back().y != loop.front().y)) loop.push_back(loop.front());
  Polyline out = resample_open(loop, n);
  if (!out.empty()) out.back() = out.front();
  return out;
}

Point2 point_on_loop(const Polyline& loop, double s) {
  s -= std::floor(s);
  const double total = path_length(loop);
  double target = s * total, acc = 0;
  for (std::size_t i = 1; i < loop.size(); ++i) {
    const double len = distance(loop[i - 1], loop[i]);
    if (acc + len >= target && len > 0) {
      const double a = (target - acc) / len;
      return {loop[i - 1].x + a * (loop[i].x - loop[i - 1].x), loop[i - 1].y + a * (loop[i].y - loop[i - 1].y)};
    }
    acc += len;
  }
  return loop.empty() ? Point2{} : loop.back();
}

Point2 nearest_on_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double u = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return {a.x + u * dx, a.y + u * dy};
}

namespace {
// The squared distance from p to the segment ab.
double segment_distance2(Point2 p, Point2 a, Point2 b) {
  const Point2 q = nearest_on_segment(p, a, b);
  const double ex = p.x - q.x, ey = p.y - q.y;
  return ex * ex + ey * ey;
}
}  // namespace

double windowed_curve_distance(const Polyline& a, const Polyline& b, int window) {
  const int n = static_cast<int>(b.size()) - 1;  // segments of the closed loop b
  if (a.empty() || n < 1) return INFINITY;
  const int m = static_cast<int>(a.size()), w = 2 * window + 1;
  // Point i is tried against segments (i + k) mod n, k = -window..window: laid out once in
  // that order (column c holds segment (c - window) mod n), so that each k is one pass over
  // contiguous arrays for all points, which the compiler vectorises; the arithmetic per pair
  // and the minimum over the same pairs are as before, so the distance is too. Kept per
  // thread: allocating them cost as much as a short loop.
  static thread_local std::vector<double> ax, ay, dx, dy, inv, best;
  const int cols = m + w - 1;
  ax.resize(cols), ay.resize(cols), dx.resize(cols), dy.resize(cols), inv.resize(cols);
  for (int c = 0, j = ((-window) % n + n) % n; c < cols; ++c, j = j + 1 == n ? 0 : j + 1) {
    const double ux = b[j + 1].x - b[j].x, uy = b[j + 1].y - b[j].y, len2 = ux * ux + uy * uy;
    ax[c] = b[j].x, ay[c] = b[j].y, dx[c] = ux, dy[c] = uy, inv[c] = len2 > 0 ? 1.0 / len2 : 0.0;
  }
  best.assign(m, INFINITY);  // squared: one square root per point, not per segment
  for (int k = 0; k < w; ++k) {
    const double *sx = ax.data() + k, *sy = ay.data() + k, *tx = dx.data() + k, *ty = dy.data() + k,
                 *si = inv.data() + k;
    double* bst = best.data();
    for (int i = 0; i < m; ++i) {
      const double px = a[i].x - sx[i], py = a[i].y - sy[i];
      const double u = std::clamp((px * tx[i] + py * ty[i]) * si[i], 0.0, 1.0);
      const double ex = px - u * tx[i], ey = py - u * ty[i];
      bst[i] = std::min(bst[i], ex * ex + ey * ey);
    }
  }
  square_roots(best.data(), best.size());
  double sum = 0;
  for (int i = 0; i < m; ++i) sum += best[i];
  return sum / static_cast<double>(m);
}

double distance_to_polyline(Point2 p, const Polyline& line) {
  if (line.size() == 1) return distance(p, line[0]);
  // Squared, one square root at the end: the same number (sqrt is monotonic and correctly
  // rounded), without a square root per segment (this was a tenth of the CLI's time).
  double best = INFINITY;
  for (std::size_t i = 1; i < line.size(); ++i) best = std::min(best, segment_distance2(p, line[i - 1], line[i]));
  return std::sqrt(best);
}

// Written whether nearer or not (selects, no branch), on plain arrays: what lets the compiler
// vectorise (vectorised.hpp).
GANCNMP_VECTORISED void keep_nearer_on_segment(const double* __restrict x, const double* __restrict y, std::size_t n,
                                               double ax, double ay, double dx, double dy, double len2, int seg,
                                               double* __restrict best_d2, double* __restrict best_s,
                                               double* __restrict best_qx, double* __restrict best_qy,
                                               int* __restrict best_segment) {
  const bool has_length = len2 > 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = ((x[i] - ax) * dx + (y[i] - ay) * dy) / len2;  // (not used when of no length)
    const double si = !has_length ? 0.0 : t < 0.0 ? 0.0 : 1.0 < t ? 1.0 : t;  // std::clamp(t, 0.0, 1.0)
    const double qxi = ax + si * dx, qyi = ay + si * dy;
    const double di = (x[i] - qxi) * (x[i] - qxi) + (y[i] - qyi) * (y[i] - qyi);
    const bool nearer = di < best_d2[i];
    best_d2[i] = nearer ? di : best_d2[i], best_s[i] = nearer ? si : best_s[i];
    best_qx[i] = nearer ? qxi : best_qx[i], best_qy[i] = nearer ? qyi : best_qy[i];
    best_segment[i] = nearer ? seg : best_segment[i];
  }
}


double mean_distance_to_curve(const Polyline& a, const Polyline& b) {
  if (a.empty() || b.empty()) return INFINITY;
  double sum = 0;
  for (const Point2& p : a) sum += distance_to_polyline(p, b);
  return sum / static_cast<double>(a.size());
}

double signed_area(const Polyline& loop) {
  double area = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point2 a = loop[i], b = loop[(i + 1) % loop.size()];
    area += a.x * b.y - b.x * a.y;
  }
  return 0.5 * area;
}

// Gift wrapping: O(n h) for the few dozen corners of a drawn outline, and no sort (whose code
// weighs 9 KB in the page's module).
Polyline convex_hull(const Polyline& pts) {
  const std::size_t n = pts.size();
  if (n < 3) return pts;
  auto cross = [](Point2 o, Point2 a, Point2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::size_t start = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (pts[i].x < pts[start].x || (pts[i].x == pts[start].x && pts[i].y < pts[start].y)) start = i;
  Polyline hull;
  hull.reserve(std::min<std::size_t>(n, 64));  // (drawn outlines: a few dozen corners)
  std::size_t p = start;
  Point2 came{0, -1};  // the direction of the edge that led to p (none leads to the leftmost point:
                       // down, as counter-clockwise from there goes)
  do {
    hull.push_back(pts[p]);
    // The next corner: the point with every other point on its left (the farthest of a
    // collinear run, so that no corner repeats). A point behind p on the line of the edge that
    // led here lies on that edge: within rounding it may seem right of any line from p, and
    // taken, it turned the wrapping back round the points already wrapped (a side's evenly
    // spaced points, turned: 7 of 200 turned rectangles lost half their hull).
    std::size_t q = p;
    auto d2 = [&](std::size_t i) { return (pts[i].x - pts[p].x) * (pts[i].x - pts[p].x) + (pts[i].y - pts[p].y) * (pts[i].y - pts[p].y); };
    for (std::size_t i = 0; i < n; ++i) {
      if (pts[i].x == pts[p].x && pts[i].y == pts[p].y) continue;
      const double bx = pts[i].x - pts[p].x, by = pts[i].y - pts[p].y;
      const double along = came.x * bx + came.y * by, off = came.x * by - came.y * bx;
      if (along <= 0 && off * off <= 1e-18 * (came.x * came.x + came.y * came.y) * (bx * bx + by * by)) continue;
      const double c = q == p ? -1 : cross(pts[p], pts[q], pts[i]);
      if (c < 0 || (c == 0 && d2(i) > d2(q))) q = i;
    }
    if (q == p) break;  // every point is the same point
    came = {pts[q].x - pts[p].x, pts[q].y - pts[p].y};
    p = q;
  } while (p != start && hull.size() <= n);
  return hull;
}

std::vector<double> depths_inside(const Polyline& hull, const Polyline& pts) {
  std::vector<double> depth(pts.size(), hull.size() < 3 ? -INFINITY : INFINITY);
  if (hull.size() < 3) return depth;
  for (std::size_t i = 0; i < hull.size(); ++i) {  // edge by edge: its unit normal once
    const Point2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const double len = distance(a, b);
    if (len <= 0) continue;
    const Point2 normal{-(b.y - a.y) / len, (b.x - a.x) / len};
    for (std::size_t k = 0; k < pts.size(); ++k)
      depth[k] = std::min(depth[k], normal.x * (pts[k].x - a.x) + normal.y * (pts[k].y - a.y));
  }
  return depth;
}

double concavity_depth(const Polyline& loop) {
  double deepest = 0;
  for (double d : depths_inside(convex_hull(loop), loop)) deepest = std::max(deepest, d);
  return deepest;
}

namespace {
// The absolute turning at each of `steps` equal arc-length steps round a loop, and their sum.
// Each step's point is the loop's mean over the step's own length (kStepSubsamples points a
// step, the two at its ends half-weighted), not the loop's point there: wiggles shorter than
// a step are a device's or a shaking hand's, and at a step's point they would add turning to
// every step and take it from the corners (real squares under a tremor of 1% of their size,
// correlated over about 5 points, read as circles: unistroke rectangles named rightly 92%, 98%
// with the mean). A corner stays within a step either way. The real drawings as drawn: the same
// figures at realeval seeds 1-3 but one turned triangle.
constexpr int kStepSubsamples = 8;
std::vector<double> step_turnings(const Polyline& loop, int steps, double& total) {
  constexpr int S = kStepSubsamples, half = S / 2;
  const int n = steps * S;
  const Polyline fine = resample_closed(loop, n + 1);
  std::vector<Point2> r(steps);
  for (int i = 0; i < steps; ++i) {
    double sx = 0, sy = 0;
    for (int k = -half; k <= half; ++k) {
      const Point2& q = fine[((i * S + k) % n + n) % n];
      const double w = (k == -half || k == half) ? 0.5 : 1.0;
      sx += w * q.x, sy += w * q.y;
    }
    r[i] = {sx / S, sy / S};
  }
  std::vector<double> turn(steps);
  total = 0;
  for (int i = 0; i < steps; ++i) {
    const Point2 a = r[(i + steps - 1) % steps], b = r[i], c = r[(i + 1) % steps];
    turn[i] = std::fabs(std::atan2((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x),
                                   (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y)));
    total += turn[i];
  }
  return turn;
}
}  // namespace

Polyline open_step_means(const Polyline& line, int steps) {
  constexpr int S = kStepSubsamples;
  const Polyline fine = resample_open(line, steps * S + 1);
  Polyline mean(steps);
  for (int i = 0; i < steps; ++i) {
    double sx = 0, sy = 0;
    for (int k = 0; k <= S; ++k) {
      const double w = (k == 0 || k == S) ? 0.5 : 1.0;
      sx += w * fine[i * S + k].x, sy += w * fine[i * S + k].y;
    }
    mean[i] = {sx / S, sy / S};
  }
  return mean;
}

namespace {
// The share of the loop's turning in the sharpest quarter of `steps` steps.
double corner_share_at(const Polyline& loop, int steps) {
  double total = 0;
  std::vector<double> turn = step_turnings(loop, steps, total);
  if (!(total > 0)) return 0;
  std::nth_element(turn.begin(), turn.begin() + steps / 4, turn.end(), std::greater<double>());
  double sharpest = 0;
  for (int i = 0; i < steps / 4; ++i) sharpest += turn[i];
  return sharpest / total;
}
}  // namespace

// Read at 48 steps and at 24, the larger. A wobble as long as a step of 48 (a shaking hand's,
// a finger's) turns every step and takes the corners' share (drawn squares and hexagons read
// as circles); a step of 24 averages twice as much ink, and its quarter is still six steps,
// one for each of a hexagon's corners. Read at 24 alone, a corner falling between two steps
// would lose half of it; the larger of the two keeps both, and a circle reads 0.25 at either.
double corner_share(const Polyline& loop) { return std::max(corner_share_at(loop, 48), corner_share_at(loop, 24)); }

std::vector<double> corner_turnings(const Polyline& loop, int corners) {
  constexpr int kSteps = 48, kHalfWidth = 1;  // a corner: 3 steps of 48
  double total = 0;
  const std::vector<double> turn = step_turnings(loop, kSteps, total);
  std::vector<double> out;
  if (!(total > 0)) return out;
  out.reserve(corners);
  std::vector<bool> taken(kSteps, false);
  for (int k = 0; k < corners; ++k) {  // the sharpest stretch not yet taken, greedily
    double best = -1;
    int at = -1;
    for (int i = 0; i < kSteps; ++i) {
      double sum = 0;
      bool free = true;
      for (int o = -kHalfWidth; o <= kHalfWidth; ++o) {
        const int q = (i + o + kSteps) % kSteps;
        free = free && !taken[q];
        sum += turn[q];
      }
      if (free && sum > best) best = sum, at = i;
    }
    if (at < 0) break;  // no room for another corner
    for (int o = -kHalfWidth; o <= kHalfWidth; ++o) taken[(at + o + kSteps) % kSteps] = true;
    out.push_back(best / total);
  }
  return out;
}

namespace {
// Twice the signed area of the triangle a b c: positive when c lies left of a -> b.
double orientation(Point2 a, Point2 b, Point2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }
}  // namespace

double longest_uncovered_share(const Polyline& loop, const std::vector<Polyline>& ink, double reach) {
  constexpr int kSteps = 100;
  if (!(reach > 0) || loop.size() < 2) return 0.0;
  // Ink points binned in cells of the reach: a loop point is covered when a point in its own
  // or a neighbouring cell lies within the reach (the ink's steps are a quarter of the reach,
  // so a segment passing within the reach has a point within 1.03 of it).
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Point2& p : loop) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const int nx = static_cast<int>(std::min(256.0, std::floor((x1 - x0) / reach))) + 1;
  const int ny = static_cast<int>(std::min(256.0, std::floor((y1 - y0) / reach))) + 1;
  auto cell_of = [&](Point2 p, int& cx, int& cy) {
    cx = static_cast<int>(std::floor((p.x - x0) / reach)), cy = static_cast<int>(std::floor((p.y - y0) / reach));
  };
  // The kept ink points grouped by cell in one array (cell c's are at first[c] .. first[c + 1],
  // in the order they came), by counting: a vector per cell was a hundred allocations a stroke,
  // about a quarter of this function's time.
  static thread_local std::vector<Point2> kept, grouped;
  static thread_local std::vector<int> cell, first;
  kept.clear(), cell.clear();
  for (const Polyline& stroke : ink) {
    if (stroke.empty()) continue;
    const int n = std::max(2, static_cast<int>(std::min(1e5, std::ceil(4 * path_length(stroke) / reach))) + 1);
    for (const Point2& p : stroke.size() == 1 ? stroke : resample_open(stroke, n)) {
      int cx, cy;
      cell_of(p, cx, cy);
      if (cx < -1 || cy < -1 || cx > nx || cy > ny) continue;  // farther than the reach from the loop's box
      kept.push_back(p);
      cell.push_back(std::clamp(cy, 0, ny - 1) * nx + std::clamp(cx, 0, nx - 1));
    }
  }
  first.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
  for (const int c : cell) ++first[c + 1];
  for (std::size_t c = 1; c < first.size(); ++c) first[c] += first[c - 1];
  grouped.resize(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) grouped[first[cell[i]]++] = kept[i];
  // (each first[c] has moved on to where cell c + 1 starts: one place back)
  for (std::size_t c = first.size() - 1; c > 0; --c) first[c] = first[c - 1];
  first[0] = 0;
  const Polyline steps = resample_closed(loop, kSteps + 1);
  std::vector<char> far(kSteps);
  for (int i = 0; i < kSteps; ++i) {
    int cx, cy;
    cell_of(steps[i], cx, cy);
    bool covered = false;
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1) && !covered; ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1) && !covered; ++x) {
        const int c = y * nx + x;
        for (int k = first[c]; k < first[c + 1]; ++k)
          if (distance(grouped[k], steps[i]) <= reach) {
            covered = true;
            break;
          }
      }
    far[i] = !covered;
  }
  int longest = 0, run = 0;
  for (int i = 0; i < 2 * kSteps; ++i) {  // twice round: a stretch may span the loop's start
    run = far[i % kSteps] ? run + 1 : 0;
    longest = std::max(longest, std::min(run, kSteps));
  }
  return static_cast<double>(longest) / kSteps;
}

std::optional<Point2> segments_cross(Point2 a, Point2 b, Point2 c, Point2 d) {
  const double o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (!(((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))) return std::nullopt;
  const double f = o3 / (o3 - o4);  // along a-b: where the signed distance from c-d's line is 0
  return Point2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}

int self_crossings(const Polyline& line) {
  // Each segment's box, and one box per block of kBlock segments: most pairs of a stroke are
  // far apart, and a block whose box misses a segment's is passed over at once (each of its
  // segments' boxes would have missed it too, so the count is the pair by pair one).
  constexpr std::size_t kBlock = 8;
  struct Box {
    double x0, x1, y0, y1;
    bool misses(const Box& o) const { return o.x1 < x0 || o.x0 > x1 || o.y1 < y0 || o.y0 > y1; }
  };
  const std::size_t segments = line.size() < 2 ? 0 : line.size() - 1;
  static thread_local std::vector<Box> box, block;  // (kept per thread, as the other working arrays)
  box.resize(segments);
  block.clear();
  for (std::size_t i = 0; i < segments; ++i) {
    const Point2 a = line[i], b = line[i + 1];
    box[i] = {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)};
    if (i % kBlock == 0) block.push_back(box[i]);
    Box& k = block.back();
    k = {std::min(k.x0, box[i].x0), std::max(k.x1, box[i].x1), std::min(k.y0, box[i].y0), std::max(k.y1, box[i].y1)};
  }
  int crossings = 0;
  for (std::size_t i = 0; i < segments; ++i) {
    const Point2 a = line[i], b = line[i + 1];
    for (std::size_t first = (i + 2) / kBlock * kBlock; first < segments; first += kBlock) {
      if (box[i].misses(block[first / kBlock])) continue;
      for (std::size_t j = std::max(first, i + 2); j < std::min(first + kBlock, segments); ++j) {
        if (box[i].misses(box[j])) continue;
        crossings += segments_cross(a, b, line[j], line[j + 1]).has_value();
      }
    }
  }
  return crossings;
}

}  // namespace gancnmp
