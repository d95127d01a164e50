// Which turn puts a stroke best onto each shape of a vocabulary, before any network runs.
// People draw shapes at any turn; the model sees every stroke in its shape's frame at the turn
// where the stroke looks most like the shape's clean outline (canonical.hpp), so it never has
// to learn turns. Model-free: the stroke's canonical loop is compared with each outline's
// canonical loop (its "target") at a grid of turns, the best ones refined.
//   closed shapes: turns every 15 degrees over 360 / symmetry (made a multiple of 90: the
//                  frame stretches per axis), from the stroke's main axis (turning the
//                  stroke turns the grid with it), refined to about 1 degree;
//                  shapes that do not turn only near upright (within kUprightTolerance);
//   open shapes:   the stroke's main axis, either way round for a shape with a head.
// Scores add priors to the distance: people draw shapes upright more often than not (a rhombus
// drawn upright is a diamond, not a square turned 45 degrees), an outline's aspect may rule it
// out (a rhombus of equal diagonals is that square after all: aspect_prior), and an open stroke
// is not a closed shape (nor the other way round). The turn prior weighs which
// shape a stroke is, not which of a shape's turns: the best two shapes are also refined at the
// turn nearest the stroke, and a shape keeps that turn when it fits better there.
#pragma once

#include <vector>

#include "canonical.hpp"
#include "vocabulary.hpp"

namespace gancnmp {

// Per shape, per outline: the clean outline in its canonical frame at M timesteps.
using Targets = std::vector<std::vector<Polyline>>;
Targets canonical_targets(const Vocabulary& vocabulary, int M);
Polyline canonical_target(const ShapeSpec& shape, int outline, int M);
// `path` in the frame a closed outline's target is in: the bounding box of the outline
// `reference` (the reference pose's, ShapeSpec::outlines) onto [-0.5, 0.5]^2, the same map for
// each of `path`'s points (the outline's own vertices, or a clean way of drawing it). Empty when
// the outline's box has no area.
Polyline in_target_frame(const Polyline& reference, const Polyline& path);

// Snapping a closed shape's turn onto an axis (ShapeSpec::snap_deg): the clean shape turned by
// its period looks the same, so a star framed at -71.3 degrees is the star at 0.7, 0.7 from
// upright, and a hexagon framed at 64 is one at 4. snap_period_of: the outline's own period
// (360 over how many times a polygon outline looks the same in a round: a regular hexagon 60,
// a star 72, a square 90, an isosceles triangle 360) when the shape's symmetry divides that
// count, else 360 / symmetry (a circle's outline, sampled, is no polygon). snap_step_deg: the
// turn from `turn_deg` to the nearest turn that looks like a multiple of snap_deg, when within
// kSnapTolerance (else 0); snap_turn_deg: turn_deg plus that step (-72 for the star). When the
// period is a multiple of snap_deg (a square's, a line's) these are the nearest multiples of it.
double snap_period_of(const ShapeSpec& shape, int outline);
double snap_step_deg(const ShapeSpec& shape, int outline, double turn_deg);
double snap_turn_deg(const ShapeSpec& shape, int outline, double turn_deg);

struct Pose {
  int shape = -1, outline = 0;
  double turn_deg = 0;    // counter-clockwise as seen
  double distance = 0;    // mean distance of the stroke's loop to the target (model units)
  double score = 0;       // distance plus the priors: lower is better
  CanonicalLoop loop;     // the stroke in this pose's frame
  bool coarse = false;    // loop is the search's cheaper framing (fewer points), not frame()'s
};

// What fit() must get right: every shape's best pose (the measures, training, classification
// read them all), or only the best one (correct(): a closed shape whose coarse pose cannot win
// once refined is left at its coarse pose, unrefined, and ranked by that score).
enum class PoseScope { every_shape, best_shape };

class StrokePoser {
 public:
  // `line`: at least 2 distinct points, non-zero size (validate_stroke checks).
  StrokePoser(const Polyline& line, bool y_down);
  // The best pose of every shape, best first; with PoseScope::best_shape only the first is
  // sure to be refined (the others may be coarse poses that could not have won).
  std::vector<Pose> fit(const Vocabulary& vocabulary, const Targets& targets, int M,
                        PoseScope scope = PoseScope::every_shape) const;
  // The stroke framed for `shape` at a turn.
  CanonicalLoop frame(const ShapeSpec& shape, double turn_deg, int M) const;
  // A closed stroke's own points in a frame (ClosedFramer::points_in).
  Polyline closed_points_in(const Frame& frame) const { return closed_.points_in(frame); }
  // An open stroke's own points in a frame (OpenFramer::points_in).
  Polyline open_points_in(const Frame& frame) const { return open_.points_in(frame); }
  // The same pose at the turn snapped (snap_turn_deg; the loop, distance and score recomputed).
  Pose snapped(const Pose& pose, const ShapeSpec& shape, const Polyline& target) const;
  // The gap between the stroke's ends that a pose of `shape`'s outline `target` pays for
  // (closure_prior, the confidence): none for a polygon's outline when the gap is the one side
  // the stroke did not draw (missing_side.hpp), else the loop's own.
  double closure_gap_for(const ShapeSpec& shape, const Polyline& target, const CanonicalLoop& loop) const;
  // That side, from the stroke's end to its start (user coordinates), when the gap is one;
  // else empty. A result's outline along it is drawn, as far as the gap is concerned.
  const Polyline& missing_side() const { return missing_side_; }
  // The share of the stroke's turning at its k-th sharpest corner (corner_turnings, k from 1 to
  // 5; 0 beyond), the stroke closed by the chord from its end to its start.
  double corner_turning(int k) const;

 private:
  ClosedFramer closed_;
  OpenFramer open_;
  // What an outline of the shape costs at any turn (crossing_prior, extra_corner_prior).
  double outline_cost(const ShapeSpec& shape, const Polyline& target) const;

  int crossings_;         // how often the stroke crosses itself
  std::vector<double> corners_;  // its 5 sharpest corners' shares of its turning (corner_turnings)
  double extra_corners_;  // its turning at its 4th and 5th corners (extra_corner_share)
  Polyline missing_side_;  // the chord that is a polygon's undrawn side, or empty
};

// The score's priors, exposed for tests; pose_prior is their sum with the shape's own prior.
double turn_prior(const ShapeSpec& shape, double turn_deg);
double closure_prior(const ShapeSpec& shape, double closure_gap);
// What a drawing framed for a shape's outline costs for being more nearly square (`aspect`:
// its box's short side over its long one, CanonicalLoop::aspect) than the outline allows
// (ShapeSpec::max_aspect: a rhombus of equal diagonals is a square turned 45 degrees).
double aspect_prior(const ShapeSpec& shape, int outline, double aspect);
// (closure_gap: the gap the pose pays for, StrokePoser::closure_gap_for)
double pose_prior(const ShapeSpec& shape, int outline, double turn_deg, const CanonicalLoop& loop, double closure_gap);
// Whether a closed shape's target turns at corners as a polygon does (its corner_share at
// least kPolygonCornerShare: a square, a hexagon; not a star, 0.87, a heart, 0.6, a circle, 0.25).
bool polygon_target(const Polyline& target);
// What a closed stroke's loop costs for not denting as deep as the shape's target (both in the
// pose's frame); fit() adds it to the refined poses' scores.
double dent_prior(const Polyline& loop, const Polyline& target);
// How deep a loop dents (concavity_depth) from every third point: a ninth of the work, within
// 0.01 of it for a notch wider than 3%. What dent_prior and the product's convexity check see.
double sparse_dent(const Polyline& loop);
// How deep a loop dents (as sparse_dent: inside the hull of every third point) at its points
// within kDentReach of the index `at`, round the loop either way: where dent_prior looks.
double dent_near(const Polyline& loop, std::size_t at);
// How deep a shape's target dents (its clean outline in the canonical frame; 0 when convex).
double target_dent(const Polyline& target);
// How deep a loop dents where the shape's target dents deepest (dent_near there: a heart's
// notch), both in the pose's frame; 0 for a target that asks for no dent (a convex one).
double notch_dent(const Polyline& loop, const Polyline& target);
// Its longest straight side (longest_straight_share at kStraightSteps, kStraightReach:
// smoothness.hpp), what straight_side_factor weighs a stroke's against.
double target_straight_share(const Polyline& target);
// What it costs for turning at corners more or less than the shape does (corner_share).
double corner_prior(const Polyline& loop, const Polyline& target);
// What a stroke that crosses itself `stroke_crossings` times costs for a shape that is drawn
// in one stroke crossing itself more or less often (self_crossings of its outlines and its
// one-stroke drawn styles); fit() adds it to every pose of the shape.
double crossing_prior(const ShapeSpec& shape, int stroke_crossings);
// The share of a loop's turning at its 4th and 5th sharpest corners (corner_turnings): a
// triangle has none, a square, a diamond, a hexagon do.
double extra_corner_share(const Polyline& loop);
// What a stroke whose share is `stroke_extra` costs for a closed shape's target (the outline's
// share counted from the target) that turns more at corners beyond its third.
double extra_corner_prior(double stroke_extra, const Polyline& target);

}  // namespace gancnmp
