// The bodies of the libFuzzer targets, shared by the fuzzer executables (fuzz_main.cpp) and
// the GoogleTest replay of the seed corpora and saved crash inputs (fuzz_regression_test.cpp).
//
// Each body feeds outside data to one entry point and accepts exactly two outcomes: a result
// that passes the checks below, or a gancnmp::Error (a clear refusal). Anything else (a crash,
// a sanitizer report, another exception, NaN in a result) is a finding: a broken invariant
// throws FuzzFailure, which libFuzzer reports as a crash (uncaught -> std::terminate).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace gancnmp::fuzz {

struct FuzzFailure : std::logic_error {
  using std::logic_error::logic_error;
};

// One JSON Lines request (the CLI's stdin format) -> parse_stroke_request, then
// correct/complete (one stroke) or correct_group/complete_group/group_strokes (a group).
void stroke_json(const std::uint8_t* data, std::size_t size);
// Raw bytes as doubles (x, y, t triples, as the WASM module receives a Float64Array):
// NaN, infinities, huge and tiny values -> correct/complete/latent, and groups of strokes.
void stroke_floats(const std::uint8_t* data, std::size_t size);
// A model file (JSON text) -> model_from_json; what loads is then used once.
void model_file(const std::uint8_t* data, std::size_t size);

// By name ("stroke_json", "stroke_floats", "model_file"); nullptr if unknown.
using Target = void (*)(const std::uint8_t*, std::size_t);
Target target_by_name(const std::string& name);

}  // namespace gancnmp::fuzz
