// File I/O for the tools, kept out of the core: models and checkpoints are written to a
// temporary file in the same directory, flushed, then renamed over the target, so a crash or
// kill -9 leaves either the old file or the new one, never a broken one.
#pragma once

#include <cstddef>
#include <string>

namespace gancnmp::cli {

// Throws std::runtime_error with the path and the reason.
void write_file_atomic(const std::string& path, const std::string& contents);
// Reads a whole file, refusing files larger than max_bytes.
std::string read_file(const std::string& path, std::size_t max_bytes);
bool file_exists(const std::string& path);

}  // namespace gancnmp::cli
