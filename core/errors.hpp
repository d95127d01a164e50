// The two kinds of error a user can cause. Messages name the problem in plain words;
// the CLI and the WASM module pass them on unchanged.
#pragma once

#include <stdexcept>
#include <string>

namespace gancnmp {

// Base of every error this library throws on purpose.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A stroke (or group of strokes) that cannot be processed: empty, NaN, zero size, too long...
struct InputError : Error {
  using Error::Error;
};

// A model file that is not valid JSON, has the wrong format or version, or wrong shapes.
struct ModelFileError : Error {
  using Error::Error;
};

}  // namespace gancnmp
