// gancnmp realeval: the product's bars on all the real drawings we have (Quick, Draw! and the
// unistroke gestures): shapes named rightly, everything else left as drawn, and shapes drawn at
// any angle. Written against correct / correct_group and ShapeResult's points, shape (a name),
// confidence and closed only, so that it measures new shapes as the core learns them.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "measures.hpp"
#include "model_loader.hpp"
#include "real_sets.hpp"
#include "svg.hpp"

namespace gancnmp::cli {

namespace {

const char* kHelp =
    "usage: gancnmp realeval --model FILE [--quickdraw DIR] [--unistroke FILE] [--seed S] [--json FILE]\n"
    "                        [--misses DIR]\n"
    "  measures the product on every real drawing: Quick, Draw! DIR/*.ndjson (default\n"
    "  ../shared/data/quickdraw) and the unistroke gestures (default ../shared/data/unistroke/gestures.jsonl)\n"
    "  shapes (circle, square, triangle, diamond, hexagon, star, line; arrow, circle, rectangle = square,\n"
    "  star, triangle) are named rightly when the result has the right name, confidence >= 0.5, lies on\n"
    "  the drawing (symmetric mean distance <= 0.12 of its extent) and turns at most 10 degrees more than\n"
    "  the drawing (both resampled at 1% steps; open results as open lines). One stroke: correct;\n"
    "  several strokes (of any label): correct_group, column \"grouped\".\n"
    "  everything else (zigzag, caret, check, brackets, ...) is left as drawn when confidence < 0.5.\n"
    "  octagon is outside the vocabulary: reported on its own, in neither total.\n"
    "  turned: each single-stroke shape turned by a random angle (--seed) about its box centre, corrected\n"
    "  and turned back: right name, closer to the true shape than the stroke, median shape error\n"
    "  (true shape: the ideal shape in the unturned stroke's box; '-' for shapes without one yet)\n"
    "  --json FILE: every number; --misses DIR: DIR/<collection>-<label>.svg with the drawings missed\n";

// The product's bars.
constexpr double kMinConfidence = 0.5;   // the product changes a drawing at and above this
constexpr double kMaxOffDrawing = 0.12;  // result to drawing: symmetric mean distance / drawing's extent
constexpr double kMaxExtraTurnDeg = 10;  // result's turning over the drawing's own

using nlohmann::json;

// The true shape of a drawing meant as `shape`: the vocabulary's clean outline at the
// drawing's best place, size and turn for it, as `measure` and `eval` compare real drawings with.
std::optional<Polyline> true_shape(const Vocabulary& vocabulary, const std::string& shape, const Polyline& drawing) {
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

  Tally all() const { return Tally(single) += grouped; }
  Stats& operator+=(const Stats& o) {
    single += o.single, grouped += o.grouped, turned_class += o.turned_class, turned_closer += o.turned_closer;
    for (const auto& [k, v] : o.missed) missed[k] += v;
    for (const auto& [k, v] : o.named) named[k] += v;
    turned_error.insert(turned_error.end(), o.turned_error.begin(), o.turned_error.end());
    return *this;
  }
};

// The product on one drawing: one stroke corrected on its own, several as one shape. Nothing
// for a drawing it refuses (InputError), which therefore stays as drawn.
std::optional<ShapeResult> run(const Model& model, const Drawing& d) {
  try {
    return d.size() == 1 ? correct(model, d[0]) : correct_group(model, d);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// shape_error against a drawing of one or more strokes: the pen-up gaps are not drawn, so the
// result's points are measured to the nearest stroke.
double distance_to_drawing(const Polyline& result, const Drawing& d) {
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
double turning(const Polyline& line, bool closed) {
  return closed ? outline_turning_deg(line) : open_turning_deg(line);
}

// Every bar the result of a drawing meant as `shape` fails; none when it is named rightly.
std::vector<std::string> misses(const std::optional<ShapeResult>& r, const Drawing& d, const std::string& shape) {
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

Point2 turned(Point2 p, Point2 c, double deg) {
  const double a = deg * M_PI / 180, ca = std::cos(a), sa = std::sin(a);
  return {c.x + ca * (p.x - c.x) - sa * (p.y - c.y), c.y + sa * (p.x - c.x) + ca * (p.y - c.y)};
}

// People draw shapes at any angle: the stroke turned by `deg` about its box centre, corrected,
// the result turned back and compared with the true shape of the stroke as drawn.
void measure_turned(const Model& model, const Stroke& stroke, const std::string& shape, double deg, Stats& st) {
  const Polyline drawn = positions(stroke);
  double x0 = drawn[0].x, x1 = x0, y0 = drawn[0].y, y1 = y0;
  for (const Point2& p : drawn)
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const Point2 centre{(x0 + x1) / 2, (y0 + y1) / 2};
  Stroke turned_stroke = stroke;
  for (StrokePoint& p : turned_stroke) {
    const Point2 q = turned({p.x, p.y}, centre, deg);
    p.x = q.x, p.y = q.y;
  }
  const std::optional<ShapeResult> r = run(model, {turned_stroke});
  st.turned_class.add(r && r->shape == shape);
  const std::optional<Polyline> truth = true_shape(model.vocabulary, shape, drawn);
  if (!truth) return;
  if (!r) {
    st.turned_closer.add(false);
    return;
  }
  Polyline back;
  for (const Point2& p : r->points) back.push_back(turned(p, centre, -deg));
  st.turned_error.push_back(shape_error(back, *truth));
  st.turned_closer.add(st.turned_error.back() < shape_error(drawn, *truth));
}

std::string pct(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100 * v);
  return std::isnan(v) ? "-" : buf;
}
std::string num(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return std::isnan(v) ? "-" : buf;
}

struct Miss {
  Drawing drawing;
  std::optional<ShapeResult> result;
  std::string why;
};

// One SVG per label, also when nothing was missed (no stale picture from an earlier run).
void write_misses(const std::string& dir, const RealSet& set, const std::vector<Miss>& misses) {
  const int cols = 8;
  const double cell = 130, caption = 30;
  const int rows = (static_cast<int>(misses.size()) + cols - 1) / cols;
  Svg svg(cols * cell, 40 + rows * (cell + caption));
  svg.text({8, 20},
           set.collection + " " + set.label + ": " + std::to_string(misses.size()) + " of " +
               std::to_string(set.drawings.size()) +
               " missed (grey: drawn; blue: result, orange dashed: confidence below 0.5)",
           13);
  for (std::size_t k = 0; k < misses.size(); ++k) {
    const double x0 = (k % cols) * cell, y0 = 30 + (k / cols) * (cell + caption);
    const Miss& m = misses[k];
    Polyline all;
    for (const Stroke& s : m.drawing)
      for (const StrokePoint& p : s) all.push_back({p.x, p.y});
    if (m.result) all.insert(all.end(), m.result->points.begin(), m.result->points.end());
    const CellMap map = fit_cell(all, x0, y0, cell, 10);
    for (const Stroke& s : m.drawing) svg.polyline(map(positions(s)), "#9a9a9a", 2.2);
    std::string name = "refused";
    if (m.result) {
      const bool sure = m.result->confidence >= kMinConfidence;
      svg.polyline(map(m.result->points), sure ? "#1f5fd1" : "#e08a1e", 1.6, 1.0, sure ? "" : "3,3");
      name = m.result->shape + " " + num(m.result->confidence, 2);
    }
    svg.text({x0 + cell / 2, y0 + cell + 8}, name, 11, "middle");
    svg.text({x0 + cell / 2, y0 + cell + 21}, m.why, 10, "middle", "#a33");
  }
  write_file_atomic(dir + "/" + set.collection + "-" + set.label + ".svg", svg.str());
}

int count(const std::map<std::string, int>& m, const std::string& k) { return m.count(k) ? m.at(k) : 0; }

std::string shape_title(const RealSet& s) { return s.label == s.shape ? s.label : s.label + " (" + s.shape + ")"; }
void print_shape_header() {
  std::printf("%-20s %6s %6s %7s %6s %6s | %6s %5s %5s %6s %5s | %6s %6s %6s %7s\n", "shape (named as)", "single",
              "named", "grouped", "named", "all", "name", "conf", "off", "wiggly", "fail", "turned", "class", "closer",
              "err_med");
}
void print_shape_row(const std::string& title, const Stats& s) {
  std::printf("%-20s %6d %6s %7d %6s %6s | %6d %5d %5d %6d %5d | %6d %6s %6s %7s\n", title.c_str(), s.single.n,
              pct(s.single.rate()).c_str(), s.grouped.n, pct(s.grouped.rate()).c_str(), pct(s.all().rate()).c_str(),
              count(s.missed, "name"), count(s.missed, "confidence"), count(s.missed, "off"), count(s.missed, "wiggly"),
              count(s.missed, "failed"), s.turned_class.n, pct(s.turned_class.rate()).c_str(),
              pct(s.turned_closer.rate()).c_str(), num(median(s.turned_error)).c_str());
}
void print_other_row(const std::string& title, const Stats& s) {
  std::string named;
  for (const auto& [k, v] : s.named) named += " " + k + " " + std::to_string(v);
  std::printf("%-28s %6d %6s %7d %6s %6s   %s\n", title.c_str(), s.single.n, pct(s.single.rate()).c_str(), s.grouped.n,
              pct(s.grouped.rate()).c_str(), pct(s.all().rate()).c_str(), named.c_str());
}

json tally_json(const Tally& t) { return {{"n", t.n}, {"rate", t.rate()}}; }
json stats_json(const Stats& s, Expect e) {
  json j{{"single", tally_json(s.single)}, {"grouped", tally_json(s.grouped)}, {"all", tally_json(s.all())}};
  if (e == Expect::shape) {
    j["missed"] = s.missed;
    j["turned"] = {{"n", s.turned_class.n},
                   {"right_class", s.turned_class.rate()},
                   {"with_truth", s.turned_closer.n},
                   {"closer", s.turned_closer.rate()},
                   {"median_error", median(s.turned_error)}};
  } else {
    j["corrected_as"] = s.named;
  }
  return j;
}

}  // namespace

int cmd_realeval(const Argv& argv) {
  const Args a(argv, {"--model", "--quickdraw", "--unistroke", "--seed", "--json", "--misses"}, {});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!a.has("--model")) throw UsageError("--model FILE is required");
  const Model model = load_model_file(a.str("--model"));
  const std::string qd_dir = a.str("--quickdraw", "../shared/data/quickdraw");
  const std::string uni_file = a.str("--unistroke", "../shared/data/unistroke/gestures.jsonl");
  const long long seed = a.integer("--seed", 1, 0, 1LL << 62);
  Rng rng(static_cast<std::uint64_t>(seed));
  const std::string misses_dir = a.str("--misses");
  if (!misses_dir.empty()) std::filesystem::create_directories(misses_dir);
  const std::vector<RealSet> sets = read_real_sets(qd_dir, uni_file);

  std::vector<Stats> stats(sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const RealSet& set = sets[i];
    std::vector<Miss> missed;
    for (const Drawing& d : set.drawings) {
      const std::optional<ShapeResult> r = run(model, d);
      Tally& column = d.size() == 1 ? stats[i].single : stats[i].grouped;
      std::string why;
      if (set.expect == Expect::shape) {
        const std::vector<std::string> failed = misses(r, d, set.shape);
        column.add(failed.empty());
        for (const std::string& w : failed) ++stats[i].missed[w], why += (why.empty() ? "" : ", ") + w;
        if (d.size() == 1) measure_turned(model, d[0], set.shape, rng.uniform(0, 360), stats[i]);
      } else {
        const bool left = !r || r->confidence < kMinConfidence;
        column.add(left);
        if (!left) ++stats[i].named[r->shape], why = "corrected";
      }
      if (!why.empty() && !misses_dir.empty()) missed.push_back({d, r, why});
    }
    if (!misses_dir.empty()) write_misses(misses_dir, set, missed);
  }

  json report;
  report["model"] = a.str("--model");
  report["seed"] = seed;
  report["bars"] = {{"min_confidence", kMinConfidence},
                    {"max_off_drawing", kMaxOffDrawing},
                    {"max_extra_turning_deg", kMaxExtraTurnDeg}};
  Stats all_shapes, all_left;
  std::map<std::string, std::pair<std::string, double>> lowest;  // collection -> shape, rate
  for (const char* collection : {"quickdraw", "unistroke"}) {
    std::printf("%s (%s)\n", collection, std::string(collection) == "quickdraw" ? qd_dir.c_str() : uni_file.c_str());
    print_shape_header();
    Stats shapes, left;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      if (sets[i].collection != collection) continue;
      json& j = report["collections"][collection][sets[i].label];
      j = stats_json(stats[i], sets[i].expect);
      j["expect"] = sets[i].expect == Expect::shape         ? "shape"
                    : sets[i].expect == Expect::leave_alone ? "leave alone"
                                                            : "outside";
      if (sets[i].expect != Expect::shape) continue;
      j["shape"] = sets[i].shape;
      print_shape_row(shape_title(sets[i]), stats[i]);
      shapes += stats[i];
      const double rate = stats[i].all().rate();
      if (!lowest.count(collection) || rate < lowest[collection].second)
        lowest[collection] = {shape_title(sets[i]), rate};
    }
    print_shape_row("all shapes", shapes);
    std::printf("\n%-28s %6s %6s %7s %6s %6s   %s\n", "leave alone", "single", "left", "grouped", "left", "all",
                "corrected as");
    for (std::size_t i = 0; i < sets.size(); ++i)
      if (sets[i].collection == collection && sets[i].expect == Expect::leave_alone)
        print_other_row(sets[i].label, stats[i]), left += stats[i];
    print_other_row("all left alone", left);
    for (std::size_t i = 0; i < sets.size(); ++i)
      if (sets[i].collection == collection && sets[i].expect == Expect::outside)
        print_other_row(sets[i].label + " (not in vocabulary)", stats[i]);
    std::printf("\n");
    all_shapes += shapes, all_left += left;
    report["totals"][collection] = {
        {"shapes", stats_json(shapes, Expect::shape)},
        {"leave_alone", stats_json(left, Expect::leave_alone)},
        {"lowest_shape", {{"shape", lowest[collection].first}, {"rate", lowest[collection].second}}}};
  }

  std::printf("overall\n");
  std::printf("  shapes named rightly        %s of %d (single %s of %d, grouped %s of %d)\n",
              pct(all_shapes.all().rate()).c_str(), all_shapes.all().n, pct(all_shapes.single.rate()).c_str(),
              all_shapes.single.n, pct(all_shapes.grouped.rate()).c_str(), all_shapes.grouped.n);
  for (const auto& [collection, low] : lowest)
    std::printf("  lowest shape, %-13s %s: %s\n", collection.c_str(), low.first.c_str(), pct(low.second).c_str());
  std::printf("  left as drawn               %s of %d\n", pct(all_left.all().rate()).c_str(), all_left.all().n);
  std::printf("  turned: right class         %s of %d\n", pct(all_shapes.turned_class.rate()).c_str(),
              all_shapes.turned_class.n);
  std::printf("  turned: closer than stroke  %s of %d with a true shape, median shape error %s\n",
              pct(all_shapes.turned_closer.rate()).c_str(), all_shapes.turned_closer.n,
              num(median(all_shapes.turned_error)).c_str());
  report["overall"] = {{"shapes", stats_json(all_shapes, Expect::shape)},
                       {"leave_alone", stats_json(all_left, Expect::leave_alone)}};
  if (a.has("--json")) write_file_atomic(a.str("--json"), report.dump(1));
  return 0;
}

}  // namespace gancnmp::cli
