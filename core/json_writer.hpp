// Appending JSON text to a string, for the answer lines of the command-line tools: numbers as
// the shortest text that reads back as the same double (what nlohmann-json prints too, without
// building a tree of values first), strings escaped as RFC 8259 asks.
#pragma once

#include <string>
#include <string_view>

namespace gancnmp {

// A number; NaN and infinities, which JSON cannot hold, as null (as nlohmann-json does).
void append_json_number(std::string& out, double v);
// A string in quotes; '"', '\\' and control characters escaped, other bytes as they are.
void append_json_string(std::string& out, std::string_view s);

}  // namespace gancnmp
