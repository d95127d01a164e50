// gancnmp figure: before/after pictures of real strokes (SVG), e.g. the README's headline.
#include <cstdio>

#include "args.hpp"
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
    "  a second model's in orange with --compare, and a row of multi-stroke drawings corrected as groups\n";
}

int cmd_figure(const Argv& argv) {
  const Args a(argv, {"--model", "--compare", "--quickdraw", "--out", "--per-class"}, {});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  for (const char* k : {"--model", "--quickdraw", "--out"})
    if (!a.has(k)) throw UsageError(std::string(k) + " is required");
  const Model model = load_model_file(a.str("--model"));
  const bool compare = a.has("--compare");
  const Model other = compare ? load_model_file(a.str("--compare")) : model;
  const int per = static_cast<int>(a.integer("--per-class", 8, 1, 50));
  const double cell = 110, label = 90;

  struct Row {
    std::string title;
    std::vector<Drawing> drawings;
  };
  std::vector<Row> rows;
  for (const char* name : {"circle", "square", "triangle", "diamond", "star", "zigzag"}) {
    Row single{name, {}}, multi{std::string(name) + " (strokes)", {}};
    for (const Drawing& d : read_quickdraw(a.str("--quickdraw") + "/" + name + ".ndjson"))
      ((d.size() == 1) ? single : multi).drawings.push_back(d);
    single.drawings.resize(std::min<std::size_t>(single.drawings.size(), per));
    multi.drawings.resize(std::min<std::size_t>(multi.drawings.size(), per));
    rows.push_back(single);
    if (std::string(name) != "star" && std::string(name) != "zigzag" && !multi.drawings.empty()) rows.push_back(multi);
  }
  Svg svg(label + per * cell, 30 + rows.size() * cell);
  svg.text({8, 20}, "grey: drawn by a person (Quick, Draw!)   blue: " + model.training.mode + " model" +
                        (compare ? "   orange: " + other.training.mode + " model" : "") +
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
      auto draw = [&](const Model& m, const std::string& colour, double width) {
        try {
          const ShapeResult res = d.size() == 1 ? correct(m, d[0]) : correct_group(m, d);
          if (res.confidence >= 0.5) svg.polyline(map(res.points), colour, width);
          else svg.polyline(map(res.points), "#bbbbbb", 1, 1.0, "3,3");
        } catch (const InputError&) {
        }
      };
      if (compare) draw(other, "#e08a1e", 1.4);
      draw(model, "#1f5fd1", 1.8);
    }
  }
  write_file_atomic(a.str("--out"), svg.str());
  return 0;
}

}  // namespace gancnmp::cli
