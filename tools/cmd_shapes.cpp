// gancnmp correct | complete | group | latent: JSON Lines in, one JSON line out per input line,
// in order (on several threads: tools/answer_lines.hpp). A bad line is answered with {"error": "..."} and the others still are; the exit
// status is 1 when any line failed.
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "answer_lines.hpp"
#include "args.hpp"
#include "commands.hpp"
#include "model_loader.hpp"

namespace gancnmp::cli {

namespace {

const char* kStrokeHelp =
    "reads JSON Lines on stdin, one request per line:\n"
    "  {\"points\": [[x, y, t_ms], ...]}            one stroke (t optional)\n"
    "  {\"strokes\": [[[x, y, t_ms], ...], ...]}    several strokes forming one shape\n"
    "writes one line per input line, in order, in the input's coordinates:\n"
    "  {\"points\": [[x, y], ...], \"sigma\": [[sx, sy], ...], \"confidence\": c, \"shape\": name, \"fraction\": f}\n"
    "  or {\"error\": \"...\"} for a bad line (exit status 1 if any line failed)\n"
    "options:\n"
    "  --model FILE   model file (e.g. web/models/gan-cnmp.json)\n"
    "  --y-up         input y axis points up (default: y down, as on screens)\n"
    "  --jobs N       answer on N threads (default: this machine's, at most 8); the answers are the\n"
    "                 same, in the same order, and each is written as soon as those before it are\n"
    "  --network-output  correct: the network's own output for the stroke, which blends classes\n"
    "                 for a stroke between them (default: the model's clean shape of the nearest class)\n"
    "  --clean-network-output  the network's own output (complete; correct --network-output)\n"
    "                 cleaned (core/clean_outline.hpp: straight sides, sharp corners, smooth curves, the\n"
    "                 same points), as the page shows its auto-complete ghost; default: as decoded\n";

enum class Op { correct, complete, group, latent };

int run(const Argv& argv, Op op, const char* usage) {
  const Args a(argv, {"--model", "--jobs"}, {"--y-up", "--network-output", "--clean-network-output"});
  if (a.help()) {
    std::printf("%s%s", usage, kStrokeHelp);
    return 0;
  }
  if (!a.has("--model")) throw UsageError("--model FILE is required");
  const Model model = load_model_file(a.str("--model"));
  ShapeOptions o;
  o.y_down = !a.has("--y-up");
  o.decisive = !a.has("--network-output");
  if (a.has("--clean-network-output")) o.clean_network_output = clean_outline;

  std::ios::sync_with_stdio(false);
  const int jobs = static_cast<int>(a.integer("--jobs", default_jobs(), 1, 256));
  const AnswerLine answer_line = [&](const std::string& line, bool too_long) -> LineAnswer {
    try {
      if (too_long)
        throw InputError("input line is longer than the limit of " + std::to_string(kMaxLineBytes) + " bytes");
      const StrokeRequest req = parse_stroke_request(line);
      switch (op) {
        case Op::correct:
          return {result_to_json(req.is_group ? correct_group(model, req.strokes, o) : correct(model, req.strokes[0], o))};
        case Op::complete:
          return {result_to_json(req.is_group ? complete_group(model, req.strokes, o) : complete(model, req.strokes[0], o))};
        case Op::latent: {
          const Stroke s = req.is_group ? join_strokes(req.strokes) : req.strokes[0];
          return {nlohmann::json{{"latent", latent(model, s, o)}}.dump()};
        }
        case Op::group: {
          nlohmann::json shapes = nlohmann::json::array();
          for (const DrawingShape& d : correct_drawing(model, req.strokes, o)) {
            nlohmann::json item = d.result ? nlohmann::json::parse(result_to_json(*d.result)) : nlohmann::json{{"error", d.error}};
            item["strokes"] = d.strokes;
            shapes.push_back(item);
          }
          return {nlohmann::json{{"shapes", shapes}}.dump()};
        }
      }
      throw std::logic_error("unknown operation");
    } catch (const Error& e) {
      return {error_to_json(e.what()), true};
    }
  };
  const bool any_failed = answer_lines_in_order(std::cin, std::cout, jobs, answer_line);
  return any_failed ? 1 : 0;
}

}  // namespace

int cmd_correct(const Argv& a) {
  return run(a, Op::correct, "usage: gancnmp correct --model FILE [--y-up] < strokes.jsonl\n"
                             "auto-correct: every point is observed, the whole clean shape is generated\n");
}
int cmd_complete(const Argv& a) {
  return run(a, Op::complete, "usage: gancnmp complete --model FILE [--y-up] < strokes.jsonl\n"
                              "auto-complete: a partial stroke is observed, the rest of the shape generated;\n"
                              "\"fraction\" is the inferred part already drawn\n");
}
int cmd_group(const Argv& a) {
  return run(a, Op::group, "usage: gancnmp group --model FILE [--y-up] < drawings.jsonl\n"
                           "each line is a whole drawing {\"strokes\": [...]}: it is split into shapes and each\n"
                           "shape corrected (strokes that join but make no shape together, stroke by stroke);\n"
                           "answers {\"shapes\": [{...result..., \"strokes\": [indices]}]}; a result below\n"
                           "confidence 0.5 is to be left as drawn\n");
}
int cmd_latent(const Argv& a) {
  return run(a, Op::latent, "usage: gancnmp latent --model FILE [--y-up] < strokes.jsonl\n"
                            "prints {\"latent\": [128 numbers]} per stroke\n");
}

}  // namespace gancnmp::cli
