#include "shape_ops.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "canonical.hpp"
#include "errors.hpp"

namespace gancnmp {

namespace {

// How far (in timesteps) a stroke may run ahead of or behind its result when measuring the fit.
constexpr int kFitWindow = 6;
// How far refit_frame may change the box's size (a factor 1 +- this) and place (in units of
// the box's size).
constexpr double kRefitScale = 0.05, kRefitShift = 0.03;
// decide_class: the weight of the stroke's own distance to each ideal shape beside the
// network output's distance to the model's clean shapes. On Quick, Draw! strokes the network
// alone named 88-95% of single strokes rightly (varying from one training run to another),
// the stroke alone 94%, the two together 95-96% for every model tried, and 87-90% of
// multi-stroke shapes (network alone 76-85%).
constexpr double kStrokeEvidence = 4.0;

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

// The point of an M-point loop at time tau (in [0, 1), wrapping), by index interpolation:
// the model's output at time t belongs to the input at time t, whatever its arc length.
Point2 point_at_time(const Polyline& loop, double tau) {
  const int M = static_cast<int>(loop.size());
  tau -= std::floor(tau);
  const double x = tau * (M - 1);
  const int i = std::min(static_cast<int>(x), M - 2);
  const double a = x - i;
  return {loop[i].x + a * (loop[i + 1].x - loop[i].x), loop[i].y + a * (loop[i + 1].y - loop[i].y)};
}

// mu/sigma loops in the model frame -> result in user coordinates, from the user's start.
void to_user(const Polyline& mu, const Polyline& sigma, const Frame& f, double start, bool reversed,
             ShapeResult& r) {
  const int M = static_cast<int>(mu.size());
  r.points.resize(M);
  r.sigma.resize(M);
  for (int j = 0; j < M; ++j) {
    const double step = static_cast<double>(j) / (M - 1);
    const double tau = reversed ? start - step : start + step;
    r.points[j] = from_model(f, point_at_time(mu, tau));
    const Point2 s = point_at_time(sigma, tau);
    r.sigma[j] = {2 * f.hx * s.x, 2 * f.hy * s.y};
  }
  r.points.back() = r.points.front();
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
  CnmpCache<float> cache;
  cnmp_forward(model.cnmp, batch, cache);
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

namespace {
// Mean distance of a model-frame loop to the model's template of class c, point by point:
// both follow the model's timesteps.
double template_distance(const Model& model, const Polyline& loop, ShapeClass c) {
  const Polyline& tpl = model.templates[static_cast<int>(c)];
  double d = 0;
  for (std::size_t j = 0; j < loop.size(); ++j) d += distance(loop[j], tpl[j]);
  return d / static_cast<double>(loop.size());
}

// The class with the lowest score(c).
template <class Score> ShapeClass lowest(Score score) {
  ShapeClass best = ShapeClass::circle;
  double best_score = std::numeric_limits<double>::infinity();
  for (ShapeClass c : kAllShapes) {
    const double v = score(c);
    if (v < best_score) best_score = v, best = c;
  }
  return best;
}
}  // namespace

ShapeClass nearest_template(const Model& model, const Polyline& loop) {
  return lowest([&](ShapeClass c) { return template_distance(model, loop, c); });
}

ShapeClass decide_class(const Model& model, const Polyline& output, const Polyline& stroke) {
  return lowest([&](ShapeClass c) {
    return template_distance(model, output, c) +
           kStrokeEvidence * windowed_curve_distance(stroke, model.targets[static_cast<int>(c)], 3);
  });
}

double confidence_from_fit(double fit_error, double closure_gap) {
  // Calibrated so that 0.5 (a fit error of 11.7% of the size) keeps about 95% of the real
  // circles, squares, triangles and diamonds (Quick, Draw! single strokes). Decisive results,
  // being clean, sit a little farther from a sloppy stroke than the network's own output did:
  // the scale went from 0.13 to 0.14 with them.
  const double fit = std::exp(-std::pow(fit_error / 0.14, 2));
  // An open stroke (its ends far apart) is no closed shape: a line, a zigzag, a letter.
  const double open = closure_gap > 0.35 ? std::exp(-std::pow((closure_gap - 0.35) / 0.15, 2)) : 1.0;
  return fit * open;
}

namespace {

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
  std::vector<char> use(n, 1);
  std::vector<Point2> match(n), framed(n + 1);
  std::vector<double> res(n), inv_len2(n);
  double a[2] = {1, 1}, b[2] = {0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    // Nearest point of the (currently framed) result to each stroke point.
    for (int i = 0; i <= n; ++i) framed[i] = {a[0] * result[i].x + b[0], a[1] * result[i].y + b[1]};
    for (int i = 0; i < n; ++i) {
      const double dx = framed[i + 1].x - framed[i].x, dy = framed[i + 1].y - framed[i].y;
      inv_len2[i] = dx * dx + dy * dy > 0 ? 1.0 / (dx * dx + dy * dy) : 0.0;
    }
    for (int j = 0; j < n; ++j) {
      double best = INFINITY;
      for (int k = -kFitWindow; k <= kFitWindow; ++k) {
        const int i = ((j + k) % n + n) % n;
        const Point2 q0 = result[i], q1 = result[i + 1], p0 = framed[i], p1 = framed[i + 1];
        const double dx = p1.x - p0.x, dy = p1.y - p0.y;
        const double u = std::clamp(((stroke[j].x - p0.x) * dx + (stroke[j].y - p0.y) * dy) * inv_len2[i], 0.0, 1.0);
        const double ex = stroke[j].x - (p0.x + u * dx), ey = stroke[j].y - (p0.y + u * dy);
        if (ex * ex + ey * ey < best)
          best = ex * ex + ey * ey, match[j] = {q0.x + u * (q1.x - q0.x), q0.y + u * (q1.y - q0.y)}, res[j] = best;
      }
    }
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
        const double q = axis ? match[j].y : match[j].x, p = axis ? stroke[j].y : stroke[j].x;
        sq += q, sp += p, sqq += q * q, sqp += q * p, cnt += 1;
      }
      const double var = sqq - sq * sq / cnt;
      a[axis] = var > 1e-9 ? std::clamp((sqp - sq * sp / cnt) / var, 1 - kRefitScale, 1 + kRefitScale) : 1.0;
      b[axis] = std::clamp((sp - a[axis] * sq) / cnt, -kRefitShift, kRefitShift);
    }
  }
  Frame g = f;
  g.cx = f.cx + 2 * f.hx * b[0];
  g.hx = f.hx * a[0];
  g.cy = f.cy + f.y_sign * 2 * f.hy * b[1];
  g.hy = f.hy * a[1];
  return g;
}

}  // namespace

ShapeResult correct(const Model& model, const Stroke& raw, const ShapeOptions& o) {
  const Stroke stroke = checked(raw);
  const int M = model.config.timesteps;
  const CanonicalLoop c = canonicalise_closed(positions(stroke), M, o.y_down);
  const std::vector<float> t = model_times(M);
  Polyline mu, sigma;
  decode(model, t, c.points, mu, sigma);
  const ShapeClass shape = decide_class(model, mu, c.points);
  // The network's output for a stroke between two classes is a blend of them (a rounded
  // square for a full circle). Decisive: give the model's own output for the clean shape of
  // the class it is nearest to instead (sharp corners), still framed on the stroke.
  if (o.decisive) mu = model.templates[static_cast<int>(shape)];

  ShapeResult r;
  to_user(mu, sigma, refit_frame(c.frame, mu, c.points), c.user_start, c.reversed, r);
  r.shape = shape_name(shape);
  r.fit_error = std::max(windowed_curve_distance(c.points, mu, kFitWindow), windowed_curve_distance(mu, c.points, kFitWindow));
  r.confidence = c.aspect < kMinAspect ? 0.0 : confidence_from_fit(r.fit_error, c.closure_gap);
  return r;
}

std::vector<float> latent(const Model& model, const Stroke& raw, const ShapeOptions& o) {
  const Stroke stroke = checked(raw);
  const int M = model.config.timesteps;
  const CanonicalLoop c = canonicalise_closed(positions(stroke), M, o.y_down);
  const std::vector<float> t = model_times(M);
  CnmpBatch<float> batch = observation_batch(t, c.points, 1);
  CnmpCache<float> cache;
  cnmp_encode(model.cnmp, batch, cache);
  return std::vector<float>(cache.r.data(), cache.r.data() + cache.r.size());
}

namespace {

// One hypothesis for a partial stroke: which template, where on it the stroke began (phase,
// in time), which way it goes and how much of it is drawn; and the per-axis frame that best
// maps the template onto the stroke.
struct CompletionFit {
  int shape = 0;
  double phase = 0, fraction = 1;
  bool reversed = false;
  Frame frame;
  double error = std::numeric_limits<double>::infinity();  // rms distance / stroke size
};

// Least squares  p_i ~= a q_i + b  for one axis; returns (a, b).
std::pair<double, double> fit_axis(const std::vector<double>& q, const std::vector<double>& p) {
  const double n = static_cast<double>(q.size());
  double sq = 0, sp = 0, sqq = 0, sqp = 0;
  for (std::size_t i = 0; i < q.size(); ++i) sq += q[i], sp += p[i], sqq += q[i] * q[i], sqp += q[i] * p[i];
  const double var = sqq - sq * sq / n;
  const double a = var > 1e-12 ? (sqp - sq * sp / n) / var : 0.0;
  return {a, (sp - a * sq) / n};
}

CompletionFit best_completion_fit(const Model& model, const Polyline& partial, double y_sign) {
  constexpr int K = 32;
  const Polyline pts = resample_open(partial, K);
  const double size = std::max(extent(pts), 1e-12);
  std::vector<double> px(K), py(K), qx(K), qy(K);
  for (int i = 0; i < K; ++i) px[i] = pts[i].x, py[i] = y_sign * pts[i].y;  // y up, like the model frame

  CompletionFit best;
  constexpr int kPhases = 48;
  for (int shape = 0; shape < kShapeClasses; ++shape)
    for (int ph = 0; ph < kPhases; ++ph)
      for (int fr = 0; fr <= 15; ++fr)
        for (int dir = 0; dir < 2; ++dir) {
          const double phase = static_cast<double>(ph) / kPhases, fraction = 0.25 + 0.05 * fr;
          for (int i = 0; i < K; ++i) {
            const double step = fraction * i / (K - 1);
            const Point2 q = point_at_time(model.templates_by_arc[shape], dir ? phase - step : phase + step);
            qx[i] = q.x, qy[i] = q.y;
          }
          const auto [ax, bx] = fit_axis(qx, px);
          const auto [ay, by] = fit_axis(qy, py);
          // Mirror images and extreme squashing are not the same shape.
          if (ax <= 0 || ay <= 0 || ax > 6 * ay || ay > 6 * ax) continue;
          double sse = 0;
          for (int i = 0; i < K; ++i) sse += std::pow(ax * qx[i] + bx - px[i], 2) + std::pow(ay * qy[i] + by - py[i], 2);
          const double err = std::sqrt(sse / K) / size;
          if (err < best.error) {
            best = {shape, phase, fraction, dir == 1, {}, err};
            best.frame.cx = bx, best.frame.hx = ax / 2;
            best.frame.cy = y_sign * by, best.frame.hy = ay / 2, best.frame.y_sign = y_sign;
          }
        }
  return best;
}

}  // namespace

ShapeResult complete(const Model& model, const Stroke& raw, const ShapeOptions& o) {
  const Stroke stroke = checked(raw);
  const int M = model.config.timesteps;
  const Polyline partial = positions(stroke);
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
    uv[i] = to_model(fit.frame, pts[i]);
    t[i] = static_cast<float>(clock_time(uv[i]));
  }
  Polyline mu, sigma;
  decode(model, t, uv, mu, sigma);

  ShapeResult r;
  to_user(mu, sigma, fit.frame, t[0], fit.reversed, r);
  r.fraction = fit.fraction;
  r.shape = shape_name(nearest_template(model, mu));
  r.fit_error = mean_distance_to_curve(uv, mu);
  r.confidence = confidence_from_fit(r.fit_error, 0.0);
  return r;
}

}  // namespace gancnmp
