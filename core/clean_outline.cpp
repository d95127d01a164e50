#include "clean_outline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "errors.hpp"

namespace gancnmp {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The trajectory is worked on at 200 equal arc-length steps (0.5% of its length): fine enough
// that a corner is placed within 0.25% of the length, coarse enough that a sloppy polyline's
// pixel steps are averaged out by the 3% chords.
constexpr int kFine = 200;
// The corner scale. A ReLU decoder's circle is a polygon of facets 5-10% of the loop long
// turning about 25 degrees each (median over real circles; up to 35), and the 3% chords either
// side of a point see at most one facet's kink plus a circle's own 11 degrees; a square's
// corner, rounded over a few timesteps, turns its whole 90 degrees between them, a hexagon's
// 60, a triangle's 120, a star's inner corners 72. 45 degrees lies between.
// A closed loop without corners is a low-order Fourier series: 5 harmonics keep an ellipse, a
// rounded square or an egg as the network drew it, and drop facet patterns (a 14-facet polygon
// is harmonics 13-15). A curved piece between corners is its chord plus a polynomial bulge of
// degree 6 at most that vanishes at its ends (fixed at the corners): an arc, a bulge, an S,
// not a facet pattern.
constexpr int kLoopHarmonics = 3;
constexpr int kPieceBulges = 5;
// Two straight pieces meet where their lines cross, unless the lines are within 15 degrees of
// parallel (a reversal: an arrow's barb drawn out and back) or cross farther than 10% of the
// length from the corner found; then half way between the corner's places on the two lines.
constexpr double kMinMeetDeg = 15;
constexpr double kMaxMeetReach = 0.1;
// A piece that runs 1.5 times its chord or more is no straight side, however close to a line
// it stays (a zigzag folded onto itself).
constexpr double kMaxStraightRun = 1.5;

Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
Point2 operator*(double s, Point2 a) { return {s * a.x, s * a.y}; }
double dot(Point2 a, Point2 b) { return a.x * b.x + a.y * b.y; }
double cross(Point2 a, Point2 b) { return a.x * b.y - a.y * b.x; }

void check_finite(const Polyline& line) {
  for (std::size_t i = 0; i < line.size(); ++i)
    if (!std::isfinite(line[i].x) || !std::isfinite(line[i].y))
      throw InputError("clean_outline: point " + std::to_string(i) + " of the trajectory is not a finite number");
}

// Fewer than three points, or no length, or no extent: nothing to clean.
bool degenerate(const Polyline& line) { return line.size() < 3 || !(extent(line) > 0) || !(path_length(line) > 0); }

// The trajectory at kFine equal arc-length steps; closed: without the repeat of the first.
struct Samples {
  Polyline p;
  bool closed = true;
  int n() const { return static_cast<int>(p.size()); }
  // Sample i (closed: any integer, taken around the loop).
  Point2 at(int i) const { return closed ? p[((i % n()) + n()) % n()] : p[std::clamp(i, 0, n() - 1)]; }
  // The sample index at arc fraction s, and back.
  double index_of(double s) const { return closed ? s * n() : s * (n() - 1); }
  double fraction_of(double i) const { return closed ? i / n() : i / (n() - 1); }
};

Samples sampled(const Polyline& line, bool closed) {
  Samples s;
  s.closed = closed;
  if (closed) {
    s.p = resample_closed(line, kFine + 1);
    s.p.pop_back();
  } else {
    s.p = resample_open(line, kFine);
  }
  return s;
}

int reach_samples() { return static_cast<int>(std::lround(kCleanCornerReach * kFine)); }

// The turn between the chords `k` samples before and after sample i, in degrees (unsigned, up
// to 180 for a reversal). Open: 0 within half of k of an end (too little either side to tell a
// corner from the end's own wobble).
double chord_turn_deg(const Samples& s, int i, int k) {
  if (!s.closed) {
    const int room = std::min({k, i, s.n() - 1 - i});
    if (room < (k + 1) / 2) return 0;
    k = room;
  }
  const Point2 before = s.at(i) - s.at(i - k), after = s.at(i + k) - s.at(i);
  if (!(dot(before, before) > 0 && dot(after, after) > 0)) return 0;
  return std::fabs(std::atan2(cross(before, after), dot(before, after))) * 180 / kPi;
}

// How much sharper sample i turns than the trajectory about it, at one scale: its turn between
// the chords `k` samples either side less the smaller of the same turns `away` samples before
// and after it. A corner turns where its sides do not; a faceted circle turns about as much at
// one facet as at the next, an ellipse's end about as much a little along as at its tip.
std::vector<double> excess_turns_deg(const Samples& s, int k, int away) {
  const int n = s.n();
  std::vector<double> turn(n), excess(n);
  for (int i = 0; i < n; ++i) turn[i] = chord_turn_deg(s, i, k);
  const auto around = [&](int j) { return s.closed ? turn[((j % n) + n) % n] : (j < 0 || j >= n ? 0.0 : turn[j]); };
  for (int i = 0; i < n; ++i) excess[i] = turn[i] - std::min(around(i - away), around(i + away));
  return excess;
}

// How much of a corner each sample is, in degrees: the larger of its excess turn at two scales,
// the short one less kShortScaleMargin. The short scale (3% chords, their sides 6% away) finds
// sharp corners close together (an arrow's barbs, a star's points) but sees a ReLU circle's
// facets at up to 50 degrees; the long one (5% chords, sides 9% away, inside a hexagon's side)
// sees a corner rounded over several timesteps, as the network rounds a square's, whole, and a
// circle's facets averaged out (at most 35-40 degrees on real circles).
constexpr int kLongReach = 10, kLongAway = 18;
constexpr double kShortScaleMargin = 15;
std::vector<double> corner_scores(const Samples& s) {
  const int k = reach_samples();
  std::vector<double> score = excess_turns_deg(s, k, 2 * k);
  const std::vector<double> long_scale = excess_turns_deg(s, kLongReach, kLongAway);
  for (std::size_t i = 0; i < score.size(); ++i) score[i] = std::max(score[i] - kShortScaleMargin, long_scale[i]);
  return score;
}

// Sample indices of the corners, increasing: the points scoring at least kCleanCornerDeg
// (corner_scores) that score the most within the reach either side, each placed where the
// short chords turn most within the reach (the long scale's peak can lie a few samples off
// when another corner is near); of a run of nearly equal turns there (a reversal turns 180
// degrees wherever the chords straddle its far end), the middle one.
std::vector<int> corner_indices(const Samples& s) {
  const int n = s.n(), k = reach_samples();
  const std::vector<double> score = corner_scores(s);
  std::vector<double> turn(n);
  for (int i = 0; i < n; ++i) turn[i] = chord_turn_deg(s, i, k);
  const auto wrap = [&](int j) { return ((j % n) + n) % n; };
  const auto inside = [&](int j) { return s.closed || (j >= 0 && j < n); };
  std::vector<int> corners;
  for (int i = 0; i < n; ++i) {
    if (score[i] < kCleanCornerDeg) continue;
    bool peak = true;
    for (int d = 1; d <= k && peak; ++d)
      for (const int j : {i - d, i + d})
        if (inside(j) && (score[wrap(j)] > score[i] || (score[wrap(j)] == score[i] && j < i))) peak = false;
    if (!peak) continue;
    int sharpest = i;
    for (int j = i - k; j <= i + k; ++j)
      if (inside(j) && turn[wrap(j)] > turn[wrap(sharpest)]) sharpest = j;
    const double top = turn[wrap(sharpest)] - 0.5;  // nearly equal: within half a degree
    int lo = sharpest, hi = sharpest;
    while (sharpest - lo < k && inside(lo - 1) && turn[wrap(lo - 1)] >= top) --lo;
    while (hi - sharpest < k && inside(hi + 1) && turn[wrap(hi + 1)] >= top) ++hi;
    corners.push_back(wrap((lo + hi) / 2));
  }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  return corners;
}

// A least-squares (orthogonal) line through samples a..b, and their largest distance from it.
struct Line {
  Point2 centre, along;
  double worst = 0;
  Point2 projected(Point2 p) const { return centre + dot(p - centre, along) * along; }
};

Line fit_line(const Samples& s, int a, int b) {
  const double count = b - a + 1;
  Line l;
  for (int i = a; i <= b; ++i) l.centre = l.centre + (1 / count) * s.at(i);
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = a; i <= b; ++i) {
    const Point2 d = s.at(i) - l.centre;
    sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  l.along = {std::cos(angle), std::sin(angle)};
  for (int i = a; i <= b; ++i) l.worst = std::max(l.worst, std::fabs(cross(s.at(i) - l.centre, l.along)));
  return l;
}

// One piece of the trajectory between two boundaries (corners, or an open trajectory's ends),
// samples a..b (closed: b may run past the end, around the loop).
struct Piece {
  int a = 0, b = 0;
  bool straight = false;
  Line line;
  std::vector<Point2> bulges;  // curved: the coefficients of its bulges over its chord
};

// Whether the piece is straight, judged on its samples beyond the reach of a corner at either
// end (a corner rounded by a few timesteps is the corner's, not a bow of the side).
Piece judged_piece(const Samples& s, int a, int b, bool corner_at_a, bool corner_at_b, double length) {
  Piece piece;
  piece.a = a, piece.b = b;
  const int k = reach_samples();
  int trim_a = corner_at_a ? k : 0, trim_b = corner_at_b ? k : 0;
  while (b - a - trim_a - trim_b < 2 && (trim_a > 0 || trim_b > 0)) trim_a = std::max(0, trim_a - 1), trim_b = std::max(0, trim_b - 1);
  piece.line = fit_line(s, a + trim_a, b - trim_b);
  const double chord = distance(s.at(a), s.at(b));
  const double run = length * (b - a) / (s.closed ? s.n() : s.n() - 1);
  piece.straight = chord > 1e-9 * length && piece.line.worst <= kCleanStraightness * chord && run < kMaxStraightRun * chord;
  return piece;
}

// Where a corner goes (`at`: its sample) between the piece before it and the piece after.
Point2 corner_vertex(Point2 at, const Piece& before, const Piece& after, double length) {
  if (before.straight && after.straight) {
    const double sine = cross(before.line.along, after.line.along);
    if (std::fabs(sine) >= std::sin(kMinMeetDeg * kPi / 180)) {
      // before.centre + t * before.along on after's line
      const double t = cross(after.line.centre - before.line.centre, after.line.along) / sine;
      const Point2 meet = before.line.centre + t * before.line.along;
      if (distance(meet, at) <= kMaxMeetReach * length) return meet;
    }
    return 0.5 * (before.line.projected(at) + after.line.projected(at));
  }
  if (before.straight) return before.line.projected(at);
  if (after.straight) return after.line.projected(at);
  return at;
}

// Solves the small symmetric system g x = r (Gaussian elimination with partial pivoting); a
// pivot that vanishes leaves its unknown 0 (a harmonic the samples cannot tell).
std::vector<Point2> solve(std::vector<std::vector<double>> g, std::vector<Point2> r) {
  const int h = static_cast<int>(r.size());
  for (int c = 0; c < h; ++c) {
    int pivot = c;
    for (int i = c + 1; i < h; ++i)
      if (std::fabs(g[i][c]) > std::fabs(g[pivot][c])) pivot = i;
    std::swap(g[c], g[pivot]), std::swap(r[c], r[pivot]);
    if (!(std::fabs(g[c][c]) > 1e-12)) continue;
    for (int i = c + 1; i < h; ++i) {
      const double f = g[i][c] / g[c][c];
      for (int j = c; j < h; ++j) g[i][j] -= f * g[c][j];
      r[i] = r[i] - f * r[c];
    }
  }
  std::vector<Point2> x(h);
  for (int c = h - 1; c >= 0; --c) {
    if (!(std::fabs(g[c][c]) > 1e-12)) continue;
    Point2 v = r[c];
    for (int j = c + 1; j < h; ++j) v = v - g[c][j] * x[j];
    x[c] = (1 / g[c][c]) * v;
  }
  return x;
}

// The shape functions of a curved piece over its chord, at u in [0, 1]: u (1 - u) times the
// Legendre polynomials in 2u - 1 (0 at both ends, so its ends stay at the corners).
double bulge(int j, double u) {
  const double x = 2 * u - 1;
  double p0 = 1, p1 = x;
  if (j == 0) return u * (1 - u);
  for (int m = 1; m < j; ++m) {
    const double p2 = ((2 * m + 1) * x * p1 - m * p0) / (m + 1);
    p0 = p1, p1 = p2;
  }
  return u * (1 - u) * p1;
}

// A curved piece's bulges: its samples less the chord from `from` to `to`, fitted by least
// squares.
void fit_bulges(const Samples& s, Point2 from, Point2 to, Piece& piece) {
  const int inner = piece.b - piece.a - 1;
  const int h = std::min(kPieceBulges, inner / 2);
  std::vector<std::vector<double>> g(h, std::vector<double>(h, 0.0));
  std::vector<Point2> r(h);
  for (int i = piece.a + 1; i < piece.b; ++i) {
    const double u = static_cast<double>(i - piece.a) / (piece.b - piece.a);
    const Point2 off = s.at(i) - (from + u * (to - from));
    for (int p = 0; p < h; ++p) {
      const double bp = bulge(p, u);
      r[p] = r[p] + bp * off;
      for (int q = 0; q < h; ++q) g[p][q] += bp * bulge(q, u);
    }
  }
  piece.bulges = solve(std::move(g), std::move(r));
}

Point2 piece_point(const Piece& piece, Point2 from, Point2 to, double u) {
  if (u <= 0) return from;
  if (u >= 1) return to;
  Point2 p = from + u * (to - from);
  if (!piece.straight)
    for (std::size_t j = 0; j < piece.bulges.size(); ++j) p = p + bulge(static_cast<int>(j), u) * piece.bulges[j];
  return p;
}

// A closed loop without corners: its low-order Fourier series over the arc fraction.
struct Loop {
  Point2 mean;
  std::vector<Point2> cosines, sines;
  Point2 at(double s) const {
    Point2 p = mean;
    for (std::size_t h = 0; h < cosines.size(); ++h) {
      const double w = 2 * kPi * (h + 1) * s;
      p = p + std::cos(w) * cosines[h] + std::sin(w) * sines[h];
    }
    return p;
  }
};

Loop fit_loop(const Samples& s) {
  const int n = s.n();
  Loop loop;
  for (int i = 0; i < n; ++i) loop.mean = loop.mean + (1.0 / n) * s.p[i];
  for (int h = 1; h <= kLoopHarmonics; ++h) {
    Point2 c, sn;  // equal steps around the loop: the harmonics are orthogonal
    for (int i = 0; i < n; ++i) {
      const double w = 2 * kPi * h * i / n;
      c = c + (2.0 / n * std::cos(w)) * s.p[i];
      sn = sn + (2.0 / n * std::sin(w)) * s.p[i];
    }
    loop.cosines.push_back(c), loop.sines.push_back(sn);
  }
  return loop;
}

// The arc fraction of each point of `line` along it (closed: of the loop back to its first).
std::vector<double> arc_fractions(const Polyline& line, bool closed) {
  std::vector<double> f(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) f[i] = f[i - 1] + distance(line[i - 1], line[i]);
  const double total = f.back() + (closed ? distance(line.back(), line.front()) : 0.0);
  for (double& v : f) v /= total;
  return f;
}

// The cleaned trajectory as a function of the arc fraction.
class Cleaned {
 public:
  Cleaned(const Samples& s, double length) : s_(s), corners_(corner_indices(s)) {
    if (s.closed && corners_.empty()) {
      loop_ = fit_loop(s);
      return;
    }
    // Boundaries: the corners; an open trajectory's ends too. A closed loop's last piece runs
    // from its last corner around to its first, one loop on.
    bounds_ = corners_;
    if (!s.closed) {
      bounds_.insert(bounds_.begin(), 0);
      bounds_.push_back(s.n() - 1);
    } else {
      bounds_.push_back(corners_.front() + s.n());
    }
    const auto is_corner = [&](std::size_t b) { return s.closed || (b > 0 && b + 1 < bounds_.size()); };
    for (std::size_t j = 0; j + 1 < bounds_.size(); ++j)
      pieces_.push_back(judged_piece(s, bounds_[j], bounds_[j + 1], is_corner(j), is_corner(j + 1), length));
    // Vertices at the boundaries (closed: vertex j is corner j, and the last bound repeats the first).
    const std::size_t m = pieces_.size();
    for (std::size_t j = 0; j < bounds_.size(); ++j) {
      const Point2 at = s.at(bounds_[j]);
      if (s.closed) {
        const Piece& before = pieces_[(j + m - 1) % m];
        vertices_.push_back(corner_vertex(at, before, pieces_[j % m], length));
      } else if (j == 0 || j + 1 == bounds_.size()) {
        const Piece& end = pieces_[j == 0 ? 0 : m - 1];
        vertices_.push_back(end.straight ? end.line.projected(at) : at);
      } else {
        vertices_.push_back(corner_vertex(at, pieces_[j - 1], pieces_[j], length));
      }
    }
    for (std::size_t j = 0; j < m; ++j)
      if (!pieces_[j].straight) fit_bulges(s, vertices_[j], vertices_[j + 1], pieces_[j]);
  }

  const std::vector<int>& corners() const { return corners_; }

  Point2 at(double fraction) const {
    if (pieces_.empty()) return loop_.at(fraction);
    double x = s_.index_of(fraction);
    if (s_.closed && x < bounds_.front()) x += s_.n();
    std::size_t j = 0;
    while (j + 1 < pieces_.size() && x >= bounds_[j + 1]) ++j;
    const double u = std::clamp((x - bounds_[j]) / (bounds_[j + 1] - bounds_[j]), 0.0, 1.0);
    return piece_point(pieces_[j], vertices_[j], vertices_[j + 1], u);
  }

 private:
  const Samples& s_;
  std::vector<int> corners_, bounds_;
  std::vector<Piece> pieces_;
  Polyline vertices_;
  Loop loop_;
};

}  // namespace

std::vector<double> trajectory_corners(const Polyline& line, bool closed) {
  check_finite(line);
  if (degenerate(line)) return {};
  const Samples s = sampled(line, closed);
  std::vector<double> fractions;
  for (const int i : corner_indices(s)) fractions.push_back(s.fraction_of(i));
  return fractions;
}

Polyline clean_outline(const Polyline& line, bool closed) {
  check_finite(line);
  if (degenerate(line)) return line;
  const Samples s = sampled(line, closed);
  const double length = path_length(line) + (closed ? distance(line.back(), line.front()) : 0.0);
  const Cleaned cleaned(s, length);

  // Each point at its own arc fraction, but the point nearest each corner on the corner, so
  // that the corner is drawn, not cut (an open trajectory's ends and a closed loop's repeat of
  // its first point stay ends and repeat).
  std::vector<double> at = arc_fractions(line, closed);
  const bool repeats_first = closed && distance(line.front(), line.back()) <= 1e-12 * extent(line);
  const std::size_t first = closed ? 0 : 1, last = line.size() - (closed && !repeats_first ? 0 : 1);
  std::vector<bool> moved(line.size(), false);
  for (const int c : cleaned.corners()) {
    const double corner = s.fraction_of(c);
    std::size_t nearest = line.size();
    double best = INFINITY;
    for (std::size_t i = first; i < last; ++i) {
      double d = std::fabs(at[i] - corner);
      if (closed) d = std::min(d, 1 - d);
      if (!moved[i] && d < best) best = d, nearest = i;
    }
    if (nearest < line.size()) at[nearest] = corner, moved[nearest] = true;
  }
  Polyline out(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) out[i] = cleaned.at(at[i]);
  if (repeats_first) out.back() = out.front();
  return out;
}

}  // namespace gancnmp
