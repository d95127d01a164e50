// Running another program for the benchmarks: its standard input and output redirected to
// files, its environment given, and its wall-clock time measured from spawn to exit. No shell
// is involved, so paths need no quoting.
#pragma once

#include <string>
#include <vector>

namespace gancnmp::cli {

struct ChildRun {
  int status = -1;       // exit status, or -1 if it died of a signal
  double seconds = 0;    // wall-clock time from spawn to exit
  double cpu_seconds = 0;  // its user + system CPU time
};

// argv[0] is the program's path. stdin_path and stdout_path may be empty (/dev/null). `env`
// entries are NAME=value; the child gets exactly these. Throws std::runtime_error if the
// program cannot be started.
ChildRun run_child(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                   const std::string& stdin_path, const std::string& stdout_path);

// This process's environment, less the variables named in `drop`, plus (or replaced by) `set`.
std::vector<std::string> environment_with(const std::vector<std::string>& drop, const std::vector<std::string>& set);

// The path of the running executable (to run this very binary's subcommands).
std::string self_executable();

// A new empty file under $TMPDIR (or /tmp) whose name starts with `stem`; removed when the
// returned object goes.
class TempFile {
 public:
  explicit TempFile(const std::string& stem);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace gancnmp::cli
