// gancnmp realeval: the product's bars on all the real drawings we have (Quick, Draw! and the
// unistroke gestures): shapes named rightly, everything else left as drawn, and shapes drawn at
// any angle. Written against correct / correct_group and ShapeResult's points, shape (a name),
// confidence and closed only, so that it measures new shapes as the core learns them.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "measures.hpp"
#include "model_loader.hpp"
#include "perturbed_eval.hpp"
#include "written_marks.hpp"
#include "real_measures.hpp"
#include "real_sets.hpp"
#include "svg.hpp"

namespace gancnmp::cli {

namespace {

const char* kHelp =
    "usage: gancnmp realeval --model FILE [--quickdraw DIR] [--unistroke FILE] [--seed S] [--json FILE]\n"
    "                        [--misses DIR] [--network-output] [--clean-network-output] [--perturb] [--written]\n"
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
    "  clean: how clean the results of the right class look, per shape over both collections (medians;\n"
    "  the outline resampled at 1% steps): the sharpest turn between neighbouring steps (a smooth circle\n"
    "  3.6 degrees; a polygon its corner), the total turning over the true shape's, and for shapes whose\n"
    "  outlines are rectangles the sides' largest bow from their chords (% of the size; the tenth of a\n"
    "  side next to a corner left out), and its corners (turning 45 degrees or more over 3% of its length\n"
    "  either side; medians). Bars: smooth shapes' sharpest turn <= 5, turning over <= 10,\n"
    "  bow <= 0.5%. Then the network's own outlines: its output for each closed shape's clean outline\n"
    "  (its template), decoded at M and 4M query times, in the model frame (off: mean distance to the\n"
    "  outline). With --network-output or --clean-network-output, then the auto-complete ghost: each\n"
    "  single-stroke closed shape's first 60% completed, as the network draws it and cleaned, with\n"
    "  complete()'s cost each way\n"
    "  --json FILE: every number; --misses DIR: DIR/<collection>-<label>.svg with the drawings missed,\n"
    "  and for shapes DIR/<collection>-<label>-turned.svg with the turned strokes missed (as turned)\n"
    "  --network-output: the network's own output for each stroke, not the decisive result\n"
    "  --clean-network-output: the network's own output cleaned (core/clean_outline.hpp: straight sides,\n"
    "  sharp corners, smooth curves); also how far it moved the output (mean over its points, of the\n"
    "  drawing's extent) and its cost per stroke. The templates are cleaned too.\n"
    "  --perturb: instead of the tables above, every drawing once under each device-like perturbation below\n"
    "  (tools/perturbations.hpp), one row each: shapes named rightly and the others left as drawn, per\n"
    "  collection and over all, judged as above (the \"none\" row is the figures above); the random ones\n"
    "  (jitter, tremor) from --seed; with --json, those numbers. Not with --misses.\n"
    "  --written: instead, letters, digits and signs written by formula (tools/written_marks.hpp: a D,\n"
    "  a B, an @, an equals sign, ...), each 6 times from --seed: how many the product leaves as drawn\n"
    "  (one stroke: correct, several: correct_group; left when confidence < 0.5), and what the others\n"
    "  became; column split: the same writings split into shapes as `gancnmp group` splits a drawing\n"
    "  (correct_drawing), left when none of its shapes is confident; with --json, those\n"
    "  numbers. Not with --misses or --perturb.\n";

using nlohmann::json;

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

// One picture of a grid of drawings, kCols a row, each cell fitted to what it shows.
constexpr int kCols = 8;
constexpr double kCell = 130, kCaption = 30;
struct MissCell {
  std::vector<Polyline> drawn;  // grey
  Polyline joined;              // thin red: several strokes as joined (join_strokes)
  const ShapeResult* result;    // blue, orange dashed when unsure; none: refused
  Polyline truth;               // green dotted: the true shape (turned misses)
  std::string why;
};
void write_miss_grid(const std::string& path, const std::string& title, const std::vector<MissCell>& cells) {
  const int rows = (static_cast<int>(cells.size()) + kCols - 1) / kCols;
  Svg svg(kCols * kCell, 40 + rows * (kCell + kCaption));
  svg.text({8, 20}, title, 13);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const double x0 = (k % kCols) * kCell, y0 = 30 + (k / kCols) * (kCell + kCaption);
    const MissCell& c = cells[k];
    Polyline all = c.truth;
    for (const Polyline& s : c.drawn) all.insert(all.end(), s.begin(), s.end());
    if (c.result) all.insert(all.end(), c.result->points.begin(), c.result->points.end());
    const CellMap map = fit_cell(all, x0, y0, kCell, 10);
    if (!c.truth.empty()) svg.polyline(map(c.truth), "#2e9b4a", 1.4, 0.9, "2,3");
    for (const Polyline& s : c.drawn) svg.polyline(map(s), "#9a9a9a", 2.2);
    if (!c.joined.empty()) svg.polyline(map(c.joined), "#d02020", 0.8, 0.8);
    std::string name = "refused";
    if (c.result) {
      const bool sure = c.result->confidence >= kMinConfidence;
      svg.polyline(map(c.result->points), sure ? "#1f5fd1" : "#e08a1e", 1.6, 1.0, sure ? "" : "3,3");
      name = c.result->shape + " " + num(c.result->confidence, 2);
    }
    svg.text({x0 + kCell / 2, y0 + kCell + 8}, name, 11, "middle");
    svg.text({x0 + kCell / 2, y0 + kCell + 21}, c.why, 10, "middle", "#a33");
  }
  write_file_atomic(path, svg.str());
}

// One SVG per label, also when nothing was missed (no stale picture from an earlier run).
void write_misses(const std::string& dir, const RealSet& set, const std::vector<Miss>& misses) {
  std::vector<MissCell> cells;
  for (const Miss& m : misses) {
    MissCell c{{}, {}, m.result ? &*m.result : nullptr, {}, m.why};
    for (const Stroke& s : m.drawing) c.drawn.push_back(positions(s));
    // Several strokes: the one trajectory they were joined into, pen-up jumps and all.
    if (m.drawing.size() > 1) c.joined = positions(join_strokes(m.drawing));
    cells.push_back(std::move(c));
  }
  write_miss_grid(dir + "/" + set.collection + "-" + set.label + ".svg",
                  set.collection + " " + set.label + ": " + std::to_string(misses.size()) + " of " +
                      std::to_string(set.drawings.size()) +
                      " missed (grey: drawn; thin red: several strokes as joined; blue: result, orange dashed: confidence below 0.5)",
                  cells);
}

// The turned strokes of a shape's set that missed a turned bar (class or closer), as turned:
// DIR/<collection>-<label>-turned.svg, with the true shape they are judged against.
void write_turned_misses(const std::string& dir, const RealSet& set, const std::vector<TurnedOutcome>& turned) {
  std::vector<MissCell> cells;
  for (const TurnedOutcome& t : turned) {
    if (t.right_class && (t.closer || t.truth.empty())) continue;
    // "158 deg class 0.068/0.054": the turn, the bars missed, the result's and the stroke's errors
    std::string why = num(t.deg, 0) + " deg";
    if (!t.right_class) why += " class";
    if (!t.truth.empty() && !t.closer) why += " " + num(t.error, 3) + "/" + num(t.stroke_error, 3);
    cells.push_back({{positions(t.turned)}, {}, t.result ? &*t.result : nullptr, t.truth, why});
  }
  const std::size_t missed = cells.size();
  write_miss_grid(dir + "/" + set.collection + "-" + set.label + "-turned.svg",
                  set.collection + " " + set.label + " turned: " + std::to_string(missed) + " of " +
                      std::to_string(turned.size()) +
                      " missed (grey: turned stroke; blue: result; green dotted: true shape)",
                  cells);
}

int count(const std::map<std::string, int>& m, const std::string& k) { return m.count(k) ? m.at(k) : 0; }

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

// Whether a shape is smooth (no corners): its clean outlines turn less than this at any 1% step
// (a circle's 96-point outline 3.75 degrees; a hexagon's corners 60).
constexpr double kSmoothOutlineDeg = 10;
bool smooth_shape(const ShapeSpec& spec) {
  if (!spec.closed) return false;
  for (const Polyline& o : spec.outlines)
    if (sharpest_step_turn_deg(o) >= kSmoothOutlineDeg) return false;
  return true;
}

// The clean-shape measures of the shapes' sets, pooled per shape over the collections, in the
// vocabulary's order; and over the smooth shapes and all shapes.
struct CleanTotals {
  std::vector<std::pair<std::string, Stats>> shapes;
  Stats smooth, all;
};
CleanTotals clean_totals(const Vocabulary& vocabulary, const std::vector<RealSet>& sets, const std::vector<Stats>& stats) {
  CleanTotals t;
  for (const ShapeSpec& spec : vocabulary.shapes) {
    Stats pooled;
    bool any = false;
    for (std::size_t i = 0; i < sets.size(); ++i)
      if (sets[i].expect == Expect::shape && sets[i].shape == spec.name) pooled += stats[i], any = true;
    if (!any) continue;
    t.shapes.emplace_back(spec.name, pooled);
    t.all += pooled;
    if (smooth_shape(spec)) t.smooth += pooled;
  }
  return t;
}

void print_clean(const CleanTotals& t) {
  std::printf("clean shapes (results of the right class, both collections; medians at 1%% steps)\n");
  std::printf("%-20s %6s %10s %10s %8s %8s\n", "shape", "n", "sharpest", "turn_over", "side_bow", "corners");
  const auto row = [](const std::string& title, const Stats& s) {
    std::printf("%-20s %6zu %10s %10s %8s %8s\n", title.c_str(), s.sharpest_turn.size(), num(median(s.sharpest_turn), 1).c_str(),
                num(median(s.excess_turning), 1).c_str(), s.side_bow.empty() ? "-" : pct(median(s.side_bow)).c_str(),
                num(median(s.corners), 1).c_str());
  };
  for (const auto& [name, s] : t.shapes) row(name, s);
  row("smooth shapes", t.smooth);
  row("all shapes", t.all);
  std::printf("\n");
}

// The network's own outline of each closed shape's clean outline (its template: the clean
// outline observed at all M timesteps), in the model frame, decoded at `queries` query times
// (the CNMP is continuous in t) and its ends met as decode() meets them: how clean the
// GAN-CNMP itself draws, beside the decisive result (the vocabulary's outline). At M query
// times this is the model's template (model.hpp).
Polyline template_at(const Model& model, const Polyline& target, int queries) {
  if (queries == model.config.timesteps) {
    Polyline mu, sigma;
    decode(model, model_times(static_cast<int>(target.size())), target, mu, sigma);
    return mu;
  }
  Model dense = model;  // decode() queries at config.timesteps times
  dense.config.timesteps = queries;
  return template_at(dense, target, queries);
}

json templates_clean(const Model& model, bool cleaned) {
  json j = json::array();
  std::printf("the network's own outlines (templates, model frame; M = %d%s)\n", model.config.timesteps,
              cleaned ? "; cleaned by clean_outline" : "");
  std::printf("%-12s %-7s %10s %10s %8s %8s\n", "outline", "queries", "sharpest", "turn_over", "side_bow", "off");
  for (std::size_t s = 0; s < model.vocabulary.shapes.size(); ++s) {
    const ShapeSpec& spec = model.vocabulary.shapes[s];
    if (!spec.closed) continue;
    for (std::size_t k = 0; k < spec.outlines.size(); ++k) {
      const Polyline& target = model.targets[s][k];
      for (const int queries : {model.config.timesteps, 4 * model.config.timesteps}) {
        const Polyline decoded = template_at(model, target, queries);
        const Polyline tpl = cleaned ? clean_outline(decoded, true) : decoded;
        const double sharpest = sharpest_step_turn_deg(tpl), over = outline_turning_deg(tpl) - outline_turning_deg(target);
        const double bow = is_rectangle(spec.outlines[k]) ? rectangle_side_bow(tpl) : NAN;
        const double off = 0.5 * (mean_distance_to_curve(tpl, target) + mean_distance_to_curve(target, tpl));
        const std::string name = spec.name + " " + std::to_string(k);
        std::printf("%-12s %-7d %10s %10s %8s %8s\n", name.c_str(), queries, num(sharpest, 1).c_str(), num(over, 1).c_str(),
                    pct(bow).c_str(), pct(off).c_str());
        j.push_back({{"shape", spec.name}, {"outline", k}, {"queries", queries}, {"sharpest_step_turn_deg", sharpest},
                     {"excess_turning_deg", over}, {"side_bow", std::isnan(bow) ? json() : json(bow)}, {"off", off}});
      }
    }
  }
  std::printf("\n");
  return j;
}

// The auto-complete ghost, the network's own output the page shows: each single-stroke drawing
// of a closed shape cut to the first kGhostPart of its length and completed, as drawn and
// cleaned (clean_outline), measured as the results above (right class only, against the whole
// drawing's true shape), with the cost of complete() each way.
constexpr double kGhostPart = 0.6;

Stroke first_part(const Stroke& stroke, double part) {
  const Polyline line = positions(stroke);
  const double keep = part * path_length(line);
  Stroke out{stroke.front()};
  double run = 0;
  for (std::size_t i = 1; i < stroke.size(); ++i) {
    run += distance({stroke[i - 1].x, stroke[i - 1].y}, {stroke[i].x, stroke[i].y});
    if (run > keep) break;
    out.push_back(stroke[i]);
  }
  return out;
}

json ghosts_clean(const Model& model, const std::vector<RealSet>& sets) {
  Stats raw, cleaned, raw_smooth, cleaned_smooth;
  std::vector<double> raw_us, cleaned_us, step_us, moved;
  int tried = 0;
  ShapeOptions o_raw, o_clean;
  o_clean.clean_network_output = clean_outline;
  for (const RealSet& set : sets) {
    const int index = model.vocabulary.find(set.shape);
    if (set.expect != Expect::shape || index < 0 || !model.vocabulary.shapes[index].closed) continue;
    const bool smooth = smooth_shape(model.vocabulary.shapes[index]);
    for (const Drawing& d : set.drawings) {
      if (d.size() != 1) continue;
      const Stroke part = first_part(d[0], kGhostPart);
      if (part.size() < 2) continue;
      ++tried;
      ShapeResult a, b;
      try {
        auto t0 = std::chrono::steady_clock::now();
        a = complete(model, part, o_raw);
        auto t1 = std::chrono::steady_clock::now();
        b = complete(model, part, o_clean);
        auto t2 = std::chrono::steady_clock::now();
        raw_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        cleaned_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
      } catch (const InputError&) {
        continue;
      }
      if (a.shape != set.shape) continue;
      measure_clean(model.vocabulary, a, d, smooth ? raw_smooth : raw);
      measure_clean(model.vocabulary, b, d, smooth ? cleaned_smooth : cleaned);
      const auto t0 = std::chrono::steady_clock::now();
      const Polyline again = clean_outline(a.points, a.closed);
      step_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      double sum = 0;
      for (std::size_t i = 0; i < a.points.size(); ++i) sum += distance(a.points[i], again[i]);
      moved.push_back(sum / a.points.size() / std::max(extent(positions(d[0])), 1e-12));
    }
  }
  raw += raw_smooth, cleaned += cleaned_smooth;
  std::printf("auto-complete ghost (each single-stroke closed shape's first %.0f%% completed, %d tried; right class;\n"
              "medians at 1%% steps; the smooth shapes' sharpest step, every closed shape's turning over the true shape)\n",
              100 * kGhostPart, tried);
  std::printf("%-10s %6s %10s %10s %8s %8s %10s\n", "ghost", "n", "sharpest", "turn_over", "side_bow", "corners", "us/stroke");
  const auto row = [](const char* title, const Stats& smooth, const Stats& all, const std::vector<double>& us) {
    std::printf("%-10s %6zu %10s %10s %8s %8s %10s\n", title, all.sharpest_turn.size(),
                num(median(smooth.sharpest_turn), 1).c_str(), num(median(all.excess_turning), 1).c_str(),
                all.side_bow.empty() ? "-" : pct(median(all.side_bow)).c_str(), num(median(all.corners), 1).c_str(),
                num(median(us), 0).c_str());
  };
  row("as drawn", raw_smooth, raw, raw_us);
  row("cleaned", cleaned_smooth, cleaned, cleaned_us);
  std::printf("  cleaning moved the ghost by %s of the drawing's extent (median; 90th percentile %s); clean_outline\n"
              "  itself %s us a ghost (median)\n\n",
              pct(median(moved)).c_str(), pct(quantile(moved, 0.9)).c_str(), num(median(step_us), 1).c_str());
  json j;
  for (const auto& [name, smooth, all, us] :
       {std::tuple{"raw", &raw_smooth, &raw, &raw_us}, std::tuple{"cleaned", &cleaned_smooth, &cleaned, &cleaned_us}}) {
    j[name] = clean_json(*all);
    j[name]["smooth_sharpest_step_turn_deg"] = median(smooth->sharpest_turn);
    j[name]["us_median"] = median(*us);
  }
  j["moved_median"] = median(moved);
  j["clean_outline_us_median"] = median(step_us);
  j["part"] = kGhostPart;
  return j;
}

// The written marks (written_marks.hpp): each left as drawn or not, the others by what they
// became. Returns the numbers for --json.
json written_eval(const Model& model, std::uint64_t seed, const ShapeOptions& options) {
  std::printf("letters, digits and signs written by formula (tools/written_marks.hpp, seed %llu): left as drawn\n",
              static_cast<unsigned long long>(seed));
  std::printf("%-36s %7s %6s %6s   %s\n", "mark", "strokes", "left", "split", "corrected as");
  int left = 0, left_split = 0, n = 0;
  json rows = json::array();
  for (const WrittenMark& m : written_marks(seed)) {
    const auto [mark_left, became, mark_left_split] = judge_written(model, m, options);
    std::string as;
    for (const auto& [shape, k] : became) as += " " + shape + " " + std::to_string(k);
    std::printf("%-36s %7zu %3d/%-2zu %3d/%-2zu  %s\n", m.name.c_str(), m.drawings.front().size(), mark_left,
                m.drawings.size(), mark_left_split, m.drawings.size(), as.c_str());
    left += mark_left, left_split += mark_left_split, n += static_cast<int>(m.drawings.size());
    rows.push_back({{"mark", m.name}, {"strokes", m.drawings.front().size()}, {"left", mark_left},
                    {"left_split", mark_left_split}, {"drawings", m.drawings.size()}, {"became", became}});
  }
  const auto share = [n](int k) { return pct(n > 0 ? static_cast<double>(k) / n : NAN); };
  std::printf("  left as drawn %s of %d; split into shapes (gancnmp group) %s\n", share(left).c_str(), n,
              share(left_split).c_str());
  return {{"marks", rows}, {"left", left}, {"left_split", left_split}, {"drawings", n}};
}

}  // namespace

int cmd_realeval(const Argv& argv) {
  const Args a(argv, {"--model", "--quickdraw", "--unistroke", "--seed", "--json", "--misses"},
               {"--network-output", "--clean-network-output", "--perturb", "--written"});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    for (const Perturbation& p : perturbations()) std::printf("    %-22s %s\n", p.name, p.what);
    return 0;
  }
  if (!a.has("--model")) throw UsageError("--model FILE is required");
  if (a.has("--perturb") && a.has("--misses"))
    throw UsageError("--misses draws the drawings as drawn; it cannot be combined with --perturb");
  if (a.has("--written") && (a.has("--misses") || a.has("--perturb")))
    throw UsageError("--written measures the written marks alone; it cannot be combined with --misses or --perturb");
  const Model model = load_model_file(a.str("--model"));
  const std::string qd_dir = a.str("--quickdraw", "../shared/data/quickdraw");
  const std::string uni_file = a.str("--unistroke", "../shared/data/unistroke/gestures.jsonl");
  const long long seed = a.integer("--seed", 1, 0, 1LL << 62);
  Rng rng(static_cast<std::uint64_t>(seed));
  const std::string misses_dir = a.str("--misses");
  if (!misses_dir.empty()) std::filesystem::create_directories(misses_dir);
  const std::vector<RealSet> sets = read_real_sets(qd_dir, uni_file);
  ShapeOptions options;
  if (a.has("--clean-network-output")) options.clean_network_output = clean_outline;
  options.decisive = !a.has("--network-output") && !options.clean_network_output;
  if (a.has("--written")) {
    json report = written_eval(model, static_cast<std::uint64_t>(seed), options);
    report["model"] = a.str("--model"), report["seed"] = seed, report["network_output"] = !options.decisive;
    if (a.has("--json")) write_file_atomic(a.str("--json"), report.dump(1));
    return 0;
  }
  if (a.has("--perturb")) {
    const std::vector<PerturbedRow> rows = perturbed_eval(model, sets, perturbations(), static_cast<std::uint64_t>(seed), options);
    std::printf("the real drawings under device-like perturbations (seed %lld%s)\n", seed,
                options.decisive ? "" : "; the network's own output");
    std::fputs(perturbed_table(rows).c_str(), stdout);
    const json report{{"perturbed", perturbed_json(rows)}, {"model", a.str("--model")}, {"seed", seed},
                      {"network_output", !options.decisive}, {"clean_network_output", options.clean_network_output != nullptr}};
    if (a.has("--json")) write_file_atomic(a.str("--json"), report.dump(1));
    return 0;
  }

  // Cleaned: how far the cleaning moved each result (mean over its points, of the drawing's
  // extent), from the same drawing's raw network output; and what it cost.
  std::vector<double> moved, clean_us;
  ShapeOptions raw = options;
  raw.clean_network_output = nullptr;
  std::vector<Stats> stats;
  for (const RealSet& set : sets) {
    std::vector<Miss> missed;
    std::vector<TurnedOutcome> turned;
    const TurnedHook keep_turned = [&](const TurnedOutcome& t) {
      if (!misses_dir.empty()) turned.push_back(t);
    };
    stats.push_back(measure_real_set(model, set, rng, options, [&](const Drawing& d, const std::optional<ShapeResult>& r,
                                                              const std::string& why) {
      if (!why.empty() && !misses_dir.empty()) missed.push_back({d, r, why});
      if (!options.clean_network_output || !r) return;
      const std::optional<ShapeResult> before = product_result(model, d, raw);
      if (!before || before->points.size() != r->points.size()) return;
      const auto start = std::chrono::steady_clock::now();
      const Polyline again = clean_outline(before->points, before->closed);
      clean_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
      double sum = 0;
      for (std::size_t i = 0; i < again.size(); ++i) sum += distance(again[i], before->points[i]);
      Polyline ink;
      for (const Stroke& st : d)
        for (const StrokePoint& p : st) ink.push_back({p.x, p.y});
      moved.push_back(sum / again.size() / std::max(extent(ink), 1e-12));
    }, keep_turned));
    if (!misses_dir.empty()) write_misses(misses_dir, set, missed);
    if (!misses_dir.empty() && set.expect == Expect::shape) write_turned_misses(misses_dir, set, turned);
  }

  const RealTotals totals = real_totals(sets, stats);
  for (const CollectionTotals& c : totals.collections) {
    std::printf("%s (%s)\n", c.collection.c_str(), c.collection == "quickdraw" ? qd_dir.c_str() : uni_file.c_str());
    print_shape_header();
    for (std::size_t i = 0; i < sets.size(); ++i)
      if (sets[i].collection == c.collection && sets[i].expect == Expect::shape)
        print_shape_row(shape_title(sets[i]), stats[i]);
    print_shape_row("all shapes", c.shapes);
    std::printf("\n%-28s %6s %6s %7s %6s %6s   %s\n", "leave alone", "single", "left", "grouped", "left", "all",
                "corrected as");
    for (std::size_t i = 0; i < sets.size(); ++i)
      if (sets[i].collection == c.collection && sets[i].expect == Expect::leave_alone)
        print_other_row(sets[i].label, stats[i]);
    print_other_row("all left alone", c.left);
    for (std::size_t i = 0; i < sets.size(); ++i)
      if (sets[i].collection == c.collection && sets[i].expect == Expect::outside)
        print_other_row(sets[i].label + " (not in vocabulary)", stats[i]);
    std::printf("\n");
  }

  const CleanTotals clean = clean_totals(model.vocabulary, sets, stats);
  print_clean(clean);
  const json templates = templates_clean(model, options.clean_network_output != nullptr);
  // The ghost only with the network's output measures (it doubles the run's time).
  const json ghosts = options.decisive ? json() : ghosts_clean(model, sets);

  const Stats& all_shapes = totals.shapes;
  std::printf("overall\n");
  std::printf("  shapes named rightly        %s of %d (single %s of %d, grouped %s of %d)\n",
              pct(all_shapes.all().rate()).c_str(), all_shapes.all().n, pct(all_shapes.single.rate()).c_str(),
              all_shapes.single.n, pct(all_shapes.grouped.rate()).c_str(), all_shapes.grouped.n);
  for (const CollectionTotals& c : totals.collections)
    if (c.has_lowest)
      std::printf("  lowest shape, %-13s %s: %s\n", c.collection.c_str(), c.lowest.first.c_str(),
                  pct(c.lowest.second).c_str());
  std::printf("  left as drawn               %s of %d\n", pct(totals.left.all().rate()).c_str(), totals.left.all().n);
  std::printf("  turned: right class         %s of %d\n", pct(all_shapes.turned_class.rate()).c_str(),
              all_shapes.turned_class.n);
  std::printf("  turned: closer than stroke  %s of %d with a true shape, median shape error %s\n",
              pct(all_shapes.turned_closer.rate()).c_str(), all_shapes.turned_closer.n,
              num(median(all_shapes.turned_error)).c_str());
  std::printf("  clean: smooth shapes' sharpest step turn %s deg, turning over the true shape %s deg, "
              "rectangles' side bow %s (medians)\n",
              num(median(clean.smooth.sharpest_turn), 1).c_str(), num(median(clean.all.excess_turning), 1).c_str(),
              pct(median(clean.all.side_bow)).c_str());
  if (options.clean_network_output)
    std::printf("  cleaning: moved the network's output by %s of the drawing's extent (mean over its points, median over\n"
                "  %zu drawings; 90th percentile %s), %s us a result (median)\n",
                pct(median(moved)).c_str(), moved.size(), pct(quantile(moved, 0.9)).c_str(), num(median(clean_us), 1).c_str());
  json report = real_eval_json(sets, stats, totals);
  report["clean_network_output"] = options.clean_network_output != nullptr;
  if (options.clean_network_output)
    report["cleaning"] = {{"moved_median", median(moved)}, {"moved_p90", quantile(moved, 0.9)}, {"us_median", median(clean_us)}};
  for (const auto& [name, st] : clean.shapes) report["clean"]["shapes"][name] = clean_json(st);
  report["clean"]["smooth_shapes"] = clean_json(clean.smooth);
  report["clean"]["all_shapes"] = clean_json(clean.all);
  report["clean"]["templates"] = templates;
  if (!ghosts.is_null()) report["clean"]["ghosts"] = ghosts;
  report["bars"]["clean"] = {{"smooth_sharpest_step_turn_deg", 5}, {"excess_turning_deg", 10}, {"side_bow", 0.005}};
  report["model"] = a.str("--model");
  report["seed"] = seed;
  report["network_output"] = !options.decisive;
  if (a.has("--json")) write_file_atomic(a.str("--json"), report.dump(1));
  return 0;
}

}  // namespace gancnmp::cli
