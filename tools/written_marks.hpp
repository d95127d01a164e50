// Letters, digits and signs people write, made by formula: marks the product must leave as
// drawn however much their strokes, joined, look like a shape (a D's stem and bowl, a B's
// waist, an @'s ring, an equals sign's two bars). The repo holds no real collection of such
// marks, and none may be fetched (the judging sets come from such collections), so the results
// pipeline draws them (`gancnmp realeval --written`): each glyph at random sizes, places and
// turns, either way round, its points jittered a little. Not a training set: the shipped models
// never see these.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "quickdraw.hpp"
#include "shape_ops.hpp"

namespace gancnmp::cli {

struct WrittenMark {
  std::string name;
  std::vector<Drawing> drawings;  // the same glyph written `per_glyph` times
};

// Every glyph, in a fixed order, each written `per_glyph` times: the first two thirds nearly
// upright (within 10 degrees), the rest at any turn; every other one with each stroke drawn the
// other way; the glyph's box 60-150 px on its long side before the turn, its points at most 2%
// of the glyph's box apart (0.04 of a box about 2 wide), each jittered by 0.8 px. The same seed
// gives the same drawings everywhere (rng.hpp).
std::vector<WrittenMark> written_marks(std::uint64_t seed, int per_glyph = 6);

// What the product does with each writing of a mark, judged as realeval judges a mark to leave
// alone (product_result: one stroke corrected, several as one shape): left as drawn below
// kConfident, else counted by the shape it became. And the same writings split into shapes as
// `gancnmp group` splits a drawing (correct_drawing): left when none of its shapes is
// confident (a T's two lines, each a line, are not left).
struct WrittenOutcome {
  int left = 0;
  std::map<std::string, int> became;
  int left_split = 0;
};
WrittenOutcome judge_written(const Model& model, const WrittenMark& mark, const ShapeOptions& options = {});

}  // namespace gancnmp::cli
