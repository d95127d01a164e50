#include "shapes.hpp"

#include <algorithm>
#include <cmath>

#include "grouping.hpp"

namespace gancnmp {

namespace {
constexpr double kPi = 3.14159265358979323846;

bool is_loop(const Polyline& p) { return p.size() > 2 && distance(p.front(), p.back()) < 1e-9 * extent(p); }

// Where the "person" puts the shape: unit coordinates (y up, about [-1, 1]^2) -> drawing.
struct Placement {
  Point2 centre;
  double sx = 1, sy = 1;  // half-size per axis
  double turn = 0;        // radians, counter-clockwise as seen
  double y_sign = -1;
  Point2 operator()(Point2 p, double extra_turn = 0) const {
    const double x = p.x * sx, y = p.y * sy, a = turn + extra_turn, c = std::cos(a), s = std::sin(a);
    return {centre.x + c * x - s * y, centre.y + y_sign * (s * x + c * y)};
  }
};

// The hand's errors along one stroke, in units of the shape's size.
struct Hand {
  double amp[2][3], phase[2][3];
  double jitter, warp, warp_phase;
  bool hook_start, hook_end;
  double hook_len, hook_angle[2];
  int smooth;  // corner rounding: a moving average over this many dense points each side

  Hand(Rng& rng, double r, int dense, double scale) {
    for (int d = 0; d < 2; ++d)
      for (int k = 0; k < 3; ++k) amp[d][k] = rng.uniform(0, 0.05 / (k + 1)) * r * scale, phase[d][k] = rng.uniform(0, 2 * kPi);
    jitter = 0.006 * r;
    warp = rng.uniform(0, 0.6), warp_phase = rng.uniform(0, 2 * kPi);
    hook_start = rng.uniform() < 0.25 * r, hook_end = rng.uniform() < 0.25 * r;
    hook_len = rng.uniform(0.03, 0.12) * scale;
    hook_angle[0] = rng.uniform(0, 2 * kPi), hook_angle[1] = rng.uniform(0, 2 * kPi);
    smooth = static_cast<int>(rng.uniform(0, 0.025) * r * dense);
  }
  // Arc position (0..1) reached at time fraction tau: the pen's uneven speed.
  double arc_at(double tau) const {
    return tau + warp * std::sin(2 * kPi * tau + warp_phase) / (2 * kPi) - warp * std::sin(warp_phase) / (2 * kPi);
  }
  Point2 disturb(Point2 p, double s, double tau, Rng& rng) const {
    for (int k = 0; k < 3; ++k) {
      p.x += amp[0][k] * std::sin(2 * kPi * (k + 1) * s + phase[0][k]);
      p.y += amp[1][k] * std::sin(2 * kPi * (k + 1) * s + phase[1][k]);
    }
    p.x += rng.normal(0, jitter), p.y += rng.normal(0, jitter);
    // The hook bends the first / last 8% of the stroke away: the pen lands or lifts with a flick.
    const double lead = hook_start ? std::max(0.0, 1 - tau / 0.08) : 0.0;
    const double tail = hook_end ? std::max(0.0, 1 - (1 - tau) / 0.08) : 0.0;
    p.x += hook_len * (lead * lead * std::cos(hook_angle[0]) + tail * tail * std::cos(hook_angle[1]));
    p.y += hook_len * (lead * lead * std::sin(hook_angle[0]) + tail * tail * std::sin(hook_angle[1]));
    return p;
  }
};

// The point at arc position `arc` of a dense path, averaged over the hand's smoothing window
// (wrapping round a loop, clamped on an open path).
Point2 smoothed(const Polyline& dense, bool loop, double arc, int smooth) {
  const int n = static_cast<int>(dense.size()) - (loop ? 1 : 0);
  const double pos = (loop ? arc - std::floor(arc) : std::clamp(arc, 0.0, 1.0)) * (loop ? n : n - 1);
  const int centre = static_cast<int>(std::floor(pos));
  Point2 p{0, 0};
  for (int k = -smooth; k <= smooth; ++k) {
    const int i = loop ? ((centre + k) % n + n) % n : std::clamp(centre + k, 0, n - 1);
    p.x += dense[i].x, p.y += dense[i].y;
  }
  return {p.x / (2 * smooth + 1), p.y / (2 * smooth + 1)};
}

// One stroke along a dense path (unit coordinates): a loop from a random start either way
// round, with overshoot or a gap; an open path end to end. Times from t0, in ms.
Stroke draw_one(const Polyline& dense, bool loop, bool reverse, const Placement& place, double tilt, double r,
                double scale, Rng& rng, double& t) {
  const Hand hand(rng, r, static_cast<int>(dense.size()), scale);
  const double start = loop ? rng.uniform() : 0.0;
  const double coverage = loop ? 1.0 + rng.uniform(-0.12, 0.15) * r : 1.0;
  const int points = std::max(8, static_cast<int>(rng.integer(30, 160) * (loop ? 1.0 : 0.4 + 0.6 * scale)));
  const double dt = rng.uniform(6, 18);
  Stroke out;
  for (int i = 0; i < points; ++i) {
    const double tau = static_cast<double>(i) / (points - 1), s = hand.arc_at(tau);
    const double arc = loop ? start + (reverse ? -1 : 1) * coverage * s : (reverse ? 1 - s : s);
    const Point2 p = hand.disturb(smoothed(dense, loop, arc, loop ? hand.smooth : 0), s, tau, rng);
    const Point2 q = place(p, tilt);
    out.push_back({q.x, q.y, t + i * dt});
  }
  t += points * dt;
  return out;
}
}  // namespace

Polyline clean_outline(const ShapeSpec& shape, int k, int n) {
  const Polyline& o = shape.outlines[k];
  return shape.closed ? resample_closed(is_loop(o) ? Polyline(o.begin(), o.end() - 1) : o, n) : resample_open(o, n);
}

Stroke HumanDrawing::joined() const { return strokes.size() == 1 ? strokes[0] : join_strokes(strokes); }

HumanDrawing human_like_drawing(const Vocabulary& vocabulary, int shape, Rng& rng, const HumanStrokeOptions& o) {
  const ShapeSpec& spec = vocabulary.shapes[shape];
  const double r = o.roughness;
  constexpr int kDense = 600;
  HumanDrawing h;
  h.shape = shape;
  // Which style: a drawn style, or a clean outline in one stroke.
  std::vector<Polyline> strokes;
  if (!spec.drawn.empty()) {
    const DrawnStyle& style = spec.drawn[rng.integer(0, static_cast<int>(spec.drawn.size()) - 1)];
    h.outline = style.outline;
    strokes = style.strokes;
  } else {
    h.outline = rng.integer(0, static_cast<int>(spec.outlines.size()) - 1);
    strokes = {spec.outlines[h.outline]};
  }

  // Place, size, aspect and turn: this is the "true" shape the person had in mind. Open marks
  // keep their proportions but for the width of an arrow's head.
  Placement place;
  const double size = rng.uniform(30, 300);  // half-size in pixels
  const double aspect = spec.closed ? std::exp(rng.uniform(-0.4, 0.4)) : std::exp(rng.uniform(-0.5, 0.3));
  place.sx = spec.closed ? size * std::sqrt(aspect) : size;
  place.sy = spec.closed ? size / std::sqrt(aspect) : size * aspect;
  place.centre = {rng.uniform(-400, 800), rng.uniform(-400, 800)};
  place.y_sign = o.y_down ? -1 : 1;
  if (o.turn_probability < 0) {
    h.turn_deg = o.turn_deg;
  } else if (spec.turns && rng.uniform() < o.turn_probability) {
    h.turn_deg = rng.uniform(-180, 180);
  }
  place.turn = h.turn_deg * kPi / 180;
  const double tilt = rng.uniform(-8, 8) * r * kPi / 180;  // the hand's error, as the wobble is
  for (const Point2& p : clean_outline(spec, h.outline, kDense)) h.truth.push_back(place(p));

  double t = rng.uniform(0, 5000);
  const double total = path_length(spec.outlines[h.outline]);
  for (const Polyline& s : strokes) {
    const bool loop = is_loop(s);
    const Polyline dense = loop ? resample_closed(Polyline(s.begin(), s.end() - 1), kDense) : resample_open(s, kDense);
    // Open strokes go either way; a loop's direction is chosen inside draw_one.
    const bool reverse = rng.uniform() < (strokes.size() == 1 && !loop ? 0.5 : loop ? 0.5 : 0.3);
    const double scale = std::clamp(path_length(s) / std::max(total, 1e-12), 0.2, 1.0);
    h.strokes.push_back(draw_one(dense, loop, reverse, place, tilt, r, scale, rng, t));
    t += rng.uniform(80, 400);  // the pen is lifted
  }
  return h;
}

}  // namespace gancnmp
