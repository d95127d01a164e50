#include "shape_ops.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "canonical.hpp"
#include "cnmp_exact_inference.hpp"
#include "cnmp_inference.hpp"
#include "completion_fit.hpp"
#include "errors.hpp"
#include "open_fit.hpp"
#include "ordered_match.hpp"
#include "pose.hpp"
#include "sharp_corners.hpp"
#include "smoothness.hpp"
#include "vectorised.hpp"

namespace gancnmp {

namespace {

// How far (in timesteps) a stroke may run ahead of or behind its result when measuring the fit.
constexpr int kFitWindow = 6;
// A closed result must lie along the ink: a stretch of its outline longer than
// kMaxUncoveredRun of it with no ink within kUncoveredReach of the drawing's size (a side
// nobody drew) costs confidence: a factor exp(-(excess / kUncoveredScale)^2), 0.37 at 0.22.
// Over the real drawings' results of the right class the longest such stretch is at most
// 0.15 (a sloppy star's), 0.13 for squares and triangles; an arrow whose lower barb runs
// back along its shaft to its start (a closed loop) fitted a hexagon or a square 0.22-0.30 of
// whose outline no ink was near (the shaft ran through the inside).
constexpr double kUncoveredReach = 0.1, kMaxUncoveredRun = 0.18, kUncoveredScale = 0.04;
// A convex result (its shape's target dents less than kConvexDent) must not cut across a deep
// dent of the stroke's loop (sparse_dent, in the pose's frame, where the box is 1 wide): beyond
// kMaxConvexDent the confidence falls by exp(-(excess / kConvexDentScale)^2), 0.37 at 0.35.
// Over every real drawing's closed result (turned ones too) the loop dents at most 0.27 (a
// gem drawn with its facets, a hexagon), 0.16 for circles; a figure eight drawn in one stroke
// (its waist 0.39-0.44 deep) was a confident circle (0.74).
constexpr double kConvexDent = 0.02, kMaxConvexDent = 0.3, kConvexDentScale = 0.05;
// A round one (no polygon: the circle) allows kMaxRoundDent, falling off over kRoundDentScale:
// no drawn circle dents more than 0.16, a fat heart's notch (round lobes touching, the point
// near) 0.18-0.4; hearts drawn with round lobes 220 degrees round were circles 32 of 108
// times, now none (left as drawn, or hearts). The real drawings as drawn and under every
// perturbation of realeval unchanged (seeds 1-3); 6 fewer of 204 synthetic letters circles.
constexpr double kMaxRoundDent = 0.17, kRoundDentScale = 0.02;
// The frame's loop is sampled by angle round its centre, which steps over a notch that runs
// back towards the centre: a B written in one stroke (its waist at its stem) framed as a square
// denting 0.06, an @ as a circle. The stroke's own points in the same frame (one in six, as
// sparse_dent's every third of every other) dent 0.21-0.29 there; real one-stroke circles,
// squares, triangles, diamonds and hexagons 0.14 at most. Beyond kMaxDrawnDent a convex result
// falls off as above. One stroke only: a group's joined line jumps between its strokes. The
// real drawings as drawn unchanged (realeval seeds 1-3); under the perturbations up to 3 more
// of the marks to leave alone left, one unistroke shape fewer under a tremor of 2%. 0.2 at
// first; 0.17 since a block arrow drawn in one stroke (a diagram's fat arrow, its head
// overhanging its shaft: 0.19-0.28) was a triangle or a diamond 10 of 20 times (now none; of
// 27 proportions 19 -> 11, the rest shallow notches read as hexagons and diamonds): the real
// drawings as drawn unchanged (seeds 1-3), one written mark more left, under jitter 2% one
// shape fewer named.
constexpr double kMaxDrawnDent = 0.17;
constexpr double kMinLastCorner = 0.3, kLastCornerScale = 0.03;
constexpr int kMaxCornerCheckedSides = 4;
// How far refit_frame may change the box's size (a factor 1 +- this) and place (in units of
// the box's size).
constexpr double kRefitScale = 0.05, kRefitShift = 0.03;

// A polygon has its sides drawn. In several strokes: a stroke draws as many sides as it
// has straight pieces (split where it lies farthest from its chord until every piece lies
// within kStraightPart of its own chord's length from it, as Douglas and Peucker simplify a
// line), and all the polygon's sides but one must be drawn so (one may be left for the gap,
// as missing_side.hpp allows a stroke). Joined, two straight lines side by side (an equals
// sign, a pause sign's bars) make a loop whose two other sides are pen-up jumps, which
// join_strokes draws as straight segments: a confident rectangle of two drawn sides (every
// equals sign with its lines 15-40% of their length apart was one). A curve splits into many
// pieces, noise into more: the count errs towards more sides, never fewer.
constexpr double kStraightPart = 0.1, kSidesGap = 0.3;
constexpr int kMaxPieces = 16;
// Where the points of a path (a Stroke's or a Polyline's) between `from` and `to` lie farthest
// from the chord joining those two, and how far: the split of Douglas and Peucker's
// simplification (`from` itself when nothing lies off it; a chord of no length measures from
// its end). Also the chord's length.
struct ChordSplit {
  std::size_t at;
  double farthest, chord;
};
template <class Points>
ChordSplit farthest_from_chord(const Points& line, std::size_t from, std::size_t to) {
  const Point2 a{line[from].x, line[from].y}, b{line[to].x, line[to].y};
  ChordSplit c{from, 0.0, distance(a, b)};
  for (std::size_t i = from + 1; i < to; ++i) {
    const double off = c.chord > 0 ? std::fabs((b.x - a.x) * (line[i].y - a.y) - (b.y - a.y) * (line[i].x - a.x)) / c.chord
                                   : distance({line[i].x, line[i].y}, a);
    if (off > c.farthest) c.farthest = off, c.at = i;
  }
  return c;
}
int straight_pieces(const Stroke& s, std::size_t from, std::size_t to, int budget) {
  const auto [at, farthest, chord] = farthest_from_chord(s, from, to);
  if (budget <= 1 || at == from || !(farthest > kStraightPart * chord)) return 1;
  const int first = straight_pieces(s, from, at, budget - 1);
  return first + straight_pieces(s, at, to, budget - first);
}
// A polygon's strokes turn at its corners: one of several strokes that turns at least
// kCurvedTurnDeg from end to end, never more than kCurveCornerDeg within two of kCurveSteps
// steps (open_step_means), is a curve, no polygon's sides (a D's bowl beside its stem was a
// hexagon, drawn narrow a triangle or a diamond). The real drawings' polygons drawn in several
// strokes turn 65 degrees or more so at a corner of each stroke that turns 90; a D's bowl
// under a wobble of 1% of its size 29-44.
constexpr int kCurveSteps = 16;
constexpr double kCurvedTurnDeg = 90, kCurveCornerDeg = 45;
bool curved_part(const Stroke& s) {
  const Polyline line = positions(s);
  if (line.size() < 3) return false;
  const Polyline mean = open_step_means(line, kCurveSteps);
  double net = 0, sharpest = 0, previous = 0;
  for (int i = 1; i + 1 < kCurveSteps; ++i) {
    const double turn = signed_turn_deg(mean[i - 1], mean[i], mean[i + 1]);
    net += turn;
    sharpest = std::max({sharpest, std::fabs(turn), std::fabs(turn + previous)});
    previous = turn;
  }
  return std::fabs(net) >= kCurvedTurnDeg && sharpest < kCurveCornerDeg;
}

// A stroke's straight sides: split where it lies farthest from its chord until every piece
// lies within kStraightStroke of its own chord's length from it (as straight_pieces, tighter),
// the longest piece's chord, as a share of all the strokes' length (each measured along its
// open_step_means, so that a tremor does not lengthen it): what straight_side_factor weighs
// against a smooth outline's longest side. A stroke's pieces are straighter than a side of the
// loop framed at the loop's reach (2.5% of its box): a D's stem beside its bowl, drawn with a
// wobble, was a circle as often as not, and so was a P's big bowl drawn on from its stem; a D
// written in one stroke, small and jittered, a hexagon (`realeval --written`: D's 3 of 12 and
// big-bowled P's 1 of 6 left as drawn, now 12 and 6; the real drawings as drawn unchanged at
// seeds 1-3, squashed to 0.6 in x or y one Quick, Draw! and one unistroke drawing fewer each).
constexpr double kStraightStroke = 0.05;
constexpr int kMaxSplitDepth = 8;
double longest_straight_piece(const Polyline& line, std::size_t from, std::size_t to, int depth) {
  const auto [at, farthest, chord] = farthest_from_chord(line, from, to);
  if (at == from || !(farthest > kStraightStroke * chord)) return chord;
  if (depth >= kMaxSplitDepth) return 0.0;  // (too many pieces to be one side)
  return std::max(longest_straight_piece(line, from, at, depth + 1), longest_straight_piece(line, at, to, depth + 1));
}
double longest_straight_stroke_share(const std::vector<Stroke>& parts) {
  double ink = 0, longest = 0;
  for (const Stroke& s : parts) {
    const Polyline line = positions(s);
    if (line.size() < 2) continue;
    ink += path_length(open_step_means(line, kCurveSteps));
    longest = std::max(longest, longest_straight_piece(line, 0, line.size() - 1, 0));
  }
  return ink > 0 ? longest / ink : 0.0;
}
int sides_drawn(const std::vector<Stroke>& parts) {
  int sides = 0;
  for (const Stroke& s : parts) sides += s.size() < 2 ? 0 : straight_pieces(s, 0, s.size() - 1, kMaxPieces);
  return sides;
}
// The sides of a closed outline (its distinct vertices; the last may repeat the first).
int outline_sides(const Polyline& outline) {
  const bool repeats = outline.size() > 1 && outline.front().x == outline.back().x && outline.front().y == outline.back().y;
  return static_cast<int>(outline.size()) - (repeats ? 1 : 0);
}

CnmpBatch<float> observation_batch(const std::vector<float>& t, const Polyline& uv, int queries) {
  CnmpBatch<float> batch;
  const int n = static_cast<int>(uv.size());
  batch.obs.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    batch.obs(i, 0) = t[i];
    batch.obs(i, 1) = static_cast<float>(uv[i].x);
    batch.obs(i, 2) = static_cast<float>(uv[i].y);
  }
  batch.obs_count = {n};
  batch.queries_per_drawing = queries;
  batch.query_t.resize(queries, 1);
  for (int j = 0; j < queries; ++j) batch.query_t(j, 0) = static_cast<float>(j) / (queries - 1);
  return batch;
}

// mu/sigma loops in the model frame -> result in user coordinates, from the user's start.
// `place` maps a model-frame point into the drawing; sigma is scaled by (sx, sy), along the
// shape's own axes.
template <class Place>
void to_user(const Polyline& mu, const Polyline& sigma, Place place, double sx, double sy, double start, bool reversed,
             ShapeResult& r) {
  const int M = static_cast<int>(mu.size());
  r.points.resize(M);
  r.sigma.resize(M);
  for (int j = 0; j < M; ++j) {
    const double step = static_cast<double>(j) / (M - 1);
    const double tau = reversed ? start - step : start + step;
    r.points[j] = place(point_at_time(mu, tau));
    const Point2 s = point_at_time(sigma, tau);
    r.sigma[j] = {sx * s.x, sy * s.y};
  }
  r.points.back() = r.points.front();
}

// An angle in degrees into (-180, 180].
constexpr double kDegree = 3.14159265358979323846 / 180;

double normal_deg(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180) deg -= 360;
  if (deg <= -180) deg += 360;
  return deg;
}

Stroke checked(const Stroke& stroke) {
  validate_stroke(stroke);
  return stroke;
}

}  // namespace

std::vector<float> model_times(int M) {
  std::vector<float> t(M);
  for (int j = 0; j < M; ++j) t[j] = static_cast<float>(j) / (M - 1);
  return t;
}

void decode_network(const Model& model, const std::vector<float>& t, const Polyline& uv, Polyline& mu,
                    Polyline& sigma) {
  const int M = model.config.timesteps;
  const CnmpBatch<float> batch = observation_batch(t, uv, M);
  // The network's working matrices (some 300 KB) kept per thread: every one is sized and
  // written in full by the forward pass before it is read.
  static thread_local CnmpCache<float> cache;
  if constexpr (kSparseInference) cnmp_forward_sparse(model.cnmp, model.cnmp_rows, batch, cache);
  else if constexpr (kExactInference) cnmp_forward_exact(model.cnmp, model.cnmp_rows, batch, cache);
  else cnmp_forward(model.cnmp, batch, cache);
  // Loading checks that a model's outputs for its own shapes are finite; any other input
  // stays in the model frame, but never hand NaN to a user.
  if (!cache.mu.allFinite() || !cache.sigma.allFinite())
    throw Error("the model gave a result that is not a finite number for this stroke");
  mu.resize(M);
  sigma.resize(M);
  for (int j = 0; j < M; ++j) {
    mu[j] = {cache.mu(j, 0), cache.mu(j, 1)};
    sigma[j] = {cache.sigma(j, 0), cache.sigma(j, 1)};
  }
}

void decode(const Model& model, const std::vector<float>& t, const Polyline& uv, Polyline& mu, Polyline& sigma) {
  decode_network(model, t, uv, mu, sigma);
  const int M = static_cast<int>(mu.size());
  // Timesteps 0 and M-1 are the same point of the closed loop, but the network predicts them
  // separately and they end a few % apart. Meet half way, easing the correction in over the
  // last and first few timesteps instead of leaving a kink at the start.
  const Point2 half{0.5 * (mu[M - 1].x - mu[0].x), 0.5 * (mu[M - 1].y - mu[0].y)};
  const int ease = std::max(1, M / 12);
  for (int k = 0; k <= ease; ++k) {
    const double w = 1.0 - static_cast<double>(k) / (ease + 1);
    mu[k].x += w * half.x, mu[k].y += w * half.y;
    mu[M - 1 - k].x -= w * half.x, mu[M - 1 - k].y -= w * half.y;
  }
}

double confidence_from_fit(double fit_error, double closure_gap, bool closed_shape) {
  // Calibrated so that 0.5 (a fit error of 11.7% of the size) keeps about 95% of the real
  // circles, squares, triangles and diamonds (Quick, Draw! single strokes). Decisive results,
  // being clean, sit a little farther from a sloppy stroke than the network's own output did:
  // the scale went from 0.13 to 0.14 with them.
  const double fit = std::exp(-std::pow(fit_error / 0.14, 2));
  // An open stroke (its ends far apart) is no closed shape: a zigzag, a letter; a closed one
  // is no line or arrow. Open marks' fit is their bent outline's worst stretch (0.5 at 5% of
  // the length): keeps 99% of real lines and most arrows, leaves braces, brackets, zigzags,
  // carets, V's and check marks as drawn.
  if (!closed_shape) {
    const double open_fit = std::exp(-std::pow(fit_error / 0.06, 2));
    return closure_gap < 0.45 ? open_fit * std::exp(-std::pow((0.45 - closure_gap) / 0.15, 2)) : open_fit;
  }
  const double open = closure_gap > 0.35 ? std::exp(-std::pow((closure_gap - 0.35) / 0.15, 2)) : 1.0;
  return fit * open;
}

namespace {

// One window step of refit_frame's matching, for every stroke point j at once: the segment of
// the framed result laid out at index j of the arrays (their starts p0, their steps d = p1 - p0,
// 1 / |d|^2, the unframed result's starts q0 and steps dq), kept when nearer than the best so
// far. The very arithmetic of one point at a time, on plain
// arrays with selects so that the compiler vectorises across j (vectorised.hpp); the window
// steps k go in order, so ties go to the same segment.
GANCNMP_VECTORISED void keep_nearer_in_window(const double* __restrict sx, const double* __restrict sy, int n,
                                              const double* __restrict p0x, const double* __restrict p0y,
                                              const double* __restrict dx, const double* __restrict dy,
                                              const double* __restrict inv_len2, const double* __restrict q0x,
                                              const double* __restrict q0y, const double* __restrict dqx,
                                              const double* __restrict dqy, double* __restrict best,
                                              double* __restrict res, double* __restrict match_x,
                                              double* __restrict match_y) {
  for (int j = 0; j < n; ++j) {
    const double t = ((sx[j] - p0x[j]) * dx[j] + (sy[j] - p0y[j]) * dy[j]) * inv_len2[j];
    const double u = t < 0.0 ? 0.0 : 1.0 < t ? 1.0 : t;  // std::clamp(t, 0.0, 1.0)
    const double ex = sx[j] - (p0x[j] + u * dx[j]), ey = sy[j] - (p0y[j] + u * dy[j]);
    const double e2 = ex * ex + ey * ey;
    const bool nearer = e2 < best[j];
    best[j] = nearer ? e2 : best[j], res[j] = nearer ? e2 : res[j];
    match_x[j] = nearer ? q0x[j] + u * dqx[j] : match_x[j];
    match_y[j] = nearer ? q0y[j] + u * dqy[j] : match_y[j];
  }
}

// The bounding box of a stroke is pushed out a little by wobble, hooks and tilt. Refit the
// result's place and size per axis (least squares) so that it sits on the stroke rather than
// around it, by a little only (kRefitScale, kRefitShift): on real drawings the box is the
// better guide. A refit free to move 25% put 10% of Quick, Draw! results farther from the shape
// than the stroke; within +-5% in size and +-3% in place, 5%, keeping most of the gain on
// wobbly strokes. Each stroke point is matched to the nearest point of the result within
// kFitWindow timesteps (not the same timestep: a stroke that cuts a corner would shrink a sharp
// result), and the worst 20% of matches (hooks, overshoot) are dropped after the first pass.
Frame refit_frame(const Frame& f, const Polyline& result, const Polyline& stroke) {
  const int n = static_cast<int>(result.size()) - 1;  // the last point repeats the first
  // Segment i = (e - kFitWindow) mod n at index e of the laid-out arrays (e < n + 2 kFitWindow):
  // window step k of stroke point j reads index j + k + kFitWindow.
  const int laid = n + 2 * kFitWindow;
  std::vector<int> segment(laid);
  for (int e = 0; e < laid; ++e) segment[e] = ((e - kFitWindow) % n + n) % n;
  std::vector<double> sx(n), sy(n), q0x(laid), q0y(laid), dqx(laid), dqy(laid);
  std::vector<double> p0x(laid), p0y(laid), dx(laid), dy(laid), inv_len2(laid);
  for (int j = 0; j < n; ++j) sx[j] = stroke[j].x, sy[j] = stroke[j].y;
  for (int e = 0; e < laid; ++e) {
    const Point2 q0 = result[segment[e]], q1 = result[segment[e] + 1];
    q0x[e] = q0.x, q0y[e] = q0.y, dqx[e] = q1.x - q0.x, dqy[e] = q1.y - q0.y;
  }
  std::vector<char> use(n, 1);
  // (res: the squared distance of each point's match; best: this pass's nearest so far)
  std::vector<double> match_x(n, 0.0), match_y(n, 0.0), res(n), best(n);
  std::vector<Point2> framed(n + 1);
  double a[2] = {1, 1}, b[2] = {0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    // Nearest point of the (currently framed) result to each stroke point.
    for (int i = 0; i <= n; ++i) framed[i] = {a[0] * result[i].x + b[0], a[1] * result[i].y + b[1]};
    for (int e = 0; e < laid; ++e) {
      const Point2 p0 = framed[segment[e]], p1 = framed[segment[e] + 1];
      p0x[e] = p0.x, p0y[e] = p0.y, dx[e] = p1.x - p0.x, dy[e] = p1.y - p0.y;
      inv_len2[e] = dx[e] * dx[e] + dy[e] * dy[e] > 0 ? 1.0 / (dx[e] * dx[e] + dy[e] * dy[e]) : 0.0;
    }
    std::fill(best.begin(), best.end(), INFINITY);
    for (int k = 0; k <= 2 * kFitWindow; ++k)
      keep_nearer_in_window(sx.data(), sy.data(), n, p0x.data() + k, p0y.data() + k, dx.data() + k, dy.data() + k,
                            inv_len2.data() + k, q0x.data() + k, q0y.data() + k, dqx.data() + k, dqy.data() + k,
                            best.data(), res.data(), match_x.data(), match_y.data());
    if (pass > 0) {  // drop the points that fit worst
      std::vector<double> sorted = res;
      std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(0.8 * n), sorted.end());
      const double cut = sorted[static_cast<std::size_t>(0.8 * n)];
      for (int j = 0; j < n; ++j) use[j] = res[j] <= cut;
    }
    for (int axis = 0; axis < 2; ++axis) {
      double sq = 0, sp = 0, sqq = 0, sqp = 0, cnt = 0;
      for (int j = 0; j < n; ++j) {
        if (!use[j]) continue;
        const double q = axis ? match_y[j] : match_x[j], p = axis ? stroke[j].y : stroke[j].x;
        sq += q, sp += p, sqq += q * q, sqp += q * p, cnt += 1;
      }
      const double var = sqq - sq * sq / cnt;
      a[axis] = var > 1e-9 ? std::clamp((sqp - sq * sp / cnt) / var, 1 - kRefitScale, 1 + kRefitScale) : 1.0;
      b[axis] = std::clamp((sp - a[axis] * sq) / cnt, -kRefitShift, kRefitShift);
    }
  }
  // u -> a u + b in the model frame, composed with f (which may be turned).
  Frame g = f;
  const Point2 centre = from_model(f, {b[0], b[1]});
  g.cx = centre.x, g.cy = centre.y;
  g.hx = f.hx * a[0];
  g.hy = f.hy * a[1];
  return g;
}

}  // namespace

namespace {
// How far the network's output may be from a shape's template, as evidence beside the stroke's
// own distance to the shape's clean outline (kStrokeEvidence times it), for the runner-up pose
// when its score is within kAmbiguous of the best one's. With four shapes the network's
// evidence helped (95-96% of Quick, Draw! single strokes against 94%); with nine, whose
// templates blend their neighbours, it hurt on every real set (shapes named rightly 70.7%
// without, 68.3% at 0.012, 67.8% at 0.03): the pose search alone decides, and one decode runs.
// (A runner-up within kAmbiguous > 0 would have to be refined: correct_joined asks fit() for
// PoseScope::best_shape, which leaves shapes that cannot beat the best unrefined.)
constexpr double kStrokeEvidence = 4.0;
constexpr double kAmbiguous = 0.0;

// The mean distance of a model-frame loop to another, point by point (both follow the model's
// timesteps).
double pointwise_distance(const Polyline& a, const Polyline& b) {
  double d = 0;
  for (std::size_t j = 0; j < a.size(); ++j) d += distance(a[j], b[j]);
  return d / static_cast<double>(a.size());
}

// The largest mean distance between two loops over any stretch of 7 timesteps (wrapping).
double worst_stretch(const Polyline& a, const Polyline& b) {
  const int n = static_cast<int>(a.size()) - 1, w = 3;
  std::vector<double> d(n);
  for (int j = 0; j < n; ++j) d[j] = distance(a[j], b[j]);
  double worst = 0;
  for (int j = 0; j < n; ++j) {
    double sum = 0;
    for (int k = -w; k <= w; ++k) sum += d[((j + k) % n + n) % n];
    worst = std::max(worst, sum / (2 * w + 1));
  }
  return worst;
}

// An open mark's outline (from the reference pose's [-1, 1] into the model frame's
// [-0.5, 0.5]) bent onto the stroke framed as `pose` frames it (open_fit.hpp).
struct OpenChoice {
  Pose pose;
  OpenFit fit;
  double error = 0;  // the fit's distance and asymmetry; 1 (the mark's length) when a mirror pair changed sides
};

constexpr double kMinSpread = 0.25;
constexpr double kMinInk = 0.8, kMaxInk = 1.3;
constexpr double kMaxTurnFromOutlineDeg = 45;
// A mark that does not bend is judged by its envelope's worst stretch (timesteps, as the
// network sees it), on the bent fit's scale: confidence 0.5 at 7% of the length, as before
// marks bent.
constexpr double kEnvelopeToBent = 0.06 / 0.084;
constexpr double kStraightKinkReach = 0.15, kStraightKinkMargin = 0.1, kMaxStraightKinkDeg = 50;

OpenChoice bend_open(const Model& model, const Pose& pose, const StrokePoser& poser) {
  const ShapeSpec& spec = model.vocabulary.shapes[pose.shape];
  Polyline placed;
  for (const Point2& p : spec.outlines[pose.outline]) placed.push_back({0.5 * p.x, 0.5 * p.y});
  OpenChoice c{pose, fit_open_outline(placed, poser.open_points_in(pose.loop.frame), spec.bends), 0};
  if (!spec.bends) {
    c.error = kEnvelopeToBent * worst_stretch(pose.loop.points, model.targets[pose.shape][pose.outline]);
    return c;
  }
  // A lopsided head is still an arrow, but a check mark is not one with a barb folded onto its
  // short arm and the other laid along its long one: asymmetry counts a sixth as much as
  // distance, and a pair of barbs less than kMinSpread apart not at all (on the real gestures,
  // arrows that fit spread 0.58 and more in 9 of 10, check marks that fit 0.17 and less). Real
  // heads are lopsided by up to a fifth of the arrow's length (one barb long and low, one short
  // and steep): at a quarter, 13 of 60 real one-stroke arrows were left as drawn, at a sixth 8,
  // while the marks to leave alone stayed within one drawing (a curly brace).
  c.error = c.fit.spread >= kMinSpread ? std::sqrt(c.fit.error * c.fit.error + c.fit.asymmetry * c.fit.asymmetry / 36) : 1.0;
  // As much ink as the mark (OpenFit::ink): a stroke much longer than the bent path wiggles or
  // goes back and forth along it (a zigzag's teeth hug a line's envelope), one much shorter
  // leaves parts of the path undrawn (a check mark or a brace bent into an arrow's head). On
  // the real drawings one-stroke lines draw 1.00-1.07 times their bent path's length (also
  // stretched twice as wide), arrows 0.88-1.21; the marks to leave alone that were given as
  // lines 1.13-1.48, as arrows 0.45-0.68.
  if (c.fit.ink < kMinInk || c.fit.ink > kMaxInk) c.error = 1.0;
  // Bent no further from the outline's shape than kMaxTurnFromOutlineDeg (OpenFit::
  // turn_from_outline_deg): a T drawn as a bar and a stem fits an arrow whose barbs stand
  // square to the shaft (88 degrees from it, the outline's 28-29). Real arrows' heads, made
  // symmetric, stand 24-59 degrees from their shafts.
  if (c.fit.turn_from_outline_deg > kMaxTurnFromOutlineDeg) c.error = 1.0;
  // An outline of one segment (a line) has no corner to draw: a stroke that turns by more than
  // kMaxStraightKinkDeg away from its ends (sharpest_mid_turn_deg over kStraightKinkReach either
  // side, kStraightKinkMargin at each end left to hooks) is some other mark. A curly brace drawn
  // narrow lies within a line's tolerance of its chord but turns at its point: the unistroke
  // braces squashed to 0.6 of their width (13 of 60 were lines) turn 37 degrees or more there
  // (9 in 10 of the left ones, 46 of the right; median 67-70), the Quick, Draw! lines 16 or less
  // (97 in 100; 41 under a jitter of 2% of their size, 38 under a tremor). (Asked of an arrow's
  // shaft too, up to its bent vertices, it left 7 of 60 real one-stroke arrows as drawn: their
  // heads' turns lie off the bent tip.)
  if (spec.outlines[pose.outline].size() == 2 &&
      sharpest_mid_turn_deg(poser.open_points_in(pose.loop.frame), kStraightKinkReach, kStraightKinkMargin) > kMaxStraightKinkDeg)
    c.error = 1.0;
  return c;
}

// The open mark to give for a stroke whose best pose is `best`: of the decided shape, the
// outline and the way round (an arrow's head at either end) that bend best onto the stroke;
// another open shape only when the decided one fits less than well (kGoodOpenFit) and the
// other clearly better (kClearlyBetter times the error): a line is an arrow with a vanishing
// head, and must stay a line.
constexpr double kClearlyBetter = 0.7, kGoodOpenFit = 0.02;
OpenChoice best_open(const Model& model, const StrokePoser& poser, const std::vector<Pose>& poses, const Pose& best) {
  const int M = model.config.timesteps;
  OpenChoice chosen;
  chosen.error = INFINITY;
  for (const bool same_shape : {true, false})  // the decided shape first
    for (const Pose& q : poses) {
      const ShapeSpec& spec = model.vocabulary.shapes[q.shape];
      if (spec.closed || (q.shape == best.shape) != same_shape) continue;
      // Another shape is taken only from a decided one that fits less than well: none is
      // bent when it fits well (it could not be taken).
      if (!same_shape && !(chosen.error > kGoodOpenFit)) break;
      for (const double turn : spec.symmetry == 1 ? std::vector<double>{q.turn_deg, q.turn_deg + 180}
                                                  : std::vector<double>{q.turn_deg}) {
        Pose p = q;
        p.turn_deg = turn;
        if (turn != q.turn_deg || q.coarse) p.loop = poser.frame(spec, turn, M);  // (else q's loop is that framing)
        OpenChoice c = bend_open(model, p, poser);
        if (same_shape ? c.error < chosen.error : chosen.error > kGoodOpenFit && c.error < kClearlyBetter * chosen.error)
          chosen = std::move(c);
      }
    }
  return chosen;
}

// An open mark's clean path (the bent outline made symmetric), its axis snapped as the
// shape's turns snap, placed on the drawing, with the network's sigma at the nearest step of
// its upper envelope.
void open_to_user(const ShapeSpec& spec, const OpenChoice& c, const Polyline& sigma, ShapeResult& r) {
  const int M = static_cast<int>(sigma.size()), H = M / 2;
  const Frame& f = c.pose.loop.frame;
  // The model frame is the drawing turned by f.turn and scaled uniformly (2 hx user units to
  // one), y up as seen: an angle in it plus f.turn is the angle as seen.
  const Point2 from = c.fit.axis_from, to = c.fit.axis_to;
  const double axis_len = std::max(distance(from, to), 1e-12);
  const Point2 along{(to.x - from.x) / axis_len, (to.y - from.y) / axis_len};
  const double angle = f.turn / kDegree + std::atan2(along.y, along.x) / kDegree;
  const double nearest = spec.snap_deg > 0 ? spec.snap_deg * std::round(angle / spec.snap_deg) : angle;
  const double final_deg = std::fabs(angle - nearest) <= kSnapTolerance ? nearest : angle;
  // Rebuilt about the axis's middle along the final direction as seen; exact on the axes, so
  // that a line snapped horizontal has both ends at exactly the same height.
  const double quarter = final_deg / 90;
  Point2 dir{std::cos(final_deg * kDegree), std::sin(final_deg * kDegree)};
  if (quarter == std::round(quarter)) {
    const int q = ((static_cast<int>(std::lround(quarter)) % 4) + 4) % 4;
    dir = Point2{q == 0 ? 1.0 : q == 2 ? -1.0 : 0.0, q == 1 ? 1.0 : q == 3 ? -1.0 : 0.0};
  }
  const Point2 mid{0.5 * (from.x + to.x), 0.5 * (from.y + to.y)};
  const Point2 centre = from_model(f, mid);
  const double scale = 2 * f.hx;
  r.points.clear();
  r.sigma.clear();
  for (const Point2& p : c.fit.clean) {
    const double a = (p.x - mid.x) * along.x + (p.y - mid.y) * along.y;
    double b = -(p.x - mid.x) * along.y + (p.y - mid.y) * along.x;
    if (std::fabs(b) < 1e-9 * axis_len) b = 0;  // on the axis
    const Point2 seen{scale * (a * dir.x - b * dir.y), scale * (a * dir.y + b * dir.x)};
    r.points.push_back({centre.x + seen.x, centre.y + f.y_sign * seen.y});
    const int k = std::clamp(static_cast<int>(std::lround((p.x + 0.5) * (H - 1))), 0, H - 1);
    r.sigma.push_back({2 * f.hx * sigma[k].x, 2 * f.hy * sigma[k].y});
  }
  r.angle_deg = normal_deg(final_deg);
  r.fit_error = c.error;
}


// A clean drawn style of the decided outline that the stroke follows more closely than the
// outline itself (a star drawn as a pentagram keeps its inner lines), in the model frame `f`;
// empty when there is none.
Polyline clean_style_path(const ShapeSpec& spec, int outline, const Polyline& target, const StrokePoser& poser,
                          const Frame& f) {
  Polyline best;
  // Most outlines have no clean style: then the stroke's distance to the outline (a tenth of
  // correct()'s work) is not needed.
  if (std::none_of(spec.drawn.begin(), spec.drawn.end(),
                   [&](const DrawnStyle& s) { return s.clean && s.outline == outline; }))
    return best;
  const Polyline stroke = poser.closed_points_in(f);
  double best_d = mean_distance_to_curve(stroke, target);
  for (const DrawnStyle& style : spec.drawn) {
    if (!style.clean || style.outline != outline) continue;
    const Polyline path = in_target_frame(spec.outlines[outline], style.strokes[0]);
    const double d = mean_distance_to_curve(stroke, path);
    if (d < best_d) best_d = d, best = path;
  }
  return best;
}

// The result becomes the open mark (of the best-scored open shape among `poses`) that bends
// best onto the stroke, when that fits confidently judged as an open stroke and better than
// the result so far. (One more decode, for the mark's sigma: this is rare.)
void take_open_mark_drawn_closed(const Model& model, const StrokePoser& poser, const std::vector<Pose>& poses,
                                 ShapeResult& r) {
  const auto first_open = std::find_if(poses.begin(), poses.end(),
                                       [&](const Pose& q) { return !model.vocabulary.shapes[q.shape].closed; });
  if (first_open == poses.end()) return;
  const OpenChoice open = best_open(model, poser, poses, *first_open);
  const double confidence = confidence_from_fit(open.error, /*closure_gap: as an open stroke's*/ 1.0, false);
  if (!(confidence >= kConfident && confidence > r.confidence)) return;
  Polyline mu, sigma;
  decode(model, model_times(model.config.timesteps), open.pose.loop.points, mu, sigma);
  ShapeResult mark;
  mark.shape = model.vocabulary.shapes[open.pose.shape].name;
  mark.closed = false;
  open_to_user(model.vocabulary.shapes[open.pose.shape], open, sigma, mark);
  mark.confidence = confidence;
  r = std::move(mark);
}

// Whether the ink spreads to both sides of an open result's first stretch (from its first
// point, the tail, towards its point farthest from there, the tip), within kTailShare of that
// length of the tail (a big head's barb may run back beside the shaft), by more than
// kTailSpread of it each way, over kTailSamples of the ink's
// kInkSamples even steps or more each way: a head drawn at the tail too. (A hook, a wobble, a
// pen set down askew go one way or stay within it, a device's noise is a step or two wide; the
// smallest head the generator draws at the tip spreads 0.11 of the length each way, a head a
// tenth of the length at 30 degrees 0.05, over a third of its barbs.)
constexpr double kTailShare = 0.25, kTailSpread = 0.03;
constexpr int kInkSamples = 256, kTailSamples = 4;
bool headed_at_tail(const Polyline& drawn, const Polyline& result) {
  if (result.size() < 2) return false;
  const Point2 tail = result.front();
  Point2 tip = tail;
  for (const Point2& q : result)
    if (distance(q, tail) > distance(tip, tail)) tip = q;
  const double length = distance(tip, tail);
  if (!(length > 0)) return false;
  const Point2 along{(tip.x - tail.x) / length, (tip.y - tail.y) / length};
  int left = 0, right = 0;
  for (const Point2& q : resample_open(drawn, kInkSamples)) {
    const double v = (along.x * (q.y - tail.y) - along.y * (q.x - tail.x)) / length;
    if (distance(q, tail) < kTailShare * length) left += v > kTailSpread, right += v < -kTailSpread;
  }
  return left >= kTailSamples && right >= kTailSamples;
}

struct Choice {
  Pose pose;
  Polyline mu, sigma;
  double score = INFINITY;
};

// The pose to correct a stroke in: the best model-free one, or the runner-up when the network's
// output for it agrees better with the shape's template. mu and sigma are left empty when
// there was no runner-up to weigh (the network has not run).
Choice choose(const Model& model, const StrokePoser& poser, const std::vector<Pose>& poses) {
  const int M = model.config.timesteps;
  const std::vector<float> t = model_times(M);
  // The runner-up too when its score is within kAmbiguous of the best one's.
  const std::size_t candidates = poses.size() >= 2 && !(poses[1].score - poses[0].score > kAmbiguous) ? 2 : 1;
  Choice best;
  for (std::size_t i = 0; i < candidates; ++i) {
    const ShapeSpec& spec = model.vocabulary.shapes[poses[i].shape];
    const Polyline& target = model.targets[poses[i].shape][poses[i].outline];
    Choice c;
    c.pose = poser.snapped(poses[i], spec, target);
    // Alone, it is chosen whatever its score (a finite one would win): the caller decodes it,
    // once it knows the pose it keeps (an open mark may change it).
    if (candidates == 1) return c;
    decode(model, t, c.pose.loop.points, c.mu, c.sigma);
    c.score = pointwise_distance(c.mu, model.templates[c.pose.shape][c.pose.outline]) +
              kStrokeEvidence * windowed_curve_distance(c.pose.loop.points, target, 3) +
              pose_prior(spec, c.pose.outline, c.pose.turn_deg, c.pose.loop, poser.closure_gap_for(spec, target, c.pose.loop));
    if (c.score < best.score) best = std::move(c);
  }
  return best;
}

// A taught open mark is known by the order of its ink (ordered_match.hpp), not by its
// envelope: the stroke's result becomes the taught mark it lies on best in drawing order when
// that is confident and the result so far is not a built-in shape at least as confident; a
// result that was a taught mark by its envelope is judged again this way. The network's sigma
// is the decided pose's (`decided`, decoded already) when that is the mark's, else the network
// is run on the mark's pose among `poses`.
void judge_taught_marks(const Model& model, const std::vector<Pose>& poses, const Choice& decided, const Polyline& line,
                        const std::vector<Stroke>& parts, bool y_down, ShapeResult& r) {
  const double y_sign = y_down ? -1 : 1;
  auto y_up = [&](auto&& points) {
    Polyline up;
    up.reserve(points.size());
    for (const auto& p : points) up.push_back({p.x, y_sign * p.y});
    return up;
  };
  std::vector<Polyline> parts_up;
  for (const Stroke& s : parts) parts_up.push_back(y_up(s));
  const OrderedFit fit = match_taught_marks(model.vocabulary, model.ordered_templates, y_up(line), parts_up);
  if (fit.shape < 0) return;
  const double confidence = ordered_confidence(fit.distance);
  const int current = model.vocabulary.find(r.shape);
  const bool was_taught_mark = current >= 0 && model.vocabulary.shapes[current].taught && !r.closed;
  if (!was_taught_mark && (confidence < kConfident || r.confidence >= confidence)) return;

  const ShapeSpec& spec = model.vocabulary.shapes[fit.shape];
  const Pose* pose = &decided.pose;
  Polyline mu, decoded;
  if (decided.pose.shape != fit.shape) {
    pose = &*std::find_if(poses.begin(), poses.end(), [&](const Pose& p) { return p.shape == fit.shape; });
    decode(model, model_times(model.config.timesteps), pose->loop.points, mu, decoded);
  }
  const Polyline& sigma = pose == &decided.pose ? decided.sigma : decoded;
  const Frame& f = pose->loop.frame;
  const int H = static_cast<int>(sigma.size()) / 2;
  const Polyline placed = place_in_order(spec, fit);
  r = ShapeResult{};
  r.shape = spec.name;
  r.closed = false;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    r.points.push_back({placed[i].x, y_sign * placed[i].y});
    const std::size_t k = i * (H - 1) / std::max<std::size_t>(placed.size() - 1, 1);
    r.sigma.push_back({2 * f.hx * sigma[k].x, 2 * f.hy * sigma[k].y});
  }
  r.angle_deg = normal_deg((fit.template_turn - fit.turn) / kDegree);
  r.fit_error = fit.distance;
  r.confidence = confidence;
}

}  // namespace

ShapeResult correct(const Model& model, const Stroke& raw, const ShapeOptions& o) { return correct_joined(model, raw, {}, o); }

ShapeResult correct_joined(const Model& model, const Stroke& raw, const std::vector<Stroke>& parts, const ShapeOptions& o) {
  const Stroke stroke = checked(raw);
  const Polyline line = [&] {
    Polyline l = positions(stroke);
    denoise(l);
    return l;
  }();
  const StrokePoser poser(line, o.y_down);
  // (choose() weighs a runner-up only when it ties the best, and the open marks' poses, which
  // best_open starts from, are always refined: no other closed shape need be)
  const std::vector<Pose> poses = poser.fit(model.vocabulary, model.targets, model.config.timesteps, PoseScope::best_shape);
  Choice c = choose(model, poser, poses);
  std::optional<OpenChoice> open;
  if (o.decisive && !model.vocabulary.shapes[c.pose.shape].closed) {
    open = best_open(model, poser, poses, c.pose);
    // The network's sigma for the mark found, unless it is the decided one (turned a little).
    if (open->pose.shape != c.pose.shape || std::fabs(normal_deg(open->pose.turn_deg - c.pose.turn_deg)) > 90) {
      c.pose = open->pose;
      c.mu.clear(), c.sigma.clear();
    }
  }
  if (c.sigma.empty()) decode(model, model_times(model.config.timesteps), c.pose.loop.points, c.mu, c.sigma);
  const Pose& p = c.pose;
  const ShapeSpec& spec = model.vocabulary.shapes[p.shape];
  // The network's output for a stroke between two shapes is a blend of them (a rounded
  // square for a full circle), and so is its output for a clean outline that has neighbours in
  // the vocabulary (its template: an isosceles triangle pinched towards the right-angled one, a
  // rhombus towards the kite and the gem). Decisive: give the clean outline the model's
  // vocabulary holds for the shape decided on, in its canonical frame, framed on the stroke.
  const Polyline& mu_target = model.targets[p.shape][p.outline];
  const Polyline& mu = o.decisive ? mu_target : c.mu;

  ShapeResult r;
  r.shape = spec.name;
  r.closed = spec.closed;
  r.angle_deg = normal_deg(p.turn_deg);
  const Polyline style = spec.closed && o.decisive ? clean_style_path(spec, p.outline, mu, poser, p.loop.frame) : Polyline{};
  std::optional<Frame> corners_frame;  // closed decisive results drawn as the sampled outline
  if (spec.closed) {
    const Frame f = refit_frame(p.loop.frame, mu, p.loop.points);
    if (o.decisive && style.empty()) corners_frame = f;
    to_user(mu, c.sigma, [&](Point2 q) { return from_model(f, q); }, 2 * f.hx, 2 * f.hy, p.loop.user_start,
            p.loop.reversed, r);
    if (!style.empty()) {  // its corners as the path joins them, the sigma where each lies in time
      // From the corner nearest where the pen started, the way round the stroke went.
      Polyline corners(style.begin(), style.end() - 1);
      for (Point2& q : corners) q = from_model(f, q);
      const Point2 start{stroke.front().x, stroke.front().y};
      std::size_t first = 0;
      for (std::size_t i = 1; i < corners.size(); ++i)
        if (distance(corners[i], start) < distance(corners[first], start)) first = i;
      std::rotate(corners.begin(), corners.begin() + static_cast<long>(first), corners.end());
      const Point2 along = point_on_loop(resample_closed(line, 200), 0.2);
      Polyline back{corners.front()};
      back.insert(back.end(), corners.rbegin(), corners.rend() - 1);
      if (distance(point_on_loop(resample_closed(back, 200), 0.2), along) <
          distance(point_on_loop(resample_closed(corners, 200), 0.2), along))
        corners = back;
      corners.push_back(corners.front());
      r.points = corners;
      r.sigma.clear();
      // Between timesteps, sigma is interpolated: the nearest one flipped where a corner lay
      // half way between two (a pentagram turned by -35.75 degrees: 6.6 natively, 11.2 in WASM,
      // from a rounding difference in the corner's time).
      for (const Point2& q : r.points) {
        const Point2 sg = point_at_time(c.sigma, clock_time(to_model(f, q)));
        r.sigma.push_back({2 * f.hx * sg.x, 2 * f.hy * sg.y});
      }
    }
  } else if (o.decisive) {
    open_to_user(spec, *open, c.sigma, r);
  } else {
    to_user(mu, c.sigma, [&](Point2 q) { return from_model(p.loop.frame, q); }, 2 * p.loop.frame.hx,
            2 * p.loop.frame.hy, 0, false, r);
  }
  // Closed outlines are judged by their mean distance to the result; open marks by their worst
  // stretch (a line with one kink, a check mark's short arm, a brace's point are no line).
  if (spec.closed)
    r.fit_error = std::max(windowed_curve_distance(p.loop.points, mu, kFitWindow),
                           windowed_curve_distance(mu, p.loop.points, kFitWindow));
  else if (!o.decisive)
    r.fit_error = worst_stretch(p.loop.points, mu);
  const double closure_gap = poser.closure_gap_for(spec, mu_target, p.loop);  // (none for a missing side)
  r.confidence = spec.closed && p.loop.aspect < kMinAspect ? 0.0 : confidence_from_fit(r.fit_error, closure_gap, spec.closed);
  // A mark with a head at one end (an arrow: no symmetry) has none at its other; the result
  // would drop it (a double-headed arrow with small heads was an arrow, one head gone).
  if (!spec.closed && o.decisive && spec.symmetry == 1 && r.confidence > 0 && headed_at_tail(line, r.points)) r.confidence = 0;
  if (spec.closed && r.confidence > 0 && target_dent(model.targets[p.shape][p.outline]) < kConvexDent) {
    const double dent = sparse_dent(p.loop.points);
    const bool round = !polygon_target(mu_target);
    const double most = round ? kMaxRoundDent : kMaxConvexDent, scale = round ? kRoundDentScale : kConvexDentScale;
    if (dent > most) r.confidence *= std::exp(-std::pow((dent - most) / scale, 2));
    if (r.confidence > 0 && parts.size() <= 1) {
      const Polyline own = poser.closed_points_in(p.loop.frame);
      Polyline every_other;  // (sparse_dent takes every third of these: 40 of the 240)
      for (std::size_t i = 0; i < own.size(); i += 2) every_other.push_back(own[i]);
      const double drawn = sparse_dent(every_other);
      if (drawn > kMaxDrawnDent) r.confidence *= std::exp(-std::pow((drawn - kMaxDrawnDent) / kConvexDentScale, 2));
    }
  }
  if (spec.closed && r.confidence > 0) {
    std::vector<Polyline> ink;
    for (const Stroke& s : parts) ink.push_back(positions(s));
    if (ink.empty()) ink.push_back(line);
    // The side the gap stands for is drawn as far as the result's cover is concerned.
    if (closure_gap < p.loop.closure_gap) ink.push_back(poser.missing_side());
    const double run = longest_uncovered_share(r.points, ink, kUncoveredReach * extent(line));
    if (run > kMaxUncoveredRun) {
      r.confidence *= std::exp(-std::pow((run - kMaxUncoveredRun) / kUncoveredScale, 2));
      // Drawn back to its start, an open mark makes a closed loop whose closed result has
      // sides nobody drew: its bent fit decides, without the cost of the ends having met.
      if (o.decisive && r.confidence < kConfident) take_open_mark_drawn_closed(model, poser, poses, r);
    }
  }
  // A polygon's sides drawn (sides_drawn): of several strokes all but one. Of one stroke (a
  // group of one is one too: correct_drawing's, `group`'s) whose ends lie far apart (a gap that
  // is no missing side: closure_gap_for), every one: people leave a gap at a corner, not a
  // side. A caret or a V drawn narrow (its ends closer than its height) closed with the chord
  // is a triangle by its outline, and was one (unistroke carets squashed to 0.6 of their width:
  // 10 of 60; 3 with this; the real drawings as drawn unchanged; from kSidesGap 0.2 a real
  // diamond of three sides was lost).
  if (r.closed && polygon_target(mu_target)) {
    const bool several = parts.size() > 1;
    if ((several || closure_gap > kSidesGap) &&
        sides_drawn(several ? parts : std::vector<Stroke>{stroke}) < outline_sides(spec.outlines[p.outline]) - (several ? 1 : 0))
      r.confidence = 0;
    if (several && std::any_of(parts.begin(), parts.end(), curved_part)) r.confidence = 0;
  }
  // A polygon of a few sides has each corner drawn as one: the stroke's k-th sharpest corner
  // (corner_turning) turns at least kMinLastCorner of what the result's own k-th does (the
  // clean outline framed on the stroke, so a narrow rhombus's blunt corners ask less), falling
  // off over kLastCornerScale of it. A D or a P drawn in one stroke, its bowl a square's two
  // far corners, turns 0.22-0.31 of a square's 4th corner there (a circle 0.25-0.37); real
  // squares and rectangles 0.35 or more (9 in 10: 0.43), triangles 0.28 or more (0.45).
  // Synthetic one-stroke letters corrected 36 -> 26 of 204 (P's with a big bowl and D's no
  // longer squares); the real drawings as drawn unchanged (realeval seeds 1-3), under the
  // perturbations one Quick, Draw! drawing fewer with a tremor of 2% and one squashed in x.
  // Hexagons, drawn round (their 6th corner 0.17-0.48 of a 6th), are not asked.
  if (r.closed && polygon_target(mu_target) && r.confidence > 0) {
    const int k = outline_sides(spec.outlines[p.outline]);
    const double drawn = poser.corner_turning(k);
    // (The result's own k-th corner is at most a k-th of its turning: a stroke whose corner
    // turns kMinLastCorner of that passes without measuring it, as most polygons drawn do.)
    if (k <= kMaxCornerCheckedSides && drawn < kMinLastCorner / k) {
      const std::vector<double> corners = corner_turnings(r.points, k);
      const double own = corners.size() == static_cast<std::size_t>(k) ? corners.back() : 0.0;
      if (drawn < kMinLastCorner * own) r.confidence *= std::exp(-std::pow((kMinLastCorner * own - drawn) / (kLastCornerScale * own), 2));
    }
  }
  // A smooth result must not straighten a long straight side (smoothness.hpp): a D is no circle.
  // (r.closed: not taken for an open mark above)
  // (Measured only for a smooth outline: a polygon's own sides are long.) The loop framed is
  // weighed against the outline, the strokes' straight pieces against the outline or a clean
  // way of drawing it, whichever has the longer side (a pentagram's lines are a fifth of it).
  const double outline_share = target_straight_share(mu_target);
  if (r.closed && r.confidence >= kConfident && outline_share < kSmoothSide) {
    double drawn_share = outline_share;
    for (const DrawnStyle& style : spec.drawn)
      if (style.clean && style.outline == p.outline) drawn_share = std::max(drawn_share, target_straight_share(style.strokes.front()));
    r.confidence *= std::min(
        straight_side_factor(longest_straight_share(p.loop.points, kStraightSteps, kStraightReach), outline_share),
        straight_side_factor(longest_straight_stroke_share(parts.empty() ? std::vector<Stroke>{stroke} : parts), drawn_share));
  }
  if (o.decisive) judge_taught_marks(model, poses, c, line, parts, o.y_down, r);
  else if (o.clean_network_output) r.points = o.clean_network_output(r.points, r.closed);
  if (corners_frame && r.closed && r.shape == spec.name)  // (not replaced by an open mark)
    sharpen_corners(spec.outlines[p.outline], *corners_frame, r.points);
  return r;
}

std::vector<float> latent(const Model& model, const Stroke& raw, const ShapeOptions& o) {
  const Stroke stroke = checked(raw);
  const int M = model.config.timesteps;
  const StrokePoser poser(positions(stroke), o.y_down);
  const Pose best = poser.fit(model.vocabulary, model.targets, M).front();
  const Pose p = poser.snapped(best, model.vocabulary.shapes[best.shape], model.targets[best.shape][best.outline]);
  CnmpBatch<float> batch = observation_batch(model_times(M), p.loop.points, 1);
  CnmpCache<float> cache;
  if constexpr (kSparseInference) cnmp_encode_sparse(model.cnmp, model.cnmp_rows, batch, cache);
  else cnmp_encode(model.cnmp, batch, cache);
  return std::vector<float>(cache.r.data(), cache.r.data() + cache.r.size());
}

namespace {

// Open marks drawn so far (a shaft) are completed by correcting them: the ghost is the clean
// line or arrow. A partial stroke straighter than this (its best open pose's distance) is one.
constexpr double kOpenCompletion = 0.03;

}  // namespace

ShapeResult complete(const Model& model, const Stroke& raw, const ShapeOptions& o) {
  const Stroke stroke = checked(raw);
  const int M = model.config.timesteps;
  const Polyline partial = positions(stroke);
  {
    const StrokePoser poser(partial, o.y_down);
    for (const Pose& p : poser.fit(model.vocabulary, model.targets, M))
      if (!model.vocabulary.shapes[p.shape].closed) {
        if (p.distance < kOpenCompletion) return correct(model, stroke, o);
        break;
      }
  }
  const double y_sign = o.y_down ? -1 : 1;
  const CompletionFit fit = best_completion_fit(model, partial, y_sign);
  if (!std::isfinite(fit.error)) throw InputError("stroke is too straight to say which shape it starts");

  // Observe the partial stroke in the fitted frame; a point's time is its clockwise angle
  // around the centre, as for every stroke the model sees.
  const int n = std::clamp(static_cast<int>(std::lround(fit.fraction * (M - 1))) + 1, 2, M);
  const Polyline pts = resample_open(partial, n);
  std::vector<float> t(n);
  Polyline uv(n);
  for (int i = 0; i < n; ++i) {
    uv[i] = fit.map.inverse({pts[i].x, y_sign * pts[i].y});
    t[i] = static_cast<float>(clock_time(uv[i]));
  }
  Polyline mu, sigma;
  decode(model, t, uv, mu, sigma);

  ShapeResult r;
  const Affine& m = fit.map;
  to_user(mu, sigma, [&](Point2 q) { const Point2 e = m(q); return Point2{e.x, y_sign * e.y}; },
          std::hypot(m.a, m.c), std::hypot(m.b, m.d), t[0], fit.reversed, r);
  r.fraction = fit.fraction;
  r.shape = model.vocabulary.shapes[fit.shape].name;
  r.angle_deg = normal_deg(std::atan2(m.c, m.a) * 180 / 3.14159265358979323846);
  r.fit_error = mean_distance_to_curve(uv, mu);
  r.confidence = confidence_from_fit(r.fit_error, 0.0);
  if (o.clean_network_output) r.points = o.clean_network_output(r.points, r.closed);
  return r;
}

}  // namespace gancnmp
