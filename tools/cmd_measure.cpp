// gancnmp measure: every measure of docs/RESULTS.md for one model, as one JSON file that
// `gancnmp report` turns into tables and figures. Over the model's whole vocabulary (its shapes
// by name, from the model file). Data: the vocabulary's clean outlines at ten sizes (clean and
// noisy; they replace the paper's 40 formula shapes, which only knew four shapes), human-like
// drawings at several roughness levels, and the real drawings of realeval (Quick, Draw! and the
// unistroke gestures, test only).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "measures.hpp"
#include "model_loader.hpp"
#include "real_measures.hpp"
#include "real_sets.hpp"

namespace gancnmp::cli {

namespace {

// --network-output: measure the network's own outputs instead of the decisive results
// (ShapeOptions::decisive), for the ablation table.
bool g_network_output = false;

ShapeOptions options(bool y_down) {
  ShapeOptions o;
  o.y_down = y_down;
  o.decisive = !g_network_output;
  return o;
}

using nlohmann::json;

const char* kHelp =
    "usage: gancnmp measure --model FILE --out FILE.json [--n N] [--seed S] [--label NAME] [--examples K]\n"
    "                       [--quickdraw DIR] [--unistroke FILE] [--no-real]\n"
    "                       [--network-output]   (the network's own outputs, not the decisive results)\n"
    "  measures one model over every shape of its vocabulary (see docs/RESULTS.md for the definitions)\n"
    "  and writes one JSON report:\n"
    "    sets: the vocabulary's clean outlines at 10 sizes, clean and with noise (in place of the paper's\n"
    "          40 formula shapes), human-like drawings at roughness 0.5/1/2 (N per shape, default 100),\n"
    "          real single strokes and multi-stroke drawings of each collection (Quick, Draw! DIR, default\n"
    "          ../shared/data/quickdraw; unistroke FILE, default ../shared/data/unistroke/gestures.jsonl)\n"
    "    per set: class accuracy (model-free class of the output) + confusion, named rightly (the\n"
    "    result's name), per shape, shape error (out vs raw), extra turning, closure gap\n"
    "    consistency (random observation subsets; start point and direction), auto-complete from\n"
    "    30/50/70% (human-like, Quick, Draw!), latent PCA and nearest-centroid accuracy / silhouette,\n"
    "    observations at inference, confidence-based rejection of the drawings to leave alone\n"
    "    real: the product's bars, exactly as `gancnmp realeval --seed S` measures them (without\n"
    "    --network-output; per label: named rightly / left as drawn, turned shapes)\n"
    "    examples: K (default 8) drawings of every shape with their results, for the report's before/after\n"
    "    figure (real drawings where a collection has the shape, else human-like ones, marked generated)\n"
    "  --no-real: human-like and clean outlines only\n"
    "  --network-output: only the measures that depend on it (not auto-complete, latent space,\n"
    "    observations at inference, no start point and direction, examples)\n";

// Per-set accumulator over a vocabulary.
struct SetStats {
  struct PerShape {
    int n = 0, ok = 0, named = 0, improved = 0;
    std::vector<double> err_out;
  };
  int n = 0, ok = 0, named = 0, improved = 0, failed = 0;
  std::vector<double> err_out, err_raw, turn_out, turn_raw, gap_out, gap_raw, conf;
  std::vector<std::vector<int>> confusion, raw_confusion;  // [true][predicted]
  std::vector<PerShape> per_shape;

  explicit SetStats(std::size_t shapes = 0)
      : confusion(shapes, std::vector<int>(shapes)), raw_confusion(shapes, std::vector<int>(shapes)), per_shape(shapes) {}

  // A drawing meant as shape `c` that the product refused or could not correct: wrong.
  void add_failure(int c) { ++n, ++failed, ++per_shape[c].n; }
  // A drawing `drawn` (its strokes joined) meant as shape `c`, whose clean form is `truth`.
  void add(const Vocabulary& v, int c, const Polyline& drawn, const Polyline& truth, const ShapeResult& r, bool y_down) {
    const int pred = classify_outline(v, r.points, y_down).shape, raw_pred = classify_outline(v, drawn, y_down).shape;
    const bool closed = v.shapes[c].closed;
    const double eo = shape_error(r.points, truth), er = shape_error(drawn, truth), ideal_turn = turning(truth, closed);
    PerShape& ps = per_shape[c];
    ++n, ++ps.n;
    ++confusion[c][pred], ++raw_confusion[c][raw_pred];
    ok += pred == c, ps.ok += pred == c;
    named += r.shape == v.shapes[c].name, ps.named += r.shape == v.shapes[c].name;
    err_out.push_back(eo), err_raw.push_back(er), ps.err_out.push_back(eo);
    improved += eo < er, ps.improved += eo < er;
    turn_out.push_back(turning(r.points, closed) - ideal_turn);
    turn_raw.push_back(turning(drawn, closed) - ideal_turn);
    conf.push_back(r.confidence);
  }

  json to_json(const Vocabulary& v) const {
    auto rate = [](int k, int of) { return of ? double(k) / of : NAN; };
    json j{{"n", n},
           {"failed", failed},
           {"accuracy", rate(ok, n)},
           {"named", rate(named, n)},
           {"improved", rate(improved, n)},
           {"err_out_median", median(err_out)},
           {"err_out_mean", mean(err_out)},
           {"err_raw_median", median(err_raw)},
           {"extra_turn_out_median", median(turn_out)},
           {"extra_turn_out_mean", mean(turn_out)},
           {"extra_turn_raw_median", median(turn_raw)},
           {"gap_out_median", median(gap_out)},
           {"gap_out_mean", mean(gap_out)},
           {"gap_raw_median", median(gap_raw)},
           {"confidence_median", median(conf)},
           {"confusion", confusion},
           {"raw_confusion", raw_confusion}};
    for (std::size_t c = 0; c < per_shape.size(); ++c) {
      const PerShape& ps = per_shape[c];
      if (!ps.n) continue;
      j["per_shape"][v.shapes[c].name] = {{"n", ps.n},
                                          {"accuracy", rate(ps.ok, ps.n)},
                                          {"named", rate(ps.named, ps.n)},
                                          {"improved", rate(ps.improved, ps.n)},
                                          {"err_out_median", median(ps.err_out)}};
    }
    return j;
  }
};

// The closure gap of a stroke meant as shape `c`: the network's loop before its ends are made
// to meet, and the stroke's own. Closed shapes only.
void add_closure_gap(const Model& model, const Stroke& stroke, int c, bool y_down, SetStats& s) {
  if (!model.vocabulary.shapes[c].closed) return;
  const ModelFrameOutput mf = decode_all(model, stroke, y_down);
  s.gap_out.push_back(distance(mf.mu.front(), mf.mu.back()));
  s.gap_raw.push_back(mf.loop.closure_gap);
}

// One auto-corrected stroke meant as shape `c`, with its clean form `truth`.
void measure_correct(const Model& model, const Stroke& stroke, const Polyline& truth, int c, bool y_down, SetStats& s) {
  try {
    const ShapeResult r = correct(model, stroke, options(y_down));
    s.add(model.vocabulary, c, positions(stroke), truth, r, y_down);
    add_closure_gap(model, stroke, c, y_down, s);
  } catch (const std::exception&) {
    s.add_failure(c);  // counted as wrong
  }
}

// k of the M - 1 distinct canonical timesteps at random, decoded: the network's loop from k
// observations of a stroke (model frame).
Polyline decode_subset(const Model& model, const Polyline& loop, int k, Rng& rng) {
  const int M = model.config.timesteps;
  std::vector<int> idx(M - 1);
  std::iota(idx.begin(), idx.end(), 0);
  for (int i = 0; i < k; ++i) std::swap(idx[i], idx[i + rng.integer(0, M - 2 - i)]);
  std::vector<float> t(k);
  Polyline uv(k), mu, sigma;
  for (int i = 0; i < k; ++i) t[i] = static_cast<float>(idx[i]) / (M - 1), uv[i] = loop[idx[i]];
  decode(model, t, uv, mu, sigma);
  return mu;
}

// Consistency: spread of the decoded loop (model frame, a fraction of the shape's size) over
// R random subsets of k canonical points, and the mean curve distance between the outputs of
// one closed outline drawn from 4 start points x 2 directions.
struct Consistency {
  std::map<int, std::vector<double>> subset_spread;
  std::vector<double> start_dir;
};

void measure_consistency(const Model& model, const Stroke& stroke, bool closed, bool y_down, Rng& rng,
                         Consistency& out) {
  const int M = model.config.timesteps;
  const ModelFrameOutput base = decode_all(model, stroke, y_down);
  for (int k : {5, 10, 25, 50}) {
    constexpr int R = 8;
    std::vector<Polyline> mus;
    for (int r = 0; r < R; ++r) mus.push_back(decode_subset(model, base.loop.points, k, rng));
    double spread = 0;
    for (int j = 0; j < M; ++j) {
      double mx = 0, my = 0, v = 0;
      for (const Polyline& mu : mus) mx += mu[j].x / R, my += mu[j].y / R;
      for (const Polyline& mu : mus) v += (std::pow(mu[j].x - mx, 2) + std::pow(mu[j].y - my, 2)) / R;
      spread += std::sqrt(v) / M;
    }
    out.subset_spread[k].push_back(spread);
  }
  if (!closed) return;
  // The same outline from other start points and the other way round.
  const Polyline loop = resample_closed(trim_overshoot(positions(stroke)), 101);
  std::vector<Polyline> outs;
  for (int dir = 0; dir < 2; ++dir)
    for (int start : {0, 25, 50, 75}) {
      Stroke v;
      for (int i = 0; i <= 100; ++i) {
        const int j = dir == 0 ? (start + i) % 100 : ((start - i) % 100 + 100) % 100;
        v.push_back({loop[j].x, loop[j].y, NAN});
      }
      try {
        outs.push_back(correct(model, v, options(y_down)).points);
      } catch (const std::exception&) {
      }
    }
  if (outs.size() < 2) return;
  double d = 0;
  for (std::size_t i = 1; i < outs.size(); ++i) d += shape_error(outs[i], outs[0]);
  out.start_dir.push_back(d / (outs.size() - 1));
}

json consistency_json(const Consistency& c) {
  json j;
  for (const auto& [k, v] : c.subset_spread) j["subset_spread"][std::to_string(k)] = mean(v);
  j["start_dir_mean"] = mean(c.start_dir);
  j["start_dir_median"] = median(c.start_dir);
  return j;
}

// Auto-complete from the first `share` of the stroke (arc length), closed shapes only (open
// marks are completed by correcting them). Right: the model-free class of the completion;
// named: the completion's name.
struct CompleteStats {
  int n = 0, ok = 0, named = 0;
  std::vector<double> err;
};
const double kShares[] = {0.3, 0.5, 0.7};
void measure_complete(const Model& model, const Stroke& stroke, const Polyline& truth, int c,
                      std::map<std::string, CompleteStats>& by_share) {
  for (double share : kShares) {
    CompleteStats& s = by_share[fmt(share, 2)];
    ++s.n;
    try {
      const ShapeResult r = complete(model, head_of_stroke(stroke, share));
      s.ok += classify_outline(model.vocabulary, r.points, true).shape == c;
      s.named += r.shape == model.vocabulary.shapes[c].name;
      s.err.push_back(shape_error(r.points, truth));
    } catch (const std::exception&) {
      s.err.push_back(1.0);  // no completion: as far off as a shape can sensibly be
    }
  }
}
json complete_json(const std::map<std::string, CompleteStats>& by_share) {
  json j;
  for (const auto& [share, s] : by_share)
    j[share] = {{"n", s.n},
                {"accuracy", s.n ? double(s.ok) / s.n : NAN},
                {"named", s.n ? double(s.named) / s.n : NAN},
                {"err_median", median(s.err)}};
  return j;
}

// Latent vectors with their shape (vocabulary index).
struct Latents {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  std::vector<std::string> set;
  void add(std::vector<float> v, int c, const std::string& from) { x.push_back(std::move(v)), y.push_back(c), set.push_back(from); }
};

// Silhouette (Euclidean) of labelled points, `classes` labels.
double silhouette(const Latents& l, int classes) {
  const std::size_t n = l.x.size();
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> sum(classes, 0.0), cnt(classes, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double d = 0;
      for (std::size_t k = 0; k < l.x[i].size(); ++k) d += std::pow(l.x[i][k] - l.x[j][k], 2);
      sum[l.y[j]] += std::sqrt(d), cnt[l.y[j]] += 1;
    }
    const double a = cnt[l.y[i]] ? sum[l.y[i]] / cnt[l.y[i]] : 0;
    double b = INFINITY;
    for (int c = 0; c < classes; ++c)
      if (c != l.y[i] && cnt[c]) b = std::min(b, sum[c] / cnt[c]);
    total += std::isfinite(b) ? (b - a) / std::max(a, b) : 0;
  }
  return n ? total / n : NAN;
}

// Ablation: the same network without the canonical frame's start point and direction: the
// stroke (overshoot trimmed, closed) resampled by arc length from the person's own first point,
// in their own direction, only its box normalised. Returns whether the network's output is the
// right shape (model-free class). Closed shapes only.
bool right_without_start_direction(const Model& model, const Stroke& stroke, int c, bool y_down) {
  const int M = model.config.timesteps;
  const Polyline dense = resample_closed(trim_overshoot(positions(stroke)), M);
  const Frame frame = bounding_frame(dense, y_down);
  Polyline uv(M), mu, sigma;
  for (int j = 0; j < M; ++j) uv[j] = to_model(frame, dense[j]);
  decode_network(model, model_times(M), uv, mu, sigma);
  return classify_outline(model.vocabulary, mu, /*y_down=*/false).shape == c;
}

// An example for the before/after figure: what was drawn and what the product made of it.
json point_json(Point2 p) { return {std::round(p.x * 100) / 100, std::round(p.y * 100) / 100}; }
json example_json(const std::string& shape, const std::string& source, const Drawing& d,
                  const std::optional<ShapeResult>& r) {
  json strokes = json::array();
  for (const Stroke& s : d) {
    strokes.push_back(json::array());
    for (const StrokePoint& p : s) strokes.back().push_back(point_json({p.x, p.y}));
  }
  json j{{"shape", shape}, {"source", source}, {"strokes", strokes}, {"result", nullptr}};
  if (r) {
    json pts = json::array();
    for (const Point2& p : r->points) pts.push_back(point_json(p));
    j["result"] = {{"points", pts}, {"shape", r->shape}, {"confidence", r->confidence}, {"closed", r->closed}};
  }
  return j;
}

// Nearest centroid (centroids of the training-like latents) accuracy of a set of latents.
double nearest_centroid_accuracy(const std::vector<std::vector<double>>& centroid, const Latents& l) {
  int ok = 0;
  for (std::size_t i = 0; i < l.x.size(); ++i) {
    int best = 0;
    double bd = INFINITY;
    for (std::size_t c = 0; c < centroid.size(); ++c) {
      double d = 0;
      for (std::size_t k = 0; k < centroid[c].size(); ++k) d += std::pow(l.x[i][k] - centroid[c][k], 2);
      if (d < bd) bd = d, best = static_cast<int>(c);
    }
    ok += best == l.y[i];
  }
  return l.x.empty() ? NAN : double(ok) / l.x.size();
}

// Rejection: the confidences of the shapes' single strokes and of the drawings to leave alone
// (and of those outside the vocabulary), by collection and label.
struct Rejection {
  std::vector<double> shape_conf;
  std::map<std::string, std::map<std::string, std::vector<double>>> other_conf, outside_conf;

  json to_json() const {
    const double keep95 = quantile(shape_conf, 0.05);
    auto below = [](const std::vector<double>& v, double t) {
      int k = 0;
      for (double c : v) k += c < t;
      return v.empty() ? NAN : double(k) / v.size();
    };
    json j{{"threshold_keep95", keep95}, {"shapes_kept_at_0.5", 1 - below(shape_conf, kMinConfidence)}};
    std::vector<double> all;
    for (const auto& [collection, labels] : other_conf)
      for (const auto& [label, v] : labels) {
        j["per_label"][collection][label] = {{"drawings", v.size()},
                                             {"rejected_keep95", below(v, keep95)},
                                             {"rejected_at_0.5", below(v, kMinConfidence)}};
        all.insert(all.end(), v.begin(), v.end());
      }
    for (const auto& [collection, labels] : outside_conf)
      for (const auto& [label, v] : labels)
        j["outside"][collection][label] = {{"drawings", v.size()},
                                           {"rejected_keep95", below(v, keep95)},
                                           {"rejected_at_0.5", below(v, kMinConfidence)}};
    j["nonshapes_rejected_keep95"] = below(all, keep95);
    j["nonshapes_rejected_at_0.5"] = below(all, kMinConfidence);
    return j;
  }
};

}  // namespace

int cmd_measure(const Argv& argv) {
  const Args a(argv, {"--model", "--out", "--n", "--seed", "--quickdraw", "--unistroke", "--label", "--examples"},
               {"--network-output", "--no-real"});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  for (const char* k : {"--model", "--out"})
    if (!a.has(k)) throw UsageError(std::string(k) + " is required");
  const Model model = load_model_file(a.str("--model"));
  g_network_output = a.has("--network-output");
  const int n = static_cast<int>(a.integer("--n", 100, 4, 100000));
  const int examples = static_cast<int>(a.integer("--examples", 8, 0, 50));
  const std::uint64_t seed = static_cast<std::uint64_t>(a.integer("--seed", 2024, 0, 1LL << 62));
  const int M = model.config.timesteps;
  const Vocabulary& vocab = model.vocabulary;
  const int K = static_cast<int>(vocab.shapes.size());
  // The measures that do not depend on --network-output (auto-complete, latent space,
  // observations at inference, no canonical start and direction, the examples) only without it.
  const bool full = !g_network_output;
  json report;
  report["model"] = {{"path", a.str("--model")},
                     {"label", a.str("--label", model.training.mode)},
                     {"mode", model.training.mode},
                     {"seed", model.training.seed},
                     {"steps", model.training.steps},
                     {"max_obs", model.config.max_obs},
                     {"max_roughness", model.training.max_roughness},
                     {"wall_seconds", model.training.wall_seconds},
                     {"n_per_class", n},
                     {"eval_seed", seed},
                     {"network_output", g_network_output}};
  for (const ShapeSpec& s : vocab.shapes) report["vocabulary"].push_back({{"name", s.name}, {"closed", s.closed}});

  // --- the vocabulary's clean outlines (in place of the paper's 40 formula shapes): each outline
  // of each shape at 10 sizes (half-size 0.1-0.5), centred, y up, as drawn from its first point;
  // clean, and with Gaussian noise of sd 4% of the half-size on every point.
  Latents lat_train, lat_test, lat_real;
  {
    SetStats clean(K), noisy(K);
    Rng rng(seed + 1);
    for (int c = 0; c < K; ++c)
      for (int k = 0; k < static_cast<int>(vocab.shapes[c].outlines.size()); ++k)
        for (int i = 0; i < 10; ++i) {
          const double size = 0.1 + 0.4 * i / 9;
          Polyline truth;
          for (const Point2& q : clean_outline(vocab.shapes[c], k, 400)) truth.push_back({size * q.x, size * q.y});
          Stroke s, z;
          for (const Point2& q : clean_outline(vocab.shapes[c], k, M)) {
            s.push_back({size * q.x, size * q.y, NAN});
            z.push_back({size * q.x + rng.normal(0, 0.04 * size), size * q.y + rng.normal(0, 0.04 * size), NAN});
          }
          measure_correct(model, s, truth, c, false, clean);
          measure_correct(model, z, truth, c, false, noisy);
          if (full) lat_train.add(stroke_latent(model, s, false), c, "outlines");
        }
    report["sets"]["outlines_clean"] = clean.to_json(vocab);
    report["sets"]["outlines_noisy"] = noisy.to_json(vocab);
  }

  // --- human-like drawings at three roughness levels (one or several strokes, joined as the
  // product joins them); consistency, auto-complete and the ablations at roughness 1.
  Consistency consistency;
  std::map<std::string, CompleteStats> comp_h;
  std::map<int, std::vector<double>> obs_err;  // observations at inference -> shape errors
  std::map<int, int> obs_ok;
  const std::vector<int> obs_counts = {1, 2, 3, 5, 10, 25, 50, 99};
  std::vector<double> no_start_dir_human;  // 1 = right class
  Rng obs_rng(seed + 200);  // its own stream: the drawings are the same with --network-output
  for (double rough : {0.5, 1.0, 2.0}) {
    SetStats st(K);
    Rng rng(seed + 100 + static_cast<std::uint64_t>(rough * 10));
    HumanStrokeOptions ho;
    ho.roughness = rough;
    for (int c = 0; c < K; ++c) {
      const bool closed = vocab.shapes[c].closed;
      for (int i = 0; i < n; ++i) {
        const HumanDrawing h = human_like_drawing(vocab, c, rng, ho);
        const Stroke stroke = h.joined();
        measure_correct(model, stroke, h.truth, c, true, st);
        if (rough != 1.0) continue;
        try {
          if (i < std::max(4, n / 4)) measure_consistency(model, stroke, closed, true, rng, consistency);
        } catch (const std::exception&) {
        }
        if (!closed || !full) continue;
        try {
          no_start_dir_human.push_back(right_without_start_direction(model, stroke, c, true));
        } catch (const std::exception&) {
          no_start_dir_human.push_back(0);
        }
        if (h.strokes.size() == 1) measure_complete(model, stroke, h.truth, c, comp_h);
        try {
          const ModelFrameOutput base = decode_all(model, stroke, true);
          for (int k : obs_counts) {
            Polyline user;
            for (const Point2& p : decode_subset(model, base.loop.points, k, obs_rng))
              user.push_back(from_model(base.loop.frame, p));
            obs_err[k].push_back(shape_error(user, h.truth));
            obs_ok[k] += classify_outline(vocab, user, true).shape == c;
          }
        } catch (const std::exception&) {
        }
      }
    }
    report["sets"]["human_r" + fmt(rough, 2)] = st.to_json(vocab);
  }
  report["consistency"] = consistency_json(consistency);
  if (full) {
    report["complete"]["human_r1"] = complete_json(comp_h);
    for (int k : obs_counts)
      report["obs_ablation"][std::to_string(k)] = {
          {"err_median", median(obs_err[k])}, {"accuracy", obs_err[k].empty() ? NAN : double(obs_ok[k]) / obs_err[k].size()}};
    report["no_start_direction"]["human_r1_accuracy"] = mean(no_start_dir_human);
  }

  // --- latent space: fitted on training-like drawings (clean outlines + human-like), applied to
  // held-out human-like drawings and to real single strokes.
  if (full) {
    Rng rng(seed + 7);
    for (int c = 0; c < K; ++c)
      for (int i = 0; i < n; ++i) {
        lat_train.add(stroke_latent(model, human_like_drawing(vocab, c, rng).joined(), true), c, "human");
        lat_test.add(stroke_latent(model, human_like_drawing(vocab, c, rng).joined(), true), c, "human");
      }
  }

  // --- real drawings: the product's bars (realeval's code, same seed -> same numbers), and on the
  // same results the measures above, per collection.
  std::vector<std::vector<json>> real_examples(K);  // per shape, per real set: its first drawings
  if (!a.has("--no-real")) {
    const std::vector<RealSet> sets =
        read_real_sets(a.str("--quickdraw", "../shared/data/quickdraw"),
                       a.str("--unistroke", "../shared/data/unistroke/gestures.jsonl"));
    std::map<std::string, SetStats> single, grouped;
    std::map<std::string, std::map<std::string, CompleteStats>> comp_real;
    std::map<std::string, std::vector<double>> no_start_dir_real;
    Rejection rej;
    std::vector<Stats> stats;
    Rng rng(seed);
    for (const RealSet& set : sets) {
      const int c = vocab.find(set.shape);
      single.try_emplace(set.collection, K), grouped.try_emplace(set.collection, K);
      json picked = json::array();
      auto each = [&](const Drawing& d, const std::optional<ShapeResult>& r, const std::string&) {
        const double conf = r ? r->confidence : 0.0;  // refused: left as drawn
        if (set.expect != Expect::shape) {
          (set.expect == Expect::outside ? rej.outside_conf : rej.other_conf)[set.collection][set.label].push_back(conf);
          return;
        }
        if (c < 0) return;  // a shape this model does not know: only the product's bars count it
        if (d.size() == 1) rej.shape_conf.push_back(conf);
        if (full && static_cast<int>(picked.size()) < examples)
          picked.push_back(example_json(set.shape, set.collection + " " + set.label, d, r));
        SetStats& s = (d.size() == 1 ? single : grouped).at(set.collection);
        try {
          const Stroke joined = d.size() == 1 ? d[0] : join_strokes(d);
          const Polyline drawn = positions(joined);
          if (!r) throw InputError("refused");
          const Polyline truth = ideal_at_stroke(vocab, drawn, c, true);
          s.add(vocab, c, drawn, truth, *r, true);
          add_closure_gap(model, joined, c, true, s);
          if (d.size() > 1 || !full) return;
          lat_real.add(stroke_latent(model, d[0], true), c, set.collection);
          if (!vocab.shapes[c].closed) return;
          no_start_dir_real[set.collection].push_back(right_without_start_direction(model, d[0], c, true));
          // Auto-complete on Quick, Draw! only (the unistroke shapes would double its cost).
          if (set.collection == "quickdraw") measure_complete(model, d[0], truth, c, comp_real[set.collection]);
        } catch (const std::exception&) {
          s.add_failure(c);
        }
      };
      stats.push_back(measure_real_set(model, set, rng, options(true), each));
      if (c >= 0 && !picked.empty()) real_examples[c].push_back(picked);
    }
    report["real"] = real_eval_json(sets, stats, real_totals(sets, stats));
    for (const auto& [collection, s] : single) {
      report[collection]["single"] = s.to_json(vocab);
      report[collection]["grouped"] = grouped.at(collection).to_json(vocab);
      if (!full) continue;
      if (comp_real.count(collection)) report["complete"][collection] = complete_json(comp_real.at(collection));
      report["no_start_direction"][collection + "_single_accuracy"] = mean(no_start_dir_real[collection]);
    }
    report["rejection"] = rej.to_json();
  }

  // --- examples for the before/after figure: per shape, `examples` drawings taken in turn from
  // the shape's real sets (Quick, Draw! and unistroke), else human-like ones (generated).
  if (full) {
    Rng rng(seed + 11);
    for (int c = 0; c < K; ++c) {
      const std::vector<json>& from = real_examples[c];
      int taken = 0;
      for (std::size_t round = 0; taken < examples; ++round) {
        bool any = false;
        for (const json& list : from)
          if (round < list.size() && taken < examples) report["examples"].push_back(list[round]), ++taken, any = true;
        if (!any) break;
      }
      for (; taken < examples; ++taken) {
        const HumanDrawing h = human_like_drawing(vocab, c, rng);
        report["examples"].push_back(
            example_json(vocab.shapes[c].name, "generated", h.strokes, product_result(model, h.strokes, options(true))));
      }
    }
  }

  // --- nearest centroid (centroids of the training-like latents) and silhouette, then PCA.
  if (full) {
    const std::size_t H = lat_train.x.empty() ? 0 : lat_train.x[0].size();
    std::vector<std::vector<double>> centroid(K, std::vector<double>(H, 0.0));
    std::vector<int> count(K, 0);
    for (std::size_t i = 0; i < lat_train.x.size(); ++i) {
      for (std::size_t k = 0; k < H; ++k) centroid[lat_train.y[i]][k] += lat_train.x[i][k];
      count[lat_train.y[i]]++;
    }
    for (int c = 0; c < K; ++c)
      for (double& v : centroid[c]) v /= std::max(count[c], 1);
    report["latent"]["nearest_centroid_human"] = nearest_centroid_accuracy(centroid, lat_test);
    report["latent"]["silhouette_human"] = silhouette(lat_test, K);
    for (const char* collection : {"quickdraw", "unistroke"}) {
      Latents l;
      for (std::size_t i = 0; i < lat_real.x.size(); ++i)
        if (lat_real.set[i] == collection) l.add(lat_real.x[i], lat_real.y[i], lat_real.set[i]);
      if (l.x.empty()) continue;
      report["latent"][std::string("nearest_centroid_") + collection] = nearest_centroid_accuracy(centroid, l);
      report["latent"][std::string("silhouette_") + collection] = silhouette(l, K);
    }

    Eigen::MatrixXd X(lat_train.x.size(), H);
    for (std::size_t i = 0; i < lat_train.x.size(); ++i)
      for (std::size_t k = 0; k < H; ++k) X(i, k) = lat_train.x[i][k];
    const Eigen::RowVectorXd mu = X.colwise().mean();
    const Eigen::MatrixXd Xc = X.rowwise() - mu;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Xc.transpose() * Xc / std::max<double>(1, X.rows() - 1));
    const Eigen::MatrixXd P = eig.eigenvectors().rightCols(2).rowwise().reverse();  // top 2, largest first
    const double total_var = eig.eigenvalues().sum();
    report["latent"]["pca_explained"] = {eig.eigenvalues()(H - 1) / total_var, eig.eigenvalues()(H - 2) / total_var};
    json pts = json::array();
    for (const Latents* l : {&lat_train, &lat_real})
      for (std::size_t i = 0; i < l->x.size(); ++i) {
        Eigen::RowVectorXd v(H);
        for (std::size_t k = 0; k < H; ++k) v(k) = l->x[i][k];
        const Eigen::RowVectorXd z = (v - mu) * P;
        pts.push_back({l->set[i], vocab.shapes[l->y[i]].name, z(0), z(1)});
      }
    report["latent"]["pca_points"] = pts;  // [set, shape, pc1, pc2]
  }

  write_file_atomic(a.str("--out"), report.dump(1));
  std::fprintf(stderr, "measured %s -> %s\n", a.str("--model").c_str(), a.str("--out").c_str());
  return 0;
}

}  // namespace gancnmp::cli
