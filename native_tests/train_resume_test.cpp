// kill -9 in the middle of `gancnmp train` loses at most the work since the last checkpoint,
// never leaves a broken model file, and `--resume` continues from the checkpoint to the end.
// Runs the real CLI (fork + exec) and kills it with SIGKILL: no handler, no clean-up.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "gancnmp.hpp"

namespace gancnmp {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Starts the CLI with these arguments; stderr goes to err_file. Returns the child's pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& err_file) {
  std::vector<char*> argv;
  static std::string cli = GANCNMP_CLI;
  argv.push_back(cli.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

ino_t inode_of(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

TEST(TrainCrash, KillNineLosesOnlyTheWorkSinceTheLastCheckpointAndResumeFinishes) {
  std::string tmpl = (fs::temp_directory_path() / "gancnmp-kill-XXXXXX").string();
  const fs::path dir = ::mkdtemp(tmpl.data());
  const fs::path out = dir / "m.json", ckpt = dir / "m.json.ckpt.json";
  constexpr long long kSteps = 3000, kEvery = 200;
  // --batch 8 keeps the test cheap; what is tested is the checkpointing, not the model.
  const std::vector<std::string> args = {"train", "--mode", "cnmp", "--steps", std::to_string(kSteps),
                                         "--checkpoint-every", std::to_string(kEvery), "--pool", "8",
                                         "--batch", "8", "--quiet", "--out", out.string()};

  // 1. Train until the checkpoint has been written and then rewritten (renamed over) at
  //    least once, then kill -9 at a random moment during the following steps.
  const pid_t pid = spawn(args, dir / "err1.txt");
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + 600s;
  ino_t first = 0;
  bool rewritten = false, exited = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, nullptr, WNOHANG) == pid) {
      exited = true;
      break;
    }
    const ino_t now = inode_of(ckpt);
    if (now && !first) first = now;
    if (now && first && now != first) {
      rewritten = true;
      break;
    }
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_FALSE(exited) << "training ended before it could be killed: " << slurp(dir / "err1.txt");
  if (rewritten) std::this_thread::sleep_for(std::chrono::milliseconds(std::random_device{}() % 400));
  ::kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), 128 + SIGKILL);
  ASSERT_TRUE(rewritten) << "the checkpoint was not rewritten within 10 minutes";

  // 2. What is left: a checkpoint that loads, at a multiple of the checkpoint interval, and
  //    no final model (or, were there one, a whole one). A temp file of an interrupted
  //    write may be left; it never has the name of a model or checkpoint.
  const LoadedModel cp = model_from_json(slurp(ckpt));
  ASSERT_TRUE(cp.checkpoint.has_value());
  const long long step = cp.checkpoint->step;
  EXPECT_GE(step, 2 * kEvery);
  EXPECT_LT(step, kSteps);
  EXPECT_EQ(step % kEvery, 0) << step;
  if (fs::exists(out)) EXPECT_NO_THROW(model_from_json(slurp(out)));
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("err", 0) == 0 || name == "m.json" || name == "m.json.ckpt.json") continue;
    EXPECT_NE(name.find(".tmp."), std::string::npos) << "unexpected file " << name;
  }

  // 3. --resume continues from that step and finishes.
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  const pid_t pid2 = spawn(resume, dir / "err2.txt");
  ASSERT_GT(pid2, 0);
  EXPECT_EQ(wait_exit(pid2), 0) << slurp(dir / "err2.txt");
  const std::string err2 = slurp(dir / "err2.txt");
  EXPECT_NE(err2.find("from step " + std::to_string(step)), std::string::npos) << err2;

  // 4. The final model loads and is complete; the last checkpoint is at the end.
  const LoadedModel final_model = model_from_json(slurp(out));
  EXPECT_FALSE(final_model.checkpoint.has_value());
  EXPECT_EQ(final_model.model.training.steps, kSteps);
  const LoadedModel last = model_from_json(slurp(ckpt));
  ASSERT_TRUE(last.checkpoint.has_value());
  EXPECT_EQ(last.checkpoint->step, kSteps);
  EXPECT_EQ(last.model.cnmp.params, final_model.model.cnmp.params);
  fs::remove_all(dir);
}

TEST(TrainResume, AnOutlineDiscriminatorRunStoppedAndResumedEndsAsTheRunStraightThrough) {
  std::string tmpl = (fs::temp_directory_path() / "gancnmp-outline-XXXXXX").string();
  const fs::path dir = ::mkdtemp(tmpl.data());
  const fs::path straight = dir / "straight.json", out = dir / "m.json", ckpt = dir / "m.json.ckpt.json";
  auto args = [](const fs::path& file) {
    return std::vector<std::string>{"train", "--discriminator", "outline", "--steps", "3000", "--checkpoint-every",
                                    "100", "--pool", "4", "--batch", "4", "--quiet", "--out", file.string()};
  };
  ASSERT_EQ(wait_exit(spawn(args(straight), dir / "err0.txt")), 0) << slurp(dir / "err0.txt");

  // Ctrl-C once a checkpoint is there: the run saves where it stopped.
  const pid_t pid = spawn(args(out), dir / "err1.txt");
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + 600s;
  while (!fs::exists(ckpt) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  ::kill(pid, SIGINT);
  const int rc = wait_exit(pid);
  ASSERT_EQ(rc, 130) << "the run ended before it was stopped: " << slurp(dir / "err1.txt");
  const LoadedModel cp = model_from_json(slurp(ckpt));
  ASSERT_TRUE(cp.checkpoint.has_value());
  EXPECT_LT(cp.checkpoint->step, 3000);
  EXPECT_EQ(cp.model.config.discriminator_input, DiscriminatorInput::outline);

  // Resuming with the window discriminator is refused; with the same flags it ends exactly
  // where the run straight through ended.
  std::vector<std::string> wrong = args(out);
  wrong[2] = "window";
  wrong.push_back("--resume");
  EXPECT_NE(wait_exit(spawn(wrong, dir / "err2.txt")), 0);
  EXPECT_NE(slurp(dir / "err2.txt").find("discriminator outline"), std::string::npos) << slurp(dir / "err2.txt");
  std::vector<std::string> resume = args(out);
  resume.push_back("--resume");
  ASSERT_EQ(wait_exit(spawn(resume, dir / "err3.txt")), 0) << slurp(dir / "err3.txt");
  const Model a = model_from_json(slurp(straight)).model, b = model_from_json(slurp(out)).model;
  EXPECT_EQ(a.cnmp.params, b.cnmp.params);
  ASSERT_TRUE(a.discriminator && b.discriminator);
  EXPECT_EQ(a.discriminator->params, b.discriminator->params);
  fs::remove_all(dir);
}

// The instance noise is one of the settings a checkpoint was made with: --resume with
// another is refused and names the one stored, with the same one it continues.
TEST(TrainResume, ResumingWithOtherInstanceNoiseIsRefused) {
  std::string tmpl = (fs::temp_directory_path() / "gancnmp-noise-XXXXXX").string();
  const fs::path dir = ::mkdtemp(tmpl.data());
  const fs::path out = dir / "m.json";
  auto args = [&](const char* noise, long long steps) {
    return std::vector<std::string>{"train", "--instance-noise", noise, "--steps", std::to_string(steps), "--pool",
                                    "2", "--batch", "4", "--quiet", "--out", out.string()};
  };
  ASSERT_EQ(wait_exit(spawn(args("0.02", 40), dir / "err0.txt")), 0) << slurp(dir / "err0.txt");
  std::vector<std::string> other = args("0.03", 40);
  other.push_back("--resume");
  EXPECT_NE(wait_exit(spawn(other, dir / "err1.txt")), 0);
  EXPECT_NE(slurp(dir / "err1.txt").find("instance noise 0.02 to 0"), std::string::npos) << slurp(dir / "err1.txt");
  std::vector<std::string> same = args("0.02", 40);
  same.push_back("--resume");
  EXPECT_EQ(wait_exit(spawn(same, dir / "err2.txt")), 0) << slurp(dir / "err2.txt");
  EXPECT_EQ(model_from_json(slurp(out)).model.training.instance_noise, 0.02);
  fs::remove_all(dir);
}

// The gradient penalty is one of the settings a checkpoint was made with, and needs a GAN.
TEST(TrainResume, ResumingWithAnotherGradientPenaltyIsRefused) {
  std::string tmpl = (fs::temp_directory_path() / "gancnmp-r1-XXXXXX").string();
  const fs::path dir = ::mkdtemp(tmpl.data());
  const fs::path out = dir / "m.json";
  auto args = [&](const char* gamma) {
    return std::vector<std::string>{"train", "--gradient-penalty", gamma, "--steps", "40", "--pool",
                                    "2", "--batch", "4", "--quiet", "--out", out.string()};
  };
  ASSERT_EQ(wait_exit(spawn(args("10"), dir / "err0.txt")), 0) << slurp(dir / "err0.txt");
  std::vector<std::string> other = args("1");
  other.push_back("--resume");
  EXPECT_NE(wait_exit(spawn(other, dir / "err1.txt")), 0);
  EXPECT_NE(slurp(dir / "err1.txt").find("gradient penalty 10"), std::string::npos) << slurp(dir / "err1.txt");
  std::vector<std::string> same = args("10");
  same.push_back("--resume");
  EXPECT_EQ(wait_exit(spawn(same, dir / "err2.txt")), 0) << slurp(dir / "err2.txt");
  EXPECT_EQ(model_from_json(slurp(out)).model.training.gradient_penalty, 10.0);
  std::vector<std::string> cnmp = args("10");
  cnmp.insert(cnmp.begin() + 1, {"--mode", "cnmp"});
  EXPECT_NE(wait_exit(spawn(cnmp, dir / "err3.txt")), 0);
  EXPECT_NE(slurp(dir / "err3.txt").find("--gradient-penalty needs --mode gan"), std::string::npos)
      << slurp(dir / "err3.txt");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gancnmp
