#include "open_fit.hpp"

#include <algorithm>
#include <cmath>

namespace gancnmp {

namespace {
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

struct Nearest {
  Point2 point;
  int segment = 0;
  double s = 0;  // along the segment, 0..1
};

Nearest nearest_on(const Polyline& line, Point2 p) {
  Nearest best;
  double best_d2 = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Point2 a = line[i], b = line[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double s = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const Point2 q{a.x + s * dx, a.y + s * dy};
    const double d2 = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
    if (d2 < best_d2) best_d2 = d2, best = {q, static_cast<int>(i), s};
  }
  return best;
}

// The stroke's segments, prepared once per fit: the fit asks for the nearest point of the same
// stroke some 2,000 times (a tenth of correct()'s work went there). Answers are exactly
// nearest_on's: the same arithmetic on each segment tried, and a segment is skipped only when
// its bounding box is (with a margin for rounding) no nearer than a segment already found.
class SegmentIndex {
 public:
  explicit SegmentIndex(const Polyline& line) : line_(line) {
    double extent = 0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Point2 a = line[i], b = line[i + 1];
      boxes_.push_back({std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)});
      extent = std::max({extent, std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y)});
    }
    extent_ = extent;
    // Each block's box holds its segments' boxes (min of the mins, max of the maxes, exactly).
    for (std::size_t first = 0; first < boxes_.size(); first += kBlock) {
      Box b = boxes_[first];
      for (std::size_t i = first + 1; i < std::min(first + kBlock, boxes_.size()); ++i)
        b = {std::min(b.x0, boxes_[i].x0), std::max(b.x1, boxes_[i].x1), std::min(b.y0, boxes_[i].y0),
             std::max(b.y1, boxes_[i].y1)};
      blocks_.push_back(b);
    }
  }

  // `hint`: a segment likely to be near (the previous answer for a neighbouring point), tried
  // first for a bound; set to this answer's segment.
  Nearest nearest(Point2 p, int& hint) const {
    const int n = static_cast<int>(boxes_.size());
    // Far more than the rounding of any coordinate here (about 1e-16 of its size).
    const double tol = 1e-9 * (extent_ + std::fabs(p.x) + std::fabs(p.y));
    const auto lower_bound = [&](const Box& b) {
      const double ex = std::max(std::max(b.x0 - p.x, p.x - b.x1) - tol, 0.0);
      const double ey = std::max(std::max(b.y0 - p.y, p.y - b.y1) - tol, 0.0);
      return (ex * ex + ey * ey) * (1 - 1e-12);
    };
    double bound = INFINITY;
    if (hint >= 0 && hint < n) bound = at(p, hint).d2;
    Nearest best;
    double best_d2 = INFINITY;
    // A block is passed over when its box could not be nearer: lower_bound is monotonic in the
    // box (a larger box gives a bound no larger, in floating point too: each step is a
    // subtraction, max, square or sum of the coordinates), so then each of its segments' boxes
    // would have been passed over too (best_d2 does not change while they are), and the answer
    // is the one segment by segment gives.
    for (int first = 0; first < n; first += kBlock) {
      const double block_lb = lower_bound(blocks_[first / kBlock]);
      if (block_lb > bound || block_lb >= best_d2) continue;
      for (int i = first; i < std::min(first + kBlock, n); ++i) {
        const double lb = lower_bound(boxes_[i]);
        if (lb > bound || lb >= best_d2) continue;  // cannot be nearer than what is known
        const Candidate c = at(p, i);
        if (c.d2 < best_d2) best_d2 = c.d2, best = c.nearest;
      }
    }
    hint = best.segment;
    return best;
  }

 private:
  struct Box {
    double x0, x1, y0, y1;
  };
  struct Candidate {
    Nearest nearest;
    double d2;
  };
  // nearest_on's arithmetic for one segment.
  Candidate at(Point2 p, int i) const {
    const Point2 a = line_[i], b = line_[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double s = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const Point2 q{a.x + s * dx, a.y + s * dy};
    return {{q, i, s}, (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y)};
  }

  // Segments in blocks of kBlock with one box each: most of a 63-segment stroke is far from
  // any one point, and is passed over a block at a time.
  static constexpr int kBlock = 8;
  const Polyline& line_;
  std::vector<Box> boxes_, blocks_;
  double extent_ = 0;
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
    const Point2 a = stroke[i - kCornerReach], b = stroke[i], c = stroke[i + kCornerReach];
    const double t1 = std::atan2(b.y - a.y, b.x - a.x), t2 = std::atan2(c.y - b.y, c.x - b.x);
    turn[i] = std::fabs(std::remainder(t2 - t1, 2 * 3.14159265358979323846)) * 180 / 3.14159265358979323846;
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
                   const SegmentIndex& stroke_index) {
  const int n = static_cast<int>(vertices.size());
  for (int it = 0; it < kIterations; ++it) {
    const Polyline path = path_of(vertices, order);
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
    for (const Point2& q : stroke) {
      const Nearest m = nearest_on(path, q);
      add(m.segment, m.s, q, 1.0 / stroke.size());
    }
    const int segments = static_cast<int>(path.size()) - 1;
    int hint = -1;
    for (int e = 0; e < segments; ++e)
      for (int i = 0; i < kSamplesPerSegment; ++i) {
        const double s = (i + 0.5) / kSamplesPerSegment;
        add(e, s, stroke_index.nearest(lerp(path[e], path[e + 1], s), hint).point,
            1.0 / (segments * kSamplesPerSegment));
      }
    if (!solve_spd(std::move(A), rhs)) return;
    if (!std::all_of(rhs.begin(), rhs.end(), [](Point2 p) { return std::isfinite(p.x) && std::isfinite(p.y); })) return;
    vertices = rhs;
  }
}

// Both ways: the stroke's distance to the path, the path's distance to the stroke.
double fit_error(const Polyline& path, const Polyline& stroke, const SegmentIndex& stroke_index) {
  std::vector<double> to_path, to_stroke;
  for (const Point2& q : stroke) to_path.push_back(distance(q, nearest_on(path, q).point));
  int hint = -1;
  for (const Point2& q : resample_open(path, kSamples))
    to_stroke.push_back(distance(q, stroke_index.nearest(q, hint).point));
  return std::max(worst_window(to_path), worst_window(to_stroke));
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

OpenFit fit_open_outline(const Polyline& outline, const Polyline& raw_stroke, bool bend) {
  const Polyline stroke = resample_open(raw_stroke, kSamples);
  const SegmentIndex stroke_index(stroke);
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

  OpenFit fit;
  const bool bends = bend && n <= kMaxBentVertices && outline.size() >= 2;
  if (bends) {
    start_at_corners(vertices, corners_of(stroke));
    bend_vertices(vertices, order, stroke, stroke_index);
  }
  fit.bent = path_of(vertices, order);
  fit.ink = path_length(stroke) / std::max(path_length(fit.bent), 1e-12);
  if (bend) fit.error = fit_error(fit.bent, stroke, stroke_index);  // unbent, a mark is judged by its envelope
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
    bend_vertices(passes, each, stroke, stroke_index);
    double apart = 0;
    for (std::size_t i = 0; i < order.size(); ++i)
      for (std::size_t j = i + 1; j < order.size(); ++j)
        if (order[i] == order[j]) apart = std::max(apart, distance(passes[i], passes[j]));
    if (apart <= kMaxReturnGap)
      fit.error = std::min(fit.error, std::max(fit_error(passes, stroke, stroke_index), kReturnShare * fit.error));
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
  return fit;
}

}  // namespace gancnmp
