// gancnmp figure: before/after pictures of real strokes (SVG), e.g. the README's headline.
#include <cstdio>

#include "args.hpp"
#include "measures.hpp"
#include "commands.hpp"
#include "model_loader.hpp"
#include "quickdraw.hpp"
#include "svg.hpp"

namespace gancnmp::cli {

namespace {
const char* kHelp =
    "usage: gancnmp figure --model FILE [--compare FILE] --quickdraw DIR --out FILE.svg [--per-class N]\n"
    "  draws the first N single-stroke Quick, Draw! drawings of each class (grey) with the model's\n"
    "  correction (blue; dashed grey when the confidence is below 0.5 and the stroke stays as drawn),\n"
    "  a second model's in orange with --compare, and a row of multi-stroke drawings corrected as groups\n"
    "  --network-output: orange is the same model's network output for the stroke (not decisive)\n"
    "  --complete: auto-complete instead: the first 30/50/70% of each stroke (black) and the completion\n";
}

int cmd_figure(const Argv& argv) {
  const Args a(argv, {"--model", "--compare", "--quickdraw", "--out", "--per-class"}, {"--complete", "--network-output"});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  for (const char* k : {"--model", "--quickdraw", "--out"})
    if (!a.has(k)) throw UsageError(std::string(k) + " is required");
  const Model model = load_model_file(a.str("--model"));
  const bool network_output = a.has("--network-output");
  if (network_output && a.has("--compare")) throw UsageError("--network-output and --compare both use orange: give one");
  if (network_output && a.has("--complete")) throw UsageError("--network-output is for corrections, not --complete");
  const bool compare = a.has("--compare") || network_output;
  const Model other = a.has("--compare") ? load_model_file(a.str("--compare")) : model;
  const std::string other_name = network_output ? "its network output (not decisive)" : other.training.mode + " model";
  const int per = static_cast<int>(a.integer("--per-class", 8, 1, 50));
  const double cell = 110, label = 90;
  if (a.has("--complete")) {
    const std::vector<double> shares = {0.3, 0.5, 0.7};
    Svg svg(label + per * cell, 30 + 6 * shares.size() * cell);
    svg.text({8, 20}, "auto-complete, Quick, Draw!: black = part given, light grey = rest as drawn, blue = " +
                          model.training.mode + (compare ? ", orange = " + other.training.mode : ""), 12);
    int row = 0;
    for (const char* name : {"circle", "square", "triangle", "diamond", "hexagon", "star"}) {
      std::vector<Stroke> singles;
      for (const Drawing& d : read_quickdraw(a.str("--quickdraw") + "/" + name + ".ndjson"))
        if (d.size() == 1 && static_cast<int>(singles.size()) < per) singles.push_back(d[0]);
      for (double share : shares) {
        const double y0 = 30 + row++ * cell;
        svg.text({6, y0 + cell / 2}, std::string(name) + " " + std::to_string(int(share * 100 + 0.5)) + "%", 12);
        for (std::size_t k = 0; k < singles.size(); ++k) {
          const Polyline drawn = positions(singles[k]);
          const Stroke part = head_of_stroke(singles[k], share);
          auto completion = [&](const Model& m) {
            try {
              return complete(m, part).points;
            } catch (const InputError&) {
              return Polyline{};
            }
          };
          const Polyline mine = completion(model), theirs = compare ? completion(other) : Polyline{};
          Polyline all = drawn;  // the cell holds the stroke and the completions
          all.insert(all.end(), mine.begin(), mine.end());
          all.insert(all.end(), theirs.begin(), theirs.end());
          const CellMap map = fit_cell(all, label + k * cell, y0, cell, 12);
          svg.polyline(map(drawn), "#dddddd", 2.2);
          svg.polyline(map(positions(part)), "#222222", 2.2);
          auto draw = [&](const Polyline& pts, const std::string& colour) {
            if (!pts.empty()) svg.polyline(map(pts), colour, 1.6, 0.9);
          };
          if (compare) draw(theirs, "#e08a1e");
          draw(mine, "#1f5fd1");
        }
      }
    }
    write_file_atomic(a.str("--out"), svg.str());
    return 0;
  }

  struct Row {
    std::string title;
    std::vector<Drawing> drawings;
  };
  std::vector<Row> rows;
  for (const char* name : {"circle", "square", "triangle", "diamond", "hexagon", "star", "line", "zigzag"}) {
    Row single{name, {}}, multi{std::string(name) + " (strokes)", {}};
    for (const Drawing& d : read_quickdraw(a.str("--quickdraw") + "/" + name + ".ndjson"))
      ((d.size() == 1) ? single : multi).drawings.push_back(d);
    single.drawings.resize(std::min<std::size_t>(single.drawings.size(), per));
    multi.drawings.resize(std::min<std::size_t>(multi.drawings.size(), per));
    rows.push_back(single);
    if (!multi.drawings.empty()) rows.push_back(multi);
  }
  Svg svg(label + per * cell, 30 + rows.size() * cell);
  svg.text({8, 20}, "grey: drawn by a person (Quick, Draw!)   blue: " + model.training.mode + " model" +
                        (compare ? "   orange: " + other_name : "") +
                        "   dashed: left as drawn (low confidence)", 13);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y0 = 30 + r * cell;
    svg.text({6, y0 + cell / 2}, rows[r].title, 12);
    for (std::size_t k = 0; k < rows[r].drawings.size(); ++k) {
      const Drawing& d = rows[r].drawings[k];
      Polyline all;
      for (const Stroke& s : d)
        for (const StrokePoint& p : s) all.push_back({p.x, p.y});
      const CellMap map = fit_cell(all, label + k * cell, y0, cell, 12);
      for (const Stroke& s : d) svg.polyline(map(positions(s)), "#9a9a9a", 2.2);
      auto draw = [&](const Model& m, const std::string& colour, double width, bool decisive) {
        try {
          ShapeOptions o;
          o.decisive = decisive;
          const ShapeResult res = d.size() == 1 ? correct(m, d[0], o) : correct_group(m, d, o);
          if (res.confidence >= 0.5) svg.polyline(map(res.points), colour, width);  // open marks: a path
          else svg.polyline(map(res.points), "#bbbbbb", 1, 1.0, "3,3");
        } catch (const InputError&) {
        }
      };
      if (compare) draw(other, "#e08a1e", 1.4, !network_output);
      draw(model, "#1f5fd1", 1.8, true);
    }
  }
  write_file_atomic(a.str("--out"), svg.str());
  return 0;
}

}  // namespace gancnmp::cli
