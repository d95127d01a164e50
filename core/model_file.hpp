// Model files: JSON (written with nlohmann-json, read with JsonTree) holding format and version, architecture, how strokes are
// normalised, training settings and the weights; optionally the optimiser state of a
// training checkpoint. Parsing checks every shape and value and names what is wrong.
// No file I/O here: the tools write files atomically (tools/atomic_file.hpp).
#pragma once

#include <optional>
#include <string>

#include "model.hpp"
#include "training.hpp"

namespace gancnmp {

// Files larger than this are refused before parsing (a model is ~1 MB, a checkpoint ~3 MB).
constexpr std::size_t kMaxModelFileBytes = 64u << 20;

// How weights are written: their float32 bytes in base64 (the default: exact, a third of the
// text, fast to read) or as decimal numbers (each the shortest that reads back exactly, for
// people reading the file); both are read.
enum class WeightText { base64, numbers };
std::string model_to_json(const Model& model, const OptimizerState* checkpoint = nullptr,
                          WeightText weights = WeightText::base64);

struct LoadedModel {
  Model model;                              // prepared, ready to use
  std::optional<OptimizerState> checkpoint;  // present in training checkpoints
};
// Throws ModelFileError with a message naming the problem.
LoadedModel model_from_json(const std::string& text);

}  // namespace gancnmp
