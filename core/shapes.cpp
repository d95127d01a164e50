#include "shapes.hpp"

#include <algorithm>
#include <cmath>

#include "errors.hpp"

namespace gancnmp {

namespace {
constexpr double kPi = 3.14159265358979323846;

Polyline polygon(const std::vector<Point2>& vertices, int n) {
  Polyline loop = vertices;
  loop.push_back(vertices.front());
  return resample_open(loop, n);
}
// How people draw each shape, beyond a noisy copy of the ideal one (seen in real drawings):
// circles fuller than round; squares a little skewed; diamonds as kites (the side corners
// above the middle) or as gems (a flat top above wide shoulders). y up, within [-1, 1]^2,
// the same extremes as the ideal shape.
Polyline drawn_style(ShapeClass c, Rng& rng, double r, int n) {
  const double k = std::min(r, 1.5);
  switch (c) {
    case ShapeClass::circle: {
      // Fuller than round: a superellipse |x|^e + |y|^e = 1.
      const double e = 2.0 + rng.uniform(0, 0.7) * k;
      Polyline out = ideal_shape(c, 1.0, n);
      for (Point2& p : out) {
        const double len = std::pow(std::pow(std::fabs(p.x), e) + std::pow(std::fabs(p.y), e), 1.0 / e);
        p.x /= len, p.y /= len;
      }
      return out;
    }
    case ShapeClass::square: {
      // The top and bottom differ a little in width.
      const double skew = rng.uniform(-0.08, 0.08) * k;
      Polyline out = ideal_shape(c, 1.0, n);
      for (Point2& p : out) p.x *= 1.0 + skew * p.y;
      return out;
    }
    case ShapeClass::diamond: {
      const double side_y = rng.uniform(-0.1, 0.35) * k;  // a kite: the side corners higher
      if (rng.uniform() < 0.35 * k) {
        const double top = rng.uniform(0.25, 0.65);  // half-width of the gem's flat top
        return polygon({{0, 1}, {top, 1}, {1, side_y + 0.2}, {0, -1}, {-1, side_y + 0.2}, {-top, 1}}, n);
      }
      return polygon({{0, 1}, {1, side_y}, {0, -1}, {-1, side_y}}, n);
    }
    case ShapeClass::triangle: break;
  }
  return ideal_shape(c, 1.0, n);
}

}  // namespace

const char* shape_name(ShapeClass c) {
  switch (c) {
    case ShapeClass::circle: return "circle";
    case ShapeClass::square: return "square";
    case ShapeClass::triangle: return "triangle";
    case ShapeClass::diamond: return "diamond";
  }
  return "?";
}

ShapeClass shape_from_name(const std::string& name) {
  for (ShapeClass c : kAllShapes)
    if (name == shape_name(c)) return c;
  throw InputError("unknown shape '" + name + "' (known: circle, square, triangle, diamond)");
}

Polyline ideal_shape(ShapeClass c, double s, int n) {
  switch (c) {
    case ShapeClass::circle: {
      Polyline out(n);
      for (int j = 0; j < n; ++j) {
        const double th = kPi / 2 - 2 * kPi * j / (n - 1);
        out[j] = {s * std::cos(th), s * std::sin(th)};
      }
      out.back() = out.front();
      return out;
    }
    case ShapeClass::square: return polygon({{0, s}, {s, s}, {s, -s}, {-s, -s}, {-s, s}}, n);
    case ShapeClass::triangle: {
      std::vector<Point2> v;
      for (double deg : {90.0, -30.0, 210.0}) v.push_back({s * std::cos(deg * kPi / 180), s * std::sin(deg * kPi / 180)});
      return polygon(v, n);
    }
    case ShapeClass::diamond: return polygon({{0, s}, {s, 0}, {0, -s}, {-s, 0}}, n);
  }
  return {};
}

std::vector<PaperShape> paper_shapes(int M) {
  std::vector<PaperShape> out;
  for (ShapeClass c : {ShapeClass::square, ShapeClass::triangle, ShapeClass::circle, ShapeClass::diamond})
    for (int k = 0; k < 10; ++k) {
      const double s = 0.1 + 0.4 * k / 9.0;
      out.push_back({c, s, ideal_shape(c, s, M)});
    }
  return out;
}

HumanStroke human_like_stroke(ShapeClass c, Rng& rng, const HumanStrokeOptions& o) {
  const double r = o.roughness;
  constexpr int kDense = 600;
  const Polyline unit = drawn_style(c, rng, r, kDense);

  // Place, size, aspect and a slight tilt: this is the "true" shape the person had in mind.
  const double size = rng.uniform(30, 300);  // half-size in pixels
  const double aspect = std::exp(rng.uniform(-0.4, 0.4));
  const double tilt = rng.uniform(-8, 8) * r * kPi / 180;
  const Point2 centre{rng.uniform(-400, 800), rng.uniform(-400, 800)};
  const double ys = o.y_down ? -1 : 1;
  auto place = [&](Point2 p, double turn) {
    const double x = p.x * size * std::sqrt(aspect), y = p.y * size / std::sqrt(aspect);
    return Point2{centre.x + std::cos(turn) * x - std::sin(turn) * y, centre.y + ys * (std::sin(turn) * x + std::cos(turn) * y)};
  };
  HumanStroke h;
  h.shape = c;
  // The intended shape is upright; the tilt is the hand's error, as the wobble is.
  const Polyline ideal = ideal_shape(c, 1.0, kDense);
  h.truth.reserve(ideal.size());
  for (const Point2& p : ideal) h.truth.push_back(place(p, 0.0));

  // Where the pen starts, which way it goes, and how far past (or short of) the start it stops.
  const double start = rng.uniform();
  const double dir = rng.uniform() < 0.5 ? 1.0 : -1.0;
  const double coverage = 1.0 + rng.uniform(-0.12, 0.15) * r;
  // Rounded corners: the hand cuts corners, a moving average over a few % of the perimeter.
  const int smooth = static_cast<int>(rng.uniform(0, 0.025) * r * kDense);
  // Slow wobble (three harmonics per axis, in units of the size) plus a little jitter.
  double amp[2][3], phase[2][3];
  for (int d = 0; d < 2; ++d)
    for (int k = 0; k < 3; ++k) amp[d][k] = rng.uniform(0, 0.05 / (k + 1)) * r, phase[d][k] = rng.uniform(0, 2 * kPi);
  const double jitter = 0.006 * r;
  // Uneven speed: the pen's arc position is a warped function of time.
  const double warp = rng.uniform(0, 0.6), warp_phase = rng.uniform(0, 2 * kPi);
  const int points = rng.integer(30, 160);
  const double dt = rng.uniform(6, 18);
  const double t0 = rng.uniform(0, 5000);

  // A hook at the start or end: the pen lands or lifts with a short flick.
  const bool hook_start = rng.uniform() < 0.25 * r, hook_end = rng.uniform() < 0.25 * r;
  const double hook_len = rng.uniform(0.03, 0.12), hook_angle[2] = {rng.uniform(0, 2 * kPi), rng.uniform(0, 2 * kPi)};

  for (int i = 0; i < points; ++i) {
    const double tau = static_cast<double>(i) / (points - 1);
    const double s = tau + warp * std::sin(2 * kPi * tau + warp_phase) / (2 * kPi) - warp * std::sin(warp_phase) / (2 * kPi);
    const double arc = start + dir * coverage * s;
    // Average over the smoothing window around `arc` on the dense unit shape.
    Point2 p{0, 0};
    const int centre_i = static_cast<int>(std::floor((arc - std::floor(arc)) * (kDense - 1)));
    for (int k = -smooth; k <= smooth; ++k) {
      const Point2 q = unit[((centre_i + k) % (kDense - 1) + (kDense - 1)) % (kDense - 1)];
      p.x += q.x, p.y += q.y;
    }
    p.x /= (2 * smooth + 1), p.y /= (2 * smooth + 1);
    for (int k = 0; k < 3; ++k) {
      p.x += amp[0][k] * std::sin(2 * kPi * (k + 1) * s + phase[0][k]);
      p.y += amp[1][k] * std::sin(2 * kPi * (k + 1) * s + phase[1][k]);
    }
    p.x += rng.normal(0, jitter), p.y += rng.normal(0, jitter);
    // The hook bends the first / last 8% of the stroke away.
    const double lead = hook_start ? std::max(0.0, 1 - tau / 0.08) : 0.0;
    const double tail = hook_end ? std::max(0.0, 1 - (1 - tau) / 0.08) : 0.0;
    p.x += hook_len * (lead * lead * std::cos(hook_angle[0]) + tail * tail * std::cos(hook_angle[1]));
    p.y += hook_len * (lead * lead * std::sin(hook_angle[0]) + tail * tail * std::sin(hook_angle[1]));
    const Point2 q = place(p, tilt);
    h.stroke.push_back({q.x, q.y, t0 + i * dt});
  }
  return h;
}

}  // namespace gancnmp
