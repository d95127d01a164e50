// Shapes drawn in several strokes: people lift the pen (a diamond as two V's, a triangle as
// three lines, a square as two L's). The strokes of one shape are joined into one trajectory
// and corrected as one stroke; a drawing of several shapes is split into groups.
//
// The rule (simple and tunable, see GroupingRule): a stroke joins the shape in progress when
// that shape is still open, the stroke is not closed by itself, it starts or ends near one of
// the shape's open ends, and the pen was not lifted for too long. A group that closes finishes
// its shape.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry.hpp"
#include "shape_ops.hpp"

namespace gancnmp {

struct GroupingRule {
  double join_distance = 0.3;  // endpoint gap allowed, as a fraction of the larger extent
  double max_pause_ms = 2000;  // longest pen-up between strokes of one shape (if times known)
  double closed_gap = 0.2;     // a trajectory whose ends are this close (of its extent) is closed
};

// The strokes joined into one stroke in the order and directions that connect them best: the
// least pen-up travel (a jump back to where three or more stroke ends meet, an arrow's tip,
// counted at half along ink it runs beside) over every order and direction for up to
// kExactChainStrokes strokes,
// from the first stroke (turned round as needed) unless another start saves more than
// kChainStartSlack of the group's extent (more strokes: from the first stroke, each next one
// the stroke whose end is nearest to the chain's end, turned round as needed, the first one too
// when the second fits its start better); pen-up gaps become straight segments. Strokes that
// retrace others (retraced_strokes) are left out. Where one stroke's tail crosses the next
// one's head (within kOvershootShare of the length of each; of three strokes or more, the last
// one's and the first's too), a corner was drawn with both sides running past it: both are
// cut at the crossing. Times are dropped (NaN).
// Throws InputError for an empty group, too many strokes, or a bad stroke.
Stroke join_strokes(const std::vector<Stroke>& strokes);
constexpr std::size_t kExactChainStrokes = 8;
constexpr double kChainStartSlack = 0.01, kOvershootShare = 0.3;

// Which strokes of a group go over others already drawn (a line drawn twice over, a side gone
// over again): kRetraceShare of the stroke (at kRetraceSamples even steps) within
// kRetraceDistance of the group's extent of a longer stroke kept. Joined in, such a stroke
// sends the chain back along the shape: as much ink again as an open mark's path, and a closed
// outline doubled back on itself.
std::vector<char> retraced_strokes(const std::vector<Stroke>& strokes);
constexpr double kRetraceDistance = 0.08, kRetraceShare = 0.9, kRetraceOwnShare = 0.3;
constexpr int kRetraceSamples = 32;

// The strokes of a group that draw its outline (indices, in order): all but the marks that
// decorate it, which people add to a shape they draw (a gem's facets, a face's eyes, a dot):
// strokes smaller than kDecorationSize of the group's extent, and strokes with kInsideShare of
// their length (at kInsideSamples even steps) at least kInsideMargin of the extent inside the
// convex hull of the others.
std::vector<int> outline_strokes(const std::vector<Stroke>& strokes);
constexpr double kDecorationSize = 0.15, kInsideMargin = 0.04, kInsideShare = 0.75;
constexpr int kInsideSamples = 32;

// A letter or sign written as one stroke and a dot beyond one of its ends (an i, a j, an
// exclamation mark): all the group's strokes but one smaller than kDecorationSize of its
// extent, one of them with its centre (the mean of its points) beyond an end of the big
// stroke, within kDotReach of the stroke's chord from that end and kDotConeDeg of the chord's
// line. Such a group is no shape, and its stroke none alone either: its outline alone was a
// confident line (every i and exclamation mark of `realeval --written`), its dot left beside
// the straightened stroke.
bool dotted_stroke(const std::vector<Stroke>& strokes);
constexpr double kDotReach = 0.6, kDotConeDeg = 30;

// A group whose ink lies along one straight band is one line, however many strokes drew it
// and in whatever order (a line drawn over again, back and forth along itself, or in pieces
// that overlap): all strokes, at kRetraceSamples even steps, within a band along the ink's
// main axis (least squares over those steps, so that where a device's samples crowd does not
// turn it) no wider than kBandWidth of its length. Joined end to end, such strokes would fold
// back along the line (an arrow, a heart or a triangle of no confidence). The width is a
// retrace's reach (kRetraceDistance): across the band every stroke is as near to the others as
// a stroke drawn twice over is. An equals sign's two lines further apart stay two lines (nearer,
// the second is a retrace already), and an arrowhead stands out of the band (the smallest the
// generator draws, squashed to 0.6 of its aspect, is 0.15 of the arrow's length wide). Ink
// lies in each of kBandSteps steps along the band (a stroke across its whole length has a
// sample in every one): a gap along it is marks apart (an exclamation mark's dot, a dashed
// line). The band's middle line is then the stroke: the mean across the band in each step,
// from the end the first stroke began nearer. None for a group that is no band.
std::optional<Stroke> band_midline(const std::vector<Stroke>& strokes);
constexpr double kBandWidth = kRetraceDistance;
constexpr int kBandSteps = kRetraceSamples / 2;

bool group_is_closed(const std::vector<Stroke>& group, const GroupingRule& rule = {});
bool continues_group(const std::vector<Stroke>& group, const Stroke& next, const GroupingRule& rule = {});

// Splits a drawing (strokes in drawing order) into groups of stroke indices, one per shape.
std::vector<std::vector<int>> group_strokes(const std::vector<Stroke>& strokes, const GroupingRule& rule = {});

// One shape of a drawing: the strokes it is made of, and its correction (or why there is none).
struct DrawingShape {
  std::vector<int> strokes;
  std::optional<ShapeResult> result;
  std::string error;
};
// A whole drawing, shape by shape: split into groups (group_strokes), each corrected as one
// shape; a group of several strokes that is not confidently a shape is corrected stroke by
// stroke instead (two lines meeting at a corner), unless one of its strokes is no shape by
// itself either (a D's bowl): then every stroke of it is left as drawn (confidence 0), one
// drawing. Results below kConfident are for the caller to leave as drawn.
std::vector<DrawingShape> correct_drawing(const Model& model, const std::vector<Stroke>& strokes,
                                          const ShapeOptions& o = {}, const GroupingRule& rule = {});
// Lines (open results of one stroke whose path is their two ends) drawn one soon after another
// that cross each other in their middles (each at least kCrossedMiddle of its length from both
// of its ends) are a sign written in strokes: an x, a plus, an asterisk, a hash. They are left
// as drawn (confidence 0), as the sign written in one stroke is (a unistroke x). A diagram's
// lines meet at their ends, or one ends on another (a T), and stay lines; so do a box's sides
// drawn past its corners (crossing within a sixth of each side's ends), and lines that cross
// but were drawn apart (two connectors of a diagram, one drawn later). Soon after: fewer than
// `reach` strokes of `strokes` (the drawing, in order) apart, and the later one begun within
// rule.max_pause_ms of the earlier one's end where both times are known. correct_drawing does
// this last, over its shapes, with reach kMergedRun; the page over the lines it corrected last
// (wasm: crossedLines, every pair).
// So is a line whose two ends each join another line at its middle (within kJoinReach of its
// own length, at least kCrossedMiddle of the other's from its ends), with those two: an H's
// bar, an I's stem between its bars. A T's stem joins one line only, a box's sides meet at
// their ends, and a line between two boxes joins no line.
void leave_crossed_lines(std::vector<DrawingShape>& shapes, const std::vector<Stroke>& strokes, std::size_t reach,
                         const GroupingRule& rule = {});
constexpr double kCrossedMiddle = 0.2, kJoinReach = 0.15;
// A line (as above) one of whose ends lies on the ink of a stroke left as drawn (within
// kJoinReach of the line's length), or on which such a stroke's V tip lies (a stroke bent into
// a V, v_tip), drawn soon after it (as above), is part of that drawing and left as drawn too
// (confidence 0): an E's or an F's bars on the stroke of its stem, an A's bar across the legs
// of its caret, a K's stem under the corner of its "<". Lines meeting lines and shapes are not
// touched: a diagram's connectors end on boxes. correct_drawing does this after
// leave_crossed_lines (the lines that leaves count as left here), with reach kMergedRun.
void leave_lines_on_drawings(std::vector<DrawingShape>& shapes, const std::vector<Stroke>& strokes, std::size_t reach,
                             const GroupingRule& rule = {});
// How many groups in a row correct_drawing weighs as one shape drawn out of order, and how near
// the ink (of the shape's extent) the corners of such a shape of three groups or more lie.
constexpr std::size_t kMergedRun = 4;
constexpr double kCornerInkReach = 0.08;

// Correct / complete a group of strokes as one shape. correct_group: when its outline strokes
// (outline_strokes, fewer than all) are confidently a shape, and the whole group is no
// confident shape or the same one, that shape, with ShapeResult::strokes naming them (the
// others stay as drawn, not drawn into the shape: an exclamation mark's dot).
ShapeResult correct_group(const Model& model, const std::vector<Stroke>& strokes, const ShapeOptions& o = {});
ShapeResult complete_group(const Model& model, const std::vector<Stroke>& strokes, const ShapeOptions& o = {});

}  // namespace gancnmp
