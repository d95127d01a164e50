#include "canonical.hpp"

#include <algorithm>
#include <cmath>

#include "vectorised.hpp"

namespace gancnmp {

Point2 to_model(const Frame& f, Point2 p) {
  const double dx = p.x - f.cx, dy = f.y_sign * (p.y - f.cy), c = std::cos(f.turn), s = std::sin(f.turn);
  return {(c * dx + s * dy) / (2 * f.hx), (-s * dx + c * dy) / (2 * f.hy)};
}
Point2 from_model(const Frame& f, Point2 p) {
  const double u = 2 * f.hx * p.x, v = 2 * f.hy * p.y, c = std::cos(f.turn), s = std::sin(f.turn);
  return {f.cx + c * u - s * v, f.cy + f.y_sign * (s * u + c * v)};
}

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

namespace {
// How far the cut ends of r (before i, after j) reach out of the box of the loop kept (r[i..j]),
// of that box's larger side.
double tail_reach(const Polyline& r, int i, int j) {
  double x0 = r[i].x, x1 = x0, y0 = r[i].y, y1 = y0;
  for (int k = i; k <= j; ++k) x0 = std::min(x0, r[k].x), x1 = std::max(x1, r[k].x), y0 = std::min(y0, r[k].y), y1 = std::max(y1, r[k].y);
  double reach = 0;
  for (int k = 0; k < static_cast<int>(r.size()); ++k) {
    if (k == i) k = j + 1;
    if (k >= static_cast<int>(r.size())) break;
    const double dx = std::max({x0 - r[k].x, r[k].x - x1, 0.0}), dy = std::max({y0 - r[k].y, r[k].y - y1, 0.0});
    reach = std::max(reach, std::sqrt(dx * dx + dy * dy));
  }
  const double side = std::max(x1 - x0, y1 - y0);
  return side > 0 ? reach / side : 0;
}

// Whether every cut point of r (before i, after j: every second one) lies within `reach` of a
// point of the loop kept (r[i..j]): the pen went on round the outline it had drawn.
bool retraced(const Polyline& r, int i, int j, double reach) {
  const int n = static_cast<int>(r.size());
  for (int k = 0; k < n; k += 2) {
    if (k >= i && k <= j) continue;
    bool near = false;
    for (int m = i; m <= j && !near; ++m) near = distance(r[k], r[m]) <= reach;
    if (!near) return false;
  }
  return true;
}
}  // namespace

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
  // A small price for every point cut, so that a closed stroke is left whole: for m points
  // cut, price_of[m] (the same numbers from a table: a division for each pair tried was about
  // a sixth of this function's time).
  double price_of[n];
  for (int m = 0; m < n; ++m) price_of[m] = 0.02 * size * m / n;
  for (int i = 0; i < n / 5 && price_of[i] < best; ++i)  // (no pair of a later i costs less)
    for (int j = n - 1; j >= 7 * n / 10; --j) {
      const double price = price_of[i + (n - 1 - j)];
      if (price >= best) break;  // the price only grows as j goes down
      const double dx = r[i].x - r[j].x, dy = r[i].y - r[j].y, room = best - price;
      if (dx * dx + dy * dy < room * room) best = std::sqrt(dx * dx + dy * dy) + price, best_i = i, best_j = j;
    }
  // Overshoot and hooks are short: a stroke that crosses itself far from its ends (a star
  // drawn as a pentagram, a pigtail, a delete mark) is left whole, so that it stays what it is
  // (a closed star; an open scribble). Real shapes' overshoot is up to 15% of the stroke.
  const double cut = static_cast<double>(best_i + (n - 1 - best_j)) / n;
  const bool short_enough = cut <= kMaxOvershoot || (cut <= kMaxRetrace && retraced(r, best_i, best_j, kRetraceReach * size));
  if ((best_i > 0 || best_j < n - 1) && short_enough && distance(r[best_i], r[best_j]) < 0.15 * size &&
      distance(r[best_i], r[best_j]) < end_gap && tail_reach(r, best_i, best_j) <= kMaxTailReach)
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

// A cheap stand-in for the clockwise angle from straight up of n points: monotonic in it, in
// [0, 4), one unit per quadrant, and a half turn is exactly 2 (no atan2 in the hot loop). In
// quadrant q (from the top, clockwise) it is q plus the quadrant's quotient; 0 at the centre
// itself. Without a branch, the quadrant chosen by selects (the loop vectorises,
// vectorised.hpp; the arrays never overlap). The rays' pseudo-angles and the points' come from
// this one function, so a point on a ray has the ray's.
GANCNMP_VECTORISED void pseudo_angles(const Point2* __restrict p, std::size_t n, double* __restrict angle) {
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p[i].x, y = p[i].y;
    const bool q1 = (x >= 0) & (y > 0), q2 = (x > 0) & (y <= 0), q3 = (x <= 0) & (y < 0), q4 = (x < 0) & (y >= 0);
    const double sum = x + y, diff = x - y, neg_sum = -x - y, neg_diff = y - x;  // (all, then chosen)
    const double num = q1 ? x : q2 ? -y : q3 ? -x : y;
    const double den = q1 ? sum : q2 ? diff : q3 ? neg_sum : neg_diff;
    const double v = num / den, shifted = (q2 ? 1.0 : q3 ? 2.0 : 3.0) + v;
    const double a = q1 ? v : shifted;
    angle[i] = (q1 | q2 | q3 | q4) ? a : 0.0;  // (0: the centre itself)
  }
}

// Rays::count for n pseudo-angles: the bucket of v (buckets of 1 / scale over [0, 4): at most one
// ray each), the rays below it, and that bucket's ray when it is below v too (pseudo ends with
// +infinity). Without a branch, as pseudo_angles.
GANCNMP_VECTORISED void ray_counts(const double* __restrict angle, std::size_t n, double eps,
                                   const int* __restrict below, const double* __restrict pseudo, int buckets,
                                   double scale, int* __restrict F, int* __restrict G) {
  const double top = buckets;
  for (std::size_t i = 0; i < n; ++i) {
    const double lo = angle[i] - eps, hi = angle[i] + eps;
    const double xl = lo * scale, xh = hi * scale;
    // (past the top: the top bucket; below 0 or NaN: bucket 0)
    const int bl = static_cast<int>(xl >= 0 ? (xl < top ? xl : top) : 0.0);
    const int bh = static_cast<int>(xh >= 0 ? (xh < top ? xh : top) : 0.0);
    const int kl = below[bl], kh = below[bh];
    F[i] = kl + (pseudo[kl] < lo);
    G[i] = kh + (pseudo[kh] <= hi);
  }
}

// The M - 1 rays' directions and pseudo-angles, computed once per M (per thread). The pose
// search alternates between two M (its coarse and fine loops): a few are kept, not one.
// `below[b]` counts the rays whose pseudo-angle is below b / scale: the buckets (`buckets` of
// them over the pseudo-angles' [0, 4), 1 / scale wide) are narrower
// than the rays' spacing, so at most one ray lies in a bucket, and the rays below any angle
// are the bucket's count plus that one ray when it is below too (pseudo ends with +infinity).
struct Rays {
  int M = 0, buckets = 0;
  double scale = 0;  // buckets / 4, a power of 2
  Polyline direction;
  std::vector<double> pseudo;
  std::vector<int> below;
  // For each of n pseudo-angles a: F, how many rays lie below a - eps, and G, how many at or
  // below a + eps: exactly what walking the sorted pseudo-angles would count. (v * scale is
  // exact: a power of 2.)
  void count(const double* angle, std::size_t n, double eps, int* F, int* G) const {
    ray_counts(angle, n, eps, below.data(), pseudo.data(), buckets, scale, F, G);
  }
};
const Rays& rays_for(int M) {
  static thread_local Rays kept[4];
  static thread_local int next = 0;
  for (const Rays& r : kept)
    if (r.M == M) return r;
  Rays& r = kept[next];
  next = (next + 1) % 4;
  const int n = M - 1;
  r.M = M;
  r.direction.resize(n);
  r.pseudo.resize(n + 1);
  for (int j = 0; j < n; ++j) r.direction[j] = {std::sin(j * kTwoPi / n), std::cos(j * kTwoPi / n)};
  pseudo_angles(r.direction.data(), n, r.pseudo.data());
  r.pseudo[n] = INFINITY;
  // Rays are pi / n apart or more in pseudo-angle (it grows at least half as fast as the
  // angle); buckets of 4 / (2 n) or less are narrower. Checked, not assumed: doubled until no
  // bucket holds two rays.
  r.buckets = 8;
  while (r.buckets < 2 * n) r.buckets *= 2;
  for (;; r.buckets *= 2) {
    r.scale = r.buckets / 4.0;
    r.below.assign(r.buckets + 1, 0);
    bool one_each = true;
    for (int b = 0, k = 0; b <= r.buckets; ++b) {
      while (k < n && r.pseudo[k] < static_cast<double>(b) / r.scale) ++k;
      r.below[b] = k;
      one_each = one_each && (b == 0 || k - r.below[b - 1] <= 1);
    }
    if (one_each) return r;
  }
}

Polyline resample_by_angle(const Polyline& loop, int M, double* start_time) {
  const std::size_t K = loop.size();
  if (start_time) *start_time = clock_angle(loop[0]) / kTwoPi;
  // For every ray, the FARTHEST point where the loop crosses it: the outline. Strokes inside
  // the shape (facets of a gem, a hook) and loops that double back are ignored. Each segment
  // is visited once and only tried against the rays it spans.
  const int rays = M - 1;
  const Rays& R = rays_for(M);
  // Working arrays kept per thread (the pose search resamples some 50 loops a stroke, and
  // allocating these was a good part of it); each is written in full before it is read.
  static thread_local std::vector<double> best_r2, angle;
  static thread_local std::vector<int> F, G;
  best_r2.assign(rays, -1.0);  // squared radius of the farthest crossing so far
  Polyline out(M);
  // For each point: F = the first ray at or after its pseudo-angle, G = one past the last ray
  // at or before it (counted by bucket: walking from the previous point's was a branch per
  // step that the processor could not foresee).
  angle.resize(K);
  F.resize(K), G.resize(K);
  pseudo_angles(loop.data(), K, angle.data());
  R.count(angle.data(), K, 1e-12, F.data(), G.data());
  for (std::size_t i = 0; i + 1 < K; ++i) {
    const Point2 a = loop[i], b = loop[i + 1];
    double span = angle[i + 1] - angle[i];
    if (span > 2) span -= 4;
    if (span < -2) span += 4;  // the short way round
    // The rays from the clockwise-first end (lo) to the other (hi), wrapping past the top.
    const std::size_t lo = span >= 0 ? i : i + 1, hi = span >= 0 ? i + 1 : i;
    const bool wraps = angle[hi] < angle[lo];
    const long first = F[lo], last = (wraps ? rays : 0) + G[hi] - 1;
    for (long k = first; k <= last; ++k) {
      // k < 2 * rays (first >= 0, last < rays + G[hi] <= 2 * rays): k % rays without a division
      const int ray = static_cast<int>(k < rays ? k : k - rays);
      const Point2 hit = ray_hit(a, b, R.direction[ray]);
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
      out[j] = {r * R.direction[j].x, r * R.direction[j].y};
    }
  out[M - 1] = out[0];
  return out;
}


namespace {
constexpr double kDegree = 3.14159265358979323846 / 180;

struct Box {
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  void add(double x, double y) {
    min_x = std::min(min_x, x), max_x = std::max(max_x, x);
    min_y = std::min(min_y, y), max_y = std::max(max_y, y);
  }
};

// p (user coordinates) -> y up, relative to `centre`.
Polyline y_up_about(const Polyline& line, Point2 centre, double y_sign) {
  Polyline out(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) out[i] = {line[i].x - centre.x, y_sign * (line[i].y - centre.y)};
  return out;
}

// The frame whose centre is `centre` + the turned point b (y up), with the given half sizes.
Frame turned_frame(Point2 centre, double y_sign, double turn, Point2 b, double hx, double hy) {
  const double c = std::cos(turn), s = std::sin(turn);
  Frame f;
  f.cx = centre.x + c * b.x - s * b.y;
  f.cy = centre.y + y_sign * (s * b.x + c * b.y);
  f.hx = hx, f.hy = hy, f.y_sign = y_sign, f.turn = turn;
  return f;
}

// Points kept y up relative to `centre` (as the framers keep a stroke) in a model frame.
Polyline in_frame(const Polyline& relative, Point2 centre, double y_sign, const Frame& frame) {
  Polyline out(relative.size());
  for (std::size_t i = 0; i < relative.size(); ++i)
    out[i] = to_model(frame, {centre.x + relative[i].x, centre.y + y_sign * relative[i].y});
  return out;
}
}  // namespace

ClosedFramer::ClosedFramer(const Polyline& line, bool y_down) {
  y_sign_ = y_down ? -1 : 1;
  const Polyline trimmed = trim_overshoot(line);
  const double size = extent(trimmed);
  closure_gap_ = size > 0 ? distance(trimmed.front(), trimmed.back()) / size : 0;
  const Polyline loop = resample_closed(trimmed, 240);  // loop[0] is the user's first point
  const Frame box = bounding_frame(loop, y_down);
  centre_ = {box.cx, box.cy};
  loop_ = y_up_about(loop, centre_, y_sign_);
  // Clockwise (y up) means negative signed area; reversing keeps the user's start first.
  reversed_ = signed_area(loop_) > 0;
  if (reversed_) std::reverse(loop_.begin(), loop_.end());
  coarse_.reserve(loop_.size() / 4 + 2);
  for (std::size_t i = 0; i < loop_.size(); i += 4) coarse_.push_back(loop_[i]);
  coarse_.push_back(loop_.back());
}

CanonicalLoop ClosedFramer::at(double turn_deg, int M, bool coarse) const {
  const double turn = turn_deg * kDegree, c = std::cos(turn), s = std::sin(turn);
  const Polyline& loop = coarse ? coarse_ : loop_;
  static thread_local Polyline turned;  // (written in full below; kept, as resample_by_angle's arrays)
  turned.resize(loop.size());
  Box box;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    turned[i] = {c * loop[i].x + s * loop[i].y, -s * loop[i].x + c * loop[i].y};
    box.add(turned[i].x, turned[i].y);
  }
  const double w = box.max_x - box.min_x, h = box.max_y - box.min_y, big = std::max(w, h);
  const Point2 b{0.5 * (box.min_x + box.max_x), 0.5 * (box.min_y + box.max_y)};
  // A line has one side near zero: pad it so that the mapping stays finite.
  const double hx = 0.5 * std::max(w, kMinAspect * big), hy = 0.5 * std::max(h, kMinAspect * big);
  CanonicalLoop out;
  out.frame = turned_frame(centre_, y_sign_, turn, b, hx, hy);
  out.aspect = big > 0 ? std::min(w, h) / big : 0;
  out.closure_gap = closure_gap_;
  out.reversed = reversed_;
  for (Point2& p : turned) p = {(p.x - b.x) / (2 * hx), (p.y - b.y) / (2 * hy)};
  out.points = resample_by_angle(turned, M, &out.user_start);
  return out;
}

Polyline ClosedFramer::points_in(const Frame& frame) const { return in_frame(loop_, centre_, y_sign_, frame); }

Polyline OpenFramer::points_in(const Frame& frame) const { return in_frame(path_, centre_, y_sign_, frame); }

OpenFramer::OpenFramer(const Polyline& line, bool y_down) {
  y_sign_ = y_down ? -1 : 1;
  const double size = extent(line);
  closure_gap_ = size > 0 ? distance(line.front(), line.back()) / size : 0;
  const Polyline path = resample_open(line, 200);
  Point2 mean{0, 0};
  for (const Point2& p : path) mean.x += p.x / path.size(), mean.y += p.y / path.size();
  centre_ = mean;
  path_ = y_up_about(path, centre_, y_sign_);
  // The main axis: the direction of largest spread, pointed from the start towards the end.
  Spread spread;
  for (const Point2& p : path_) spread.add(p);
  axis_deg_ = spread.main_axis_towards({path_.back().x - path_.front().x, path_.back().y - path_.front().y}) / kDegree;
}

CanonicalLoop OpenFramer::at(double turn_deg, int M) const {
  const double turn = turn_deg * kDegree, c = std::cos(turn), s = std::sin(turn);
  Polyline turned(path_.size());
  Box box;
  double mean_y = 0;
  for (std::size_t i = 0; i < path_.size(); ++i) {
    turned[i] = {c * path_[i].x + s * path_[i].y, -s * path_[i].x + c * path_[i].y};
    box.add(turned[i].x, turned[i].y);
    mean_y += turned[i].y / path_.size();
  }
  // Uniform scale: an arrow's head keeps its proportions and a line stays a line.
  const double length = std::max(box.max_x - box.min_x, 1e-12 * std::max(1.0, box.max_y - box.min_y));
  const Point2 b{0.5 * (box.min_x + box.max_x), mean_y};
  for (Point2& p : turned) p = {(p.x - b.x) / length, (p.y - b.y) / length};

  // The envelopes at H positions u_k = -0.5 + k / (H - 1): the first H timesteps are the upper
  // envelope from the tail (u = -0.5) to the head, the rest the lower one back to the tail.
  const int H = M / 2;
  std::vector<double> upper(H, -INFINITY), lower(H, INFINITY);
  for (std::size_t i = 0; i + 1 < turned.size(); ++i) {
    const Point2 a = turned[i], q = turned[i + 1];
    const double lo = std::min(a.x, q.x), hi = std::max(a.x, q.x);
    const int k0 = std::max(0, static_cast<int>(std::ceil((lo + 0.5) * (H - 1) - 1e-9)));
    const int k1 = std::min(H - 1, static_cast<int>(std::floor((hi + 0.5) * (H - 1) + 1e-9)));
    for (int k = k0; k <= k1; ++k) {
      const double u = -0.5 + static_cast<double>(k) / (H - 1);
      const double w = hi > lo ? std::clamp((u - a.x) / (q.x - a.x), 0.0, 1.0) : 0.5;
      const double v = a.y + w * (q.y - a.y);
      upper[k] = std::max(upper[k], v), lower[k] = std::min(lower[k], v);
    }
  }
  // Positions no segment reached (rounding at the very ends): the nearest one that was.
  for (int k = 0; k < H; ++k)
    if (!std::isfinite(upper[k]))
      for (int d = 1; d < H; ++d) {
        const int n = k - d >= 0 && std::isfinite(upper[k - d]) ? k - d : k + d < H && std::isfinite(upper[k + d]) ? k + d : -1;
        if (n >= 0) {
          upper[k] = upper[n], lower[k] = lower[n];
          break;
        }
      }
  CanonicalLoop out;
  out.points.resize(M);
  for (int j = 0; j < M - 1; ++j) {
    const bool up = j < H;
    const int k = up ? j : (M - 2) - j;
    out.points[j] = {-0.5 + static_cast<double>(k) / (H - 1), up ? upper[k] : lower[k]};
  }
  out.points[M - 1] = out.points[0];
  out.frame = turned_frame(centre_, y_sign_, turn, b, 0.5 * length, 0.5 * length);
  out.closure_gap = closure_gap_;
  out.aspect = (box.max_y - box.min_y) / length;
  return out;
}

CanonicalLoop canonicalise_closed(const Polyline& line, int M, bool y_down, double turn_deg) {
  return ClosedFramer(line, y_down).at(turn_deg, M);
}

}  // namespace gancnmp
