// Taught marks known by the way they are drawn: a stroke compared with a taught open mark's
// drawings point by point in drawing order, as the $1 recogniser compares gestures (Wobbrock,
// Wilson & Li 2007).
//
// The pose search (pose.hpp) knows an open mark by its upper and lower envelopes along its main
// axis. That suits lines and arrows, whose ink is all that matters, but it loses the order of
// the ink: a pigtail, an x and a delete mark have alike envelopes, and another person's caret
// is far from the teacher's in its worst stretch. Taught marks are few-point gestures a person
// draws the same way each time, so here the order is the evidence:
//   1. Both paths are resampled to kOrderedPoints points along their length, from where the
//      pen started, y up. A drawing of several strokes is tried in every order and direction of
//      its strokes, each joined to the next (as the $N recogniser does, Anthony & Wobbrock
//      2010), against the person's drawings' strokes as drawn.
//   2. Each is centred on its mean and scaled to a root mean square radius of 1.
//   3. The stroke is turned onto the template by the least-squares turn (Procrustes), at most
//      kMaxOrderedTurn either way from the template as the person drew it (a caret turned over
//      is a v, a bracket turned a quarter a caret), then stretched along the template's axes
//      by the least-squares factors, within kMaxStretch of each other: people draw a zigzag
//      wide or narrow, but a stretch past that makes any mark another.
//   4. The distance is the mean distance of corresponding points, in units of that radius,
//      where a point may correspond to one a little earlier or later along the other (within
//      kOrderedBand points: people pace a mark's parts differently, above all a pigtail's loop).
// A taught shape drawn the same way every time (symmetry 2, teach.hpp) is compared only in the
// order drawn: a caret drawn left to right is no v turned over. Otherwise both ways.
#pragma once

#include <array>
#include <optional>
#include <cmath>
#include <vector>

#include "geometry.hpp"
#include "vocabulary.hpp"

namespace gancnmp {

constexpr int kOrderedPoints = 64;
// Drawings of more strokes than this are matched joined as grouping.hpp joins them (3 strokes:
// 48 orders and directions).
constexpr int kMaxOrderedStrokes = 3;
// How far a stroke may be turned from a template drawn at a known turn, in degrees, and the
// largest ratio of the stretch along one of the template's axes to the other's. On the real
// unistroke gestures (5 drawings of one person taught, the other five people's named by the
// nearest template) the names are right 92.6-93.2% for turns of 10-45 degrees and stretches of
// 1.6-5; with the turn free (a taught file without turns) 88%, as $1, which is turn-free.
constexpr double kMaxOrderedTurn = 15, kMaxStretch = 1.6;
// How far along the other path (in points of kOrderedPoints) a point may find its partner: a
// tenth of the length, the classic Sakoe-Chiba band. On the real unistroke gestures (5 drawings
// of one person taught, the others' named) 2-10 points all beat point by point; a check's short
// first arm and a v's half differ by more than this, so they are not warped into each other.
constexpr int kOrderedBand = 6;

// How one stroke lies on one template: the map from the template's normalised frame into the
// stroke's (y up), p = centre + scale * R(turn) * (stretch_x * q.x, stretch_y * q.y).
struct OrderedFit {
  int shape = -1;             // the vocabulary's index of the taught shape, -1: none
  double distance = INFINITY;  // mean distance of corresponding points, in units of the rms radius
  bool reversed = false;       // the stroke matched the template drawn the other way
  double template_turn = 0;    // radians: the template's turn from the shape's reference pose
  double turn = 0;             // radians, counter-clockwise: the stroke's onto the template
  double stretch_x = 1, stretch_y = 1;
  double scale = 1;
  Point2 centre{0, 0};
};

// A path at kOrderedPoints points along its length, centred on its mean, rms radius 1; `scale`
// and `centre` (if given) receive what was taken off.
Polyline ordered_signature(const Polyline& path, double* scale = nullptr, Point2* centre = nullptr);

// The mean distance of corresponding points of `a` and `t` (the same number of points), where
// a point may correspond to one up to `band` points earlier or later along the other (dynamic
// time warping in a Sakoe-Chiba band). People pace the parts of a mark differently: a pigtail's
// loop drawn larger moves every later point along the length, and point by point ($1's way)
// that reads as another mark. Never more than the pointwise mean (band 0), equal to it for
// paths paced alike.
double banded_distance(const Polyline& a, const Polyline& t, int band);

// The best lie of `stroke` (y up, at least 2 distinct points) on the template `signature`
// (an ordered_signature), in the order drawn and, if `either_way`, reversed; turned at most
// `max_turn_deg` either way.
OrderedFit fit_in_order(const Polyline& stroke, const Polyline& signature, bool either_way,
                        double max_turn_deg = kMaxOrderedTurn);

// Near twins: two taught marks that a stroke lies on almost equally well (a check and a v,
// whose drawings differ in the arms' ratio more than in where their points lie) are told apart
// by what tells the person's own drawings of the one from the other. A few measures of a
// one-stroke drawing as drawn (y up), each in units where a hand's spread is about 0.05-0.2:
// where along its length its lowest, highest, leftmost and rightmost points and its sharpest
// turn lie (fractions of the length), how much it turns in all and net (in half turns), and how
// far its end lies from its start (of the length). Not its width against its height: that is
// how one person draws (a teacher's tall checks), and with it others' checks went to the
// teacher's v's (docs/RESULTS.md, "Teaching a shape of your own").
constexpr int kMarkFeatures = 8;
using MarkFeatures = std::array<double, kMarkFeatures>;
MarkFeatures mark_features(const Polyline& drawn);
// The twins step applies when the second taught mark's distance is within this factor of the
// nearest's; a measure takes part when the two marks' drawings lie at least kTwinSeparation
// pooled spreads apart on it (each spread at least kTwinSpreadFloor: five drawings can agree by
// chance). Chosen on the real unistroke gestures (five drawings taught, the others' named):
// 1.3 / 1.5 / 2 spreads and a factor of 1.3 / 1.5 tried (docs/RESULTS.md).
constexpr double kTwinRatio = 1.5, kTwinSeparation = 1.5, kTwinSpreadFloor = 0.05;
// A template of a taught open mark: the ordered_signature of its clean outline or of one of
// the person's drawings, as drawn when the turns are known (the outline at the drawings' mean
// turn), else in the reference pose and turned freely.
struct OrderedTemplate {
  Polyline signature;
  double turn = 0;            // radians: its turn from the shape's reference pose
  double max_turn_deg = 180;  // how far a stroke may be turned onto it
  // A one-stroke drawing's measures as the person drew it (the twins step); absent for the
  // clean outline and for drawings of several strokes or of unknown turn.
  std::optional<MarkFeatures> features;
};
// Which of two taught marks the measures `x` of a stroke are nearer, by the measures of each
// one's drawings (the templates `a` and `b` that have them, at least 2 of each): the
// equal-spread Gaussian log odds (a diagonal linear discriminant) over the measures that set
// them apart; > 0 for a, < 0 for b, 0 when no measure sets them apart.
double twin_log_odds(const std::vector<OrderedTemplate>& a, const std::vector<OrderedTemplate>& b, const MarkFeatures& x);

// Per shape of a vocabulary: a taught open mark's templates, none for any other shape. Made
// once per model (prepare(), model.hpp), not for every stroke.
using OrderedTemplates = std::vector<std::vector<OrderedTemplate>>;
OrderedTemplates ordered_templates(const Vocabulary& vocabulary);

// The taught open mark of the vocabulary whose templates (`templates`, made from that
// vocabulary) a stroke (y up) lies on best in drawing order, by the mean distance of its two
// nearest, the nearest two told apart by the twins step when they are near twins; shape -1
// when the vocabulary has none. `strokes`: the strokes (y up, as drawn)
// `stroke` was joined from, if it was.
OrderedFit match_taught_marks(const Vocabulary& vocabulary, const OrderedTemplates& templates, const Polyline& stroke,
                              const std::vector<Polyline>& strokes = {});

// The confidence of an ordered fit, 0..1: 0.5 at kOrderedHalf (calibrated on the real
// unistroke gestures taught from one person and drawn by the others: see docs/RESULTS.md,
// "Teaching a shape of your own").
constexpr double kOrderedHalf = 0.24;
double ordered_confidence(double distance);

// The taught shape's clean outline (its reference pose) laid on the stroke as `fit` lays its
// template: in the stroke's coordinates, y up.
Polyline place_in_order(const ShapeSpec& shape, const OrderedFit& fit);

}  // namespace gancnmp
