// The model's frame. The paper's shapes all start at the top, go clockwise and sit centred at
// the origin; people start anywhere, go either way, at any place, size, aspect and speed.
// So every closed stroke is first brought into one canonical form:
//   1. overshoot past the closing point is trimmed, and the loop is closed;
//   2. resampled uniformly in arc length (speed no longer matters);
//   2b. turned upright: a tilt of up to kMaxTilt degrees is the hand's error, undone by the
//      turn (within those limits) that gives the smallest bounding box (a diamond, a square
//      turned 45 degrees, is not a tilted square); the result is upright, at the size of
//      the turned stroke;
//   3. mapped per axis so that its bounding box is [-0.5, 0.5]^2, y up (place, size, aspect);
//   4. turned clockwise and sampled by angle: timestep j is where the ray from the centre at
//      clockwise angle 360 * j / (M - 1) degrees from straight up last meets the loop (the
//      outline: strokes inside the shape are ignored).
// Sampling by angle (not arc length) makes time robust to wobble, speed, overshoot and to
// where the user started: a corner of a square is always at the same timestep, so the
// model can keep corners sharp.
// The model is trained on shapes put through the very same steps, and its output is mapped
// back with the stored frame, so the result sits where the user drew it, at the same size.
#pragma once

#include "geometry.hpp"

namespace gancnmp {

// model u = (x - cx) / (2 hx),  v = y_sign * (y - cy) / (2 hy)
struct Frame {
  double cx = 0, cy = 0, hx = 0.5, hy = 0.5;
  double y_sign = 1;  // -1 when the input's y axis points down (screens, Quick, Draw!)
};
Point2 to_model(const Frame& f, Point2 p);
Point2 from_model(const Frame& f, Point2 p);
// The frame that maps the bounding box of `line` onto [-0.5, 0.5]^2.
Frame bounding_frame(const Polyline& line, bool y_down);

struct CanonicalLoop {
  Polyline points;           // M points in the model frame; points.back() == points.front()
  Frame frame;               // how to map them back: the box's centre, the turned stroke's size
  bool reversed = false;     // the user went counter-clockwise (as seen on screen)
  double user_start = 0;     // timestep (as a fraction of the loop) where the user's stroke began
  double closure_gap = 0;    // distance between the stroke's (trimmed) ends / its extent
  double aspect = 1;         // smaller / larger side of the bounding box
  double tilt_deg = 0;       // the turn of step 2b (0 when the stroke is upright already)
  Frame box;                 // the stroke's own bounding box, untilted (the measures' frame)
};

// The model time of a model-frame point: its clockwise angle from straight up / 2 pi, in [0, 1).
double clock_time(Point2 p);

// A clockwise closed loop around the origin (model frame) -> M points at the clockwise angles
// 2 pi j / (M - 1) from straight up (the last point repeats the first). start_time receives
// the time (angle / 2 pi) of loop[0].
Polyline resample_by_angle(const Polyline& loop, int M, double* start_time = nullptr);

// Cuts what runs on past the point where a stroke closes (overshoot), and hooks at its ends:
// the stroke is kept between the closest pair of points near its start and near its end.
Polyline trim_overshoot(const Polyline& line);

// Steps 1-4 above; `line` must have at least 2 distinct points and a non-zero size.
// Aspect below kMinAspect (a line) cannot be framed per axis: aspect reports it and the
// caller decides; the points are still produced with the short side padded.
CanonicalLoop canonicalise_closed(const Polyline& line, int M, bool y_down);
constexpr double kMinAspect = 0.08;
constexpr double kMaxTilt = 15;

// Step 2b: the turn in [-kMaxTilt, kMaxTilt] degrees (whole degrees) that gives `loop` the
// smallest bounding box, or 0 when the smallest is at a limit (a diamond's box shrinks all
// the way to 45 degrees) or saves less than 1% of the area (a circle's barely changes).
double upright_tilt_deg(const Polyline& loop);

}  // namespace gancnmp
