// denoise and point_noise (declared in geometry.hpp): a stroke's device noise measured and
// smoothed out, once per stroke. A file of its own so that the page's WASM module can build it
// for size (wasm/CMakeLists.txt) while the geometry the pose search runs per step stays -O3.
#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry.hpp"
#include "vectorised.hpp"

namespace gancnmp {

double point_noise(const Polyline& line) {
  // Each point's signed distance from the line through its two neighbours, and how much that
  // changes from one point to the next: for independent noise of deviation s per coordinate (a
  // point's own, as a sensor's), Gaussian of deviation 2.24 s, whose median is 1.51 s; along a
  // clean stroke nearly nothing, however sparsely a curve is sampled (its bend changes slowly),
  // but at its few corners: the median is the noise's, not the corners'.
  // (Kept per thread; the chords' square roots taken together.)
  static thread_local std::vector<double> off, chord;
  off.clear(), chord.clear();
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const Point2 a = line[i - 1], p = line[i], b = line[i + 1];
    const double cx = b.x - a.x, cy = b.y - a.y, chord2 = cx * cx + cy * cy;
    if (!(chord2 > 0)) continue;
    off.push_back(cx * (p.y - a.y) - cy * (p.x - a.x));
    chord.push_back(chord2);
  }
  square_roots(chord.data(), chord.size());
  for (std::size_t i = 0; i < off.size(); ++i) off[i] /= chord[i];  // the signed offsets
  for (std::size_t i = 0; i + 1 < off.size(); ++i) off[i] = std::fabs(off[i + 1] - off[i]);  // their changes
  if (!off.empty()) off.pop_back();
  if (off.empty()) return 0;
  std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
  return off[off.size() / 2] / 1.51;
}

void denoise(Polyline& line) {
  // Wiggles shorter than the steps are the stroke's noise, not its shape, and the features that
  // tell shapes apart see them: the bounding box that frames a closed stroke grows by them (a
  // square no longer fills it and reads as round), its turning spreads from the corners to every
  // step, tiny loops count as crossings. Real drawings are 1.00-1.09 times as long as their
  // smoothing (95 in 100; Quick, Draw! and the unistroke gestures), with per-point jitter of 1%
  // of their size 1.1-2.1 times, 2% 1.2-3.6 times; scribbles and zigzags stay near 1 (their
  // teeth are many steps long).
  // The Gaussian's width: a step, or more for noise of more than a quarter step: four times the
  // noise's deviation (point_noise), but no wider than the stroke's own point spacing, the
  // wavelength of a noise each point has on its own. Quick, Draw!'s strokes have 20-100 points
  // (a step is a fifth to a whole of their spacing): jittered by 2% of their size, a square's
  // points wander a third of a step, which a step's smoothing leaves in (the stroke not 1.1
  // times its length, so untouched) and every corner measure reads as turning (real squares
  // named rightly 63% under 2% jitter; 93% at this width). The real drawings' strokes as drawn
  // have noise of a tenth of a step (median; 9 in 10 under a third, 99 in 100 under 1.4 steps):
  // the wider smoothing of their noisiest is still given only when the length test
  // (kNoisyLength) says so, and none of their answers changed.
  // (Kept per thread, written in full: a clean stroke, nearly every one, costs no allocation.)
  static thread_local Polyline u, out;
  static thread_local std::vector<double> steps;  // squared step lengths, u's then out's
  static thread_local std::vector<double> w;      // the Gaussian's taps, 0..reach
  static thread_local double taps_sigma = 0;      // the width they are for
  constexpr int n = kDenoiseSteps;
  // A stroke of kDenoiseSteps points or more is smoothed a step wide whatever its noise (its
  // spacing is a step or less): its noise is not measured.
  const double spacing = static_cast<double>(n - 1) / static_cast<double>(std::max<std::size_t>(line.size(), 2) - 1);
  double sigma = kDenoiseSigma;
  if (spacing > kDenoiseSigma) {
    double length = 0;
    for (std::size_t i = 1; i < line.size(); ++i) length += distance(line[i - 1], line[i]);
    const double noise = point_noise(line), step = length / (n - 1);
    // Wiggles of more than kMaxNoiseShare of the drawing's size are drawn (a zigzag of a few
    // steep teeth, each a point: its "noise" a sixth of its size), not a device's.
    if (step > 0 && noise <= kMaxNoiseShare * extent(line))
      sigma = std::clamp(std::min(kNoiseWidths * noise / step, spacing), kDenoiseSigma, kMaxDenoiseSigma);
  }
  const int reach = static_cast<int>(3 * sigma);
  if (taps_sigma != sigma) {
    w.resize(reach + 1);
    for (int k = 0; k <= reach; ++k) w[k] = std::exp(-0.5 * k * k / (sigma * sigma));
    taps_sigma = sigma;
  }
  u = resample_open(line, n);
  out.resize(n);
  auto smooth_at = [&](int i, int r) {  // the window shrinks at the ends, which stay put
    double sx = w[0] * u[i].x, sy = w[0] * u[i].y, sw = w[0];
    for (int k = 1; k <= r; ++k)
      sx += w[k] * (u[i - k].x + u[i + k].x), sy += w[k] * (u[i - k].y + u[i + k].y), sw += 2 * w[k];
    out[i] = {sx / sw, sy / sw};
  };
  for (int i = 0; i < reach; ++i) smooth_at(i, i), smooth_at(n - 1 - i, i);
  for (int i = reach; i < n - reach; ++i) smooth_at(i, reach);
  // Both lengths with their square roots taken together (the same sums, in the same order).
  steps.resize(2 * (n - 1));
  for (int i = 0; i + 1 < n; ++i) {
    const double ux = u[i + 1].x - u[i].x, uy = u[i + 1].y - u[i].y;
    const double ox = out[i + 1].x - out[i].x, oy = out[i + 1].y - out[i].y;
    steps[i] = ux * ux + uy * uy, steps[n - 1 + i] = ox * ox + oy * oy;
  }
  square_roots(steps.data(), steps.size());
  double drawn = 0, smoothed = 0;
  for (int i = 0; i + 1 < n; ++i) drawn += steps[i];
  for (int i = 0; i + 1 < n; ++i) smoothed += steps[n - 1 + i];
  if (drawn > kNoisyLength * smoothed) line.assign(out.begin(), out.end());
}

}  // namespace gancnmp
