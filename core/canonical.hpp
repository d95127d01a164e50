// The model's frames. The paper's shapes all start at the top, go clockwise and sit centred at
// the origin; people start anywhere, go either way, at any place, size, aspect, turn and speed.
// So every stroke is first brought into one canonical form, at a given turn (pose.hpp finds
// the turn that fits each shape of the vocabulary best).
//
// Closed outlines (ClosedFramer):
//   1. overshoot past the closing point is trimmed, and the loop is closed;
//   2. resampled uniformly in arc length (speed no longer matters);
//   3. turned back by the turn being tried, then mapped per axis so that its bounding box is
//      [-0.5, 0.5]^2, y up (place, size, aspect);
//   4. turned clockwise and sampled by angle: timestep j is where the ray from the centre at
//      clockwise angle 360 * j / (M - 1) degrees from straight up last meets the loop (the
//      outline: strokes inside the shape, a pentagram's crossings, are ignored).
// Sampling by angle (not arc length) makes time robust to wobble, speed, overshoot and to
// where the user started: a corner of a square is always at the same timestep, so the
// model can keep corners sharp.
//
// Open marks (OpenFramer: lines, arrows):
//   1. resampled uniformly in arc length;
//   2. turned back by the turn being tried (the main axis for a line; an arrow's tail to tip),
//      scaled uniformly so that the mark spans u in [-0.5, 0.5] along that axis, centred;
//   3. sampled as a loop: the first half of the timesteps is the upper envelope (the largest v
//      where the mark crosses u) from the tail to the head, the second half the lower
//      envelope back. Drawing order, the number of strokes and retraced head strokes drop out,
//      as wobble and start point do for closed outlines.
// The model is trained on shapes put through the very same steps, and its output is mapped
// back with the stored frame, so the result sits where the user drew it, at the same size
// and turn.
#pragma once

#include <algorithm>
#include <cmath>

#include "geometry.hpp"

namespace gancnmp {

// d = rotate(-turn) * ((p - c) with y * y_sign);  model u = d.x / (2 hx),  v = d.y / (2 hy)
struct Frame {
  double cx = 0, cy = 0, hx = 0.5, hy = 0.5;
  double y_sign = 1;  // -1 when the input's y axis points down (screens, Quick, Draw!)
  double turn = 0;    // radians, counter-clockwise as seen: the model's u axis in the drawing
};
Point2 to_model(const Frame& f, Point2 p);
Point2 from_model(const Frame& f, Point2 p);
// The frame that maps the bounding box of `line` onto [-0.5, 0.5]^2 (no turn).
Frame bounding_frame(const Polyline& line, bool y_down);

struct CanonicalLoop {
  Polyline points;           // M points in the model frame; points.back() == points.front()
  Frame frame;               // how to map them back
  bool reversed = false;     // closed: the user went counter-clockwise (as seen on screen)
  double user_start = 0;     // closed: timestep (as a fraction of the loop) where the user began
  double closure_gap = 0;    // distance between the stroke's (trimmed) ends / its extent
  double aspect = 1;         // smaller / larger side of the turned bounding box
};

// The model time of a model-frame point: its clockwise angle from straight up / 2 pi, in [0, 1).
double clock_time(Point2 p);

// The point of an M-point loop at time tau (in [0, 1), wrapping), by index interpolation:
// the model's output at time t belongs to the input at time t, whatever its arc length.
inline Point2 point_at_time(const Polyline& loop, double tau) {
  const int M = static_cast<int>(loop.size());
  tau -= std::floor(tau);
  const double x = tau * (M - 1);
  const int i = std::min(static_cast<int>(x), M - 2);
  const double a = x - i;
  return {loop[i].x + a * (loop[i + 1].x - loop[i].x), loop[i].y + a * (loop[i + 1].y - loop[i].y)};
}

// A clockwise closed loop around the origin (model frame) -> M points at the clockwise angles
// 2 pi j / (M - 1) from straight up (the last point repeats the first). start_time receives
// the time (angle / 2 pi) of loop[0].
Polyline resample_by_angle(const Polyline& loop, int M, double* start_time = nullptr);

// Cuts what runs on past the point where a stroke closes (overshoot), and hooks at its ends:
// the stroke is kept between the closest pair of points near its start and near its end.
// Nothing is cut when that would take more than kMaxOvershoot of the stroke's length.
// Nor when what it cuts reaches out of the kept loop's box by more than kMaxTailReach of the
// box's larger side: overshoot runs on along the outline and a hook is short, but a P's stem
// below its bowl (drawn from the bottom up, 20% of the stroke) is as long as the bowl is high,
// and cut, the bowl alone was a heart, a triangle or a diamond.
// A shape drawn on round past its start, over what it drew (1.3 or 1.6 times round: a hand
// that cannot see its ink, a circle gone over), is cut up to kMaxRetrace of the stroke when
// every point cut lies within kRetraceReach of the box's size of the loop kept.
Polyline trim_overshoot(const Polyline& line);
constexpr double kMaxOvershoot = 0.22, kMaxTailReach = 0.6, kMaxRetrace = 0.45, kRetraceReach = 0.08;

// A closed stroke prepared once (steps 1-2), framed at any turn (steps 3-4).
// `line` must have at least 2 distinct points and a non-zero size.
class ClosedFramer {
 public:
  ClosedFramer(const Polyline& line, bool y_down);
  // `coarse`: from a quarter of the points, for searching.
  CanonicalLoop at(double turn_deg, int M, bool coarse = false) const;
  // The stroke itself (its 240 points, not sampled by angle) in the frame of at(turn_deg).
  Polyline points_in(const Frame& frame) const;
  double closure_gap() const { return closure_gap_; }

 private:
  // y up, relative to centre_, clockwise, from the user's first point: 240 and 60 points.
  Polyline loop_, coarse_;
  Point2 centre_;  // the untilted bounding box's centre, user coordinates
  double y_sign_ = 1, closure_gap_ = 0;
  bool reversed_ = false;
};

// An open stroke prepared once (step 1), framed at any turn (steps 2-3).
class OpenFramer {
 public:
  OpenFramer(const Polyline& line, bool y_down);
  CanonicalLoop at(double turn_deg, int M) const;
  // The main axis (least squares line), pointing from where the pen started towards where it
  // ended, in degrees counter-clockwise as seen.
  double axis_deg() const { return axis_deg_; }
  double closure_gap() const { return closure_gap_; }
  // The stroke itself (its 200 points along its length) in the frame of at(turn_deg).
  Polyline points_in(const Frame& frame) const;

 private:
  Polyline path_;  // y up, relative to centre_
  Point2 centre_;
  double y_sign_ = 1, closure_gap_ = 0, axis_deg_ = 0;
};

// A closed stroke at one turn (ClosedFramer in one call).
CanonicalLoop canonicalise_closed(const Polyline& line, int M, bool y_down, double turn_deg = 0);
// Aspect below kMinAspect cannot be framed per axis (a line): the short side is padded.
constexpr double kMinAspect = 0.08;

}  // namespace gancnmp
