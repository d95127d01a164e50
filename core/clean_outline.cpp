#include "clean_outline.hpp"

#include <algorithm>
#include <cmath>


namespace gancnmp {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The trajectory is worked on at 200 equal arc-length steps (0.5% of its length): fine enough
// that a corner is placed within 0.25% of the length, coarse enough that a sloppy polyline's
// pixel steps are averaged out by the 3% chords. Everything is held in arrays of this size (the
// page's WASM module has a size budget, and vectors' code is most of a small file's).
constexpr int kFine = 200;
// The corner scales: see corner_scores.
// A closed loop without corners is a low-order Fourier series: 3 harmonics keep an ellipse or
// an egg as the network drew it and drop facet patterns (a 14-facet polygon is harmonics
// 13-15); 4 and 5 kept the network's rounded-square wobble on real circles (sharpest step 5.1
// and 4.9 -> 5.1 and 7.0 degrees; docs/RESULTS.md). A curved piece between corners is its chord plus a polynomial bulge of
// degree 6 at most that vanishes at its ends (fixed at the corners): an arc, a bulge, an S,
// not a facet pattern.
constexpr int kLoopHarmonics = 3;
constexpr int kPieceBulges = 5;
// Two straight pieces meet where their lines cross, unless the lines are within 15 degrees of
// parallel (kMinMeetSine: a reversal, an arrow's barb drawn out and back) or cross farther than
// 10% of the length from the corner found; then half way between the corner's places on the
// two lines.
constexpr double kMaxMeetReach = 0.1;

Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
Point2 operator*(double s, Point2 a) { return {s * a.x, s * a.y}; }
double dot(Point2 a, Point2 b) { return a.x * b.x + a.y * b.y; }
double cross(Point2 a, Point2 b) { return a.x * b.y - a.y * b.x; }

// Fewer than three points, no length, or a point that is not finite (its length is not):
// nothing to clean.
bool degenerate(const Polyline& line) {
  const double length = path_length(line);
  return line.size() < 3 || !(length > 0 && length < INFINITY);
}

constexpr int reach_samples() { return static_cast<int>(kCleanCornerReach * kFine + 0.5); }

// The trajectory at kFine equal arc-length steps; closed: without the repeat of the first.
struct Samples {
  // The samples from index -n to 2n: around the loop again either side (closed), the end
  // repeated (open), so that taking one is one load (the page's module has a size budget).
  Point2 padded[3 * kFine];
  bool closed = true;
  static constexpr int n = kFine;
  int wrap(int i) const { return ((i % n) + n) % n; }
  bool inside(int i) const { return closed || (i >= 0 && i < n); }
  // Sample i, -n <= i < 2n (closed: taken around the loop; open: the nearest end beyond it).
  Point2 at(int i) const { return padded[i + n]; }
  // The sample index at arc fraction s, and back.
  double index_of(double s) const { return closed ? s * n : s * (n - 1); }
  double fraction_of(double i) const { return closed ? i / n : i / (n - 1); }

  Samples(const Polyline& line, bool is_closed) : closed(is_closed) {
    const Polyline q = closed ? resample_closed(line, kFine + 1) : resample_open(line, kFine);
    for (int i = -n; i < 2 * n; ++i) padded[i + n] = q[closed ? wrap(i) : std::clamp(i, 0, n - 1)];
  }
};

// The turn between the chords `k` samples before and after sample i, in degrees (unsigned, up
// to 180 for a reversal). Open: 0 within half of k of an end (too little either side to tell a
// corner from the end's own wobble).
double chord_turn_deg(const Samples& s, int i, int k) {
  if (!s.closed && std::min(i, s.n - 1 - i) < (k + 1) / 2) return 0;
  const Point2 before = s.at(i) - s.at(i - k), after = s.at(i + k) - s.at(i);  // (none: atan2 gives 0)
  return std::fabs(std::atan2(cross(before, after), dot(before, after))) * 180 / kPi;
}

// How much sharper each sample turns than the trajectory about it, at one scale: its turn
// between the chords `k` samples either side less the smaller of the same turns `away` samples
// before and after it. A corner turns where its sides do not; a faceted circle turns about as
// much at one facet as at the next, an ellipse's end about as much a little along as at its tip.
void excess_turns_deg(const Samples& s, int k, int away, double excess[kFine]) {
  double turn[kFine];
  for (int i = 0; i < s.n; ++i) turn[i] = chord_turn_deg(s, i, k);
  for (int i = 0; i < s.n; ++i) {
    const double before = s.inside(i - away) ? turn[s.wrap(i - away)] : 0.0;
    const double after = s.inside(i + away) ? turn[s.wrap(i + away)] : 0.0;
    excess[i] = turn[i] - std::min(before, after);
  }
}

// How much of a corner each sample is, in degrees: its excess turn between chords 5% of the
// length either side, their sides 9% away (inside a hexagon's side, an arrow's barb). It sees a
// corner rounded over several timesteps, as the network rounds a square's, whole (about 90; a
// triangle's 120, a star's inner corners 72), and a ReLU circle's facets (5-10% of the loop
// long, about 25 degrees each) averaged out: at most 35-40 on real circles. kCleanCornerDeg
// (45) lies between. (With 3% chords, their sides 6% away, as well, less 15 degrees, nothing
// measured changed: see docs/RESULTS.md.)
constexpr int kLongReach = 10, kLongAway = 18;
void corner_scores(const Samples& s, double score[kFine]) { excess_turns_deg(s, kLongReach, kLongAway, score); }

// The corners' sample indices, increasing. Peaks are more than the reach apart, so there are
// never more than this many.
constexpr int kMaxCorners = kFine / 6 + 2;
struct Corners {
  int at[kMaxCorners];
  int count = 0;
};

// The corners: the points scoring at least kCleanCornerDeg (corner_scores) that score the most
// within the reach either side, each placed where the short chords turn most within the reach
// (the long scale's peak can lie a few samples off when another corner is near); of a run of
// nearly equal turns there (a reversal turns 180 degrees wherever the chords straddle its far
// end), the middle one.
Corners corner_indices(const Samples& s) {
  const int n = s.n, k = reach_samples();
  double score[kFine], turn[kFine];
  corner_scores(s, score);
  for (int i = 0; i < n; ++i) turn[i] = chord_turn_deg(s, i, k);
  Corners corners;
  for (int i = 0; i < n; ++i) {
    if (score[i] < kCleanCornerDeg) continue;
    bool peak = true;
    double top = 0;
    for (int j = i - k; j <= i + k; ++j) {
      if (!s.inside(j)) continue;
      const double other = score[s.wrap(j)];
      if (other > score[i] || (other == score[i] && j < i)) peak = false;
      top = std::max(top, turn[s.wrap(j)]);
    }
    if (!peak) continue;
    int lo = i + k, hi = i - k;  // the first and last nearly as sharp (within half a degree)
    for (int j = i - k; j <= i + k; ++j)
      if (s.inside(j) && turn[s.wrap(j)] >= top - 0.5) lo = std::min(lo, j), hi = std::max(hi, j);
    // In order along the trajectory, once (a run's middle can lie past the end of a loop).
    // (Two peaks may land on one sample: a piece of no length, which nothing lands on.)
    const int at = s.wrap((lo + hi) / 2);
    int slot = corners.count++;
    for (corners.at[slot] = at; slot > 0 && corners.at[slot - 1] > at; --slot) std::swap(corners.at[slot - 1], corners.at[slot]);
  }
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
  Spread spread;
  for (int i = a; i <= b; ++i) spread.add(s.at(i) - l.centre);
  const double angle = spread.main_axis();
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
  Point2 bulges[kPieceBulges] = {};  // curved: the coefficients of its bulges over its chord
  int count = 0;                      // how many of them
};

// Whether the piece is straight, judged on its samples beyond the reach of a corner at either
// end (a corner rounded by a few timesteps is the corner's, not a bow of the side).
Piece judged_piece(const Samples& s, int a, int b, bool corner_at_a, bool corner_at_b) {
  Piece piece;
  piece.a = a, piece.b = b;
  const int k = reach_samples();
  int trim_a = corner_at_a ? k : 0, trim_b = corner_at_b ? k : 0;
  if (b - a - trim_a - trim_b < 2) trim_a = trim_b = 0;  // too short to leave the corners out
  piece.line = fit_line(s, a + trim_a, b - trim_b);
  const double chord = distance(s.at(a), s.at(b));
  piece.straight = piece.line.worst <= kCleanStraightness * chord;
  return piece;
}

// Where a corner goes (`at`: its sample) between the piece before it and the piece after: where
// their lines cross when both are straight, else onto the straight one's line, else `at`.
constexpr double kMinMeetSine = 0.2588;  // sin 15 degrees
Point2 corner_vertex(Point2 at, const Piece& before, const Piece& after, double length) {
  const Point2 on_before = before.straight ? before.line.projected(at) : at;
  const Point2 on_after = after.straight ? after.line.projected(at) : at;
  if (!before.straight || !after.straight) return before.straight ? on_before : on_after;
  const double sine = cross(before.line.along, after.line.along);
  if (std::fabs(sine) >= kMinMeetSine) {
    const double t = cross(after.line.centre - before.line.centre, after.line.along) / sine;
    const Point2 meet = before.line.centre + t * before.line.along;
    if (distance(meet, at) <= kMaxMeetReach * length) return meet;
  }
  return 0.5 * (on_before + on_after);
}

// A curved piece's bulge over its chord from `from` to `to`: the half-sine series of its
// samples less the chord (0 at both ends, so the ends stay at the corners). Its samples are at
// equal steps, so the harmonics are orthogonal and each coefficient is its own sum.
void fit_bulges(const Samples& s, Point2 from, Point2 to, Piece& piece) {
  const int steps = piece.b - piece.a;
  piece.count = std::min(kPieceBulges, (steps - 1) / 2);
  for (int h = 0; h < piece.count; ++h) {
    Point2 c;
    for (int i = 1; i < steps; ++i) {
      const double u = static_cast<double>(i) / steps;
      c = c + (2.0 / steps * std::sin((h + 1) * kPi * u)) * (s.at(piece.a + i) - (from + u * (to - from)));
    }
    piece.bulges[h] = c;
  }
}

Point2 piece_point(const Piece& piece, Point2 from, Point2 to, double u) {
  if (u <= 0) return from;
  if (u >= 1) return to;
  Point2 p = from + u * (to - from);
  for (int h = 0; h < piece.count; ++h)  // none for a straight piece
    p = p + std::sin((h + 1) * kPi * u) * piece.bulges[h];
  return p;
}

// The cleaned trajectory as a function of the arc fraction: a closed loop without corners its
// low-order Fourier series; otherwise its pieces between boundaries (the corners; an open
// trajectory's ends too; a closed loop's last piece runs from its last corner around to its
// first, one loop on), each from its vertex to the next.
class Cleaned {
 public:
  Cleaned(const Samples& s, double length) : s_(s), corners_(corner_indices(s)) {
    if (s.closed && corners_.count == 0) {
      fit_loop();
      return;
    }
    bounds_count_ = 0;
    if (!s.closed) bounds_[bounds_count_++] = 0;
    for (int c = 0; c < corners_.count; ++c) bounds_[bounds_count_++] = corners_.at[c];
    bounds_[bounds_count_++] = s.closed ? corners_.at[0] + s.n : s.n - 1;
    pieces_count_ = bounds_count_ - 1;
    const int m = pieces_count_;
    for (int j = 0; j < m; ++j)
      pieces_[j] = judged_piece(s, bounds_[j], bounds_[j + 1], s.closed || j > 0, s.closed || j + 1 < m);
    // Closed: vertex j is corner j, and the last bound repeats the first. Open: its ends lie
    // beside a piece on one side only (as beside a curved one on the other).
    const Piece none;
    for (int j = 0; j <= m; ++j) {
      const Piece& before = s.closed ? pieces_[(j + m - 1) % m] : j == 0 ? none : pieces_[j - 1];
      const Piece& after = s.closed ? pieces_[j % m] : j == m ? none : pieces_[j];
      vertices_[j] = corner_vertex(s.at(bounds_[j]), before, after, length);
    }
    for (int j = 0; j < m; ++j)
      if (!pieces_[j].straight) fit_bulges(s, vertices_[j], vertices_[j + 1], pieces_[j]);
  }

  const Corners& corners() const { return corners_; }

  Point2 at(double fraction) const {
    if (pieces_count_ == 0) return loop_at(fraction);
    double x = s_.index_of(fraction);
    if (s_.closed && x < bounds_[0]) x += s_.n;
    int j = 0;
    while (j + 1 < pieces_count_ && x >= bounds_[j + 1]) ++j;
    const double u = std::clamp((x - bounds_[j]) / std::max(bounds_[j + 1] - bounds_[j], 1), 0.0, 1.0);
    return piece_point(pieces_[j], vertices_[j], vertices_[j + 1], u);
  }

 private:
  // Equal steps around the loop: the harmonics are orthogonal, each its own sum.
  void fit_loop() {
    const int n = s_.n;
    for (int i = 0; i < n; ++i) mean_ = mean_ + (1.0 / n) * s_.at(i);
    for (int h = 0; h < kLoopHarmonics; ++h)
      for (int i = 0; i < n; ++i) {
        const double w = 2 * kPi * (h + 1) * i / n;
        cosines_[h] = cosines_[h] + (2.0 / n * std::cos(w)) * s_.at(i);
        sines_[h] = sines_[h] + (2.0 / n * std::sin(w)) * s_.at(i);
      }
  }
  Point2 loop_at(double fraction) const {
    Point2 p = mean_;
    for (int h = 0; h < kLoopHarmonics; ++h) {
      const double w = 2 * kPi * (h + 1) * fraction;
      p = p + std::cos(w) * cosines_[h] + std::sin(w) * sines_[h];
    }
    return p;
  }

  const Samples& s_;
  Corners corners_;
  int bounds_[kMaxCorners + 2] = {}, bounds_count_ = 0, pieces_count_ = 0;
  Piece pieces_[kMaxCorners + 1];
  Point2 vertices_[kMaxCorners + 2];
  Point2 mean_, cosines_[kLoopHarmonics] = {}, sines_[kLoopHarmonics] = {};
};

}  // namespace

std::vector<double> trajectory_corners(const Polyline& line, bool closed) {
  if (degenerate(line)) return {};
  const Samples s(line, closed);
  const Corners corners = corner_indices(s);
  std::vector<double> fractions;
  for (int c = 0; c < corners.count; ++c) fractions.push_back(s.fraction_of(corners.at[c]));
  return fractions;
}

Polyline clean_outline(const Polyline& line, bool closed) {
  if (degenerate(line)) return line;
  const Samples s(line, closed);
  const double length = path_length(line) + (closed ? distance(line.back(), line.front()) : 0.0);
  const Cleaned cleaned(s, length);

  // Each point at its own arc fraction (held in x while the points are made), but the point
  // nearest each corner on the corner (held in y), so that the corner is drawn, not cut (an
  // open trajectory's ends and a closed loop's repeat of its first point stay ends and repeat).
  const bool repeats_first = closed && line.front().x == line.back().x && line.front().y == line.back().y;
  const std::size_t first = closed ? 0 : 1, last = line.size() - (closed && !repeats_first ? 0 : 1);
  Polyline out(line.size());
  double run = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i > 0) run += distance(line[i - 1], line[i]);
    out[i] = {run / length, -1};
  }
  const Corners& corners = cleaned.corners();
  for (int c = 0; c < corners.count; ++c) {
    const double corner = s.fraction_of(corners.at[c]);
    std::size_t nearest = first;
    double best = INFINITY;
    for (std::size_t i = first; i < last; ++i) {
      double d = std::fabs(out[i].x - corner);
      if (closed) d = std::min(d, 1 - d);
      if (d < best) best = d, nearest = i;
    }
    if (nearest < last) out[nearest].y = corner;
  }
  for (Point2& p : out) p = cleaned.at(p.y >= 0 ? p.y : p.x);
  if (repeats_first) out.back() = out.front();
  return out;
}

}  // namespace gancnmp
