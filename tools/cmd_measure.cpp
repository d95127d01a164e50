// gancnmp measure: every measure of docs/RESULTS.md for one model, as one JSON file that
// `gancnmp report` turns into tables and figures. Data: the paper's 40 shapes (clean and noisy),
// human-like strokes at several roughness levels, and Quick, Draw! drawings (test only).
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
#include "quickdraw.hpp"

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
    "usage: gancnmp measure --model FILE --out FILE.json [--n N] [--seed S] [--quickdraw DIR] [--label NAME]\n"
    "                       [--network-output]   (the network's own outputs, not the decisive results)\n"
    "  measures one model (see docs/RESULTS.md for the definitions) and writes one JSON report:\n"
    "    sets: paper shapes clean/noisy, human-like strokes at roughness 0.5/1/2 (N per class),\n"
    "          Quick, Draw! single strokes and multi-stroke groups of the four classes\n"
    "    per set: class accuracy + confusion, shape error (out vs raw), extra turning, closure gap\n"
    "    consistency (random observation subsets; start point and direction), auto-complete from\n"
    "    30/50/70%, latent PCA and nearest-centroid accuracy / silhouette, observations at inference,\n"
    "    confidence-based rejection of line/zigzag/star/hexagon/octagon strokes\n";

// Per-set accumulator.
struct SetStats {
  int n = 0, ok = 0, improved = 0, failed = 0;
  std::vector<double> err_out, err_raw, turn_out, turn_raw, gap_out, gap_raw, conf;
  int confusion[kShapeClasses][kShapeClasses] = {};  // [true][predicted]
  int raw_confusion[kShapeClasses][kShapeClasses] = {};

  json to_json() const {
    json j{{"n", n},
           {"failed", failed},
           {"accuracy", n ? double(ok) / n : NAN},
           {"improved", n ? double(improved) / n : NAN},
           {"err_out_median", median(err_out)},
           {"err_out_mean", mean(err_out)},
           {"err_raw_median", median(err_raw)},
           {"extra_turn_out_median", median(turn_out)},
           {"extra_turn_out_mean", mean(turn_out)},
           {"extra_turn_raw_median", median(turn_raw)},
           {"gap_out_median", median(gap_out)},
           {"gap_out_mean", mean(gap_out)},
           {"gap_raw_median", median(gap_raw)},
           {"confidence_median", median(conf)}};
    json cm = json::array(), rcm = json::array();
    for (int a = 0; a < kShapeClasses; ++a) {
      cm.push_back(json::array()), rcm.push_back(json::array());
      for (int b = 0; b < kShapeClasses; ++b) cm[a].push_back(confusion[a][b]), rcm[a].push_back(raw_confusion[a][b]);
    }
    j["confusion"] = cm;
    j["raw_confusion"] = rcm;
    return j;
  }
};

// One auto-corrected stroke with a known class and ideal shape.
void measure_correct(const Model& model, const Stroke& stroke, const Polyline& truth, ShapeClass c, bool y_down,
                     SetStats& s) {
  ++s.n;
  try {
    const ShapeResult r = correct(model, stroke, options(y_down));
    const int pred = static_cast<int>(classify_outline(r.points, y_down).shape);
    const int raw_pred = static_cast<int>(classify_outline(positions(stroke), y_down).shape);
    s.confusion[static_cast<int>(c)][pred]++;
    s.raw_confusion[static_cast<int>(c)][raw_pred]++;
    s.ok += pred == static_cast<int>(c);
    const double eo = shape_error(r.points, truth), er = shape_error(positions(stroke), truth);
    s.err_out.push_back(eo), s.err_raw.push_back(er);
    s.improved += eo < er;
    const double ideal_turn = outline_turning_deg(truth);
    s.turn_out.push_back(outline_turning_deg(r.points) - ideal_turn);
    s.turn_raw.push_back(outline_turning_deg(positions(stroke)) - ideal_turn);
    const ModelFrameOutput mf = decode_all(model, stroke, y_down);
    s.gap_out.push_back(distance(mf.mu.front(), mf.mu.back()));
    s.gap_raw.push_back(mf.loop.closure_gap);
    s.conf.push_back(r.confidence);
  } catch (const std::exception&) {
    ++s.failed;  // counted as wrong
  }
}

// Consistency: spread of the decoded loop (model frame, a fraction of the shape's size) over
// R random subsets of k canonical points, and the mean curve distance between the outputs of
// one stroke drawn from 4 start points x 2 directions.
struct Consistency {
  std::map<int, std::vector<double>> subset_spread;
  std::vector<double> start_dir;
};

void measure_consistency(const Model& model, const Stroke& stroke, bool y_down, Rng& rng, Consistency& out) {
  const int M = model.config.timesteps;
  const ModelFrameOutput base = decode_all(model, stroke, y_down);
  for (int k : {5, 10, 25, 50}) {
    constexpr int R = 8;
    std::vector<Polyline> mus;
    for (int r = 0; r < R; ++r) {
      std::vector<int> idx(M - 1);
      std::iota(idx.begin(), idx.end(), 0);
      for (int i = 0; i < k; ++i) std::swap(idx[i], idx[i + rng.integer(0, M - 2 - i)]);
      std::vector<float> t(k);
      Polyline uv(k), mu, sigma;
      for (int i = 0; i < k; ++i) t[i] = static_cast<float>(idx[i]) / (M - 1), uv[i] = base.loop.points[idx[i]];
      decode(model, t, uv, mu, sigma);
      mus.push_back(mu);
    }
    double spread = 0;
    for (int j = 0; j < M; ++j) {
      double mx = 0, my = 0, v = 0;
      for (const Polyline& mu : mus) mx += mu[j].x / R, my += mu[j].y / R;
      for (const Polyline& mu : mus) v += (std::pow(mu[j].x - mx, 2) + std::pow(mu[j].y - my, 2)) / R;
      spread += std::sqrt(v) / M;
    }
    out.subset_spread[k].push_back(spread);
  }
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

// Auto-complete from the first `share` of the stroke (arc length).
struct CompleteStats {
  int n = 0, ok = 0;
  std::vector<double> err;
};
void measure_complete(const Model& model, const Stroke& stroke, const Polyline& truth, ShapeClass c, double share,
                      CompleteStats& s) {
  ++s.n;
  try {
    const ShapeResult r = complete(model, head_of_stroke(stroke, share));
    s.ok += classify_outline(r.points, true).shape == c;
    s.err.push_back(shape_error(r.points, truth));
  } catch (const std::exception&) {
    s.err.push_back(1.0);  // no completion: as far off as a shape can sensibly be
  }
}

// Silhouette (Euclidean) of labelled points.
double silhouette(const std::vector<std::vector<float>>& x, const std::vector<int>& y) {
  const std::size_t n = x.size();
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double sum[kShapeClasses] = {}, cnt[kShapeClasses] = {};
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double d = 0;
      for (std::size_t k = 0; k < x[i].size(); ++k) d += std::pow(x[i][k] - x[j][k], 2);
      sum[y[j]] += std::sqrt(d), cnt[y[j]] += 1;
    }
    const double a = cnt[y[i]] ? sum[y[i]] / cnt[y[i]] : 0;
    double b = INFINITY;
    for (int c = 0; c < kShapeClasses; ++c)
      if (c != y[i] && cnt[c]) b = std::min(b, sum[c] / cnt[c]);
    total += (b - a) / std::max(a, b);
  }
  return n ? total / n : NAN;
}

// Ablation: the same network without the canonical frame's start point and direction: the
// stroke (overshoot trimmed, closed) resampled by arc length from the person's own first point,
// in their own direction, only its box normalised. Returns whether the network's output is the
// right class (model-free classifier).
bool right_without_start_direction(const Model& model, const Stroke& stroke, ShapeClass c, bool y_down) {
  const int M = model.config.timesteps;
  const Polyline dense = resample_closed(trim_overshoot(positions(stroke)), M);
  const Frame frame = bounding_frame(dense, y_down);
  Polyline uv(M), mu, sigma;
  for (int j = 0; j < M; ++j) uv[j] = to_model(frame, dense[j]);
  decode_network(model, model_times(M), uv, mu, sigma);
  return classify_outline(mu, /*y_down=*/false).shape == c;
}

}  // namespace

int cmd_measure(const Argv& argv) {
  const Args a(argv, {"--model", "--out", "--n", "--seed", "--quickdraw", "--label"}, {"--network-output"});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  for (const char* k : {"--model", "--out"})
    if (!a.has(k)) throw UsageError(std::string(k) + " is required");
  const Model model = load_model_file(a.str("--model"));
  g_network_output = a.has("--network-output");
  const int n = static_cast<int>(a.integer("--n", 100, 4, 100000));
  const std::uint64_t seed = static_cast<std::uint64_t>(a.integer("--seed", 2024, 0, 1LL << 62));
  const int M = model.config.timesteps;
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

  // --- the paper's 40 shapes: as in the paper (top start, clockwise, centred), clean and noisy.
  {
    SetStats clean, noisy;
    Rng rng(seed + 1);
    for (const PaperShape& p : paper_shapes(M)) {
      const Polyline truth = ideal_shape(p.shape, p.size, 400);
      Stroke s, z;
      for (const Point2& q : p.points) {
        s.push_back({q.x, q.y, NAN});
        z.push_back({q.x + rng.normal(0, 0.04 * p.size), q.y + rng.normal(0, 0.04 * p.size), NAN});
      }
      measure_correct(model, s, truth, p.shape, false, clean);
      measure_correct(model, z, truth, p.shape, false, noisy);
    }
    report["sets"]["paper_clean"] = clean.to_json();
    report["sets"]["paper_noisy"] = noisy.to_json();
  }

  // --- human-like strokes at three roughness levels; consistency and auto-complete at 1.
  Consistency consistency;
  std::map<std::string, CompleteStats> comp_h;
  std::map<int, std::vector<double>> obs_err;  // observations at inference -> shape errors
  std::map<int, int> obs_ok;
  const std::vector<int> obs_counts = {1, 2, 3, 5, 10, 25, 50, 99};
  std::vector<double> no_start_dir_human, no_start_dir_qd;  // 1 = right class
  for (double rough : {0.5, 1.0, 2.0}) {
    SetStats st;
    Rng rng(seed + 100 + static_cast<std::uint64_t>(rough * 10));
    HumanStrokeOptions ho;
    ho.roughness = rough;
    for (ShapeClass c : kAllShapes)
      for (int i = 0; i < n; ++i) {
        const HumanStroke h = human_like_stroke(c, rng, ho);
        measure_correct(model, h.stroke, h.truth, c, true, st);
        if (rough != 1.0) continue;
        try {
          no_start_dir_human.push_back(right_without_start_direction(model, h.stroke, c, true));
        } catch (const std::exception&) {
          no_start_dir_human.push_back(0);
        }
        if (i < std::max(4, n / 4)) measure_consistency(model, h.stroke, true, rng, consistency);
        for (double share : {0.3, 0.5, 0.7}) measure_complete(model, h.stroke, h.truth, c, share, comp_h[fmt(share, 2)]);
        try {
          const ModelFrameOutput base = decode_all(model, h.stroke, true);
          for (int k : obs_counts) {
            std::vector<int> idx(M - 1);
            std::iota(idx.begin(), idx.end(), 0);
            for (int q = 0; q < k; ++q) std::swap(idx[q], idx[q + rng.integer(0, M - 2 - q)]);
            std::vector<float> t(k);
            Polyline uv(k), mu, sigma;
            for (int q = 0; q < k; ++q) t[q] = static_cast<float>(idx[q]) / (M - 1), uv[q] = base.loop.points[idx[q]];
            decode(model, t, uv, mu, sigma);
            Polyline user;
            for (const Point2& p : mu) user.push_back(from_model(base.loop.frame, p));
            obs_err[k].push_back(shape_error(user, h.truth));
            obs_ok[k] += classify_outline(user, true).shape == c;
          }
        } catch (const std::exception&) {
        }
      }
    report["sets"]["human_r" + fmt(rough, 2)] = st.to_json();
  }
  report["consistency"] = consistency_json(consistency);
  for (auto& [share, s] : comp_h)
    report["complete"]["human_r1"][share] = {{"n", s.n}, {"accuracy", double(s.ok) / s.n}, {"err_median", median(s.err)}};
  for (int k : obs_counts)
    report["obs_ablation"][std::to_string(k)] = {{"err_median", median(obs_err[k])},
                                                 {"accuracy", obs_err[k].empty() ? NAN : double(obs_ok[k]) / obs_err[k].size()}};
  report["no_start_direction"]["human_r1_accuracy"] = mean(no_start_dir_human);

  // --- latent space: fitted on training-like shapes (paper shapes + human-like strokes),
  // applied to held-out human-like strokes and to Quick, Draw! strokes.
  std::vector<std::vector<float>> lat_train, lat_test, lat_qd;
  std::vector<int> y_train, y_test, y_qd;
  std::vector<std::string> set_train;
  {
    ShapeOptions up;
    up.y_down = false;
    for (const PaperShape& p : paper_shapes(M)) {
      Stroke s;
      for (const Point2& q : p.points) s.push_back({q.x, q.y, NAN});
      lat_train.push_back(latent(model, s, up)), y_train.push_back(static_cast<int>(p.shape)), set_train.push_back("paper");
    }
    Rng rng(seed + 7);
    for (ShapeClass c : kAllShapes)
      for (int i = 0; i < n; ++i) {
        const HumanStroke h = human_like_stroke(c, rng);
        lat_train.push_back(latent(model, h.stroke)), y_train.push_back(static_cast<int>(c)), set_train.push_back("human");
        const HumanStroke g = human_like_stroke(c, rng);
        lat_test.push_back(latent(model, g.stroke)), y_test.push_back(static_cast<int>(c));
      }
  }

  // --- Quick, Draw!
  if (a.has("--quickdraw")) {
    const std::string dir = a.str("--quickdraw");
    SetStats single, grouped, all;
    std::map<std::string, CompleteStats> comp_q;
    std::vector<double> shape_conf;
    std::map<std::string, std::vector<double>> other_conf;
    json per_class;
    for (ShapeClass c : kAllShapes) {
      const std::string name = shape_name(c);
      SetStats cs, cg;
      for (const Drawing& d : read_quickdraw(dir + "/" + name + ".ndjson")) {
        try {
          if (d.size() == 1) {
            const Polyline truth = ideal_at_stroke(positions(d[0]), c, true);
            const std::size_t before = single.conf.size();
            measure_correct(model, d[0], truth, c, true, single);
            measure_correct(model, d[0], truth, c, true, cs);
            measure_correct(model, d[0], truth, c, true, all);
            try {
              no_start_dir_qd.push_back(right_without_start_direction(model, d[0], c, true));
            } catch (const std::exception&) {
              no_start_dir_qd.push_back(0);
            }
            shape_conf.push_back(single.conf.size() > before ? single.conf.back() : 0.0);
            for (double share : {0.3, 0.5, 0.7}) measure_complete(model, d[0], truth, c, share, comp_q[fmt(share, 2)]);
            lat_qd.push_back(latent(model, d[0])), y_qd.push_back(static_cast<int>(c));
          } else {
            // The strokes of one shape corrected as a group (grouping.hpp); measured on the
            // joined trajectory.
            const Stroke joined = join_strokes(d);
            const Polyline truth = ideal_at_stroke(positions(joined), c, true);
            const ShapeResult r = correct_group(model, d, options(true));
            const int pred = static_cast<int>(classify_outline(r.points, true).shape);
            const int raw_pred = static_cast<int>(classify_outline(positions(joined), true).shape);
            const double eo = shape_error(r.points, truth), er = shape_error(positions(joined), truth);
            for (SetStats* s : {&grouped, &cg, &all}) {
              ++s->n;
              s->confusion[static_cast<int>(c)][pred]++;
              s->raw_confusion[static_cast<int>(c)][raw_pred]++;
              s->ok += pred == static_cast<int>(c);
              s->err_out.push_back(eo), s->err_raw.push_back(er), s->improved += eo < er;
              s->turn_out.push_back(outline_turning_deg(r.points) - outline_turning_deg(truth));
              s->conf.push_back(r.confidence);
            }
          }
        } catch (const std::exception&) {
          ++all.n, ++all.failed;
        }
      }
      per_class[name] = {{"single", cs.to_json()}, {"grouped", cg.to_json()}};
    }
    report["quickdraw"]["single"] = single.to_json();
    report["no_start_direction"]["quickdraw_single_accuracy"] = mean(no_start_dir_qd);
    report["quickdraw"]["grouped"] = grouped.to_json();
    report["quickdraw"]["all"] = all.to_json();
    report["quickdraw"]["per_class"] = per_class;
    for (auto& [share, s] : comp_q)
      report["complete"]["quickdraw"][share] = {{"n", s.n}, {"accuracy", double(s.ok) / s.n}, {"err_median", median(s.err)}};

    // Rejection: every stroke of the drawings of other things, stroke by stroke.
    for (const char* name : {"line", "zigzag", "star", "hexagon", "octagon"})
      for (const Drawing& d : read_quickdraw(dir + "/" + name + ".ndjson"))
        for (const Stroke& s : d) {
          try {
            other_conf[name].push_back(correct(model, s, options(true)).confidence);
          } catch (const std::exception&) {
            other_conf[name].push_back(0.0);  // refused: never forced into a shape
          }
        }
    const double keep95 = quantile(shape_conf, 0.05);
    json rej;
    rej["threshold_keep95"] = keep95;
    int kept05 = 0;
    for (double c : shape_conf) kept05 += c >= 0.5;
    rej["shapes_kept_at_0.5"] = shape_conf.empty() ? NAN : double(kept05) / shape_conf.size();
    int r95 = 0, r05 = 0, tot = 0;
    for (const auto& [name, v] : other_conf) {
      int a95 = 0, a05 = 0;
      for (double c : v) a95 += c < keep95, a05 += c < 0.5;
      rej["per_class"][name] = {{"strokes", v.size()},
                                {"rejected_keep95", v.empty() ? NAN : double(a95) / v.size()},
                                {"rejected_at_0.5", v.empty() ? NAN : double(a05) / v.size()}};
      if (name == "line" || name == "zigzag" || name == "star") r95 += a95, r05 += a05, tot += static_cast<int>(v.size());
    }
    rej["nonshapes_rejected_keep95"] = tot ? double(r95) / tot : NAN;
    rej["nonshapes_rejected_at_0.5"] = tot ? double(r05) / tot : NAN;
    report["rejection"] = rej;
  }

  // Nearest centroid (centroids of the training-like latents) and silhouette, then PCA.
  {
    const std::size_t H = lat_train.empty() ? 0 : lat_train[0].size();
    std::vector<std::vector<double>> centroid(kShapeClasses, std::vector<double>(H, 0.0));
    std::vector<int> count(kShapeClasses, 0);
    for (std::size_t i = 0; i < lat_train.size(); ++i) {
      for (std::size_t k = 0; k < H; ++k) centroid[y_train[i]][k] += lat_train[i][k];
      count[y_train[i]]++;
    }
    for (int c = 0; c < kShapeClasses; ++c)
      for (double& v : centroid[c]) v /= std::max(count[c], 1);
    auto nc_acc = [&](const std::vector<std::vector<float>>& x, const std::vector<int>& y) {
      int ok = 0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        int best = 0;
        double bd = INFINITY;
        for (int c = 0; c < kShapeClasses; ++c) {
          double d = 0;
          for (std::size_t k = 0; k < H; ++k) d += std::pow(x[i][k] - centroid[c][k], 2);
          if (d < bd) bd = d, best = c;
        }
        ok += best == y[i];
      }
      return x.empty() ? NAN : double(ok) / x.size();
    };
    report["latent"]["nearest_centroid_human"] = nc_acc(lat_test, y_test);
    report["latent"]["nearest_centroid_quickdraw"] = nc_acc(lat_qd, y_qd);
    report["latent"]["silhouette_human"] = silhouette(lat_test, y_test);
    report["latent"]["silhouette_quickdraw"] = lat_qd.empty() ? NAN : silhouette(lat_qd, y_qd);

    Eigen::MatrixXd X(lat_train.size(), H);
    for (std::size_t i = 0; i < lat_train.size(); ++i)
      for (std::size_t k = 0; k < H; ++k) X(i, k) = lat_train[i][k];
    const Eigen::RowVectorXd mu = X.colwise().mean();
    const Eigen::MatrixXd Xc = X.rowwise() - mu;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Xc.transpose() * Xc / std::max<double>(1, X.rows() - 1));
    const Eigen::MatrixXd P = eig.eigenvectors().rightCols(2).rowwise().reverse();  // top 2, largest first
    const double total_var = eig.eigenvalues().sum();
    report["latent"]["pca_explained"] = {eig.eigenvalues()(H - 1) / total_var, eig.eigenvalues()(H - 2) / total_var};
    json pts = json::array();
    auto project = [&](const std::vector<std::vector<float>>& x, const std::vector<int>& y,
                       const std::function<std::string(std::size_t)>& set) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        Eigen::RowVectorXd v(H);
        for (std::size_t k = 0; k < H; ++k) v(k) = x[i][k];
        const Eigen::RowVectorXd z = (v - mu) * P;
        pts.push_back({set(i), shape_name(static_cast<ShapeClass>(y[i])), z(0), z(1)});
      }
    };
    project(lat_train, y_train, [&](std::size_t i) { return set_train[i]; });
    project(lat_qd, y_qd, [](std::size_t) { return std::string("quickdraw"); });
    report["latent"]["pca_points"] = pts;  // [set, class, pc1, pc2]
  }

  write_file_atomic(a.str("--out"), report.dump(1));
  std::fprintf(stderr, "measured %s -> %s\n", a.str("--model").c_str(), a.str("--out").c_str());
  return 0;
}

}  // namespace gancnmp::cli
