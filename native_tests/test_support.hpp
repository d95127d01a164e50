// Small helpers shared by the tests: the shipped models, clean outlines turned and placed,
// polylines as strokes. No stroke generator here: drawings come from core/shapes.hpp.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gancnmp.hpp"
#include "rng.hpp"

namespace gancnmp::testing_support {

constexpr double kPi = 3.14159265358979323846;

// Two training runs that should be one (a run resumed from a checkpoint and the run straight
// through; a run without a setting and one with it off) give exactly the same losses for
// `steps` more steps, and the same weights after them.
inline void expect_the_same_run(Trainer& a, Trainer& b, int steps) {
  for (int i = 0; i < steps; ++i) {
    const StepLosses x = a.step(), y = b.step();
    EXPECT_EQ(x.rec, y.rec);
    EXPECT_EQ(x.d, y.d);
    EXPECT_EQ(x.g, y.g);
  }
  EXPECT_EQ(a.snapshot().cnmp.params, b.snapshot().cnmp.params);
  const Model ma = a.snapshot(), mb = b.snapshot();
  ASSERT_EQ(ma.discriminator.has_value(), mb.discriminator.has_value());
  if (ma.discriminator) EXPECT_EQ(ma.discriminator->params, mb.discriminator->params);
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A model of web/models/, loaded once per test binary.
inline const Model& shipped_model(const std::string& name) {
  static std::map<std::string, Model> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, model_from_json(slurp(std::string(GANCNMP_SOURCE_DIR) + "/web/models/" + name)).model).first;
  return it->second;
}

// The difference a - b of two angles in degrees, wrapped into [-period / 2, period / 2).
inline double angle_gap(double a, double b, double period = 360) {
  const double d = std::fmod(a - b, period);
  const double w = d < 0 ? d + period : d;
  return w >= period / 2 ? w - period : w;
}

// A polyline (y up, about the origin) turned counter-clockwise by `deg`, scaled by `size`
// and placed at `centre` in screen coordinates (y down), as a user would have drawn it.
inline Polyline on_screen(const Polyline& p, double deg, double size = 80, Point2 centre = {300, 200}) {
  const double a = deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  Polyline out;
  for (const Point2& q : p) out.push_back({centre.x + size * (c * q.x - s * q.y), centre.y - size * (s * q.x + c * q.y)});
  return out;
}

// Points without times (NaN: unknown).
inline Stroke as_stroke(const Polyline& p) {
  Stroke s;
  for (const Point2& q : p) s.push_back({q.x, q.y, NAN});
  return s;
}

// A straight stroke of n points from a to b.
inline Stroke straight(Point2 a, Point2 b, int n = 40) {
  Stroke s;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    s.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), 10.0 * i});
  }
  return s;
}

inline bool all_finite(const Polyline& p) {
  for (const Point2& q : p)
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) return false;
  return true;
}

// What every result handed to a user must be: finite, confidence in [0, 1], angle_deg in
// (-180, 180], a shape of the model's vocabulary, closed when that shape is. (shape_ops.hpp
// promises M points for a closed shape; a clean drawn style, a star given back as a pentagram,
// has its own few.)
inline void expect_sane(const ShapeResult& r, const Model& m) {
  ASSERT_FALSE(r.points.empty());
  ASSERT_TRUE(all_finite(r.points));
  ASSERT_TRUE(all_finite(r.sigma));
  ASSERT_EQ(r.sigma.size(), r.points.size());
  for (const Point2& s : r.sigma) ASSERT_TRUE(s.x >= 0 && s.y >= 0);
  ASSERT_TRUE(std::isfinite(r.confidence) && r.confidence >= 0 && r.confidence <= 1) << r.confidence;
  ASSERT_TRUE(std::isfinite(r.angle_deg) && r.angle_deg > -180 && r.angle_deg <= 180) << r.angle_deg;
  ASSERT_TRUE(std::isfinite(r.fit_error) && r.fit_error >= 0);
  ASSERT_TRUE(std::isfinite(r.fraction) && r.fraction >= 0 && r.fraction <= 1);
  const int s = m.vocabulary.find(r.shape);
  ASSERT_GE(s, 0) << r.shape;
  ASSERT_EQ(r.closed, m.vocabulary.shapes[s].closed);
  if (r.closed) {  // M points, or a clean drawn style's path
    ASSERT_GE(r.points.size(), 4u);
    ASSERT_EQ(distance(r.points.front(), r.points.back()), 0);
  } else {
    ASSERT_GE(r.points.size(), 2u);
  }
}

// A batch of drawings of `obs_counts` random observations each (t in [0, 1), x and y in
// [-0.5, 0.5)), every one queried at `queries` evenly spaced times from 0 to 1.
inline CnmpBatch<float> random_batch(Rng& rng, const std::vector<int>& obs_counts, int queries) {
  CnmpBatch<float> batch;
  batch.obs_count = obs_counts;
  batch.queries_per_drawing = queries;
  int rows = 0;
  for (const int n : obs_counts) rows += n;
  batch.obs.resize(rows, 3);
  for (int i = 0; i < rows; ++i)
    batch.obs.row(i) << float(rng.uniform()), float(rng.uniform(-0.5, 0.5)), float(rng.uniform(-0.5, 0.5));
  const int drawings = static_cast<int>(obs_counts.size());
  batch.query_t.resize(drawings * queries, 1);
  for (int i = 0; i < drawings * queries; ++i) batch.query_t(i, 0) = float(i % queries) / float(queries - 1);
  return batch;
}

}  // namespace gancnmp::testing_support
