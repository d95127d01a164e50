#include "teach.hpp"

#include <algorithm>
#include <cmath>

#include "canonical.hpp"
#include "errors.hpp"
#include "grouping.hpp"
#include "open_fit.hpp"
#include "pose.hpp"
#include "shapes.hpp"

namespace gancnmp {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Points of a drawing in the common frame (closed: distinct points round the loop).
constexpr int kClosedPoints = 128, kOpenPoints = 64;
// Points of a drawn style's stroke.
constexpr int kStylePoints = 64;
// A drawing whose (trimmed) ends are closer than this, of its size, is closed.
constexpr double kClosedGap = 0.2;
// Drawings farther than this from their mean (root mean square, in units of the radius) are
// too unlike each other to be one shape.
constexpr double kMaxSpread = 0.8;
// Douglas-Peucker tolerance, of the mean outline's size.
constexpr double kSimplify = 0.01;
// The fine-tuning pool: drawings of the taught shape made by the generator, drawings of each
// other shape (replay), and copies of each of the person's own drawings.
constexpr int kPoolTaught = 192, kPoolReplay = 32, kPoolOwnCopies = 2;

// y up, as the vocabulary's outlines are.
Polyline y_up(const Stroke& s, bool y_down) {
  Polyline p = positions(s);
  if (y_down)
    for (Point2& q : p) q.y = -q.y;
  return p;
}

// A drawing brought to the common frame: its points, and the map (p - centre) / scale that
// took it there, before the turn of the alignment.
struct Normalised {
  Polyline points;  // closed: kClosedPoints round the loop clockwise; open: kOpenPoints from the pen's start
  Point2 centre;
  double scale = 1;
  bool reversed = false;  // closed: the loop was turned round to go clockwise
};

Normalised normalise(const Polyline& joined, bool closed) {
  Normalised n;
  if (closed) {
    n.points = resample_closed(trim_overshoot(joined), kClosedPoints + 1);
    n.points.pop_back();
  } else {
    n.points = resample_open(joined, kOpenPoints);
  }
  for (const Point2& p : n.points) n.centre.x += p.x / n.points.size(), n.centre.y += p.y / n.points.size();
  double r2 = 0;
  for (Point2& p : n.points) p = {p.x - n.centre.x, p.y - n.centre.y}, r2 += (p.x * p.x + p.y * p.y) / n.points.size();
  n.scale = std::sqrt(r2);
  for (Point2& p : n.points) p = {p.x / n.scale, p.y / n.scale};
  if (closed) {
    Polyline loop = n.points;
    loop.push_back(loop.front());
    if (signed_area(loop) > 0) std::reverse(n.points.begin(), n.points.end()), n.reversed = true;
  }
  return n;
}


// How `x` is best laid onto `ref`: x's point (j + shift) % n (of x reversed, if so) turned by
// `turn` matches ref's point j; `cost` is the mean squared distance left.
struct Alignment {
  int shift = 0;
  bool reversed = false;
  double turn = 0, cost = INFINITY;
};

Alignment align(const Polyline& x, const Polyline& ref, bool closed) {
  const int n = static_cast<int>(ref.size());
  double norms = 0;
  for (int j = 0; j < n; ++j) norms += ref[j].x * ref[j].x + ref[j].y * ref[j].y + x[j].x * x[j].x + x[j].y * x[j].y;
  Alignment best;
  for (int rev = 0; rev < (closed ? 1 : 2); ++rev)
    for (int shift = 0; shift < (closed ? n : 1); ++shift) {
      // The least-squares turn of x onto ref maximises cos(a) A + sin(a) B.
      double A = 0, B = 0;
      for (int j = 0; j < n; ++j) {
        const int i = rev ? n - 1 - j : (j + shift) % n;
        A += ref[j].x * x[i].x + ref[j].y * x[i].y;
        B += ref[j].y * x[i].x - ref[j].x * x[i].y;
      }
      const double cost = (norms - 2 * std::hypot(A, B)) / n;
      if (cost < best.cost) best = {shift, rev == 1, std::atan2(B, A), cost};
    }
  return best;
}

Polyline aligned(const Polyline& x, const Alignment& a) {
  const int n = static_cast<int>(x.size());
  Polyline out(n);
  for (int j = 0; j < n; ++j) out[j] = turned(x[a.reversed ? n - 1 - j : (j + a.shift) % n], a.turn);
  return out;
}

// Centred on its mean, root mean square radius 1.
void standardise(Polyline& p) {
  Point2 c{0, 0};
  for (const Point2& q : p) c.x += q.x / p.size(), c.y += q.y / p.size();
  double r2 = 0;
  for (Point2& q : p) q = {q.x - c.x, q.y - c.y}, r2 += (q.x * q.x + q.y * q.y) / p.size();
  const double r = std::sqrt(std::max(r2, 1e-300));
  for (Point2& q : p) q = {q.x / r, q.y / r};
}

// Douglas-Peucker on the open path p[i..j]: the kept indices strictly between i and j.
void simplify(const Polyline& p, int i, int j, double tol, std::vector<int>& keep) {
  if (j <= i + 1) return;
  double worst = -1;
  int at = i;
  for (int k = i + 1; k < j; ++k) {
    const double d = distance_to_polyline(p[k], {p[i], p[j]});
    if (d > worst) worst = d, at = k;
  }
  if (worst <= tol) return;
  simplify(p, i, at, tol, keep);
  keep.push_back(at);
  simplify(p, at, j, tol, keep);
}

// The mean made clean: smoothed a little (1/4, 1/2, 1/4), then its straight runs straightened.
Polyline clean_path(const Polyline& mean, bool closed) {
  const int n = static_cast<int>(mean.size());
  Polyline s(n);
  for (int j = 0; j < n; ++j) {
    const int a = closed ? (j + n - 1) % n : std::max(j - 1, 0), b = closed ? (j + 1) % n : std::min(j + 1, n - 1);
    s[j] = {0.25 * mean[a].x + 0.5 * mean[j].x + 0.25 * mean[b].x, 0.25 * mean[a].y + 0.5 * mean[j].y + 0.25 * mean[b].y};
  }
  Polyline path = s;
  int far = n - 1;
  if (closed) {  // split the loop at the point farthest from its first one
    for (int j = 1; j < n; ++j)
      if (distance(s[j], s[0]) > distance(s[far], s[0])) far = j;
    path.push_back(s[0]);
  }
  const double tol = kSimplify * extent(s);
  std::vector<int> keep{0};
  simplify(path, 0, far, tol, keep);
  keep.push_back(far);
  if (closed) simplify(path, far, n, tol, keep);  // (path[n] is path[0]: the loop is left open)
  Polyline out;
  for (int k : keep) out.push_back(path[k]);
  return out;
}

// How far `p` turned by 360 / k lies from itself at its best start point (no other turn).
double turned_misfit(const Polyline& p, int k) {
  const int n = static_cast<int>(p.size());
  Polyline t(n);
  for (int j = 0; j < n; ++j) t[j] = turned(p[j], 2 * kPi / k);
  double best = INFINITY;
  for (int shift = 0; shift < n; ++shift) {
    double d = 0;
    for (int j = 0; j < n; ++j) d += distance(p[j], t[(j + shift) % n]);
    best = std::min(best, d / n);
  }
  return best;
}

// The largest k in 2..12 such that the closed outline (reference pose, last point repeating
// the first) turned by 360 / k lies on itself, else 1. As the vocabulary means symmetry, a
// turn by a quarter may need a stretch per axis as well (a rectangle is a square).
int rotational_symmetry(const Polyline& loop) {
  Polyline even = resample_closed(Polyline(loop.begin(), loop.end() - 1), kClosedPoints + 1);
  even.pop_back();
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Point2& q : even) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  Polyline boxed = even;
  for (Point2& q : boxed) q = {(q.x - 0.5 * (x0 + x1)) / (x1 - x0), (q.y - 0.5 * (y0 + y1)) / (y1 - y0)};
  standardise(even);
  standardise(boxed);
  for (int k = 12; k >= 2; --k)
    if (turned_misfit(even, k) < kSymmetryTolerance || (k % 2 == 0 && 4 % k == 0 && turned_misfit(boxed, k) < kSymmetryTolerance))
      return k;
  return 1;
}

// The similarity that takes the common frame to the shape's reference pose: p -> R(turn) p * scale + shift.
struct Pose2 {
  double turn = 0, scale = 1;
  Point2 shift{0, 0};
  Point2 operator()(Point2 p) const {
    const Point2 q = turned(p, turn);
    return {q.x * scale + shift.x, q.y * scale + shift.y};
  }
};

// Closed: the box centred at the origin, its larger half side 1. Open: turned onto the main
// axis (from the tail to the head), the box centred in x, the mean of the path at y = 0 and
// x from -1 to 1, as the open frame (canonical.hpp) puts a mark.
Pose2 reference_pose(const Polyline& outline, bool closed, double turn) {
  Pose2 pose;
  pose.turn = turn;
  Polyline p;
  for (const Point2& q : outline) p.push_back(turned(q, turn));
  if (!closed) {
    const Polyline along = resample_open(p, 200);
    Point2 m{0, 0};
    for (const Point2& q : along) m.x += q.x / along.size(), m.y += q.y / along.size();
    Spread spread;
    for (const Point2& q : along) spread.add({q.x - m.x, q.y - m.y});
    const double axis = spread.main_axis_towards({p.back().x - p.front().x, p.back().y - p.front().y});
    pose.turn = turn - axis;
    for (Point2& q : p) q = turned(q, -axis);
    double mean_y = 0;
    for (const Point2& q : along) mean_y += turned(q, -axis).y / along.size();
    double x0 = INFINITY, x1 = -INFINITY;
    for (const Point2& q : p) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
    pose.scale = 2 / (x1 - x0);
    pose.shift = {-0.5 * (x0 + x1) * pose.scale, -mean_y * pose.scale};
    return pose;
  }
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Point2& q : p) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  pose.scale = 2 / std::max(x1 - x0, y1 - y0);
  pose.shift = {-0.5 * (x0 + x1) * pose.scale, -0.5 * (y0 + y1) * pose.scale};
  return pose;
}

void check_name(const std::string& name) {
  if (name.empty()) throw InputError("a shape needs a name");
  if (name.size() > 64) throw InputError("a shape's name is at most 64 characters");
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f) throw InputError("a shape's name must not hold control characters");
}

struct Prepared {
  std::vector<Polyline> strokes;  // y up
  Polyline joined;
  bool closed = false;
};

std::vector<Prepared> prepare_drawings(const std::vector<Drawing>& drawings, bool y_down) {
  if (drawings.empty()) throw InputError("no drawings: a shape is taught from 1 to 32 drawings of it (3 to 10 is best)");
  if (drawings.size() > static_cast<std::size_t>(kMaxTeachDrawings))
    throw InputError(std::to_string(drawings.size()) + " drawings: a shape is taught from at most " +
                     std::to_string(kMaxTeachDrawings) + " (3 to 10 is best)");
  std::vector<Prepared> out;
  for (std::size_t i = 0; i < drawings.size(); ++i) {
    const std::string which = "drawing " + std::to_string(i + 1);
    const Drawing& d = drawings[i];
    if (d.empty()) throw InputError(which + " has no strokes");
    if (d.size() > static_cast<std::size_t>(kMaxTeachStrokes))
      throw InputError(which + " has " + std::to_string(d.size()) + " strokes; the limit is " +
                       std::to_string(kMaxTeachStrokes));
    Prepared p;
    for (std::size_t k = 0; k < d.size(); ++k) {
      const std::string what = d.size() == 1 ? which : which + ", stroke " + std::to_string(k + 1) + ",";
      validate_stroke(d[k], what.c_str());
      p.strokes.push_back(y_up(d[k], y_down));
    }
    // Joined in the order that connects them (y flipped back: join_strokes is indifferent to it).
    const Stroke joined = d.size() == 1 ? d[0] : join_strokes(d);
    validate_stroke(joined, which.c_str());
    p.joined = y_up(joined, y_down);
    const Polyline trimmed = trim_overshoot(p.joined);
    p.closed = distance(trimmed.front(), trimmed.back()) < kClosedGap * extent(trimmed);
    out.push_back(std::move(p));
  }
  return out;
}

// Steps 1-4 on drawings already checked (y up).
ShapeSpec make_shape(const std::string& name, const std::vector<Prepared>& drawings) {
  const int count = static_cast<int>(drawings.size());
  int closed_votes = 0;
  for (const Prepared& d : drawings) closed_votes += d.closed;
  const bool closed = 2 * closed_votes >= count;

  std::vector<Normalised> norm;
  for (const Prepared& d : drawings) norm.push_back(normalise(d.joined, closed));

  // The reference: the drawing nearest all the others, then the mean, three times.
  int medoid = 0;
  double best_sum = INFINITY;
  for (int i = 0; i < count; ++i) {
    double sum = 0;
    for (int j = 0; j < count; ++j)
      if (j != i) sum += align(norm[j].points, norm[i].points, closed).cost;
    if (sum < best_sum) best_sum = sum, medoid = i;
  }
  Polyline ref = norm[medoid].points;
  std::vector<Alignment> al(count);
  for (int round = 0; round < 3; ++round) {
    Polyline mean(ref.size(), Point2{0, 0});
    for (int i = 0; i < count; ++i) {
      al[i] = align(norm[i].points, ref, closed);
      const Polyline a = aligned(norm[i].points, al[i]);
      for (std::size_t j = 0; j < mean.size(); ++j) mean[j].x += a[j].x / count, mean[j].y += a[j].y / count;
    }
    standardise(mean);
    ref = mean;
  }
  // Each drawing against the mean of the others (a drawing unlike the rest weighs on the full
  // mean, and so hides).
  double worst = 0;
  int worst_i = 0;
  for (int i = 0; i < count; ++i) al[i] = align(norm[i].points, ref, closed);
  for (int i = 0; i < count && count > 1; ++i) {
    Polyline others(ref.size(), Point2{0, 0});
    for (int j = 0; j < count; ++j) {
      if (j == i) continue;
      const Polyline a = aligned(norm[j].points, al[j]);
      for (std::size_t k = 0; k < others.size(); ++k) others[k].x += a[k].x, others[k].y += a[k].y;
    }
    standardise(others);
    const double cost = align(norm[i].points, others, closed).cost;
    if (cost > worst) worst = cost, worst_i = i;
  }
  if (std::sqrt(worst) > kMaxSpread)
    throw InputError("the drawings are too unlike each other to be one shape (drawing " + std::to_string(worst_i + 1) +
                     " is the most unlike the others)");

  ShapeSpec spec;
  spec.name = name;
  spec.closed = closed;
  spec.taught = true;
  spec.turns = true;
  spec.snap_deg = closed ? 90 : 45;
  bool one_way = true;
  for (const Alignment& a : al) one_way = one_way && !a.reversed;
  // Closed: the drawings' average turn (each drawing is its aligned self turned back by its own turn).
  double s = 0, c = 0;
  for (const Alignment& a : al) s += std::sin(-a.turn), c += std::cos(-a.turn);
  Polyline outline = clean_path(ref, closed);
  // An open mark is kept whole as the person drew it: its `bends` stays false (vocabulary.hpp),
  // and it is finely resampled, more points than open_fit.hpp ever bends (kMaxBentVertices):
  // bent onto a stroke, a taught brace or bracket folds onto any straight line and takes it
  // from the line (measured with bent taught marks: built-in shapes 79.3% -> 64%).
  if (!closed) outline = resample_open(outline, kMaxBentVertices + 16);
  const Pose2 pose = reference_pose(outline, closed, count > 0 ? std::atan2(s, c) : 0);
  Polyline clean;
  for (const Point2& q : outline) clean.push_back(pose(q));
  if (closed) clean.push_back(clean.front());
  spec.outlines = {clean};
  spec.symmetry = closed ? rotational_symmetry(clean) : one_way ? 2 : 1;

  // The drawings themselves, in the same pose: how this person draws the shape.
  for (int i = 0; i < count; ++i) {
    const Normalised& n = norm[i];
    auto place = [&](Point2 p) { return pose(turned({(p.x - n.centre.x) / n.scale, (p.y - n.centre.y) / n.scale}, al[i].turn)); };
    DrawnStyle style;
    style.turn_deg = -(al[i].turn + pose.turn) * 180 / kPi;  // place() turns by al[i].turn, then pose by pose.turn
    style.turn_deg = *style.turn_deg - 360 * std::round(*style.turn_deg / 360);
    if (closed && drawings[i].strokes.size() == 1) {
      // One loop (its overshoot trimmed): the generator draws it from any start, either way round.
      Polyline loop = resample_closed(trim_overshoot(drawings[i].joined), kStylePoints);
      for (Point2& q : loop) q = place(q);
      loop.back() = loop.front();
      style.strokes.push_back(loop);
    } else {
      for (const Polyline& st : drawings[i].strokes) {
        Polyline p = resample_open(st, std::clamp(static_cast<int>(st.size()), 2, kStylePoints));
        for (Point2& q : p) q = place(q);
        style.strokes.push_back(p);
      }
    }
    spec.drawn.push_back(std::move(style));
  }
  return spec;
}

// The drawn styles of a taught shape as drawings (y up), turned back as they were drawn, to be
// taught with more.
std::vector<Prepared> styles_as_drawings(const ShapeSpec& spec) {
  std::vector<Drawing> drawings;
  for (const DrawnStyle& style : spec.drawn) {
    Drawing d;
    const double back = style.turn_deg.value_or(0) * kPi / 180;
    for (const Polyline& p : style.strokes) {
      Stroke s;
      for (const Point2& q : p) {
        const Point2 drawn = turned(q, back);
        s.push_back({drawn.x, drawn.y, NAN});
      }
      d.push_back(s);
    }
    drawings.push_back(d);
  }
  return prepare_drawings(drawings, /*y_down=*/false);
}

}  // namespace

ShapeSpec shape_from_drawings(const std::string& name, const std::vector<Drawing>& drawings, bool y_down) {
  check_name(name);
  return make_shape(name, prepare_drawings(drawings, y_down));
}

Model teach(const Model& model, const std::string& name, const std::vector<Drawing>& drawings, const TeachOptions& o) {
  check_name(name);
  const int existing = model.vocabulary.find(name);
  if (existing >= 0 && !model.vocabulary.shapes[existing].taught)
    throw InputError("'" + name + "' is a built-in shape of this model; a taught shape needs a name of its own");
  if (o.steps < 0) throw InputError("fine-tuning steps must not be negative");
  std::vector<Prepared> all = prepare_drawings(drawings, o.y_down);
  if (existing >= 0) {  // taught more: with the drawings it was taught from before
    std::vector<Prepared> before = styles_as_drawings(model.vocabulary.shapes[existing]);
    if (before.size() + all.size() > static_cast<std::size_t>(kMaxTeachDrawings))
      throw InputError("'" + name + "' was taught from " + std::to_string(before.size()) + " drawings; with " +
                       std::to_string(all.size()) + " more it would have more than " +
                       std::to_string(kMaxTeachDrawings));
    all.insert(all.begin(), before.begin(), before.end());
  } else if (model.vocabulary.shapes.size() >= kMaxVocabulary) {
    throw InputError("the model knows " + std::to_string(kMaxVocabulary) + " shapes, as many as it can");
  }

  Model out = model;
  const ShapeSpec spec = make_shape(name, all);
  const int index = existing >= 0 ? existing : static_cast<int>(out.vocabulary.shapes.size());
  if (existing >= 0) out.vocabulary.shapes[existing] = spec;
  else out.vocabulary.shapes.push_back(spec);
  try {
    validate_vocabulary(out.vocabulary);
  } catch (const ModelFileError& e) {
    throw InputError(std::string("the drawings make no usable shape: ") + e.what());
  }
  if (o.steps == 0) {
    prepare(out);
    return out;
  }

  // The fine-tuning pool, as Trainer makes its own: drawings put into their shape's frame at
  // their best turn, exactly as inference sees them.
  const int M = out.config.timesteps;
  const Targets targets = canonical_targets(out.vocabulary, M);
  Rng rng(o.seed * 104729 + 11);
  std::vector<PoolDrawing> pool;
  auto add = [&](const Polyline& line, bool y_down, int shape, int outline) {
    pool.push_back({canonical_observation(out.vocabulary, targets, line, y_down, shape, outline, M), shape, outline});
  };
  for (int s = 0; s < static_cast<int>(out.vocabulary.shapes.size()); ++s)
    for (int i = 0; i < (s == index ? kPoolTaught : kPoolReplay); ++i) {
      HumanStrokeOptions ho;
      ho.roughness = rng.uniform(0.0, model.training.max_roughness);
      ho.y_down = rng.uniform() < 0.5;
      const HumanDrawing h = human_like_drawing(out.vocabulary, s, rng, ho);
      add(positions(h.joined()), ho.y_down, s, h.outline);
    }
  for (const Prepared& d : all)
    for (int k = 0; k < kPoolOwnCopies; ++k) add(d.joined, /*y_down=*/false, index, 0);

  TrainingInfo info = model.training;
  info.steps = o.steps;
  info.seed = o.seed;
  info.lr = 2e-4;
  info.lr_final = 1e-5;
  Trainer trainer(out, info, std::move(pool));
  StepLosses sum;
  int since = 0;
  while (trainer.step_count() < o.steps) {
    const StepLosses l = trainer.step();
    sum.rec += l.rec, sum.d += l.d, sum.g += l.g, ++since;
    const long long step = trainer.step_count();
    if (o.progress && (step % std::max(o.progress_every, 1) == 0 || step == o.steps)) {
      const TeachProgress p{step, o.steps, {sum.rec / since, sum.d / since, sum.g / since}};
      if (!o.progress(p)) throw Error("teaching '" + name + "' was cancelled; the model is unchanged");
      sum = {}, since = 0;
    }
  }
  Model tuned = trainer.snapshot();
  tuned.training = model.training;  // how the model was trained; the fine-tuning is in its vocabulary
  return tuned;
}

Model forget(const Model& model, const std::string& name) {
  const int i = model.vocabulary.find(name);
  if (i < 0) throw InputError("this model knows no shape called '" + name + "' (it knows " + model.vocabulary.names() + ")");
  if (!model.vocabulary.shapes[i].taught)
    throw InputError("'" + name + "' is a built-in shape; only taught shapes can be forgotten");
  Model out = model;
  out.vocabulary.shapes.erase(out.vocabulary.shapes.begin() + i);
  prepare(out);
  return out;
}

}  // namespace gancnmp
