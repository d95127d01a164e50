#include "child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace gancnmp::cli {

namespace {
std::vector<char*> c_strings(const std::vector<std::string>& v) {
  std::vector<char*> out;
  for (const std::string& s : v) out.push_back(const_cast<char*>(s.c_str()));
  out.push_back(nullptr);
  return out;
}
}  // namespace

ChildRun run_child(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                   const std::string& stdin_path, const std::string& stdout_path) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, stdin_path.empty() ? "/dev/null" : stdin_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, stdout_path.empty() ? "/dev/null" : stdout_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args = c_strings(argv), envp = c_strings(env);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int err = posix_spawn(&pid, argv.at(0).c_str(), &fa, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw std::runtime_error("cannot run " + argv[0] + ": " + std::strerror(err));
  int ws = 0;
  rusage ru{};
  while (wait4(pid, &ws, 0, &ru) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for " + argv[0] + ": " + std::strerror(errno));
  ChildRun r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_seconds = ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  r.status = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
  return r;
}

std::vector<std::string> environment_with(const std::vector<std::string>& drop, const std::vector<std::string>& set) {
  const auto name_of = [](const std::string& kv) { return kv.substr(0, kv.find('=')); };
  std::vector<std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e, name = name_of(kv);
    bool keep = true;
    for (const std::string& d : drop) keep = keep && d != name;
    for (const std::string& s : set) keep = keep && name_of(s) != name;
    if (keep) out.push_back(kv);
  }
  out.insert(out.end(), set.begin(), set.end());
  return out;
}

std::string self_executable() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find this program's own path (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

TempFile::TempFile(const std::string& stem) {
  const char* dir = std::getenv("TMPDIR");
  std::string templ = std::string(dir && *dir ? dir : "/tmp") + "/" + stem + "XXXXXX";
  const int fd = mkstemp(templ.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file " + templ + ": " + std::strerror(errno));
  close(fd);
  path_ = templ;
}

TempFile::~TempFile() { unlink(path_.c_str()); }

}  // namespace gancnmp::cli
