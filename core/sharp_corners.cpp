// outline_vertices and sharpen_corners (sharp_corners.hpp). A file of its own so that the page's
// WASM module can build it for size (wasm/CMakeLists.txt): it runs once per result.
#include "sharp_corners.hpp"

#include <cmath>
#include <initializer_list>

#include "pose.hpp"

namespace gancnmp {

OutlineVertices outline_vertices(const Polyline& reference) {
  OutlineVertices v;
  if (reference.size() < 3) return v;
  v.points = in_target_frame(reference, reference);
  if (v.points.size() > 1 && distance(v.points.front(), v.points.back()) <= 1e-9) v.points.pop_back();  // repeats the first
  const std::size_t n = v.points.size();
  for (std::size_t i = 0; i < n; ++i)
    if (std::fabs(signed_turn_deg(v.points[(i + n - 1) % n], v.points[i], v.points[(i + 1) % n])) >= kSharpCornerDeg)
      v.corners.push_back(i);
  return v;
}

int outline_turn_order(const Polyline& reference) {
  const OutlineVertices vertices = outline_vertices(reference);
  if (!vertices.polygon()) return 0;
  // The reference's own points (turned about their centroid in their pose, not the target
  // frame's stretch), as many as outline_vertices kept: a last repeating the first left out.
  const Polyline& v = reference;
  const std::size_t n = vertices.points.size();
  Point2 c{0, 0};
  for (std::size_t i = 0; i < n; ++i) c.x += v[i].x / static_cast<double>(n), c.y += v[i].y / static_cast<double>(n);
  const double tolerance = 1e-6 * distance(v[0], c);
  for (std::size_t k = n; k >= 2; --k) {
    if (n % k != 0) continue;
    const double a = 2 * 3.14159265358979323846 / static_cast<double>(k), cs = std::cos(a), sn = std::sin(a);
    std::size_t landed = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 q{c.x + cs * (v[i].x - c.x) - sn * (v[i].y - c.y), c.y + sn * (v[i].x - c.x) + cs * (v[i].y - c.y)};
      for (std::size_t j = 0; j < n; ++j)
        if (distance(q, v[j]) <= tolerance) {
          ++landed;
          break;
        }
    }
    if (landed == n) return static_cast<int>(k);
  }
  return 1;
}

void sharpen_corners(const Polyline& reference, const Frame& frame, Polyline& points) {
  const OutlineVertices v = outline_vertices(reference);
  if (v.corners.empty() || points.size() < 4) return;
  Polyline framed;
  for (const Point2& q : v.points) framed.push_back(from_model(frame, q));
  const std::size_t m = framed.size();
  const bool loop = distance(points.front(), points.back()) == 0;
  const std::size_t n = points.size() - (loop ? 1 : 0);
  auto squared = [](Point2 a, Point2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); };
  auto onto_nearer = [&](Point2 p, Point2 a, Point2 b, Point2 c) {  // of the segments a-b and b-c
    const Point2 first = nearest_on_segment(p, a, b), second = nearest_on_segment(p, b, c);
    return squared(p, first) <= squared(p, second) ? first : second;
  };
  if (v.polygon())
    for (std::size_t i = 0; i < n; ++i) {
      Point2 best = points[i];
      double best_d2 = INFINITY;
      for (std::size_t k = 0; k < m; ++k) {
        const Point2 q = nearest_on_segment(points[i], framed[k], framed[(k + 1) % m]);
        if (squared(points[i], q) < best_d2) best_d2 = squared(points[i], q), best = q;
      }
      points[i] = best;
    }
  for (const std::size_t c : v.corners) {
    const Point2 corner = framed[c], before = framed[(c + m - 1) % m], after = framed[(c + 1) % m];
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (squared(points[i], corner) < squared(points[nearest], corner)) nearest = i;
    points[nearest] = corner;
    for (const std::size_t i : {(nearest + n - 1) % n, (nearest + 1) % n})
      points[i] = onto_nearer(points[i], before, corner, after);
  }
  if (loop) points.back() = points.front();
}

}  // namespace gancnmp
