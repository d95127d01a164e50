// gancnmp fewshot: the results pipeline's measure of teaching (core/teach.hpp) on real drawings.
// Every unistroke gesture outside the model's vocabulary is taught to it from k drawings of one
// person (k = 1, 3, 5, 10; every person in turn), all of them into one model, and the other five
// people's drawings of those gestures are corrected by it; beside it, the $1 recogniser
// (dollar_one.hpp) given the same drawings as its templates. What teaching costs the built-in
// shapes is their real drawings (Quick, Draw! and unistroke) named rightly, as realeval judges
// them (real_measures.hpp), before and after. Real drawings are taught here only, to measure;
// never to the shipped models.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "dollar_one.hpp"
#include "model_loader.hpp"
#include "real_measures.hpp"
#include "real_sets.hpp"

namespace gancnmp::cli {

namespace {

const char* kHelp =
    "usage: gancnmp fewshot --model FILE [--unistroke DIR] [--quickdraw DIR] [--shots 1,3,5,10]\n"
    "                       [--steps N] [--seed S] [--json FILE] [--markdown FILE]\n"
    "  teaches the model every unistroke gesture it does not know (DIR/gestures.jsonl, default\n"
    "  ../shared/data/unistroke) from k drawings of one person (the first k of each), every person in\n"
    "  turn, and corrects the other people's drawings of them: named rightly = the gesture's name at\n"
    "  confidence >= 0.5. $1 (Wobbrock et al. 2007) is given the same drawings as templates. The built-in\n"
    "  shapes' real drawings (--quickdraw DIR, default ../shared/data/quickdraw, and the unistroke shapes)\n"
    "  are judged as realeval does, before and after teaching. Each gesture is also held out in turn, the\n"
    "  others taught, and its drawings by the others must not become a taught mark (left alone).\n"
    "  --steps N   fine-tuning steps per taught gesture (default 500: the names come from the pose search\n"
    "              and the drawing-order match, the steps tune the network's sigma and templates)\n"
    "  --json FILE every number; --markdown FILE the tables (also printed)\n";

std::vector<int> parse_shots(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    int k = 0;
    try {
      k = std::stoi(item, &used);
    } catch (...) {
      used = 0;
    }
    if (used != item.size() || k < 1 || k > kMaxTeachDrawings)
      throw UsageError("--shots must list numbers of drawings from 1 to " + std::to_string(kMaxTeachDrawings) + ", got '" +
                       s + "'");
    out.push_back(k);
  }
  if (out.empty()) throw UsageError("--shots needs at least one number");
  return out;
}

// The built-in shapes' real drawings named rightly (realeval's bars).
Tally builtin_named(const Model& model, const std::vector<RealSet>& sets) {
  Tally t;
  for (const RealSet& s : sets)
    if (s.expect == Expect::shape)
      for (const Drawing& d : s.drawings) t.add(misses(product_result(model, d), d, s.shape).empty());
  return t;
}

// The first k drawings of a gesture by one person.
std::vector<Drawing> examples_of(const RealSet& g, const std::string& person, int k) {
  std::vector<Drawing> examples;
  for (std::size_t i = 0; i < g.drawings.size() && static_cast<int>(examples.size()) < k; ++i)
    if (g.subjects[i] == person) examples.push_back(g.drawings[i]);
  return examples;
}

std::string pct(double rate) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100 * rate);
  return buf;
}

struct ShotResult {
  Tally tool, tool_named, dollar;
  std::map<std::string, Tally> tool_by, dollar_by;
  std::map<std::string, std::map<std::string, int>> named_as;  // gesture -> what the tool made of it
  Tally builtin;
  Tally held_out_alone;  // a gesture not taught, drawn by the others: not taken for a taught one
  double teach_seconds = 0;
  int teaches = 0;
};

}  // namespace

int cmd_fewshot(const Argv& argv) {
  const Args a(argv, {"--model", "--unistroke", "--quickdraw", "--shots", "--steps", "--seed", "--json", "--markdown"}, {});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!a.has("--model")) throw UsageError("--model FILE is required");
  const std::string model_path = a.str("--model");
  const std::string unistroke = a.str("--unistroke", "../shared/data/unistroke");
  const std::string quickdraw = a.str("--quickdraw", "../shared/data/quickdraw");
  const std::vector<int> shots = parse_shots(a.str("--shots", "1,3,5,10"));
  TeachOptions o;
  o.steps = a.integer("--steps", 500, 0, 1000000);
  o.seed = static_cast<std::uint64_t>(a.integer("--seed", 1, 0, (1LL << 62)));

  const Model base = load_model_file(model_path);
  const std::vector<RealSet> sets = read_real_sets(quickdraw, unistroke + "/gestures.jsonl");
  std::vector<const RealSet*> gestures;  // unistroke gestures the model does not know
  std::set<std::string> people;
  for (const RealSet& s : sets)
    if (s.collection == "unistroke" && s.expect != Expect::shape && base.vocabulary.find(s.label) < 0) {
      gestures.push_back(&s);
      people.insert(s.subjects.begin(), s.subjects.end());
    }
  if (gestures.empty()) throw std::runtime_error("the model knows every unistroke gesture already: nothing to teach");
  const Tally builtin_before = builtin_named(base, sets);
  std::fprintf(stderr, "%zu gestures to teach, %zu people; built-in shapes named rightly before: %s of %d\n",
               gestures.size(), people.size(), pct(builtin_before.rate()).c_str(), builtin_before.n);

  using clock = std::chrono::steady_clock;
  std::map<int, ShotResult> results;
  for (int k : shots) {
    ShotResult& res = results[k];
    for (const std::string& teacher : people) {
      Model model = base;
      DollarOne dollar;
      for (const RealSet* g : gestures) {
        const std::vector<Drawing> examples = examples_of(*g, teacher, k);
        for (const Drawing& d : examples) dollar.add_template(g->label, positions(d[0]));
        const auto t0 = clock::now();
        model = teach(model, g->label, examples, o);
        res.teach_seconds += std::chrono::duration<double>(clock::now() - t0).count(), ++res.teaches;
      }
      for (const RealSet* g : gestures)
        for (std::size_t i = 0; i < g->drawings.size(); ++i) {
          if (g->subjects[i] == teacher) continue;
          const Drawing& d = g->drawings[i];
          const std::optional<ShapeResult> r = product_result(model, d);
          const bool named = r && r->shape == g->label, right = named && r->confidence >= kMinConfidence;
          const bool dollar_right = dollar.recognise(positions(d[0])).name == g->label;
          res.tool.add(right), res.tool_named.add(named), res.dollar.add(dollar_right);
          res.tool_by[g->label].add(right), res.dollar_by[g->label].add(dollar_right);
          ++res.named_as[g->label][!r ? "(no result)" : r->confidence < kMinConfidence ? "(left as drawn)" : r->shape];
        }
      res.builtin += builtin_named(model, sets);
      // Never destroy a drawing: each gesture in turn held out, the others taught (vocabulary
      // only: names come from the pose search and the drawing-order match, which fine-tuning
      // does not change), its drawings by the others must not become a taught mark. All are
      // taught once and each forgotten in turn: the same vocabulary, in the same order, as the
      // others taught without it.
      TeachOptions vocabulary_only = o;
      vocabulary_only.steps = 0;
      Model all_taught = base;
      for (const RealSet* g : gestures) all_taught = teach(all_taught, g->label, examples_of(*g, teacher, k), vocabulary_only);
      for (const RealSet* held : gestures) {
        const Model without = forget(all_taught, held->label);
        for (std::size_t i = 0; i < held->drawings.size(); ++i) {
          if (held->subjects[i] == teacher) continue;
          const std::optional<ShapeResult> r = product_result(without, held->drawings[i]);
          const int s = r ? without.vocabulary.find(r->shape) : -1;
          res.held_out_alone.add(!(r && s >= 0 && without.vocabulary.shapes[s].taught && r->confidence >= kMinConfidence));
        }
      }
      std::fprintf(stderr, "k %d, taught by %s: named rightly %s (so far), $1 %s, built-in %s\n", k, teacher.c_str(),
                   pct(res.tool.rate()).c_str(), pct(res.dollar.rate()).c_str(), pct(res.builtin.rate()).c_str());
    }
  }

  std::ostringstream md;
  md << "| drawings taught | named rightly (GAN-CNMP) | named, any confidence | $1, same templates | lowest gesture "
        "(GAN-CNMP) | built-in shapes named rightly (before: "
     << pct(builtin_before.rate()) << ") | a gesture not taught left alone | teaching one gesture |\n|---|---|---|---|---|---|---|---|\n";
  nlohmann::json report;
  report["gestures"] = nlohmann::json::array();
  for (const RealSet* g : gestures) report["gestures"].push_back(g->label);
  report["builtin_before"] = tally_json(builtin_before);
  report["steps"] = o.steps;
  for (const auto& [k, r] : results) {
    std::string low;
    double low_rate = 2;
    for (const auto& [name, t] : r.tool_by)
      if (t.rate() < low_rate) low_rate = t.rate(), low = name;
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.2f s", r.teach_seconds / std::max(r.teaches, 1));
    md << "| " << k << " | " << pct(r.tool.rate()) << " | " << pct(r.tool_named.rate()) << " | " << pct(r.dollar.rate())
       << " | " << low << " " << pct(low_rate) << " | " << pct(r.builtin.rate()) << " ("
       << (r.builtin.rate() >= builtin_before.rate() ? "+" : "") << pct(r.builtin.rate() - builtin_before.rate())
       << ") | " << pct(r.held_out_alone.rate()) << " | " << secs << " |\n";
    nlohmann::json& j = report["shots"][std::to_string(k)];
    j = {{"tool", tally_json(r.tool)}, {"tool_named", tally_json(r.tool_named)}, {"dollar_one", tally_json(r.dollar)},
         {"builtin", tally_json(r.builtin)}, {"held_out_left_alone", tally_json(r.held_out_alone)}, {"teach_seconds_mean", r.teach_seconds / std::max(r.teaches, 1)}};
    for (const auto& [name, t] : r.tool_by)
      j["by_gesture"][name] = {{"tool", t.rate()}, {"dollar_one", r.dollar_by.at(name).rate()}, {"named_as", r.named_as.at(name)}};
  }
  md << "\n| gesture |";
  for (const auto& [k, r] : results) md << " GAN-CNMP, " << k << " | $1, " << k << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < results.size(); ++i) md << "---|---|";
  md << "\n";
  for (const RealSet* g : gestures) {
    md << "| " << g->label << " |";
    for (const auto& [k, r] : results) md << " " << pct(r.tool_by.at(g->label).rate()) << " | " << pct(r.dollar_by.at(g->label).rate()) << " |";
    md << "\n";
  }
  std::fputs(md.str().c_str(), stdout);
  if (a.has("--markdown")) {
    std::ofstream out(a.str("--markdown"));
    if (!(out << md.str())) throw std::runtime_error("cannot write " + a.str("--markdown"));
  }
  if (a.has("--json")) {
    std::ofstream out(a.str("--json"));
    if (!(out << report.dump(1) << '\n')) throw std::runtime_error("cannot write " + a.str("--json"));
  }
  return 0;
}

}  // namespace gancnmp::cli
