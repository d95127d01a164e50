#include "ordered_match.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gancnmp {

namespace {

struct Normalised {
  Polyline points;
  double scale = 1;
  Point2 centre{0, 0};
};

Normalised normalise(const Polyline& path) {
  Normalised n;
  n.points = resample_open(path, kOrderedPoints);
  for (const Point2& p : n.points) n.centre.x += p.x / kOrderedPoints, n.centre.y += p.y / kOrderedPoints;
  double sq = 0;
  for (Point2& p : n.points) {
    p = {p.x - n.centre.x, p.y - n.centre.y};
    sq += (p.x * p.x + p.y * p.y) / kOrderedPoints;
  }
  n.scale = std::max(std::sqrt(sq), 1e-12);
  for (Point2& p : n.points) p = {p.x / n.scale, p.y / n.scale};
  return n;
}

constexpr double kDegree = 3.14159265358979323846 / 180;

// The turn, stretch and distance that lay `a` best on `t` (both normalised, in order).
OrderedFit lay_on(const Polyline& a, const Polyline& t, double max_turn) {
  OrderedFit f;
  const std::size_t n = a.size();
  Polyline b(n);
  // Turn and stretch, each solved with the other fixed, twice: the least-squares turn of the
  // stretched stroke is the turn of the stroke against the template shrunk back.
  for (int round = 0; round < 2; ++round) {
    double dot = 0, cross = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 q{t[i].x / f.stretch_x, t[i].y / f.stretch_y};
      dot += a[i].x * q.x + a[i].y * q.y, cross += a[i].x * q.y - a[i].y * q.x;
    }
    // (the squared distance is a cosine of the turn's offset from the best one, so within a
    // limit the nearest allowed turn is the best allowed one)
    f.turn = std::clamp(std::atan2(cross, dot), -max_turn, max_turn);
    double bxt = 0, bxx = 0, byt = 0, byy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      b[i] = turned(a[i], f.turn);
      bxt += b[i].x * t[i].x, bxx += b[i].x * b[i].x, byt += b[i].y * t[i].y, byy += b[i].y * b[i].y;
    }
    // Per axis, then held within kMaxStretch of each other about their geometric mean; a
    // factor that comes out negative (the stroke goes the other way along that axis) is no
    // stretch: that axis keeps the other's.
    double sx = bxx > 1e-12 && bxt > 0 ? bxt / bxx : 0, sy = byy > 1e-12 && byt > 0 ? byt / byy : 0;
    if (sx <= 0 && sy <= 0) sx = sy = 1;
    if (sx <= 0) sx = sy;
    if (sy <= 0) sy = sx;
    const double g = std::sqrt(sx * sy), r = std::clamp(sx / sy, 1 / kMaxStretch, kMaxStretch);
    sx = g * std::sqrt(r), sy = g / std::sqrt(r);
    // Back to an rms radius of 1: the stretch changes the aspect only (a least-squares scale
    // below 1 would shrink every distance, a bad fit's most).
    double sq = 0;
    for (const Point2& p : b) sq += (sx * sx * p.x * p.x + sy * sy * p.y * p.y) / n;
    const double k = 1 / std::max(std::sqrt(sq), 1e-12);
    f.stretch_x = sx * k, f.stretch_y = sy * k;
  }
  for (Point2& p : b) p = {f.stretch_x * p.x, f.stretch_y * p.y};
  f.distance = banded_distance(b, t, kOrderedBand);
  return f;
}

// A drawn style's strokes one after the other, as drawn, turned by `turn` (radians).
Polyline joined(const DrawnStyle& style, double turn) {
  Polyline p;
  for (const Polyline& s : style.strokes)
    for (const Point2& q : s) p.push_back(turned(q, turn));
  return p;
}

// The ways a drawing's strokes may have been drawn: up to kMaxOrderedStrokes strokes in every
// order and direction, joined one after the other; more, as given (`joined`).
std::vector<Polyline> drawing_orders(const std::vector<Polyline>& strokes, const Polyline& joined) {
  if (strokes.size() < 2 || strokes.size() > static_cast<std::size_t>(kMaxOrderedStrokes)) return {joined};
  std::vector<Polyline> out;
  std::vector<int> order(strokes.size());
  std::iota(order.begin(), order.end(), 0);
  do {
    for (unsigned flips = 0; flips < (1u << strokes.size()); ++flips) {
      Polyline p;
      for (std::size_t k = 0; k < order.size(); ++k) {
        const Polyline& s = strokes[static_cast<std::size_t>(order[k])];
        if (flips >> k & 1u)
          p.insert(p.end(), s.rbegin(), s.rend());
        else
          p.insert(p.end(), s.begin(), s.end());
      }
      out.push_back(std::move(p));
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return out;
}

Polyline turned_all(const Polyline& line, double turn) {
  Polyline p;
  for (const Point2& q : line) p.push_back(turned(q, turn));
  return p;
}

// fit_in_order on a stroke already normalised (match_taught_marks normalises each drawing
// order once for all templates).
OrderedFit fit_normalised(const Normalised& s, const Polyline& signature, bool either_way, double max_turn_deg) {
  OrderedFit best;
  for (const bool reversed : {false, true}) {
    if (reversed && !either_way) break;
    Polyline a = s.points;
    if (reversed) std::reverse(a.begin(), a.end());
    OrderedFit f = lay_on(a, signature, max_turn_deg * kDegree);
    if (f.distance < best.distance) {
      best = f;
      best.reversed = reversed;
    }
  }
  best.scale = s.scale, best.centre = s.centre;
  return best;
}
}  // namespace

// Dynamic time warping in a band (see the header). Every path from (0, 0) to (n-1, n-1) has
// weights summing to 2n (a diagonal step moves along both paths and weighs 2, a step along one
// weighs 1, the first pair 2), so dividing by 2n is a weighted mean, and the straight path (i
// with i) is exactly the pointwise mean.
double banded_distance(const Polyline& a, const Polyline& t, int band) {
  const int n = static_cast<int>(a.size());
  // Rows of the cost table, kept two at a time, reused from call to call (a stroke is matched
  // against every template of every taught mark). A row is written only within its band and
  // the cell on each side of it, the ones the next row reads beyond this row's band: they are
  // infinite, as every cell outside the band is.
  thread_local std::vector<double> previous, current;
  if (static_cast<int>(previous.size()) < n) previous.resize(n), current.resize(n);
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - band), hi = std::min(n - 1, i + band);
    if (lo > 0) current[lo - 1] = INFINITY;
    for (int j = lo; j <= hi; ++j) {
      const double dx = a[i].x - t[j].x, dy = a[i].y - t[j].y, c = std::sqrt(dx * dx + dy * dy);
      double best = i == 0 && j == 0 ? 2 * c : INFINITY;
      if (i > 0 && j > 0) best = std::min(best, previous[j - 1] + 2 * c);
      if (i > 0) best = std::min(best, previous[j] + c);
      if (j > 0) best = std::min(best, current[j - 1] + c);
      current[j] = best;
    }
    if (hi + 1 < n) current[hi + 1] = INFINITY;
    std::swap(previous, current);
  }
  return previous[n - 1] / (2 * n);
}

MarkFeatures mark_features(const Polyline& drawn) {
  MarkFeatures f{};
  const Polyline p = resample_open(drawn, kOrderedPoints);
  // Where along the length the path goes farthest down, up, left and right.
  const Point2 ways[4] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
  for (int w = 0; w < 4; ++w) {
    int at = 0;
    for (int i = 1; i < kOrderedPoints; ++i)
      if (p[i].x * ways[w].x + p[i].y * ways[w].y > p[at].x * ways[w].x + p[at].y * ways[w].y) at = i;
    f[w] = static_cast<double>(at) / (kOrderedPoints - 1);
  }
  // Turning, along a coarser path: a hand's jitter turns a fine one everywhere a little. A
  // corner drawn round spreads its turn over a few points: the sharpest is the largest turn of
  // three in a row.
  constexpr int kCoarse = 32;
  const Polyline q = resample_open(drawn, kCoarse);
  double turns[kCoarse] = {};  // turns[i]: at point i (none at the ends)
  for (int i = 1; i + 1 < kCoarse; ++i) {
    const Point2 u{q[i].x - q[i - 1].x, q[i].y - q[i - 1].y}, v{q[i + 1].x - q[i].x, q[i + 1].y - q[i].y};
    turns[i] = std::atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y);
  }
  double total = 0, net = 0, sharpest = -1, length = 0;
  int corner = 0;
  for (int i = 1; i + 1 < kCoarse; ++i) {
    total += std::fabs(turns[i]), net += turns[i];
    const double around = std::fabs(turns[i] + turns[i - 1] + turns[i + 1]);
    if (around > sharpest) sharpest = around, corner = i;
  }
  for (int i = 1; i < kOrderedPoints; ++i) length += distance(p[i - 1], p[i]);
  const double half_turn = 3.14159265358979323846;
  f[4] = static_cast<double>(corner) / (kCoarse - 1);
  f[5] = total / half_turn, f[6] = net / half_turn;
  f[7] = length > 0 ? distance(p.front(), p.back()) / length : 0;
  return f;
}

double twin_log_odds(const std::vector<OrderedTemplate>& a, const std::vector<OrderedTemplate>& b, const MarkFeatures& x) {
  // Per measure: the means of the two marks' measured drawings and their pooled spread.
  MarkFeatures sum[2] = {}, squares[2] = {};
  int n[2] = {0, 0};
  for (int side = 0; side < 2; ++side)
    for (const OrderedTemplate& t : side ? b : a)
      if (t.features) {
        ++n[side];
        for (int k = 0; k < kMarkFeatures; ++k) sum[side][k] += (*t.features)[k], squares[side][k] += (*t.features)[k] * (*t.features)[k];
      }
  if (n[0] < 2 || n[1] < 2) return 0;
  double odds = 0;
  for (int k = 0; k < kMarkFeatures; ++k) {
    const double ma = sum[0][k] / n[0], mb = sum[1][k] / n[1];
    const double within = squares[0][k] - n[0] * ma * ma + squares[1][k] - n[1] * mb * mb;
    const double spread = std::max(std::sqrt(std::max(within, 0.0) / (n[0] + n[1] - 2)), kTwinSpreadFloor);
    if (std::fabs(ma - mb) < kTwinSeparation * spread) continue;
    odds += (ma - mb) / (spread * spread) * (x[k] - 0.5 * (ma + mb));
  }
  return odds;
}

Polyline ordered_signature(const Polyline& path, double* scale, Point2* centre) {
  Normalised n = normalise(path);
  if (scale) *scale = n.scale;
  if (centre) *centre = n.centre;
  return n.points;
}

OrderedFit fit_in_order(const Polyline& stroke, const Polyline& signature, bool either_way, double max_turn_deg) {
  return fit_normalised(normalise(stroke), signature, either_way, max_turn_deg);
}

OrderedTemplates ordered_templates(const Vocabulary& vocabulary) {
  OrderedTemplates out(vocabulary.shapes.size());
  for (std::size_t k = 0; k < vocabulary.shapes.size(); ++k) {
    const ShapeSpec& spec = vocabulary.shapes[k];
    if (!spec.taught || spec.closed) continue;
    std::vector<OrderedTemplate>& templates = out[k];
    double s = 0, c = 0;
    bool known = false;
    for (const DrawnStyle& style : spec.drawn) {
      const double turn = style.turn_deg.value_or(0) * kDegree;
      const Polyline drawn = joined(style, turn);
      std::optional<MarkFeatures> features;
      if (style.strokes.size() == 1 && style.turn_deg) features = mark_features(drawn);
      templates.push_back({ordered_signature(drawn), turn, style.turn_deg ? kMaxOrderedTurn : 180, features});
      if (style.turn_deg) s += std::sin(turn), c += std::cos(turn), known = true;
    }
    const double mean = known ? std::atan2(s, c) : 0;
    templates.push_back({ordered_signature(turned_all(spec.outlines[0], mean)), mean, known ? kMaxOrderedTurn : 180, std::nullopt});
  }
  return out;
}

OrderedFit match_taught_marks(const Vocabulary& vocabulary, const OrderedTemplates& templates, const Polyline& stroke,
                              const std::vector<Polyline>& strokes) {
  OrderedFit best, runner_up;
  if (templates.size() != vocabulary.shapes.size())
    throw std::logic_error("match_taught_marks: the templates are not this vocabulary's");
  std::vector<Normalised> orders;
  for (int k = 0; k < static_cast<int>(vocabulary.shapes.size()); ++k) {
    if (templates[k].empty()) continue;
    if (orders.empty())
      for (const Polyline& drawn : drawing_orders(strokes, stroke)) orders.push_back(normalise(drawn));
    const ShapeSpec& spec = vocabulary.shapes[k];
    // The shape's distance is the mean of its two nearest templates' (one odd drawing of the
    // teacher's, or another person's mark that happens to lie on it, decides less: on the real
    // gestures 0.7 points more named rightly than the nearest alone); the nearest places it.
    OrderedFit nearest;
    double second = INFINITY;
    for (const OrderedTemplate& t : templates[k]) {
      OrderedFit f;
      for (const Normalised& drawn : orders) {
        OrderedFit g = fit_normalised(drawn, t.signature, spec.symmetry == 1, t.max_turn_deg);
        if (g.distance < f.distance) f = g;
      }
      f.template_turn = t.turn;
      if (f.distance < nearest.distance) {
        second = nearest.distance;
        nearest = f;
      } else {
        second = std::min(second, f.distance);
      }
    }
    nearest.distance = 0.5 * (nearest.distance + second);  // every taught mark has its outline and a drawing
    nearest.shape = k;
    if (nearest.distance < best.distance) runner_up = best, best = nearest;
    else if (nearest.distance < runner_up.distance) runner_up = nearest;
  }
  // Near twins: the person's own drawings of the two say which measures tell them apart.
  if (runner_up.shape >= 0 && strokes.size() <= 1 && runner_up.distance < kTwinRatio * best.distance) {
    if (twin_log_odds(templates[best.shape], templates[runner_up.shape], mark_features(stroke)) < 0) best = runner_up;
  }
  return best;
}

double ordered_confidence(double distance) {
  return std::exp(-std::log(2.0) * (distance / kOrderedHalf) * (distance / kOrderedHalf));
}

Polyline place_in_order(const ShapeSpec& shape, const OrderedFit& fit) {
  // The drawings share the outline's reference pose and size, so the outline at the matched
  // template's turn, normalised by its own mean and radius, lies where that template does.
  const Polyline outline = turned_all(shape.outlines[0], fit.template_turn);
  double scale = 1;
  Point2 centre;
  ordered_signature(outline, &scale, &centre);
  Polyline out;
  for (const Point2& o : outline) {
    const Point2 q{(o.x - centre.x) / scale / fit.stretch_x, (o.y - centre.y) / scale / fit.stretch_y};
    const Point2 p = turned(q, -fit.turn);
    out.push_back({fit.centre.x + fit.scale * p.x, fit.centre.y + fit.scale * p.y});
  }
  return out;
}

}  // namespace gancnmp
