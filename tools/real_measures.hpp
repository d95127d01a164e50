// The product's bars on real drawings (real_sets.hpp), shared by `gancnmp realeval` (which
// prints them) and `gancnmp measure` (which stores them for `gancnmp report`): shapes named
// rightly, everything else left as drawn, and shapes drawn at any angle. Written against
// correct / correct_group and ShapeResult's points, shape (a name), confidence and closed only,
// so that it measures new shapes as the core learns them; and how clean the results look.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gancnmp.hpp"
#include "measures.hpp"
#include "real_sets.hpp"

namespace gancnmp::cli {

// The product's bars.
constexpr double kMinConfidence = 0.5;   // the product changes a drawing at and above this
constexpr double kMaxOffDrawing = 0.12;  // result to drawing: symmetric mean distance / drawing's extent
constexpr double kMaxExtraTurnDeg = 10;  // result's turning over the drawing's own

// The true shape of a drawing meant as `shape`: the vocabulary's clean outline at the
// drawing's best place, size and turn for it, as `measure` and `eval` compare real drawings with.
inline std::optional<Polyline> true_shape(const Vocabulary& vocabulary, const std::string& shape,
                                          const Polyline& drawing) {
  const int index = vocabulary.find(shape);
  if (index < 0) return std::nullopt;
  return ideal_at_stroke(vocabulary, drawing, index, /*y_down=*/true);
}

struct Tally {
  int n = 0, ok = 0;
  void add(bool good) { ++n, ok += good; }
  double rate() const { return n ? double(ok) / n : NAN; }
  Tally& operator+=(const Tally& o) { return n += o.n, ok += o.ok, *this; }
};

// What the drawings of one label (or several, pooled) came to.
struct Stats {
  Tally single, grouped;              // named rightly (shapes) or left as drawn (the others)
  std::map<std::string, int> missed;  // shapes: each bar a miss failed
  std::map<std::string, int> named;   // the others: what the confident results were called
  Tally turned_class, turned_closer;  // closer: only shapes with a true shape
  std::vector<double> turned_error;
  // How clean the results look (smoothness.hpp), over the drawings given the right class:
  // the sharpest turn between 1% steps, the turning over the true shape's, and (rectangles)
  // the sides' largest bow from their chords, of the size.
  std::vector<double> sharpest_turn, excess_turning, side_bow;
  // And how many corners it has (trajectory_corners, clean_outline.hpp: turning 45 degrees or
  // more over 3% of its length either side).
  std::vector<double> corners;

  Tally all() const { return Tally(single) += grouped; }
  Stats& operator+=(const Stats& o) {
    single += o.single, grouped += o.grouped, turned_class += o.turned_class, turned_closer += o.turned_closer;
    for (const auto& [k, v] : o.missed) missed[k] += v;
    for (const auto& [k, v] : o.named) named[k] += v;
    for (auto [to, from] : {std::pair{&turned_error, &o.turned_error}, std::pair{&sharpest_turn, &o.sharpest_turn},
                            std::pair{&excess_turning, &o.excess_turning}, std::pair{&side_bow, &o.side_bow},
                            std::pair{&corners, &o.corners}})
      to->insert(to->end(), from->begin(), from->end());
    return *this;
  }
};

// The product on one drawing: one stroke corrected on its own, several as one shape. Nothing
// for a drawing it refuses (InputError), which therefore stays as drawn.
inline std::optional<ShapeResult> product_result(const Model& model, const Drawing& d, const ShapeOptions& o = {}) {
  try {
    return d.size() == 1 ? correct(model, d[0], o) : correct_group(model, d, o);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// shape_error against a drawing of one or more strokes: the pen-up gaps are not drawn, so the
// result's points are measured to the nearest stroke.
inline double distance_to_drawing(const Polyline& result, const Drawing& d) {
  std::vector<Polyline> strokes;
  Polyline all;
  for (const Stroke& s : d) {
    strokes.push_back(positions(s));
    all.insert(all.end(), strokes.back().begin(), strokes.back().end());
  }
  double to_drawing = 0;
  for (const Point2& p : result) {
    double nearest = INFINITY;
    for (const Polyline& s : strokes) nearest = std::min(nearest, distance_to_polyline(p, s));
    to_drawing += nearest / result.size();
  }
  return 0.5 * (to_drawing + mean_distance_to_curve(all, result)) / std::max(extent(all), 1e-12);
}

// Result and drawing compared at the same scale (1% steps): a clean result has fewer points
// than a raw stroke, and every pixel step of a stroke would count as turning otherwise.
inline double turning(const Polyline& line, bool closed) {
  return closed ? outline_turning_deg(line) : open_turning_deg(line);
}

// Every bar the result of a drawing meant as `shape` fails; none when it is named rightly.
inline std::vector<std::string> misses(const std::optional<ShapeResult>& r, const Drawing& d, const std::string& shape) {
  if (!r) return {"failed"};
  std::vector<std::string> why;
  if (r->shape != shape) why.push_back("name");
  if (!(r->confidence >= kMinConfidence)) why.push_back("confidence");
  if (distance_to_drawing(r->points, d) > kMaxOffDrawing) why.push_back("off");
  // Several strokes: the drawing as the product joins them into one trajectory.
  const Polyline drawn = positions(d.size() == 1 ? d[0] : join_strokes(d));
  if (turning(r->points, r->closed) > turning(drawn, r->closed) + kMaxExtraTurnDeg) why.push_back("wiggly");
  return why;
}

// How clean a result of the right class looks beside its true shape (smoothness.hpp): its
// sharpest step turn, its turning over the true shape's (both at 1% steps, open results as
// open lines), and for a shape whose outlines are all rectangles, its sides' bow.
inline void measure_clean(const Vocabulary& vocabulary, const ShapeResult& r, const Drawing& d, Stats& st) {
  const int index = vocabulary.find(r.shape);
  if (index < 0) return;
  const Polyline drawn = positions(d.size() == 1 ? d[0] : join_strokes(d));
  const std::optional<Polyline> truth = true_shape(vocabulary, r.shape, drawn);
  st.sharpest_turn.push_back(sharpest_step_turn_deg(r.points, r.closed));
  st.corners.push_back(static_cast<double>(trajectory_corners(r.points, r.closed).size()));
  if (truth && !truth->empty()) st.excess_turning.push_back(turning(r.points, r.closed) - turning(*truth, r.closed));
  const std::vector<Polyline>& outlines = vocabulary.shapes[index].outlines;
  if (r.closed && std::all_of(outlines.begin(), outlines.end(), [](const Polyline& o) { return is_rectangle(o); }))
    st.side_bow.push_back(rectangle_side_bow(r.points));
}

// What one turned stroke came to (measure_turned), for a caller that shows the misses: the
// stroke as turned, the product's result on it, and the true shape in the turned frame (as the
// result is judged: snapped alike; empty for a shape without one), with both errors.
struct TurnedOutcome {
  Stroke turned;
  std::optional<ShapeResult> result;
  double deg = 0;
  bool right_class = false, closer = false;
  Polyline truth;                        // turned as the stroke, snapped as the result is judged
  double error = NAN, stroke_error = NAN;  // result and stroke to the true shape (shape_error)
};

// People draw shapes at any angle: the stroke turned by `deg` about its box centre, corrected,
// the result turned back and compared with the true shape of the stroke as drawn.
inline TurnedOutcome measure_turned(const Model& model, const Stroke& stroke, const std::string& shape, double deg,
                                    Stats& st, const ShapeOptions& o = {}) {
  const Polyline drawn = positions(stroke);
  double x0 = drawn[0].x, x1 = x0, y0 = drawn[0].y, y1 = y0;
  for (const Point2& p : drawn)
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const Point2 centre{(x0 + x1) / 2, (y0 + y1) / 2};
  TurnedOutcome out;
  out.deg = deg;
  out.turned = stroke;
  for (StrokePoint& p : out.turned) {
    const Point2 q = turned_about({p.x, p.y}, centre, deg * M_PI / 180);
    p.x = q.x, p.y = q.y;
  }
  out.result = product_result(model, {out.turned}, o);
  const std::optional<ShapeResult>& r = out.result;
  out.right_class = r && r->shape == shape;
  st.turned_class.add(out.right_class);
  const int index = model.vocabulary.find(shape);
  if (index < 0) return out;
  const PlacedIdeal truth = placed_ideal(model.vocabulary, drawn, index, /*y_down=*/true);
  // The result is asked to snap onto an axis of the turned drawing (within kSnapTolerance of a
  // multiple of the shape's snap_deg: lines to 45 degrees, as diagram tools do), so it is
  // judged against the true shape snapped alike: turned about its centre as the product turns
  // it (y down: turning by deg turns it clockwise as seen). The stroke is judged against the
  // true shape as drawn. (Against the unsnapped truth, every snapped line lost to its stroke:
  // turned Quick, Draw! lines closer 68.9%, each miss a snapped one.)
  const double off = snap_step_deg(model.vocabulary.shapes[index], truth.outline, truth.turn_deg - deg);
  Polyline snapped;
  for (const Point2& p : truth.points) snapped.push_back(off != 0 ? turned_about(p, truth.centre, -off * M_PI / 180) : p);
  for (const Point2& p : snapped) out.truth.push_back(turned_about(p, centre, deg * M_PI / 180));
  out.stroke_error = shape_error(drawn, truth.points);
  if (!r) {
    st.turned_closer.add(false);
    return out;
  }
  Polyline back;
  for (const Point2& p : r->points) back.push_back(turned_about(p, centre, -deg * M_PI / 180));
  out.error = shape_error(back, snapped);
  out.closer = out.error < out.stroke_error;
  st.turned_error.push_back(out.error);
  st.turned_closer.add(out.closer);
  return out;
}

// Whether the product did right by one drawing of a set, counted in `st` (single or grouped):
// a shape named rightly (the bars it failed counted in st.missed), anything else left as drawn
// (what it was called instead counted in st.named). Returns why it is a miss: the failed bars
// ("name, off"), "corrected" for a drawing that should have been left alone; empty when right.
// realeval's rows and its perturbed rows (perturbed_eval.hpp) both count through here.
inline std::string judge_drawing(const RealSet& set, const Drawing& d, const std::optional<ShapeResult>& r, Stats& st) {
  Tally& column = d.size() == 1 ? st.single : st.grouped;
  std::string why;
  if (set.expect == Expect::shape) {
    const std::vector<std::string> failed = misses(r, d, set.shape);
    column.add(failed.empty());
    for (const std::string& w : failed) ++st.missed[w], why += (why.empty() ? "" : ", ") + w;
  } else {
    const bool left = !r || r->confidence < kMinConfidence;
    column.add(left);
    if (!left) ++st.named[r->shape], why = "corrected";
  }
  return why;
}

// Called for every drawing of a set with the product's result (nothing: refused) and why it
// is a miss: the failed bars ("name, off"), "corrected" for a drawing that should have been
// left alone, empty when the product did right.
using RealDrawingHook = std::function<void(const Drawing&, const std::optional<ShapeResult>&, const std::string& why)>;
// Called for every turned single stroke of a shape's set (measure_turned).
using TurnedHook = std::function<void(const TurnedOutcome&)>;

// All drawings of one set. Shapes: named rightly, and each single stroke once more turned by
// an angle from `rng` (one draw per single stroke, in order; each_turned sees it); the others:
// left as drawn.
inline Stats measure_real_set(const Model& model, const RealSet& set, Rng& rng, const ShapeOptions& o = {},
                              const RealDrawingHook& each = {}, const TurnedHook& each_turned = {}) {
  Stats st;
  for (const Drawing& d : set.drawings) {
    const std::optional<ShapeResult> r = product_result(model, d, o);
    const std::string why = judge_drawing(set, d, r, st);
    if (set.expect == Expect::shape) {
      if (r && r->shape == set.shape) measure_clean(model.vocabulary, *r, d, st);
      if (d.size() == 1) {
        const TurnedOutcome t = measure_turned(model, d[0], set.shape, rng.uniform(0, 360), st, o);
        if (each_turned) each_turned(t);
      }
    }
    if (each) each(d, r, why);
  }
  return st;
}

inline std::string expect_name(Expect e) {
  return e == Expect::shape ? "shape" : e == Expect::leave_alone ? "leave alone" : "outside";
}
// "rectangle (square)" for a label named as another shape.
inline std::string shape_title(const RealSet& s) { return s.label == s.shape ? s.label : s.label + " (" + s.shape + ")"; }

// The sets of each collection pooled: its shapes, its drawings to leave alone, and its shape
// named rightly least often; and the same over all collections.
struct CollectionTotals {
  std::string collection;
  Stats shapes, left;
  bool has_lowest = false;
  std::pair<std::string, double> lowest{"", 0.0};  // shape title, rate
};
struct RealTotals {
  std::vector<CollectionTotals> collections;  // in the order of the sets
  Stats shapes, left;
};
inline RealTotals real_totals(const std::vector<RealSet>& sets, const std::vector<Stats>& stats) {
  RealTotals t;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (t.collections.empty() || t.collections.back().collection != sets[i].collection)
      t.collections.push_back({sets[i].collection, {}, {}});
    CollectionTotals& c = t.collections.back();
    if (sets[i].expect == Expect::shape) {
      c.shapes += stats[i];
      const double rate = stats[i].all().rate();
      if (!c.has_lowest || rate < c.lowest.second) c.lowest = {shape_title(sets[i]), rate}, c.has_lowest = true;
    } else if (sets[i].expect == Expect::leave_alone) {
      c.left += stats[i];
    }
  }
  for (const CollectionTotals& c : t.collections) t.shapes += c.shapes, t.left += c.left;
  return t;
}

// The clean-shape measures' medians (measure_clean).
inline nlohmann::json clean_json(const Stats& s) {
  return {{"n", s.sharpest_turn.size()},
          {"sharpest_step_turn_deg", median(s.sharpest_turn)},
          {"excess_turning_deg", median(s.excess_turning)},
          {"corners", median(s.corners)},
          {"side_bow", {{"n", s.side_bow.size()}, {"median", median(s.side_bow)}}}};
}
inline nlohmann::json tally_json(const Tally& t) { return {{"n", t.n}, {"rate", t.rate()}}; }
inline nlohmann::json stats_json(const Stats& s, Expect e) {
  nlohmann::json j{{"single", tally_json(s.single)}, {"grouped", tally_json(s.grouped)}, {"all", tally_json(s.all())}};
  if (e == Expect::shape) {
    j["missed"] = s.missed;
    j["turned"] = {{"n", s.turned_class.n},
                   {"right_class", s.turned_class.rate()},
                   {"with_truth", s.turned_closer.n},
                   {"closer", s.turned_closer.rate()},
                   {"median_error", median(s.turned_error)}};
    j["clean"] = clean_json(s);
  } else {
    j["corrected_as"] = s.named;
  }
  return j;
}

// Every number: "bars", "collections" (collection -> label -> stats_json, "expect", "shape"),
// "totals" (collection -> shapes, leave_alone, lowest_shape) and "overall".
inline nlohmann::json real_eval_json(const std::vector<RealSet>& sets, const std::vector<Stats>& stats,
                                     const RealTotals& totals) {
  nlohmann::json report;
  report["bars"] = {{"min_confidence", kMinConfidence},
                    {"max_off_drawing", kMaxOffDrawing},
                    {"max_extra_turning_deg", kMaxExtraTurnDeg}};
  for (std::size_t i = 0; i < sets.size(); ++i) {
    nlohmann::json& j = report["collections"][sets[i].collection][sets[i].label];
    j = stats_json(stats[i], sets[i].expect);
    j["expect"] = expect_name(sets[i].expect);
    if (sets[i].expect == Expect::shape) j["shape"] = sets[i].shape;
  }
  for (const CollectionTotals& c : totals.collections)
    report["totals"][c.collection] = {{"shapes", stats_json(c.shapes, Expect::shape)},
                                      {"leave_alone", stats_json(c.left, Expect::leave_alone)},
                                      {"lowest_shape", {{"shape", c.lowest.first}, {"rate", c.lowest.second}}}};
  report["overall"] = {{"shapes", stats_json(totals.shapes, Expect::shape)},
                       {"leave_alone", stats_json(totals.left, Expect::leave_alone)}};
  return report;
}

}  // namespace gancnmp::cli
