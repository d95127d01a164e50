// A small strict flag parser for the subcommands: --name value and --switch; anything
// unknown or malformed is an error with a message naming the flag.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gancnmp::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // `valued`: flags that take a value; `switches`: flags that do not.
  Args(const std::vector<std::string>& argv, const std::set<std::string>& valued, const std::set<std::string>& switches) {
    for (std::size_t i = 0; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      if (a == "--help" || a == "-h") {
        help_ = true;
        continue;
      }
      if (valued.count(a)) {
        if (i + 1 >= argv.size()) throw UsageError(a + " needs a value");
        values_[a] = argv[++i];
      } else if (switches.count(a)) {
        switches_.insert(a);
      } else {
        throw UsageError("unknown option '" + a + "' (see --help)");
      }
    }
  }
  bool help() const { return help_; }
  bool has(const std::string& k) const { return values_.count(k) || switches_.count(k); }
  std::string str(const std::string& k, const std::string& def = "") const {
    const auto it = values_.find(k);
    return it == values_.end() ? def : it->second;
  }
  long long integer(const std::string& k, long long def, long long lo, long long hi) const {
    if (!values_.count(k)) return def;
    const std::string& s = values_.at(k);
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(s, &used);
    } catch (...) {
      used = 0;
    }
    if (used != s.size() || s.empty()) throw UsageError(k + " must be an integer, got '" + s + "'");
    if (v < lo || v > hi) throw UsageError(k + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  double number(const std::string& k, double def, double lo, double hi) const {
    if (!values_.count(k)) return def;
    const std::string& s = values_.at(k);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (...) {
      used = 0;
    }
    if (used != s.size() || s.empty() || !(v >= lo && v <= hi))
      throw UsageError(k + " must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + s + "'");
    return v;
  }

 private:
  bool help_ = false;
  std::map<std::string, std::string> values_;
  std::set<std::string> switches_;
};

}  // namespace gancnmp::cli
