// Plain 2-D polyline geometry: strokes, arc-length resampling, distances.
// No model knowledge here; canonical.hpp builds the model's frame on top of it.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace gancnmp {

struct Point2 {
  double x = 0, y = 0;
};
using Polyline = std::vector<Point2>;

// One sample of a user's stroke: position and time in milliseconds (NaN when unknown).
struct StrokePoint {
  double x = 0, y = 0, t = 0;
};
using Stroke = std::vector<StrokePoint>;

// Limits on outside data (documented in README "Limits"); beyond them input is refused.
constexpr std::size_t kMaxStrokePoints = 100000;
constexpr std::size_t kMaxGroupStrokes = 256;
constexpr double kMaxCoordinate = 1e7;

// Throws InputError naming the problem: empty, one point, NaN/infinite, out of range,
// too many points, decreasing times, or zero size. `what` names it in the message.
void validate_stroke(const Stroke& stroke, const char* what = "stroke");

// The positions of a stroke with consecutive duplicate points removed.
Polyline positions(const Stroke& stroke);

double distance(Point2 a, Point2 b);
// `p` turned counter-clockwise (y up) by `radians` about the origin, or about `centre`.
Point2 turned(Point2 p, double radians);
Point2 turned_about(Point2 p, Point2 centre, double radians);
// How far the direction from a to b turns to go on from b to c: degrees, 0-180 either way.
double turn_deg(Point2 a, Point2 b, Point2 c);
// The same, signed: counter-clockwise (in the points' own axes) positive, within +-180.
double signed_turn_deg(Point2 a, Point2 b, Point2 c);
// The sharpest turn of an open path away from its ends, degrees: at each of 100 equal
// arc-length steps, the turn (turn_deg) from the path's mean over the third of `reach` (of its
// length) farthest before the step, through its mean over the middle third about the step, to
// its mean over the third farthest after it, for the steps whose reach either way stays
// farther than `margin` of the length from the ends (a hook there is not seen). Means, not
// points: a device's noise turns a chord of a few points as much as a corner does. 0 when no
// step is that far from the ends.
double sharpest_mid_turn_deg(const Polyline& path, double reach, double margin);
double path_length(const Polyline& line);
// Largest side of the bounding box.
double extent(const Polyline& line);

// The second moments of points about a centre the caller chose (each added as its offset from
// it) and their main axis: the direction of largest spread, least squares. Framing open marks,
// lines through ink and a straight side's fit all ask for it.
struct Spread {
  double sxx = 0, syy = 0, sxy = 0;
  void add(Point2 offset) { sxx += offset.x * offset.x, syy += offset.y * offset.y, sxy += offset.x * offset.y; }
  // Radians in [-pi/2, pi/2]; the axis has no direction of its own.
  double main_axis() const;
  // The main axis pointed the way `towards` goes (for a mark: from its start to its end).
  double main_axis_towards(Point2 towards) const;
};

// n points uniformly spaced in arc length along an open polyline, both ends included.
Polyline resample_open(const Polyline& line, int n);
// n points uniformly spaced in arc length around the loop closed back to line[0];
// the last point equals the first.
Polyline resample_closed(const Polyline& line, int n);
// The point at arc fraction s (taken modulo 1) around a closed loop (last point == first).
Point2 point_on_loop(const Polyline& loop, double s);

// A stroke's wiggles at the scale of its own sampling smoothed out, when it has them (a shaky
// hand, a finger on a small screen, the integer pixels of a small drawing): the line at
// kDenoiseSteps equal arc-length steps, each point the Gaussian-weighted mean of its
// neighbours (the window shrinks at the ends, which stay put). The Gaussian is kDenoiseSigma
// steps wide, or kNoiseWidths times the stroke's point_noise when that is wider, but never
// wider than the stroke's own point spacing nor kMaxDenoiseSigma steps, and only for noise
// within kMaxNoiseShare of the stroke's size. The line becomes that only when it is more than
// kNoisyLength times as long; otherwise it is untouched.
void denoise(Polyline& line);
constexpr int kDenoiseSteps = 128;
constexpr double kDenoiseSigma = 1.0, kNoisyLength = 1.1, kNoiseWidths = 4.0, kMaxDenoiseSigma = 4.0,
                 kMaxNoiseShare = 0.05;
// The deviation of a stroke's per-point noise (the same units as its points), estimated from
// how each point's offset from the chord of its two neighbours changes from point to point:
// the median of that change over the stroke, which is 1.51 times the deviation for
// independent Gaussian noise; a clean stroke's bends change slowly however sparsely it is
// sampled, and its corners are too few to move a median. 0 for fewer than 4 points.
double point_noise(const Polyline& line);

// Mean over a's points of the distance to the nearest segment of b within `window` indices
// of the same position (both loops of the same length, aligned in time): a cheap curve
// distance for outputs that follow their input.
double windowed_curve_distance(const Polyline& a, const Polyline& b, int window);

// The point of the segment ab nearest p (a when the segment has no length).
Point2 nearest_on_segment(Point2 p, Point2 a, Point2 b);
// Distance from p to the nearest point of the polyline's segments.
double distance_to_polyline(Point2 p, const Polyline& line);
// For each of n points (x[i], y[i]) and the segment from (ax, ay) along (dx, dy), len2 its
// squared length (dx * dx + dy * dy): the point's nearest point on it (s along it, 0..1, and q)
// and their squared distance, kept in best_* (with `seg`) where nearer than best_d2[i]. Over
// all the points at once (vectorised); the arrays must not overlap.
void keep_nearer_on_segment(const double* __restrict x, const double* __restrict y, std::size_t n, double ax,
                            double ay, double dx, double dy, double len2, int seg, double* __restrict best_d2,
                            double* __restrict best_s, double* __restrict best_qx, double* __restrict best_qy,
                            int* __restrict best_segment);
// Mean over a's points of their distance to polyline b (not symmetric).
double mean_distance_to_curve(const Polyline& a, const Polyline& b);
// Signed area (shoelace), positive for counter-clockwise in a y-up frame.
double signed_area(const Polyline& loop);

// The convex hull of `pts`, counter-clockwise in a y-up frame, without repeated corners.
// Fewer than three points, or all on one line: fewer than three back (no area).
Polyline convex_hull(const Polyline& pts);
// How far each point lies inside a counter-clockwise convex polygon: its distance to the
// nearest edge's line, negative outside; -infinity for a hull of fewer than three points (no
// inside).
std::vector<double> depths_inside(const Polyline& hull, const Polyline& pts);
// How deep the deepest dent of a loop is: the largest distance of its points inside its
// convex hull (0 for a convex loop; a heart's notch, a star's inner corners).
double concavity_depth(const Polyline& loop);

// How much of a loop's turning happens at corners: the share of its total absolute turning in
// the sharpest quarter of 48 equal arc-length steps, each step's point the loop's mean over
// the step, or of 24 such steps where that is more (a wobble averaged out; a circle 0.25, a
// polygon with sharp corners 1; drawn circles 0.42-0.57, drawn polygons 0.65 and more, 8 in 10).
double corner_share(const Polyline& loop);

// An open path read at `steps` equal arc-length steps, each step's point the path's mean over
// the step (8 points a step, the two at its ends half-weighted), as corner_share reads a loop:
// a device's wobble or a hand's tremor, shorter than a step, neither turns it nor lengthens it.
Polyline open_step_means(const Polyline& line, int steps);

// The loop's corners, sharpest first: the share of its total absolute turning in each of the
// `corners` sharpest non-overlapping stretches of 3 of 48 equal arc-length steps (fewer when
// no room is left). A clean triangle 1/3 each then 0, a square 1/4 each, a gem (a flat top over
// a point, 5 corners) 0.30, 0.21, 0.21, 0.14, 0.14.
std::vector<double> corner_turnings(const Polyline& loop, int corners);

// The longest stretch of a loop (last point == first) that lies farther than `reach` from
// every stroke of `ink`, as a share of the loop's length (0 when ink lies along all of it): a
// side of a result that no ink was drawn along. The loop is taken at 100 equal arc-length
// steps, the ink at steps of a quarter of the reach.
double longest_uncovered_share(const Polyline& loop, const std::vector<Polyline>& ink, double reach);

// How many times a line crosses itself: pairs of its segments, not neighbours, that cross
// properly (touching and overlapping count not). A pentagram drawn in one stroke crosses 5
// times, a circle drawn past its start once, a clean outline never.
int self_crossings(const Polyline& line);
// Where segment a-b crosses segment c-d (each strictly through the other's line); none when
// they do not cross, touch only, or run along one line.
std::optional<Point2> segments_cross(Point2 a, Point2 b, Point2 c, Point2 d);

}  // namespace gancnmp
