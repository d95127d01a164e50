#include "grouping.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "clean_outline.hpp"
#include "errors.hpp"

namespace gancnmp {

namespace {

constexpr double kPi = 3.14159265358979323846;

void check_group(const std::vector<Stroke>& strokes) {
  if (strokes.empty()) throw InputError("group has no strokes");
  if (strokes.size() > kMaxGroupStrokes)
    throw InputError("group has " + std::to_string(strokes.size()) + " strokes; the limit is " +
                     std::to_string(kMaxGroupStrokes));
  std::size_t total = 0;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (strokes[i].empty()) throw InputError("stroke " + std::to_string(i) + " of the group is empty");
    double last_t = -INFINITY;
    for (const StrokePoint& p : strokes[i]) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::fabs(p.x) > kMaxCoordinate || std::fabs(p.y) > kMaxCoordinate)
        throw InputError("stroke " + std::to_string(i) + " of the group has a coordinate that is not a finite number within +-1e7");
      if (std::isinf(p.t)) throw InputError("stroke " + std::to_string(i) + " of the group has an infinite time");
      if (!std::isnan(p.t)) {
        if (p.t < last_t)
          throw InputError("stroke " + std::to_string(i) + " of the group has a time earlier than the point before it");
        last_t = p.t;
      }
    }
    total += strokes[i].size();
  }
  if (total > kMaxStrokePoints)
    throw InputError("group has " + std::to_string(total) + " points; the limit is " + std::to_string(kMaxStrokePoints));
}

Point2 first(const Stroke& s) { return {s.front().x, s.front().y}; }
Point2 last(const Stroke& s) { return {s.back().x, s.back().y}; }

Polyline bounding_corners(const std::vector<Stroke>& strokes) {
  Polyline all;
  for (const Stroke& s : strokes)
    for (const StrokePoint& p : s) all.push_back({p.x, p.y});
  return all;
}

// Which strokes of a group are smaller than kDecorationSize of its extent: a dot, an eye, a
// short tick (outline_strokes leaves them out, dotted_stroke looks for them).
std::vector<char> decoration_sized(const std::vector<Stroke>& strokes) {
  const double size = extent(bounding_corners(strokes));
  std::vector<char> small(strokes.size());
  for (std::size_t i = 0; i < strokes.size(); ++i)
    small[i] = extent(bounding_corners({strokes[i]})) < kDecorationSize * size;
  return small;
}

}  // namespace

std::vector<int> outline_strokes(const std::vector<Stroke>& strokes) {
  check_group(strokes);
  const double size = extent(bounding_corners(strokes));
  const std::vector<char> small = decoration_sized(strokes);
  std::vector<int> outline;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (small[i]) continue;
    Polyline others;
    for (std::size_t j = 0; j < strokes.size(); ++j)
      if (j != i && !small[j])
        for (const StrokePoint& p : strokes[j]) others.push_back({p.x, p.y});
    // A share of the stroke's length, at even steps: a device's samples bunch where the pen
    // slowed (and a simplified stroke keeps only its corners), which says nothing of where the
    // stroke lies.
    const Polyline even = resample_open(positions(strokes[i]), kInsideSamples);
    std::size_t inside = 0;
    for (double d : depths_inside(convex_hull(others), even)) inside += d >= kInsideMargin * size;
    if (static_cast<double>(inside) < kInsideShare * static_cast<double>(even.size())) outline.push_back(static_cast<int>(i));
  }
  return outline;
}

bool dotted_stroke(const std::vector<Stroke>& strokes) {
  check_group(strokes);
  if (strokes.size() < 2) return false;
  const std::vector<char> small = decoration_sized(strokes);
  int big = -1;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (small[i]) continue;
    if (big >= 0) return false;  // a second stroke of the mark's own size: no dot
    big = static_cast<int>(i);
  }
  if (big < 0) return false;
  const Point2 a = first(strokes[static_cast<std::size_t>(big)]), b = last(strokes[static_cast<std::size_t>(big)]);
  const double chord = distance(a, b), cone = std::tan(kDotConeDeg * kPi / 180);
  if (!(chord > 0)) return false;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (static_cast<int>(i) == big) continue;
    Point2 c{0, 0};  // the dot's centre: the mean of its points
    for (const StrokePoint& p : strokes[i]) c.x += p.x / strokes[i].size(), c.y += p.y / strokes[i].size();
    for (int at_b = 0; at_b < 2; ++at_b) {
      const Point2 end = at_b ? b : a, other = at_b ? a : b;
      const double ux = (end.x - other.x) / chord, uy = (end.y - other.y) / chord;
      const double along = (c.x - end.x) * ux + (c.y - end.y) * uy;
      const double across = std::fabs((c.x - end.x) * uy - (c.y - end.y) * ux);
      if (along > 0 && distance(c, end) <= kDotReach * chord && across <= along * cone)
        return true;
    }
  }
  return false;
}

std::vector<char> retraced_strokes(const std::vector<Stroke>& strokes) {
  check_group(strokes);
  const double near = kRetraceDistance * extent(bounding_corners(strokes));
  std::vector<Polyline> even(strokes.size());
  std::vector<double> length(strokes.size());
  std::vector<std::size_t> longest_first(strokes.size());
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    even[i] = resample_open(positions(strokes[i]), kRetraceSamples);
    length[i] = path_length(even[i]), longest_first[i] = i;
  }
  std::stable_sort(longest_first.begin(), longest_first.end(),
                   [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });
  // The longer strokes first: of a line drawn twice over, the fuller one stays. A stroke is
  // measured against the strokes kept, never against one left out (two retraces of each other
  // both left out would leave nothing).
  std::vector<char> retraced(strokes.size(), 0);
  std::vector<std::size_t> kept;
  const int may_miss = static_cast<int>((1 - kRetraceShare) * kRetraceSamples);
  for (std::size_t i : longest_first) {
    int missed = 0;  // points away from every stroke kept; past may_miss it is no retrace
    // (near for its own size too: a small arrowhead drawn at a shaft's end lies within the
    // group's reach of it, but turns away from it by half its own size)
    const double reach = std::min(near, kRetraceOwnShare * extent(even[i]));
    for (const Point2& p : even[i]) {
      bool along = false;
      for (std::size_t k = 0; k < kept.size() && !along; ++k) along = distance_to_polyline(p, even[kept[k]]) <= reach;
      if (!along && ++missed > may_miss) break;
    }
    if (!kept.empty() && missed <= may_miss)
      retraced[i] = 1;
    else
      kept.push_back(i);
  }
  return retraced;
}

namespace {

// Every stroke of a group at kRetraceSamples even steps, all in one list.
Polyline even_ink(const std::vector<Stroke>& strokes) {
  Polyline ink;
  for (const Stroke& s : strokes) {
    const Polyline even = resample_open(positions(s), kRetraceSamples);
    ink.insert(ink.end(), even.begin(), even.end());
  }
  return ink;
}

// The ink's main axis: its mean and the unit direction of least squares.
std::pair<Point2, Point2> main_axis(const Polyline& ink) {
  Point2 mean{0, 0};
  for (const Point2& p : ink) mean.x += p.x / ink.size(), mean.y += p.y / ink.size();
  Spread spread;
  for (const Point2& p : ink) spread.add({p.x - mean.x, p.y - mean.y});
  const double axis = spread.main_axis();
  return {mean, {std::cos(axis), std::sin(axis)}};
}

}  // namespace

std::optional<Stroke> band_midline(const std::vector<Stroke>& strokes) {
  check_group(strokes);
  const Polyline ink = even_ink(strokes);
  const auto [mean, along] = main_axis(ink);
  // u along the axis, v across it (a quarter turn counter-clockwise from it)
  std::vector<double> u(ink.size()), v(ink.size());
  double u_lo = INFINITY, u_hi = -INFINITY, v_lo = INFINITY, v_hi = -INFINITY;
  for (std::size_t i = 0; i < ink.size(); ++i) {
    const double x = ink[i].x - mean.x, y = ink[i].y - mean.y;
    u[i] = x * along.x + y * along.y, v[i] = y * along.x - x * along.y;
    u_lo = std::min(u_lo, u[i]), u_hi = std::max(u_hi, u[i]), v_lo = std::min(v_lo, v[i]), v_hi = std::max(v_hi, v[i]);
  }
  const double length = u_hi - u_lo;
  if (!(length > 0) || v_hi - v_lo > kBandWidth * length) return std::nullopt;
  std::vector<double> sum_u(kBandSteps, 0), sum_v(kBandSteps, 0);
  std::vector<int> count(kBandSteps, 0);
  for (std::size_t i = 0; i < ink.size(); ++i) {
    const int step = std::min(kBandSteps - 1, static_cast<int>((u[i] - u_lo) / length * kBandSteps));
    sum_u[step] += u[i], sum_v[step] += v[i], ++count[step];
  }
  // A step without ink is a gap along the band: marks apart (an exclamation mark's dot below
  // its line, a dashed line), not one line drawn in pieces that overlap or meet.
  if (std::find(count.begin(), count.end(), 0) != count.end()) return std::nullopt;
  Stroke midline;
  for (int step = 0; step < kBandSteps; ++step) {
    const double bu = sum_u[step] / count[step], bv = sum_v[step] / count[step];
    midline.push_back({mean.x + bu * along.x - bv * along.y, mean.y + bu * along.y + bv * along.x, NAN});
  }
  if (distance(first(strokes.front()), last(midline)) < distance(first(strokes.front()), first(midline)))
    std::reverse(midline.begin(), midline.end());
  return midline;
}

namespace {

// A stroke of the chain: which one, and whether it is run backwards.
struct ChainLink {
  std::size_t stroke;
  bool reversed;
};

Point2 start_of(const Stroke& s, bool reversed) { return reversed ? last(s) : first(s); }
Point2 end_of(const Stroke& s, bool reversed) { return reversed ? first(s) : last(s); }

// How far the pen goes from a to b, a jump back to a junction (where three or more stroke ends
// meet, within `near`) counted at kAlongInk for the stretches of it (at kJumpSamples) within
// `near` of some stroke's ink. An arrow drawn as a shaft and two barbs, each barb from the tip
// outwards, starts its second barb back at the tip: that jump runs back along the first barb,
// ink already drawn; the jump from the first barb's end across to the second's, shorter in
// plain distance when the head is wide, draws a side nobody drew and closes the head into a
// triangle (a wide-headed arrow in three strokes had confidence 0.39, in two 1.00). Not for
// nothing: run back along the whole shaft to the tip, the same head would follow the shaft
// drawn backwards (a tie that a pixel of noise broke, confidence 0.21). Elsewhere a jump is its
// length: a closed outline drawn in pieces (two ends at each corner) is joined across its gaps,
// not back along its sides (jumps along ink counted so everywhere, Quick, Draw! triangles in
// several strokes fell from 90% named rightly to 57%).
constexpr int kJumpSamples = 8;
constexpr double kAlongInk = 0.5;
double jump_travel(Point2 a, Point2 b, const std::vector<Polyline>& ink, const Polyline& ends, double near) {
  const double length = distance(a, b);
  if (length <= near) return length;
  int meeting = 0;
  for (const Point2& e : ends) meeting += distance(e, b) <= near;
  if (meeting < 3) return length;
  int bare = 0;
  for (int k = 0; k < kJumpSamples; ++k) {
    const double f = (k + 0.5) / kJumpSamples;
    const Point2 p{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
    bool along = false;
    for (std::size_t s = 0; s < ink.size() && !along; ++s) along = distance_to_polyline(p, ink[s]) <= near;
    bare += !along;
  }
  return length * (bare + kAlongInk * (kJumpSamples - bare)) / kJumpSamples;
}

// Every pen-up jump between the strokes' ends, jump_travel: jumps[(i * 2 + rev_i) * 2n + j * 2 +
// rev_j] from stroke i's end (run as rev_i) to stroke j's start (run as rev_j).
std::vector<double> jump_travels(const std::vector<Stroke>& strokes) {
  const std::size_t n = strokes.size();
  std::vector<Polyline> ink;
  Polyline ends;
  for (const Stroke& s : strokes) ink.push_back(positions(s)), ends.push_back(first(s)), ends.push_back(last(s));
  const double near = kRetraceDistance * extent(bounding_corners(strokes));
  std::vector<double> jump(4 * n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (const bool ri : {false, true})
      for (std::size_t j = 0; j < n; ++j)
        for (const bool rj : {false, true})
          if (i != j) jump[(i * 2 + ri) * 2 * n + j * 2 + rj] = jump_travel(end_of(strokes[i], ri), start_of(strokes[j], rj), ink, ends, near);
  return jump;
}

// The order and directions that draw all strokes with the least pen-up travel (the sum of
// jump_travel for the jumps between one stroke's end and the next one's start), and
// that travel: exact over every order and direction (dynamic programming over the sets of
// strokes used), from any stroke or (from_first) from the first one, run either way (forwards
// when that is as short); `jump` is jump_travels(strokes).
std::pair<std::vector<ChainLink>, double> shortest_chain(const std::vector<Stroke>& strokes, const std::vector<double>& jump,
                                                         bool from_first) {
  const std::size_t n = strokes.size(), states = (std::size_t{1} << n) * n * 2;
  // cost[(set * n + stroke) * 2 + reversed]: the least travel drawing `set`, ending with `stroke`
  std::vector<double> cost(states, INFINITY);
  std::vector<std::size_t> from(states, states);
  const auto at = [n](std::size_t set, std::size_t i, bool rev) { return (set * n + i) * 2 + rev; };
  // Of chains as short, the one that runs its first stroke as it was drawn, and takes the
  // strokes in the order drawn: turning the first round, and each step back to a stroke drawn
  // earlier, costs a hair. (An arrow's two barbs are as short a way round either way; without
  // the order, which came first hung on rounding, native and WASM apart by 0.7 px.)
  const double hair = 1e-9 * extent(bounding_corners(strokes));
  for (std::size_t i = 0; i < (from_first ? 1 : n); ++i)
    for (const bool rev : {false, true}) cost[at(std::size_t{1} << i, i, rev)] = rev ? hair : 0;
  for (std::size_t set = 1; set < (std::size_t{1} << n); ++set)
    for (std::size_t i = 0; i < n; ++i)
      for (const bool rev : {false, true}) {
        const double c = cost[at(set, i, rev)];
        if (!std::isfinite(c)) continue;
        for (std::size_t j = 0; j < n; ++j) {
          if (set >> j & 1) continue;
          for (const bool rj : {false, true}) {
            const std::size_t to = at(set | std::size_t{1} << j, j, rj);
            const double d = c + jump[(i * 2 + rev) * 2 * n + j * 2 + rj] + (j < i ? hair : 0);
            if (d < cost[to]) cost[to] = d, from[to] = at(set, i, rev);
          }
        }
      }
  const std::size_t all = (std::size_t{1} << n) - 1;
  std::size_t best = at(all, 0, false);
  for (std::size_t i = 0; i < n; ++i)
    for (const bool rev : {false, true})
      if (cost[at(all, i, rev)] < cost[best]) best = at(all, i, rev);
  std::vector<ChainLink> chain;
  for (std::size_t s = best; s < states; s = from[s]) chain.push_back({s / 2 % n, (s & 1) != 0});
  std::reverse(chain.begin(), chain.end());
  return {chain, cost[best]};
}

// Many strokes: each next stroke is the one whose end is nearest to the chain's end, turned
// round as needed; the chain itself may be turned round once, for its second stroke.
std::vector<ChainLink> nearest_next_chain(const std::vector<Stroke>& strokes) {
  std::vector<ChainLink> chain{{0, false}};
  std::vector<char> used(strokes.size(), 0);
  used[0] = 1;
  for (std::size_t step = 1; step < strokes.size(); ++step) {
    double best = INFINITY;
    std::size_t best_j = 0;
    bool flip_chain = false, flip_next = false;
    for (std::size_t j = 0; j < strokes.size(); ++j) {
      if (used[j]) continue;
      for (int side = 0; side < (step == 1 ? 2 : 1); ++side) {
        const Point2 end = side ? start_of(strokes[0], chain[0].reversed) : end_of(strokes[chain.back().stroke], chain.back().reversed);
        for (const bool rev : {false, true}) {
          const double d = distance(end, start_of(strokes[j], rev));
          if (d < best) best = d, best_j = j, flip_chain = side == 1, flip_next = rev;
        }
      }
    }
    if (flip_chain) chain[0].reversed = !chain[0].reversed;
    chain.push_back({best_j, flip_next});
    used[best_j] = 1;
  }
  return chain;
}

// Where a stroke's tail (its last kOvershootShare of its length) crosses the next one's head
// (its first kOvershootShare), as the chain runs them: the segments' indices and the point.
struct CornerCrossing {
  std::size_t tail_segment, head_segment;
  Point2 at;
};
std::optional<CornerCrossing> tail_crosses_head(const Stroke& a, const Stroke& b) {
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  const double a_reach = kOvershootShare * path_length(positions(a)), b_reach = kOvershootShare * path_length(positions(b));
  std::optional<CornerCrossing> nearest;
  double nearest_travel = INFINITY;  // ink past the crossing, both strokes: the corner's overshoot
  double a_back = 0;
  for (std::size_t i = a.size() - 1; i-- > 0 && a_back <= a_reach;) {
    const Point2 a0{a[i].x, a[i].y}, a1{a[i + 1].x, a[i + 1].y};
    double b_on = 0;
    for (std::size_t j = 0; j + 1 < b.size() && b_on <= b_reach; ++j) {
      const Point2 b0{b[j].x, b[j].y}, b1{b[j + 1].x, b[j + 1].y};
      if (const std::optional<Point2> x = segments_cross(a0, a1, b0, b1)) {
        const double travel = a_back + distance(*x, a1) + b_on + distance(b0, *x);
        if (travel < nearest_travel) nearest_travel = travel, nearest = CornerCrossing{i, j, *x};
      }
      b_on += distance(b0, b1);
    }
    a_back += distance(a0, a1);
  }
  return nearest;
}

void trim_crossed_corners(std::vector<Stroke>& runs) {
  const std::size_t n = runs.size();
  if (n < 2) return;
  // (head[k], tail[k]: where run k is cut at its start and at its end, if anywhere)
  std::vector<std::optional<CornerCrossing>> head(n), tail(n);
  // The last with the first too (a loop's closing corner), but of two strokes only where the
  // first runs into the second: round the loop as well, one more real Quick, Draw! drawing of
  // two strokes was lost.
  for (std::size_t k = 0; k < (n == 2 ? 1 : n); ++k) {
    const std::size_t next = (k + 1) % n;
    if (const std::optional<CornerCrossing> x = tail_crosses_head(runs[k], runs[next])) tail[k] = x, head[next] = x;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Stroke& r = runs[k];
    const std::size_t from = head[k] ? head[k]->head_segment + 1 : 0;
    const std::size_t to = tail[k] ? tail[k]->tail_segment : r.size() - 1;
    if (from > to + 1) continue;  // a stroke cut at both ends past each other: left whole
    Stroke kept;
    if (head[k]) kept.push_back({head[k]->at.x, head[k]->at.y, NAN});
    kept.insert(kept.end(), r.begin() + static_cast<long>(from), r.begin() + static_cast<long>(to) + 1);
    if (tail[k]) kept.push_back({tail[k]->at.x, tail[k]->at.y, NAN});
    runs[k] = std::move(kept);
  }
}

}  // namespace

Stroke join_strokes(const std::vector<Stroke>& all) {
  // A stroke drawn over the others adds no outline: joined, it would go back along it.
  const std::vector<char> retraced = retraced_strokes(all);
  std::vector<Stroke> strokes;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (!retraced[i]) strokes.push_back(all[i]);
  // People draw a shape's sides in any order and direction (a square's two horizontal sides,
  // then the two vertical ones; a hexagon's left half from the top, then its right half): the
  // strokes are chained in the order and directions with the least pen-up travel, which a
  // chain built stroke by stroke from the first can miss (it takes whichever end is nearest
  // now, and is left with long jumps across the shape to the strokes it passed by).
  // The chain starts where the pen did, with the first stroke (turned round if the next one
  // fits its start), unless that costs more than kChainStartSlack of the group's extent in
  // pen-up travel.
  std::vector<ChainLink> chain;
  if (strokes.size() <= kExactChainStrokes) {
    const std::vector<double> jumps = jump_travels(strokes);
    const auto [from_first, first_travel] = shortest_chain(strokes, jumps, true);
    const auto [from_any, any_travel] = shortest_chain(strokes, jumps, false);
    chain = first_travel <= any_travel + kChainStartSlack * extent(bounding_corners(strokes)) ? from_first : from_any;
  } else {
    chain = nearest_next_chain(strokes);
  }
  std::vector<Stroke> runs;  // each stroke as the chain runs it
  for (const ChainLink& link : chain) {
    const Stroke& s = strokes[link.stroke];
    runs.push_back(link.reversed ? Stroke(s.rbegin(), s.rend()) : s);
  }
  trim_crossed_corners(runs);
  Stroke joined;
  for (const Stroke& run : runs) joined.insert(joined.end(), run.begin(), run.end());
  for (StrokePoint& p : joined) p.t = NAN;
  return joined;
}

bool group_is_closed(const std::vector<Stroke>& group, const GroupingRule& rule) {
  const Stroke joined = join_strokes(group);
  const Polyline line = positions(joined);
  const double size = extent(line);
  if (size <= 0 || line.size() < 3) return false;
  // Ends close together around some area (a line drawn back and forth encloses none).
  return distance(line.front(), line.back()) < rule.closed_gap * size &&
         std::fabs(signed_area(line)) > 0.05 * size * size;
}

namespace {

// Where an open stroke bent into a V turns (an arrow's head drawn in one stroke: barb, tip,
// barb), when it turns at least kTipTurnDeg there, between the chords kTipReach of its length
// either side, with kTipArm of its length or more on each side; none for a stroke without
// such a turn (a line, a curve, a loop).
constexpr int kTipSamples = 32, kTipReach = 4;
constexpr double kTipTurnDeg = 60, kTipArm = 0.2;
std::optional<Point2> v_tip(const Stroke& stroke) {
  const Polyline line = positions(stroke);
  if (line.size() < 3 || path_length(line) <= 0) return std::nullopt;
  const Polyline p = resample_open(line, kTipSamples + 1);
  const int first_i = static_cast<int>(std::ceil(kTipArm * kTipSamples)), last_i = kTipSamples - first_i;
  double best = kTipTurnDeg;
  std::optional<Point2> tip;
  for (int i = std::max(first_i, kTipReach); i <= std::min(last_i, kTipSamples - kTipReach); ++i) {
    const double turn = turn_deg(p[i - kTipReach], p[i], p[i + kTipReach]);
    if (turn >= best) best = turn, tip = p[i];
  }
  return tip;
}

// Whether the next stroke (`b`: taken at kOverlapSamples even steps) starts on the last
// kOverlapShare of `s` (within kOnInk of the size of that ink) and runs on the way `s` ran there
// (within kOverlapTurnDeg): the next stroke of a shape sketched in overlapping strokes, begun
// back along the last one (each arc of a circle drawn so). Each stroke either way round, so
// that either end of either stroke may be the one.
constexpr int kOverlapSamples = 40;
constexpr double kOverlapShare = 0.5, kOnInk = 0.05, kOverlapTurnDeg = 45;
bool runs_on_from(const Stroke& s, const Polyline& b, double size) {
  const Polyline a = resample_open(positions(s), kOverlapSamples + 1);
  const int from = static_cast<int>((1 - kOverlapShare) * kOverlapSamples), ahead = kOverlapSamples / 10;
  for (bool a_reversed : {false, true})
    for (bool b_reversed : {false, true}) {
      auto at = [](const Polyline& p, bool reversed, int i) { return p[reversed ? p.size() - 1 - i : i]; };
      const Point2 start = at(b, b_reversed, 0), on = at(b, b_reversed, ahead);
      for (int i = from; i < kOverlapSamples; ++i) {
        const Point2 p = at(a, a_reversed, i), q = at(a, a_reversed, i + 1);
        if (distance_to_polyline(start, {p, q}) > kOnInk * size) continue;
        // (the turn from s's direction there to next's: 180 - the angle at `start` of p, start, on)
        const Point2 behind{start.x - (q.x - p.x), start.y - (q.y - p.y)};
        if (turn_deg(behind, start, on) <= kOverlapTurnDeg) return true;
      }
    }
  return false;
}

}  // namespace

bool continues_group(const std::vector<Stroke>& group, const Stroke& next, const GroupingRule& rule) {
  if (group.empty() || next.empty()) return false;
  check_group(group);
  check_group({next});
  if (group_is_closed(group, rule)) return false;
  // A stroke closed by itself is a shape of its own (a house's body drawn after its roof: joined,
  // the two were one loop, a circle or a hexagon, in 3 of 20 synthetic houses), not the next
  // part of one in progress.
  if (group_is_closed({next}, rule)) return false;
  const double t_end = group.back().back().t, t_next = next.front().t;
  if (std::isfinite(t_end) && std::isfinite(t_next) && t_next - t_end > rule.max_pause_ms) return false;
  const double size = std::max(extent(bounding_corners(group)), extent(bounding_corners({next})));
  // Where the strokes of the shape in progress begin and end: a stroke of the same shape starts
  // or ends at one of them (a square's second L at the first's end, an arrow's second barb at
  // the tip where the shaft ended).
  // Or a head drawn in one stroke has its tip there (its ends, the barbs, are a quarter to a half
  // of the arrow's length back from the shaft's end: the shaft and head were two shapes).
  std::vector<Point2> meets{first(next), last(next)};
  if (const std::optional<Point2> tip = v_tip(next)) meets.push_back(*tip);
  double gap = INFINITY;
  for (const Stroke& s : group)
    for (Point2 a : {first(s), last(s)})
      for (Point2 b : meets) gap = std::min(gap, distance(a, b));
  if (gap < rule.join_distance * size) return true;
  const Polyline steps = resample_open(positions(next), kOverlapSamples + 1);
  for (const Stroke& s : group)
    if (runs_on_from(s, steps, size)) return true;
  return false;
}

std::vector<std::vector<int>> group_strokes(const std::vector<Stroke>& strokes, const GroupingRule& rule) {
  if (strokes.size() > 4 * kMaxGroupStrokes)
    throw InputError("drawing has " + std::to_string(strokes.size()) + " strokes; the limit is " +
                     std::to_string(4 * kMaxGroupStrokes));
  std::vector<std::vector<int>> groups;
  std::vector<Stroke> current;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (strokes[i].empty()) throw InputError("stroke " + std::to_string(i) + " is empty");
    if (!current.empty() && current.size() < kMaxGroupStrokes && continues_group(current, strokes[i], rule)) {
      current.push_back(strokes[i]);
      groups.back().push_back(static_cast<int>(i));
    } else {
      current = {strokes[i]};
      groups.push_back({static_cast<int>(i)});
    }
  }
  return groups;
}

namespace {
// Whether every corner of a closed result (trajectory_corners) lies within kCornerInkReach of its
// extent of a point of the strokes `members` of `strokes`: strokes drawn apart that are one
// polygon meet at its corners, marks along its sides (a dashed outline, the corners of an
// octagon, which lie on a square turned 45 degrees) do not.
bool corners_drawn_by(const Polyline& outline, const std::vector<Stroke>& strokes, const std::vector<int>& members) {
  const double reach = kCornerInkReach * extent(outline);
  const Polyline loop = resample_closed(outline, 200);
  for (const double at : trajectory_corners(outline, true)) {
    const Point2 corner = point_on_loop(loop, at);
    bool near = false;
    for (const int m : members)
      for (const StrokePoint& p : strokes[static_cast<std::size_t>(m)]) near = near || distance(corner, {p.x, p.y}) <= reach;
    if (!near) return false;
  }
  return true;
}

// Whether a point `on` the straight path `line` (a line's result: its two ends) lies at least
// kCrossedMiddle of its length from both of its ends.
bool in_middle(const Polyline& line, Point2 on) {
  const double along = distance(line.front(), on) / std::max(distance(line.front(), line.back()), 1e-12);
  return along >= kCrossedMiddle && along <= 1 - kCrossedMiddle;
}

// Whether two straight paths cross in both of their middles.
bool cross_in_middles(const Polyline& a, const Polyline& b) {
  const std::optional<Point2> x = segments_cross(a.front(), a.back(), b.front(), b.back());
  return x && in_middle(a, *x) && in_middle(b, *x);
}

// Whether `end` lies within `reach` of the straight path `line`, beside its middle.
bool on_middle(Point2 end, const Polyline& line, double reach) {
  const Point2 foot = nearest_on_segment(end, line.front(), line.back());
  return in_middle(line, foot) && distance(end, foot) <= reach;
}

// Whether strokes a and b of `strokes` (the drawing, in order) were drawn soon after each other:
// fewer than `reach` strokes apart, and the later one begun within rule.max_pause_ms of the
// earlier one's end where both times are known.
bool drawn_soon_after(const std::vector<Stroke>& strokes, std::size_t a, std::size_t b, std::size_t reach,
                      const GroupingRule& rule) {
  const std::size_t i = std::min(a, b), j = std::max(a, b);
  const double pause = strokes[j].front().t - strokes[i].back().t;  // (NaN when either is unknown)
  return j - i < reach && !(pause > rule.max_pause_ms);
}

// A straight open mark of one stroke of `strokes`: its path is its two ends.
bool line_of_one_stroke(const DrawingShape& d, const std::vector<Stroke>& strokes) {
  return d.result && !d.result->closed && d.result->points.size() == 2 && d.strokes.size() == 1 &&
         static_cast<std::size_t>(d.strokes[0]) < strokes.size();
}
}  // namespace

void leave_crossed_lines(std::vector<DrawingShape>& shapes, const std::vector<Stroke>& strokes, std::size_t reach,
                         const GroupingRule& rule) {
  auto line = [&](const DrawingShape& d) { return line_of_one_stroke(d, strokes); };
  auto soon_after = [&](const DrawingShape& a, const DrawingShape& b) {
    return drawn_soon_after(strokes, static_cast<std::size_t>(a.strokes[0]), static_cast<std::size_t>(b.strokes[0]), reach, rule);
  };
  std::vector<char> crossed(shapes.size(), 0);
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (std::size_t j = i + 1; j < shapes.size(); ++j)
      if (line(shapes[i]) && line(shapes[j]) && soon_after(shapes[i], shapes[j]) &&
          cross_in_middles(shapes[i].result->points, shapes[j].result->points))
        crossed[i] = crossed[j] = 1;
  // A line whose two ends each join another line at its middle (an H's bar, an I's stem).
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (!line(shapes[i])) continue;
    const Polyline& bar = shapes[i].result->points;
    const double reach = kJoinReach * distance(bar.front(), bar.back());
    std::vector<std::size_t> at[2];  // the lines each end joins
    for (std::size_t j = 0; j < shapes.size(); ++j)
      if (j != i && line(shapes[j]) && soon_after(shapes[i], shapes[j]))
        for (int e = 0; e < 2; ++e)
          if (on_middle(e ? bar.back() : bar.front(), shapes[j].result->points, reach)) at[e].push_back(j);
    for (std::size_t a : at[0])
      for (std::size_t b : at[1])
        if (a != b) crossed[i] = crossed[a] = crossed[b] = 1;
  }
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (crossed[i]) shapes[i].result->confidence = 0;
}

void leave_lines_on_drawings(std::vector<DrawingShape>& shapes, const std::vector<Stroke>& strokes, std::size_t reach,
                             const GroupingRule& rule) {
  // (left before this rule: the answer does not depend on the order of the shapes)
  std::vector<char> as_drawn(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) as_drawn[i] = !shapes[i].result || shapes[i].result->confidence < kConfident;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    DrawingShape& d = shapes[i];
    if (!line_of_one_stroke(d, strokes) || as_drawn[i]) continue;
    const std::size_t own = static_cast<std::size_t>(d.strokes[0]);
    const Point2 ends[2] = {first(strokes[own]), last(strokes[own])};
    const Polyline own_ink = positions(strokes[own]);
    const double near = kJoinReach * distance(d.result->points.front(), d.result->points.back());
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      if (!as_drawn[j]) continue;
      for (int k : shapes[j].strokes) {
        const std::size_t at = static_cast<std::size_t>(k);
        if (at >= strokes.size() || !drawn_soon_after(strokes, own, at, reach, rule)) continue;
        const Polyline ink = positions(strokes[at]);
        for (const Point2& e : ends)
          if (distance_to_polyline(e, ink) <= near) d.result->confidence = 0;
        // (or the other's V tip on the line: a K's "<" meets its stem with its corner)
        if (const std::optional<Point2> tip = v_tip(strokes[at]))
          if (distance_to_polyline(*tip, own_ink) <= near) d.result->confidence = 0;
      }
    }
  }
}

std::vector<DrawingShape> correct_drawing(const Model& model, const std::vector<Stroke>& strokes, const ShapeOptions& o,
                                          const GroupingRule& rule) {
  std::vector<DrawingShape> out;
  auto correct_one = [&](const std::vector<int>& members) {
    DrawingShape d;
    d.strokes = members;
    std::vector<Stroke> group;
    for (int i : members) group.push_back(strokes[i]);
    try {
      d.result = correct_group(model, group, o);
    } catch (const InputError& e) {
      d.error = e.what();  // e.g. a one-point dot: it stays as drawn
    }
    return d;
  };
  // (a letter's stroke and dot: no shape, nor its stroke alone)
  auto dotted_group = [&](const std::vector<int>& members) {
    std::vector<Stroke> group;
    for (int i : members) group.push_back(strokes[i]);
    return dotted_stroke(group);
  };
  // A closed shape's sides drawn in an order where one does not meet the one before (a box's
  // top, then its bottom, then its two sides) start a new group there: two groups one after
  // the other, at most one of them a closed shape (a line; three sides, a square or not sure
  // enough of one), that together are one, standing for all their strokes (and the same shape
  // as the one that was), are that shape; soon enough after each other, as group_strokes asks
  // of a shape's strokes. (Two shapes side by side, a house's roof and body, stay two.)
  // Longer runs of open marks, up to kMergedRun groups (a hexagon's top, its bottom, then its
  // sides in two runs), are one shape the same way, the longest such run first, when its
  // corners are drawn (corners_drawn_by) and the open groups drawn soon before and after it (up
  // to kMergedRun each way) do not take the shape away: joined on one by one, it is still that
  // shape, for all the strokes or some. (Else the run was part of something more: four of the
  // eight sides of an octagon drawn side by side are a square, five or six a hexagon, and the
  // last three lines of a hash sign a square.)
  std::vector<std::vector<int>> groups = group_strokes(strokes, rule);
  std::vector<DrawingShape> wholes;
  for (const std::vector<int>& g : groups) wholes.push_back(correct_one(g));
  auto closed_shape = [](const DrawingShape& d) { return d.result && d.result->closed && d.result->confidence >= kConfident; };
  auto soon_after = [&](std::size_t g) {  // group g + 1 begun soon after group g ended
    const double t_end = strokes[groups[g].back()].back().t, t_next = strokes[groups[g + 1].front()].front().t;
    return !(std::isfinite(t_end) && std::isfinite(t_next) && t_next - t_end > rule.max_pause_ms);
  };
  auto strokes_of = [&](std::size_t from, std::size_t to) {
    std::vector<int> run;
    for (std::size_t k = from; k <= to; ++k) run.insert(run.end(), groups[k].begin(), groups[k].end());
    return run;
  };
  // Whether a run of three groups or more (i..j, its strokes `run`), together `shape`, is that
  // shape drawn out of order, not part of something more: its corners drawn, and the open groups
  // drawn soon before and after it, joined on one by one, still that shape.
  auto run_stands = [&](std::size_t i, std::size_t j, const std::vector<int>& run, const ShapeResult& shape) {
    if (!corners_drawn_by(shape.points, strokes, run)) return false;
    auto still = [&](std::size_t from, std::size_t to) {
      const std::vector<int> on_run = strokes_of(from, to);
      if (on_run.size() > kMaxGroupStrokes) return true;  // (no more may join)
      const DrawingShape on = correct_one(on_run);
      return closed_shape(on) && on.result->shape == shape.shape;
    };
    for (std::size_t e = j + 1; e < groups.size() && e - j <= kMergedRun && soon_after(e - 1) && !closed_shape(wholes[e]); ++e)
      if (!still(i, e)) return false;
    for (std::size_t b = i; b > 0 && i - (b - 1) <= kMergedRun && soon_after(b - 1) && !closed_shape(wholes[b - 1]); --b)
      if (!still(b - 1, j)) return false;
    return true;
  };
  for (std::size_t i = 0; i + 1 < groups.size();) {
    // How far a run from group i may reach: each group soon after the one before, within the
    // strokes a group may have; open marks only beyond a pair.
    std::size_t last = i, count = groups[i].size();
    int closed = closed_shape(wholes[i]) ? 1 : 0;
    while (last + 1 < groups.size() && last + 1 - i < kMergedRun && soon_after(last) &&
           count + groups[last + 1].size() <= kMaxGroupStrokes) {
      const int closed_next = closed + (closed_shape(wholes[last + 1]) ? 1 : 0);
      if (closed_next > (last + 1 - i == 1 ? 1 : 0)) break;
      closed = closed_next, count += groups[last + 1].size(), ++last;
    }
    bool merged_run = false;
    for (std::size_t j = last; j > i && !merged_run; --j) {  // the longest run first
      std::string was;
      for (std::size_t k = i; k <= j; ++k)
        if (closed_shape(wholes[k])) was = wholes[k].result->shape;
      std::vector<int> run = strokes_of(i, j);
      DrawingShape merged = correct_one(run);
      if (!(closed_shape(merged) && merged.result->strokes.empty() && (was.empty() || merged.result->shape == was))) continue;
      if (j - i >= 2 && !run_stands(i, j, run, *merged.result)) continue;
      groups[i] = std::move(run), wholes[i] = std::move(merged);
      groups.erase(groups.begin() + static_cast<long>(i) + 1, groups.begin() + static_cast<long>(j) + 1);
      wholes.erase(wholes.begin() + static_cast<long>(i) + 1, wholes.begin() + static_cast<long>(j) + 1);
      merged_run = true;
    }
    if (!merged_run) ++i;  // (merged: the groups after it may complete it further)
  }
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const std::vector<int>& g = groups[gi];
    DrawingShape whole = std::move(wholes[gi]);
    // Strokes that joined but make no shape together (two lines meeting at a corner) may each
    // be one on their own; unless one of them is no shape either (a D's or a P's bowl, a j's
    // hook, a scribble drawn on from a line's end): then they are one drawing, left as drawn
    // whole, as the page leaves a group that makes no shape. (A D's stem straightened beside
    // its bowl as drawn was half a letter corrected: `realeval --written` split 71.4 -> 78.6%.)
    if (g.size() > 1 && (!whole.result || whole.result->confidence < kConfident) && !dotted_group(g)) {
      std::vector<DrawingShape> parts;
      for (int i : g) parts.push_back(correct_one({i}));
      const bool drawing = std::any_of(parts.begin(), parts.end(), [](const DrawingShape& d) {
        return d.result && d.result->confidence < kConfident;
      });
      for (DrawingShape& d : parts) {
        if (drawing && d.result) d.result->confidence = 0;
        out.push_back(std::move(d));
      }
    } else if (whole.result && !whole.result->strokes.empty()) {
      // The shape stands for some of the group's strokes (its outline); the others (a gem's
      // facets, a dot) are shapes or strokes of their own.
      std::vector<char> in_shape(g.size(), 0);
      for (int k : whole.result->strokes) in_shape[static_cast<std::size_t>(k)] = 1;
      whole.strokes.clear();
      for (std::size_t k = 0; k < g.size(); ++k)
        if (in_shape[k]) whole.strokes.push_back(g[k]);
      whole.result->strokes = whole.strokes;
      out.push_back(std::move(whole));
      for (std::size_t k = 0; k < g.size(); ++k)
        if (!in_shape[k]) out.push_back(correct_one({g[k]}));
    } else {
      out.push_back(std::move(whole));
    }
  }
  leave_crossed_lines(out, strokes, kMergedRun, rule);
  leave_lines_on_drawings(out, strokes, kMergedRun, rule);
  return out;
}

namespace {
// Whether a stroke of the group that `outline` leaves out is of a decoration's size or more.
bool has_big_stroke_left_out(const std::vector<Stroke>& strokes, const std::vector<int>& outline) {
  const std::vector<char> small = decoration_sized(strokes);
  for (std::size_t i = 0; i < strokes.size(); ++i)
    if (!small[i] && std::find(outline.begin(), outline.end(), static_cast<int>(i)) == outline.end()) return true;
  return false;
}
}  // namespace

ShapeResult correct_group(const Model& model, const std::vector<Stroke>& strokes, const ShapeOptions& o) {
  if (strokes.size() > 1)
    if (const std::optional<Stroke> midline = band_midline(strokes)) return correct_joined(model, *midline, strokes, o);
  ShapeResult whole = correct_joined(model, join_strokes(strokes), strokes, o);
  if (strokes.size() < 2) return whole;
  if (dotted_stroke(strokes)) {
    whole.confidence = 0;
    return whole;
  }
  // Its outline may be a shape drawn with marks inside or beside it (a face's eyes, a dot): the
  // shape then, with the marks left as drawn; also when the whole is that shape already, which
  // drew the marks into it (an exclamation mark's dot lengthened its line).
  const std::vector<int> outline = outline_strokes(strokes);
  if (outline.empty() || outline.size() == strokes.size()) return whole;
  std::vector<Stroke> kept;
  for (int i : outline) kept.push_back(strokes[static_cast<std::size_t>(i)]);
  ShapeResult r = correct_joined(model, join_strokes(kept), kept, o);
  if (r.confidence < kConfident || (whole.confidence >= kConfident && r.shape != whole.shape && r.confidence < whole.confidence))
    return whole;
  // An open mark has no inside for a stroke to be drawn in: beside a line or an arrow only dots
  // are left out. (A box of four strokes crossing at its corners: each side lies inside the hull
  // of the other three, whose ends run past it, and one side alone was a line, more sure of
  // itself than the box was a square.)
  if (!r.closed && has_big_stroke_left_out(strokes, outline)) return whole;
  // Nor is a small stroke at an open mark a decoration when, drawn in, it makes the group
  // another open mark (a small head, two barbs or a V, at a shaft's end: the shaft alone was a
  // line, as sure of itself as the whole was an arrow).
  if (!r.closed && !whole.closed && whole.confidence >= kConfident && whole.shape != r.shape) return whole;
  r.strokes = outline;
  return r;
}

ShapeResult complete_group(const Model& model, const std::vector<Stroke>& strokes, const ShapeOptions& o) {
  return complete(model, join_strokes(strokes), o);
}

}  // namespace gancnmp
