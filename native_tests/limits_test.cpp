// Every documented limit (README "Limits") is enforced: just inside it works, just beyond it
// is refused with a message that names the limit, never a crash, a hang or a huge allocation.
// The library limits are tested directly, the CLI's (line length, model file size) through
// the real `gancnmp` binary.
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "gancnmp.hpp"
#include "shapes.hpp"
#include "test_support.hpp"

namespace gancnmp {
namespace {

const Model& cached_untrained_model() {
  static const Model m = untrained_model(1);
  return m;
}

// Runs f, which must throw an Error whose message contains `part`.
template <class F> void expect_refused(F&& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "accepted input that should be refused with '" << part << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

Stroke circle(std::size_t n, double r = 50, double t0 = NAN) {
  Stroke s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(n);
    s[i] = {r * std::sin(a), -r * std::cos(a), std::isnan(t0) ? NAN : t0 + static_cast<double>(i)};
  }
  return s;
}

std::string points_json(std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ",[" : "[") + std::to_string(i % 97) + "," + std::to_string(i % 89) + "]";
  return s + "]";
}

TEST(Limits, TheNumbersAreTheDocumentedOnes) {
  // README "Limits"; change both together.
  EXPECT_EQ(kMaxStrokePoints, 100000u);
  EXPECT_EQ(kMaxGroupStrokes, 256u);
  EXPECT_EQ(kMaxLineBytes, 16u << 20);
  EXPECT_EQ(kMaxCoordinate, 1e7);
  EXPECT_EQ(kMaxModelFileBytes, 64u << 20);
}

TEST(Limits, PointsInOneStroke) {
  EXPECT_EQ(parse_stroke_request("{\"points\": " + points_json(kMaxStrokePoints) + "}").strokes[0].size(),
            kMaxStrokePoints);
  expect_refused([] { parse_stroke_request("{\"points\": " + points_json(kMaxStrokePoints + 1) + "}"); },
                 "has 100001 points; the limit is 100000");
  expect_refused([] { correct(cached_untrained_model(), circle(kMaxStrokePoints + 1)); }, "the limit is 100000");
  expect_refused([] { complete(cached_untrained_model(), circle(kMaxStrokePoints + 1)); }, "the limit is 100000");
  expect_refused([] { latent(cached_untrained_model(), circle(kMaxStrokePoints + 1)); }, "the limit is 100000");
}

TEST(Limits, PointsInOneGroup) {
  // Each stroke is fine, together they are too many.
  const std::vector<Stroke> group = {circle(60000), circle(40001, 60)};
  expect_refused([&] { correct_group(cached_untrained_model(), group); }, "group has 100001 points; the limit is 100000");
  expect_refused([&] { complete_group(cached_untrained_model(), group); }, "the limit is 100000");
  expect_refused([&] { join_strokes(group); }, "the limit is 100000");
}

TEST(Limits, StrokesInOneGroupAndInOneDrawing) {
  std::vector<Stroke> strokes;
  for (std::size_t i = 0; i <= kMaxGroupStrokes; ++i) strokes.push_back({{double(i), 0, NAN}, {double(i), 1, NAN}});
  expect_refused([&] { correct_group(cached_untrained_model(), strokes); }, "group has 257 strokes; the limit is 256");
  expect_refused([&] { complete_group(cached_untrained_model(), strokes); }, "the limit is 256");
  EXPECT_NO_THROW(group_strokes(strokes));  // a drawing may hold more strokes than one shape

  std::vector<Stroke> drawing;
  for (std::size_t i = 0; i <= 4 * kMaxGroupStrokes; ++i) drawing.push_back({{10.0 * i, 0, NAN}, {10.0 * i, 1, NAN}});
  expect_refused([&] { group_strokes(drawing); }, "drawing has 1025 strokes; the limit is 1024");

  // A request line: up to a drawing's worth of strokes (for `gancnmp group`).
  auto line = [](std::size_t n) {
    std::string s = "{\"strokes\": [";
    for (std::size_t i = 0; i < n; ++i) s += std::string(i ? "," : "") + "[[" + std::to_string(i) + ",0],[0,1]]";
    return s + "]}";
  };
  EXPECT_EQ(parse_stroke_request(line(4 * kMaxGroupStrokes)).strokes.size(), 4 * kMaxGroupStrokes);
  expect_refused([&] { parse_stroke_request(line(4 * kMaxGroupStrokes + 1)); },
                 "\"strokes\" has 1025 strokes; the limit is 1024");
}

TEST(Limits, LongestInputLine) {
  std::string line = "{\"points\": [[0, 0], [1, 1]]}";
  line.resize(kMaxLineBytes, ' ');  // JSON allows trailing white space
  EXPECT_NO_THROW(parse_stroke_request(line));
  line.push_back(' ');
  expect_refused([&] { parse_stroke_request(line); }, "input line is 16777217 bytes; the limit is 16777216");
}

TEST(Limits, Coordinates) {
  for (double big : {kMaxCoordinate, -kMaxCoordinate}) {
    const Stroke ok = {{0, 0, NAN}, {big, 0, NAN}, {0, big, NAN}};
    EXPECT_NO_THROW(correct(cached_untrained_model(), ok)) << big;
  }
  for (double bad : {std::nextafter(kMaxCoordinate, INFINITY), -1.5e7, 1e300, double(NAN), double(INFINITY),
                     -double(INFINITY)}) {
    const Stroke s = {{0, 0, NAN}, {bad, 0, NAN}, {0, 5, NAN}};
    const Stroke sy = {{0, 0, NAN}, {5, 0, NAN}, {0, bad, NAN}};
    const char* part = std::isfinite(bad) ? "out of range" : "not a finite number";
    for (const Stroke& x : {s, sy}) {
      expect_refused([&] { correct(cached_untrained_model(), x); }, part);
      expect_refused([&] { complete(cached_untrained_model(), x); }, part);
      expect_refused([&] { correct_group(cached_untrained_model(), {circle(20), x}); }, "within +-1e7");
      expect_refused([&] { group_strokes({circle(20), x}); }, "within +-1e7");
    }
  }
}

TEST(Limits, Times) {
  expect_refused([] { correct(cached_untrained_model(), {{0, 0, 0}, {5, 0, INFINITY}, {0, 5, 9}}); }, "infinite time");
  expect_refused([] { correct(cached_untrained_model(), {{0, 0, 5}, {5, 0, 4}, {0, 5, 9}}); }, "earlier than the point before");
  // NaN (unknown) times are allowed anywhere and do not break the order of the others.
  EXPECT_NO_THROW(correct(cached_untrained_model(), {{0, 0, 5}, {5, 0, NAN}, {0, 5, 9}}));
  // In a group too: each stroke's times must be finite and not decreasing.
  expect_refused([] { correct_group(cached_untrained_model(), {circle(20, 50, 0), {{0, 0, 5}, {5, 0, 4}}}); },
                 "earlier than the point before");
  expect_refused([] { group_strokes({circle(20, 50, 0), {{0, 0, 5}, {5, 0, -INFINITY}}}); }, "infinite time");
}

TEST(Limits, LargestModelFile) {
  std::string text(kMaxModelFileBytes + 1, ' ');
  expect_refused([&] { model_from_json(text); }, "too large (67108865 bytes; the limit is 67108864)");
}

TEST(Limits, ModelFileCannotClaimMoreWeightsThanItHolds) {
  // Found by fuzz_model_file: a 1.4 KB file saying hidden 2048 made the loader allocate
  // ~200 MB before it noticed the weights were missing.
  std::ifstream in(std::string(GANCNMP_SOURCE_DIR) + "/native_tests/fuzz/regressions/model_file/hidden_2048_in_1kb.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_LT(text.size(), 4096u);
  expect_refused([&] { model_from_json(text); }, "architecture.hidden: 2048 needs more weights than a file of");
}

// Not (yet) in the README's table: what a model file's vocabulary may hold (vocabulary.hpp).
TEST(Limits, ShapesInAVocabularyAndPointsInAnOutline) {
  EXPECT_EQ(kMaxVocabulary, 64u);
  EXPECT_EQ(kMaxOutlinePoints, 4096u);
  const Vocabulary builtin = builtin_vocabulary();
  const ShapeSpec square = builtin.shapes[builtin.find("square")];
  const auto file_with = [&](std::size_t shapes, std::size_t outline_points) {
    Model m = cached_untrained_model();
    m.vocabulary.shapes.clear();
    for (std::size_t i = 0; i < shapes; ++i) {
      ShapeSpec s = square;
      s.name = "square " + std::to_string(i);
      s.drawn.clear();
      if (i == 0) s.outlines[0] = resample_closed(s.outlines[0], static_cast<int>(outline_points));
      m.vocabulary.shapes.push_back(s);
    }
    return model_to_json(m);  // (written without checks: the limits are the reader's)
  };
  const LoadedModel ok = model_from_json(file_with(kMaxVocabulary, kMaxOutlinePoints));
  EXPECT_EQ(ok.model.vocabulary.shapes.size(), kMaxVocabulary);
  EXPECT_EQ(ok.model.vocabulary.shapes[0].outlines[0].size(), kMaxOutlinePoints);
  expect_refused([&] { model_from_json(file_with(kMaxVocabulary + 1, 5)); }, "vocabulary: has more than 64 shapes");
  expect_refused([&] { model_from_json(file_with(2, kMaxOutlinePoints + 1)); },
                 "vocabulary[0].outlines[0]: has more than 4096 points");
  // validate_vocabulary (for vocabularies built in code) says the same.
  Vocabulary v = builtin;
  v.shapes[0].outlines[0] = resample_closed(v.shapes[0].outlines[0], static_cast<int>(kMaxOutlinePoints) + 1);
  expect_refused([&] { validate_vocabulary(v); }, "has more than 4096 points");
}

// ---- the CLI ----

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string t = (std::filesystem::temp_directory_path() / "gancnmp-limits-XXXXXX").string();
    path = ::mkdtemp(t.data());
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

struct CliRun {
  int status = -1;
  std::string out, err;
};

// Runs the CLI with stdin from `in_file`; stdout and stderr are captured.
CliRun run_cli(const std::string& args, const std::filesystem::path& dir, const std::string& in_file) {
  const std::string cmd = std::string("'") + GANCNMP_CLI + "' " + args + " < '" + in_file + "' > '" +
                          (dir / "out.txt").string() + "' 2> '" + (dir / "err.txt").string() + "'";
  CliRun r;
  const int s = std::system(cmd.c_str());
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  r.out = slurp(dir / "out.txt");
  r.err = slurp(dir / "err.txt");
  return r;
}

TEST(Limits, CliRefusesAnOverlongLineAndGoesOn) {
  TempDir d;
  const std::string model = (d.path / "m.json").string();
  std::ofstream(model) << model_to_json(cached_untrained_model());
  const std::string in = (d.path / "in.jsonl").string();
  {
    std::ofstream f(in);
    f << std::string(kMaxLineBytes + 10, ' ') << "\n";
    f << "{\"points\": [[10, 10], [60, 12], [62, 60], [12, 58], [10, 12]]}\n";
  }
  const CliRun r = run_cli("correct --model '" + model + "'", d.path, in);
  EXPECT_EQ(r.status, 1) << r.err;  // one line failed
  const auto nl = r.out.find('\n');
  ASSERT_NE(nl, std::string::npos) << r.out;
  EXPECT_NE(r.out.substr(0, nl).find("longer than the limit of 16777216 bytes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"points\"", nl), std::string::npos) << "the next line was not answered: " << r.out;
}

// Several threads answer the lines of a batch: the same bytes in the same order as one thread,
// refusals included, whatever order the threads finish in.
TEST(Limits, CliAnswersOnSeveralThreadsAsOnOne) {
  TempDir d;
  const std::string in = (d.path / "in.jsonl").string();
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  {
    std::ofstream f(in);
    Rng rng(7);
    const int shapes = static_cast<int>(model.vocabulary.shapes.size());
    for (int i = 0; i < 60; ++i) {
      if (i % 9 == 4) {
        f << (i % 2 ? "{\"points\": []}\n" : "not json\n");
        continue;
      }
      const HumanDrawing h = human_like_drawing(model.vocabulary, i % shapes, rng);
      f << "{\"strokes\": [";
      for (std::size_t k = 0; k < h.strokes.size(); ++k) {
        f << (k ? ", [" : "[");
        for (std::size_t j = 0; j < h.strokes[k].size(); ++j)
          f << (j ? ", [" : "[") << h.strokes[k][j].x << ", " << h.strokes[k][j].y << "]";
        f << "]";
      }
      f << "]}\n";
    }
  }
  const std::string shipped = std::string(GANCNMP_SOURCE_DIR) + "/web/models/gan-cnmp.json";
  const CliRun one = run_cli("correct --jobs 1 --model '" + shipped + "'", d.path, in);
  const CliRun four = run_cli("correct --jobs 4 --model '" + shipped + "'", d.path, in);
  EXPECT_EQ(one.status, 1) << one.err;  // the refused lines
  EXPECT_EQ(four.status, 1) << four.err;
  EXPECT_EQ(std::count(one.out.begin(), one.out.end(), '\n'), 60);
  EXPECT_EQ(one.out, four.out);
  EXPECT_NE(one.out.find("\"shape\":\"heart\""), std::string::npos) << "no line was corrected";

  const CliRun bad = run_cli("correct --jobs 0 --model '" + shipped + "'", d.path, in);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--jobs must be in [1, 256]"), std::string::npos) << bad.err;
}

// A program that sends a line and waits for its answer before sending the next gets it at once,
// while the CLI's input is still open.
TEST(Limits, CliAnswersALineBeforeItsInputEnds) {
  const std::string shipped = std::string(GANCNMP_SOURCE_DIR) + "/web/models/gan-cnmp.json";
  int to_cli[2], from_cli[2];
  ASSERT_EQ(::pipe(to_cli), 0);
  ASSERT_EQ(::pipe(from_cli), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::dup2(to_cli[0], 0);
    ::dup2(from_cli[1], 1);
    for (int fd : {to_cli[0], to_cli[1], from_cli[0], from_cli[1]}) ::close(fd);
    ::execl(GANCNMP_CLI, GANCNMP_CLI, "correct", "--model", shipped.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(to_cli[0]);
  ::close(from_cli[1]);
  std::string answers;
  for (int i = 0; i < 2; ++i) {
    const std::string line = "{\"points\": [[10, 10], [60, 12], [62, 60], [12, 58], [10, 12]]}\n";
    ASSERT_EQ(::write(to_cli[1], line.data(), line.size()), static_cast<ssize_t>(line.size()));
    // Wait (at most 20 s: the model loads first) for the answer's newline, input still open.
    while (std::count(answers.begin(), answers.end(), '\n') <= i) {
      pollfd pfd{from_cli[0], POLLIN, 0};
      ASSERT_GT(::poll(&pfd, 1, 20000), 0) << "no answer to line " << i + 1 << " while the input was open";
      char buf[4096];
      const ssize_t got = ::read(from_cli[0], buf, sizeof buf);
      ASSERT_GT(got, 0) << "the CLI closed its output";
      answers.append(buf, static_cast<std::size_t>(got));
    }
  }
  ::close(to_cli[1]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(from_cli[0]);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(std::count(answers.begin(), answers.end(), '\n'), 2);
  EXPECT_NE(answers.find("\"shape\":\"square\""), std::string::npos) << answers;
}

TEST(Limits, CliRefusesAnOversizedModelFile) {
  TempDir d;
  const std::filesystem::path model = d.path / "big.json";
  std::ofstream(model).close();
  std::filesystem::resize_file(model, kMaxModelFileBytes + 1);  // sparse: no real disk use
  const std::string in = (d.path / "in.jsonl").string();
  std::ofstream(in).close();
  const CliRun r = run_cli("correct --model '" + model.string() + "'", d.path, in);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("is too large (67108865 bytes; the limit is 67108864)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace gancnmp
