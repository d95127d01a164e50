// Behaviour of the shipped models (web/models/): human-like strokes of every class, from a
// random start point in either direction at a random place and size, are corrected into the
// right shape, closer to the true shape than the stroke was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "classify.hpp"
#include "grouping.hpp"
#include "model_file.hpp"
#include "shape_ops.hpp"

namespace gancnmp {
namespace {

Model load_shipped(const std::string& name) {
  std::ifstream in(std::string(GANCNMP_SOURCE_DIR) + "/web/models/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return model_from_json(ss.str()).model;
}

class ShippedModel : public ::testing::TestWithParam<const char*> {
 protected:
  static const Model& model(const std::string& name) {
    static std::map<std::string, Model> cache;
    if (!cache.count(name)) cache.emplace(name, load_shipped(name));
    return cache.at(name);
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Stroke head(const Stroke& s, double share) {
  return Stroke(s.begin(), s.begin() + static_cast<long>(share * s.size()));
}

TEST_P(ShippedModel, CorrectsHumanLikeStrokesOfEveryClassCloserToTheTrueShape) {
  const Model& m = model(GetParam());
  Rng rng(2024);
  for (ShapeClass c : kAllShapes) {
    int right = 0, closer = 0;
    const int n = 40;
    std::vector<double> out_errors, raw_errors;
    for (int i = 0; i < n; ++i) {
      const HumanStroke h = human_like_stroke(c, rng);
      const ShapeResult r = correct(m, h.stroke);
      right += classify_outline(r.points, true).shape == c;
      out_errors.push_back(shape_error(r.points, h.truth));
      raw_errors.push_back(shape_error(positions(h.stroke), h.truth));
      closer += out_errors.back() < raw_errors.back();
      EXPECT_LT(distance(r.points.front(), r.points.back()), 1e-9);  // closed
      // At the stroke's place and size.
      EXPECT_NEAR(extent(r.points) / extent(h.truth), 1.0, 0.2);
    }
    EXPECT_GE(right, n * 95 / 100) << shape_name(c);
    // A tilted triangle's bounding box is off its true centre (turning an uneven shape moves its
    // box), and the result sits on the box's centre: more than half, not nearly all, end closer.
    EXPECT_GE(closer, n * (c == ShapeClass::triangle ? 50 : 85) / 100) << shape_name(c);
    EXPECT_LT(median(out_errors), median(raw_errors)) << shape_name(c);
  }
}

TEST_P(ShippedModel, CompletesTheRestOfAPartialStroke) {
  const Model& m = model(GetParam());
  Rng rng(77);
  int right = 0, total = 0;
  for (ShapeClass c : kAllShapes)
    for (int i = 0; i < 25; ++i) {
      const HumanStroke h = human_like_stroke(c, rng);
      const double share = rng.uniform(0.55, 0.8);
      const ShapeResult r = complete(m, head(h.stroke, share));
      right += classify_outline(r.points, true).shape == c;
      ++total;
      EXPECT_GT(r.fraction, 0.2);
      EXPECT_LE(r.fraction, 1.0);
    }
  EXPECT_GE(right, total * 85 / 100);
}

TEST_P(ShippedModel, IsMoreConfidentAboutShapesThanAboutZigzagsAndLines) {
  const Model& m = model(GetParam());
  Rng rng(5);
  const ShapeResult square = correct(m, human_like_stroke(ShapeClass::square, rng).stroke);
  Stroke zigzag, line;
  for (int i = 0; i <= 60; ++i) {
    zigzag.push_back({i * 5.0, (i / 10) % 2 ? 60.0 - (i % 10) * 6 : (i % 10) * 6.0, NAN});
    line.push_back({i * 5.0, i * 0.5, NAN});
  }
  EXPECT_GT(square.confidence, 0.5);
  EXPECT_LT(correct(m, zigzag).confidence, 0.5);
  EXPECT_LT(correct(m, line).confidence, 0.5);
}

TEST_P(ShippedModel, BeatsAnUntrainedNetwork) {
  const Model untrained = untrained_model();
  Rng rng(3);
  double err_trained = 0, err_untrained = 0;
  for (int i = 0; i < 20; ++i) {
    const HumanStroke h = human_like_stroke(kAllShapes[i % 4], rng);
    err_trained += shape_error(correct(model(GetParam()), h.stroke).points, h.truth);
    err_untrained += shape_error(correct(untrained, h.stroke).points, h.truth);
  }
  EXPECT_LT(err_trained, 0.5 * err_untrained);
}

TEST_P(ShippedModel, CorrectsADiamondDrawnAsTwoVsAsOneDiamond) {
  Stroke v1, v2;
  for (int i = 0; i <= 20; ++i) {
    const double a = i / 20.0;
    v1.push_back({a < 0.5 ? 2 * a * 50 : 50 + (a - 0.5) * 2 * 50, a < 0.5 ? 50 - 2 * a * 50 : (a - 0.5) * 2 * 50, NAN});
    v2.push_back({a < 0.5 ? 2 * a * 50 : 50 + (a - 0.5) * 2 * 50, a < 0.5 ? 50 + 2 * a * 50 : 100 - (a - 0.5) * 2 * 50, NAN});
  }
  const ShapeResult r = correct_group(model(GetParam()), {v1, v2});
  EXPECT_EQ(classify_outline(r.points, true).shape, ShapeClass::diamond);
  EXPECT_GT(r.confidence, 0.5);
}

TEST_P(ShippedModel, CorrectsAGemDrawnInStrokesWithFacetsAsADiamond) {
  // How people draw "a diamond" (Quick, Draw!): a flat top, two shoulders, a point at the
  // bottom, and facet lines inside; here in three outline strokes and a facet (y down).
  const auto line = [](std::vector<Point2> corners) {
    Stroke s;
    for (std::size_t k = 0; k + 1 < corners.size(); ++k)
      for (int i = 0; i < 10; ++i) {
        const double a = i / 10.0;
        s.push_back({corners[k].x + a * (corners[k + 1].x - corners[k].x),
                     corners[k].y + a * (corners[k + 1].y - corners[k].y), NAN});
      }
    s.push_back({corners.back().x, corners.back().y, NAN});
    return s;
  };
  const std::vector<Stroke> gem = {line({{-30, 0}, {30, 0}}), line({{30, 0}, {50, 25}, {0, 100}}),
                                   line({{0, 100}, {-50, 25}, {-30, 0}}), line({{-50, 25}, {50, 25}})};
  const ShapeResult r = correct_group(model(GetParam()), gem);
  EXPECT_EQ(classify_outline(r.points, true).shape, ShapeClass::diamond);
}

TEST_P(ShippedModel, DecisiveResultIsACleanShapeWhereTheNetworkBlends) {
  const Model& m = model(GetParam());
  // A stroke between two classes: a full circle (superellipse |x|^3 + |y|^3 = 1). The
  // network's own output for it blends circle and square; the decisive result is the model's
  // clean shape of one class, within 1% (of the size) of an ideal shape.
  Stroke full_circle;
  for (int i = 0; i < 120; ++i) {
    const double th = 6.283185307179586 * i / 119, c = std::cos(th), s = std::sin(th);
    const double len = std::cbrt(std::pow(std::fabs(c), 3) + std::pow(std::fabs(s), 3));
    full_circle.push_back({200 + 80 * c / len, 150 + 80 * s / len, NAN});
  }
  ShapeOptions network_output;
  network_output.decisive = false;
  const ShapeResult decisive = correct(m, full_circle), blended = correct(m, full_circle, network_output);
  EXPECT_EQ(decisive.shape, blended.shape);
  EXPECT_LT(classify_outline(decisive.points, true).distance, 0.01);
  EXPECT_LT(2 * classify_outline(decisive.points, true).distance, classify_outline(blended.points, true).distance);
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModel, ::testing::Values("gan-cnmp.json", "cnmp.json"));

}  // namespace
}  // namespace gancnmp
