#include "open_fit.hpp"

#include <algorithm>
#include <cmath>

namespace gancnmp {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The stroke and the path are compared at kSamples points each; the error is the worst mean
// over kWindow neighbouring samples (about a tenth of either: a missing barb, a hook, a
// brace's point show there, one stray sample does not).
constexpr int kSamples = 64, kWindow = 7, kSamplesPerSegment = 8, kIterations = 8;
// Each vertex is also held where it was with this weight (against the unit weight of all the
// stroke's and all the path's matches): it keeps a vertex no match reaches in place.
constexpr double kHold = 0.02;
// A vertex passed twice (an arrow's tip) is also bent as two (fit_open_outline): how far apart
// the two may end (of the mark's length), and the least share of the first fit's error the
// second fit may claim.
constexpr double kMaxReturnGap = 0.2, kReturnShare = 0.6;
// A mirror-symmetric outline's reflection is kept when its error is below this share of the
// outline's own (fit_open_outline).
constexpr double kClearlyBetter = 0.95;

struct Nearest {
  Point2 point;
  int segment = 0;
  double s = 0;  // along the segment, 0..1
};

// The nearest point of a line for each of a set of points (the stroke's onto a bent path, points
// along the path onto the stroke), the first segment of the least distance, worked out segment
// by segment over all the points (keep_nearer_on_segment, vectorised): the bend asks this 8
// times per bend, and point by point (the same arithmetic per pair) it was a tenth of correct().
struct PathMatches {
  std::vector<double> px, py;  // the points, one array per coordinate
  std::vector<double> d2, s, qx, qy;
  std::vector<int> segment;
  PathMatches() = default;
  explicit PathMatches(const Polyline& points) { set_points(points); }
  void set_points(const Polyline& points) {
    px.resize(points.size()), py.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) px[i] = points[i].x, py[i] = points[i].y;
  }
  Nearest operator[](std::size_t i) const { return {{qx[i], qy[i]}, segment[i], s[i]}; }
  void match(const Polyline& line) {
    const std::size_t n = px.size();
    d2.assign(n, INFINITY), s.assign(n, 0.0), qx.assign(n, 0.0), qy.assign(n, 0.0), segment.assign(n, 0);
    for (std::size_t e = 0; e + 1 < line.size(); ++e) {
      const double ax = line[e].x, ay = line[e].y, dx = line[e + 1].x - ax, dy = line[e + 1].y - ay;
      keep_nearer_on_segment(px.data(), py.data(), n, ax, ay, dx, dy, dx * dx + dy * dy, static_cast<int>(e), d2.data(),
                             s.data(), qx.data(), qy.data(), segment.data());
    }
  }
};

double worst_window(const std::vector<double>& d) {
  const int n = static_cast<int>(d.size()), w = std::min(kWindow, n);
  double sum = 0, worst = 0;
  for (int i = 0; i < n; ++i) {
    sum += d[i];
    if (i >= w) sum -= d[i - w];
    if (i >= w - 1) worst = std::max(worst, sum / w);
  }
  return worst;
}

// Solves A X = B for a small symmetric positive definite A (n x n, row-major) and two
// right-hand sides (Cholesky). Written out rather than Eigen's LDLT: a few lines here, and
// the WASM module stays small. False when A is not positive definite.
bool solve_spd(std::vector<double> A, std::vector<Point2>& B) {
  const int n = static_cast<int>(B.size());
  for (int j = 0; j < n; ++j) {
    double d = A[j * n + j];
    for (int k = 0; k < j; ++k) d -= A[j * n + k] * A[j * n + k];
    if (!(d > 0)) return false;
    A[j * n + j] = std::sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      double v = A[i * n + j];
      for (int k = 0; k < j; ++k) v -= A[i * n + k] * A[j * n + k];
      A[i * n + j] = v / A[j * n + j];
    }
  }
  for (int i = 0; i < n; ++i) {  // L y = b
    for (int k = 0; k < i; ++k) B[i].x -= A[i * n + k] * B[k].x, B[i].y -= A[i * n + k] * B[k].y;
    B[i].x /= A[i * n + i], B[i].y /= A[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    for (int k = i + 1; k < n; ++k) B[i].x -= A[k * n + i] * B[k].x, B[i].y -= A[k * n + i] * B[k].y;
    B[i].x /= A[i * n + i], B[i].y /= A[i * n + i];
  }
  return true;
}

Point2 lerp(Point2 a, Point2 b, double s) { return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)}; }

// The path through the vertices in the outline's order.
Polyline path_of(const Polyline& vertices, const std::vector<int>& order) {
  Polyline p;
  for (int k : order) p.push_back(vertices[k]);
  return p;
}

// Where a stroke turns sharply (more than kCornerDeg over kCornerReach samples either side, the
// sharpest of its neighbourhood) and its two ends: where an outline's vertices were drawn.
constexpr double kCornerDeg = 45;
constexpr int kCornerReach = 2;
Polyline corners_of(const Polyline& stroke) {
  const int n = static_cast<int>(stroke.size());
  std::vector<double> turn(n, 0);
  for (int i = kCornerReach; i + kCornerReach < n; ++i) {
    turn[i] = turn_deg(stroke[i - kCornerReach], stroke[i], stroke[i + kCornerReach]);
  }
  Polyline out{stroke.front(), stroke.back()};
  for (int i = kCornerReach; i + kCornerReach < n; ++i) {
    if (turn[i] < kCornerDeg) continue;
    bool sharpest = true;
    for (int k = std::max(0, i - 3); k <= std::min(n - 1, i + 3); ++k)
      if (turn[k] > turn[i] || (turn[k] == turn[i] && k < i)) sharpest = false;
    if (sharpest) out.push_back(stroke[i]);
  }
  return out;
}

// Each vertex starts at the nearest corner of the stroke (nearest pairs first, each corner
// once, none farther than kCornerSnap): a least-squares fit from the outline as placed
// can settle on a barb laid along the shaft, one started where the barb was drawn does not.
constexpr double kCornerSnap = 0.3;
void start_at_corners(Polyline& vertices, const Polyline& corners) {
  std::vector<char> vertex_done(vertices.size(), 0), corner_done(corners.size(), 0);
  for (std::size_t round = 0; round < vertices.size(); ++round) {
    double best = kCornerSnap;
    int bv = -1, bc = -1;
    for (std::size_t v = 0; v < vertices.size(); ++v)
      for (std::size_t c = 0; c < corners.size(); ++c)
        if (!vertex_done[v] && !corner_done[c] && distance(vertices[v], corners[c]) < best)
          best = distance(vertices[v], corners[c]), bv = static_cast<int>(v), bc = static_cast<int>(c);
    if (bv < 0) return;
    vertices[bv] = corners[bc], vertex_done[bv] = 1, corner_done[bc] = 1;
  }
}

// Moves the vertices (least squares, kIterations times) so that the path through them in
// `order` and the stroke match both ways.
void bend_vertices(Polyline& vertices, const std::vector<int>& order, const Polyline& stroke,
                   PathMatches& matches, PathMatches& on_stroke) {
  const int n = static_cast<int>(vertices.size());
  for (int it = 0; it < kIterations; ++it) {
    const Polyline path = path_of(vertices, order);
    matches.match(path);
    // Each match says: the point at s along segment (a, b) should be at `target`.
    std::vector<double> A(static_cast<std::size_t>(n) * n, 0.0);
    std::vector<Point2> rhs(n);
    for (int k = 0; k < n; ++k) A[k * n + k] = kHold, rhs[k] = {kHold * vertices[k].x, kHold * vertices[k].y};
    auto add = [&](int segment, double s, Point2 target, double w) {
      const int a = order[segment], b = order[segment + 1];
      const double ca = 1 - s, cb = s;
      A[a * n + a] += w * ca * ca, A[b * n + b] += w * cb * cb, A[a * n + b] += w * ca * cb, A[b * n + a] += w * ca * cb;
      rhs[a].x += w * ca * target.x, rhs[a].y += w * ca * target.y;
      rhs[b].x += w * cb * target.x, rhs[b].y += w * cb * target.y;
    };
    for (std::size_t i = 0; i < stroke.size(); ++i) {
      const Nearest m = matches[i];
      add(m.segment, m.s, stroke[i], 1.0 / stroke.size());
    }
    const int segments = static_cast<int>(path.size()) - 1;
    Polyline samples;
    for (int e = 0; e < segments; ++e)
      for (int i = 0; i < kSamplesPerSegment; ++i) samples.push_back(lerp(path[e], path[e + 1], (i + 0.5) / kSamplesPerSegment));
    on_stroke.set_points(samples);
    on_stroke.match(stroke);
    for (int e = 0, k = 0; e < segments; ++e)
      for (int i = 0; i < kSamplesPerSegment; ++i, ++k)
        add(e, (i + 0.5) / kSamplesPerSegment, on_stroke[k].point, 1.0 / (segments * kSamplesPerSegment));
    if (!solve_spd(std::move(A), rhs)) return;
    if (!std::all_of(rhs.begin(), rhs.end(), [](Point2 p) { return std::isfinite(p.x) && std::isfinite(p.y); })) return;
    vertices = rhs;
  }
}

// Both ways: the stroke's distance to the path, the path's distance to the stroke.
double both_ways_error(const Polyline& path, const Polyline& stroke, PathMatches& on_path, PathMatches& on_stroke) {
  std::vector<double> to_path, to_stroke;
  on_path.match(path);
  for (std::size_t i = 0; i < stroke.size(); ++i) to_path.push_back(distance(stroke[i], on_path[i].point));
  const Polyline samples = resample_open(path, kSamples);
  on_stroke.set_points(samples);
  on_stroke.match(stroke);
  for (std::size_t i = 0; i < samples.size(); ++i) to_stroke.push_back(distance(samples[i], on_stroke[i].point));
  return std::max(worst_window(to_path), worst_window(to_stroke));
}

// The error of the path as drawn (both_ways_error), its barbs (barbs[e]: segment e runs from a
// vertex on the outline's mirror axis to one off it) allowed to bow as people draw them: a
// rounded head's barbs are arcs, and a straight barb's error measures how round it was, not
// whether it is a barb. Each barb segment's bow is the least-squares one (a parabola through
// its two ends, 4 s (1 - s) h across it at s along it) of the stroke points matched to it, at
// most kMaxBarbBow of its length; the shaft (on the axis) stays straight, so a line's error,
// and that of a stroke that matches no barb, is the straight path's. The lesser of the two.
constexpr double kMaxBarbBow = 0.25;
double fit_error(const Polyline& path, const Polyline& stroke, const std::vector<char>& barbs, PathMatches& on_path,
                 PathMatches& on_stroke) {
  const double straight = both_ways_error(path, stroke, on_path, on_stroke);
  if (std::none_of(barbs.begin(), barbs.end(), [](char b) { return b != 0; })) return straight;
  const std::size_t segments = path.size() - 1;
  std::vector<double> num(segments, 0), den(segments, 0);
  for (std::size_t i = 0; i < stroke.size(); ++i) {  // the stroke's matches onto the straight path
    const Nearest m = on_path[i];
    if (!barbs[m.segment]) continue;
    const Point2 a = path[m.segment], b = path[m.segment + 1];
    const double len = distance(a, b);
    if (!(len > 0)) continue;
    const double across = ((b.x - a.x) * (stroke[i].y - a.y) - (b.y - a.y) * (stroke[i].x - a.x)) / len;
    const double w = 4 * m.s * (1 - m.s);
    num[m.segment] += w * across, den[m.segment] += w * w;
  }
  Polyline bowed{path.front()};
  for (std::size_t e = 0; e < segments; ++e) {
    const Point2 a = path[e], b = path[e + 1];
    const double len = distance(a, b);
    if (barbs[e] && den[e] > 0 && len > 0) {
      const double h = std::clamp(num[e] / den[e], -kMaxBarbBow * len, kMaxBarbBow * len);
      const Point2 normal{-(b.y - a.y) / len, (b.x - a.x) / len};
      for (int k = 1; k < kSamplesPerSegment; ++k) {
        const double t = static_cast<double>(k) / kSamplesPerSegment, off = 4 * t * (1 - t) * h;
        const Point2 q = lerp(a, b, t);
        bowed.push_back({q.x + off * normal.x, q.y + off * normal.y});
      }
    }
    bowed.push_back(b);
  }
  return std::min(straight, both_ways_error(bowed, stroke, on_path, on_stroke));
}

// OpenFit::turn_from_outline_deg. The outline's axis is its reference pose's x axis (its
// mirror line, mirror_pairs), the path's from axis_from to axis_to; a segment of either that has
// no length (a vertex passed twice in a row) has no direction and is skipped.
double turn_from_outline_deg(const Polyline& outline, const Polyline& path, Point2 axis_from, Point2 axis_to) {
  const double axis_turn = std::atan2(axis_to.y - axis_from.y, axis_to.x - axis_from.x);
  double worst = 0;
  for (std::size_t k = 0; k + 1 < outline.size() && k + 1 < path.size(); ++k) {
    const Point2 o{outline[k + 1].x - outline[k].x, outline[k + 1].y - outline[k].y};
    const Point2 p{path[k + 1].x - path[k].x, path[k + 1].y - path[k].y};
    if (std::hypot(o.x, o.y) < 1e-9 || std::hypot(p.x, p.y) < 1e-9) continue;
    const double turn = std::atan2(p.y, p.x) - axis_turn - std::atan2(o.y, o.x);
    worst = std::max(worst, std::fabs(std::remainder(turn, 2 * kPi)) * 180 / kPi);
  }
  return worst;
}

}  // namespace

std::vector<int> mirror_pairs(const Polyline& vertices) {
  const double size = std::max(extent(vertices), 1e-12);
  std::vector<int> mirror(vertices.size(), -1);
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    for (std::size_t m = 0; m < vertices.size(); ++m)
      if (distance(vertices[m], {vertices[k].x, -vertices[k].y}) < 1e-6 * size) mirror[k] = static_cast<int>(m);
    if (mirror[k] < 0) return std::vector<int>(vertices.size(), -1);
  }
  return mirror;
}

namespace {

// fit_open_outline for the outline as given.
OpenFit fit_outline_as_given(const Polyline& outline, const Polyline& raw_stroke, bool bend) {
  const Polyline stroke = resample_open(raw_stroke, kSamples);
  // The stroke's points matched onto a bent path, and points along a path onto the stroke.
  PathMatches matches(stroke), on_stroke;
  // The distinct vertices (an arrow's tip appears twice in its outline: one vertex).
  Polyline vertices;
  std::vector<int> order;
  for (const Point2& p : outline) {
    int k = 0;
    while (k < static_cast<int>(vertices.size()) && distance(vertices[k], p) > 1e-9) ++k;
    if (k == static_cast<int>(vertices.size())) vertices.push_back(p);
    order.push_back(k);
  }
  const int n = static_cast<int>(vertices.size());
  const std::vector<int> mirror = mirror_pairs(vertices);  // before the vertices move

  // Which segments of the path are barbs: from a vertex on the mirror axis to one off it.
  std::vector<char> barbs(order.size() > 1 ? order.size() - 1 : 0, 0);
  for (std::size_t e = 0; e < barbs.size(); ++e) {
    const int a = order[e], b = order[e + 1];
    barbs[e] = mirror[a] >= 0 && mirror[b] >= 0 && (mirror[a] == a) != (mirror[b] == b);
  }

  OpenFit fit;
  const bool bends = bend && n <= kMaxBentVertices && outline.size() >= 2;
  if (bends) {
    start_at_corners(vertices, corners_of(stroke));
    bend_vertices(vertices, order, stroke, matches, on_stroke);
  }
  fit.bent = path_of(vertices, order);
  fit.ink = path_length(stroke) / std::max(path_length(fit.bent), 1e-12);
  if (bend) fit.error = fit_error(fit.bent, stroke, barbs, matches, on_stroke);  // unbent, a mark is judged by its envelope
  // A vertex the outline passes twice (an arrow's tip: out along one barb and back for the
  // other) is drawn twice, and people come back near it, not onto it: a one-stroke head's
  // return curls past the tip or short of it, its barbs swing out. Bent again with each pass
  // its own vertex (from where the first fit put them), such a head fits as well as a straight
  // one, while a brace, a zigzag or a check mark, which come back to no point, gain little. The
  // error is that fit's, but at least kReturnShare of the first (a v's or a caret's arms, bent
  // freely, fit an arrow's shaft and barbs better than a curled head does) and only when the
  // passes stay within kMaxReturnGap of each other. On the real drawings: one-stroke arrows
  // named rightly 81.7 -> 86.7%; nothing to leave alone changed, also stretched twice as wide
  // (taking that fit freely, six v's, four checks and three carets stretched became arrows).
  if (bends && static_cast<int>(order.size()) > n) {
    Polyline passes;
    std::vector<int> each;
    for (int k : order) each.push_back(static_cast<int>(passes.size())), passes.push_back(vertices[k]);
    bend_vertices(passes, each, stroke, matches, on_stroke);
    double apart = 0;
    for (std::size_t i = 0; i < order.size(); ++i)
      for (std::size_t j = i + 1; j < order.size(); ++j)
        if (order[i] == order[j]) apart = std::max(apart, distance(passes[i], passes[j]));
    if (apart <= kMaxReturnGap)
      fit.error = std::min(fit.error, std::max(fit_error(passes, stroke, barbs, matches, on_stroke), kReturnShare * fit.error));
  }

  // Symmetric as the outline: its axis runs through the vertices that are their own mirror
  // image (an arrow's tail and tip); each other vertex and its partner are averaged across it.
  Polyline clean = vertices;
  std::vector<int> on_axis;
  for (int k = 0; k < n; ++k)
    if (mirror[k] == k) on_axis.push_back(k);
  if (on_axis.size() >= 2) {
    const Point2 a = vertices[on_axis.front()], b = vertices[on_axis.back()];
    const double len = distance(a, b);
    if (len > 0) {
      const Point2 dir{(b.x - a.x) / len, (b.y - a.y) / len};
      auto reflect = [&](Point2 p) {
        const double along = (p.x - a.x) * dir.x + (p.y - a.y) * dir.y;
        const Point2 foot{a.x + along * dir.x, a.y + along * dir.y};
        return Point2{2 * foot.x - p.x, 2 * foot.y - p.y};
      };
      for (int k = 0; k < n; ++k) {
        if (mirror[k] == k) {
          const Point2 r = reflect(vertices[k]);
          clean[k] = lerp(vertices[k], r, 0.5);  // onto the axis
        } else if (mirror[k] > k) {
          const Point2 p = vertices[k], q = vertices[mirror[k]];
          const double side_p = (p.x - a.x) * dir.y - (p.y - a.y) * dir.x, side_q = (q.x - a.x) * dir.y - (q.y - a.y) * dir.x;
          const double mean_side = 0.5 * (std::fabs(side_p) + std::fabs(side_q));
          fit.spread = side_p * side_q < 0 ? std::min(fit.spread, std::min(std::fabs(side_p), std::fabs(side_q)) / mean_side) : 0.0;
          const Point2 mean = lerp(vertices[k], reflect(vertices[mirror[k]]), 0.5);
          clean[k] = mean, clean[mirror[k]] = reflect(mean);
        }
      }
    }
  }
  fit.clean = path_of(clean, order);
  for (int k = 0; k < n; ++k) fit.asymmetry = std::max(fit.asymmetry, distance(clean[k], vertices[k]));
  fit.axis_from = on_axis.size() >= 2 ? clean[on_axis.front()] : fit.clean.front();
  fit.axis_to = on_axis.size() >= 2 ? clean[on_axis.back()] : fit.clean.back();
  fit.turn_from_outline_deg = turn_from_outline_deg(outline, fit.clean, fit.axis_from, fit.axis_to);
  return fit;
}

}  // namespace

OpenFit fit_open_outline(const Polyline& outline, const Polyline& stroke, bool bend) {
  OpenFit fit = fit_outline_as_given(outline, stroke, bend);
  // A mirror-symmetric outline (an arrow) is the same shape reflected across its axis, its
  // vertices met in the other order (the lower barb first): where the bend starts from, and so
  // where it settles, depends on that order, so it is fitted both ways and the better kept; a
  // stroke and its mirror image then fit alike. (An arrow whose first barb is drawn out and back
  // along itself fitted 0.03 of its length off as drawn and 0.11 mirrored, pointing the other
  // way: confidence 0.74 against 0.03.)
  // Not for an outline that is no mirror image of itself (its reflection is another mark), nor
  // for one whose reflection is itself in the same order (a line).
  if (!bend || fit.error == 0 || mirror_pairs(outline).front() < 0) return fit;
  Polyline reflected;
  for (const Point2& p : outline) reflected.push_back({p.x, -p.y});
  if (std::equal(reflected.begin(), reflected.end(), outline.begin(), [](Point2 a, Point2 b) { return a.x == b.x && a.y == b.y; }))
    return fit;
  // The reflection only when clearly better: a stroke drawn symmetric fits both alike, and which
  // of two equal fits wins must not hang on rounding (the WASM build's network differs from the
  // native one's in the last bits).
  OpenFit other = fit_outline_as_given(reflected, stroke, bend);
  return other.error < kClearlyBetter * fit.error ? other : fit;
}

}  // namespace gancnmp
