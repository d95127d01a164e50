// gancnmp teach | forget: a shape of one's own added to a model from a few drawings
// (core/teach.hpp), or taken out again; the model is written atomically.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "args.hpp"
#include "atomic_file.hpp"
#include "commands.hpp"
#include "model_loader.hpp"

namespace gancnmp::cli {

namespace {

const char* kTeachHelp =
    "usage: gancnmp teach --model IN --name NAME --examples FILE.jsonl --out OUT [options]\n"
    "teaches the model IN a shape of your own from a few drawings of it (3 to 10 is best, 1 to 32\n"
    "taken) and writes the model with it to OUT; a NAME taught before is taught more (its\n"
    "earlier drawings are kept). From then on `correct --model OUT` answers \"shape\": NAME.\n"
    "  --examples FILE  one drawing a line: {\"points\": [[x, y, t_ms], ...]} or\n"
    "                   {\"strokes\": [[[x, y, t_ms], ...], ...]} (t optional)\n"
    "  --seed S         random seed: same seed, same model (default 1)\n"
    "  --steps N        fine-tuning steps (default 3000, about 6 s on one core)\n"
    "  --y-up           the drawings' y axis points up (default: y down, as on screens)\n"
    "  --quiet          no progress line\n";

const char* kForgetHelp =
    "usage: gancnmp forget --model IN --name NAME --out OUT\n"
    "writes the model IN without its taught shape NAME to OUT (built-in shapes cannot be forgotten)\n";

// One drawing a line; a bad line is an error naming the line.
std::vector<Drawing> read_examples(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<Drawing> drawings;
  std::string line;
  bool too_long = false;
  for (int no = 1; read_line_limited(in, line, kMaxLineBytes, too_long); ++no) {
    if (!too_long && line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      if (too_long) throw InputError("longer than the limit of " + std::to_string(kMaxLineBytes) + " bytes");
      drawings.push_back(parse_stroke_request(line).strokes);
    } catch (const InputError& e) {
      throw InputError(path + ":" + std::to_string(no) + ": " + e.what());
    }
    if (drawings.size() > static_cast<std::size_t>(kMaxTeachDrawings))
      throw InputError(path + ": more than " + std::to_string(kMaxTeachDrawings) +
                       " drawings; a shape is taught from at most that many (3 to 10 is best)");
  }
  return drawings;
}

std::string required(const Args& a, const char* flag, const char* what) {
  if (!a.has(flag)) throw UsageError(std::string(flag) + " " + what + " is required");
  return a.str(flag);
}

}  // namespace

int cmd_teach(const Argv& argv) {
  const Args a(argv, {"--model", "--name", "--examples", "--out", "--seed", "--steps"}, {"--y-up", "--quiet"});
  if (a.help()) {
    std::fputs(kTeachHelp, stdout);
    return 0;
  }
  const std::string in = required(a, "--model", "IN"), name = required(a, "--name", "NAME");
  const std::string examples = required(a, "--examples", "FILE"), out = required(a, "--out", "OUT");
  TeachOptions o;
  o.seed = static_cast<std::uint64_t>(a.integer("--seed", 1, 0, (1LL << 62)));
  o.steps = a.integer("--steps", kTeachSteps, 0, 1000000);
  o.y_down = !a.has("--y-up");
  const bool quiet = a.has("--quiet"), tty = ::isatty(2);

  const Model model = load_model_file(in);
  const std::vector<Drawing> drawings = read_examples(examples);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  auto last_print = t0;
  o.progress = [&](const TeachProgress& p) {
    const auto now = clock::now();
    if (quiet || (std::chrono::duration<double>(now - last_print).count() < (tty ? 0.25 : 2.0) && p.step < p.steps))
      return true;
    last_print = now;
    const double rate = p.step / std::max(elapsed(), 1e-9);
    std::fprintf(stderr, "%steach %s: step %lld/%lld  rec %.4f  d %.4f  g %.4f  %.0f steps/s  ETA %.0f s%s",
                 tty ? "\r" : "", name.c_str(), p.step, p.steps, p.losses.rec, p.losses.d, p.losses.g, rate,
                 (p.steps - p.step) / std::max(rate, 1e-9), tty ? "   " : "\n");
    return true;
  };
  const Model taught = teach(model, name, drawings, o);
  if (!quiet && tty && o.steps > 0) std::fputc('\n', stderr);
  write_file_atomic(out, model_to_json(taught));
  const ShapeSpec& s = taught.vocabulary.shapes[taught.vocabulary.find(name)];
  std::fprintf(stderr, "taught '%s' (%s, symmetry %d) from %zu drawings in %.1f s; model written to %s\n", name.c_str(),
               s.closed ? "closed" : "open", s.symmetry, s.drawn.size(), elapsed(), out.c_str());
  return 0;
}

int cmd_forget(const Argv& argv) {
  const Args a(argv, {"--model", "--name", "--out"}, {});
  if (a.help()) {
    std::fputs(kForgetHelp, stdout);
    return 0;
  }
  const std::string in = required(a, "--model", "IN"), name = required(a, "--name", "NAME");
  const std::string out = required(a, "--out", "OUT");
  write_file_atomic(out, model_to_json(forget(load_model_file(in), name)));
  std::fprintf(stderr, "forgot '%s'; model written to %s\n", name.c_str(), out.c_str());
  return 0;
}

}  // namespace gancnmp::cli
