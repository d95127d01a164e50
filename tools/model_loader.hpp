// Shared by the subcommands that use a trained model.
#pragma once

#include <istream>
#include <streambuf>
#include <string>

#include "atomic_file.hpp"
#include "gancnmp.hpp"

namespace gancnmp::cli {

inline Model load_model_file(const std::string& path) {
  return model_from_json(read_file(path, kMaxModelFileBytes)).model;
}

// Reads one line without ever holding more than max_bytes of it: a longer line is consumed
// and reported through too_long. Returns false at end of input.
inline bool read_line_limited(std::istream& in, std::string& line, std::size_t max_bytes, bool& too_long) {
  line.clear();
  too_long = false;
  // From the stream's buffer directly: istream::get() per character cost more than parsing.
  std::streambuf* buf = in.rdbuf();
  bool any = false;
  for (int c; (c = buf->sbumpc()) != std::char_traits<char>::eof();) {
    any = true;
    if (c == '\n') return true;
    if (line.size() < max_bytes) line.push_back(static_cast<char>(c));
    else too_long = true;
  }
  in.setstate(std::ios::eofbit);
  return any;
}

}  // namespace gancnmp::cli
