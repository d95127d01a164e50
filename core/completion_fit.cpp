#include "completion_fit.hpp"

#include <algorithm>
#include <cmath>

#include "canonical.hpp"
#include "vocabulary.hpp"

namespace gancnmp {

namespace {

// Least squares p ~= A q + c over matched points; false when q spans no area.
bool fit_affine(const std::vector<Point2>& q, const std::vector<Point2>& p, Affine& m) {
  const double n = static_cast<double>(q.size());
  Point2 qm{0, 0}, pm{0, 0};
  for (std::size_t i = 0; i < q.size(); ++i) qm.x += q[i].x / n, qm.y += q[i].y / n, pm.x += p[i].x / n, pm.y += p[i].y / n;
  double sxx = 0, sxy = 0, syy = 0, px_x = 0, px_y = 0, py_x = 0, py_y = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double x = q[i].x - qm.x, y = q[i].y - qm.y, u = p[i].x - pm.x, v = p[i].y - pm.y;
    sxx += x * x, sxy += x * y, syy += y * y;
    px_x += u * x, px_y += u * y, py_x += v * x, py_y += v * y;
  }
  const double det = sxx * syy - sxy * sxy;
  if (det <= 1e-12 * (sxx + syy) * (sxx + syy)) return false;
  m.a = (px_x * syy - px_y * sxy) / det, m.b = (px_y * sxx - px_x * sxy) / det;
  m.c = (py_x * syy - py_y * sxy) / det, m.d = (py_y * sxx - py_x * sxy) / det;
  m.tx = pm.x - m.a * qm.x - m.b * qm.y, m.ty = pm.y - m.c * qm.x - m.d * qm.y;
  return true;
}

// A map that only turns and stretches along the shape's axes (no mirror, no strong shear or
// squash), and turns only as much as the shape may.
bool plausible(const Affine& m, const ShapeSpec& spec) {
  const double det = m.a * m.d - m.b * m.c;
  if (det <= 0) return false;  // mirror images are not the same shape
  const double sx = std::hypot(m.a, m.c), sy = std::hypot(m.b, m.d);
  if (sx > 6 * sy || sy > 6 * sx) return false;
  const double shear = std::fabs(m.a * m.b + m.c * m.d) / (sx * sy);  // cosine between the axes
  if (shear > 0.35) return false;
  return spec.turns || std::fabs(std::atan2(m.c, m.a)) * 180 / 3.14159265358979323846 <= kUprightTolerance;
}

}  // namespace

CompletionFit best_completion_fit(const Model& model, const Polyline& partial, double y_sign) {
  constexpr int K = 32;
  const Polyline pts = resample_open(partial, K);
  const double size = std::max(extent(pts), 1e-12);
  std::vector<Point2> p(K), q(K);
  for (int i = 0; i < K; ++i) p[i] = {pts[i].x, y_sign * pts[i].y};  // y up, like the model frame

  CompletionFit best;
  constexpr int kPhases = 48;
  for (int s = 0; s < static_cast<int>(model.vocabulary.shapes.size()); ++s) {
    const ShapeSpec& spec = model.vocabulary.shapes[s];
    if (!spec.closed) continue;  // open marks are completed by correcting them (complete())
    for (int k = 0; k < static_cast<int>(spec.outlines.size()); ++k)
      for (int ph = 0; ph < kPhases; ++ph)
        for (int fr = 0; fr <= 15; ++fr)
          for (int dir = 0; dir < 2; ++dir) {
            const double phase = static_cast<double>(ph) / kPhases, fraction = 0.25 + 0.05 * fr;
            for (int i = 0; i < K; ++i) {
              const double step = fraction * i / (K - 1);
              q[i] = point_at_time(model.templates_by_arc[s][k], dir ? phase - step : phase + step);
            }
            Affine m;
            if (!fit_affine(q, p, m) || !plausible(m, spec)) continue;
            double sse = 0;
            for (int i = 0; i < K; ++i) {
              const Point2 e = m(q[i]);
              sse += (e.x - p[i].x) * (e.x - p[i].x) + (e.y - p[i].y) * (e.y - p[i].y);
            }
            const double err = std::sqrt(sse / K) / size;
            if (err < best.error) best = {s, k, phase, fraction, dir == 1, m, err};
          }
  }
  return best;
}

}  // namespace gancnmp
