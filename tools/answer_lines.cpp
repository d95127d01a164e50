#include "answer_lines.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <istream>
#include <map>
#include <mutex>
#include <ostream>
#include <thread>
#include <vector>

#include "model_loader.hpp"
#include "stroke_json.hpp"

namespace gancnmp::cli {

namespace {

struct Request {
  std::size_t index = 0;
  std::string line;
  bool too_long = false;
};

// What the reader and the workers share, under one mutex.
struct Pipeline {
  std::mutex m;
  std::condition_variable work_ready, room;
  std::deque<Request> todo;
  std::map<std::size_t, LineAnswer> answered;  // answered but not yet written, by input index
  std::size_t read = 0, written = 0, max_in_flight = 1;
  bool input_done = false, any_failed = false;
};

// Writes (under the lock) every answer whose turn it is. Flushes when no answer is waiting to
// be worked on, so an answer never waits in the buffer for input that may not come; while
// lines are queued, their answers follow soon and one write carries many.
void write_ready(Pipeline& p, std::ostream& out) {
  for (auto it = p.answered.find(p.written); it != p.answered.end(); it = p.answered.find(p.written)) {
    out << it->second.text << '\n';
    p.any_failed = p.any_failed || it->second.failed;
    p.answered.erase(it);
    ++p.written;
  }
  if (p.todo.empty()) out.flush();
}

// The worker that finishes the answer whose turn it is writes it (and those after it that are
// done): no thread of its own waits on each answer.
void work(Pipeline& p, std::ostream& out, const AnswerLine& answer) {
  for (;;) {
    Request r;
    {
      std::unique_lock<std::mutex> lock(p.m);
      p.work_ready.wait(lock, [&] { return !p.todo.empty() || p.input_done; });
      if (p.todo.empty()) return;
      r = std::move(p.todo.front());
      p.todo.pop_front();
    }
    LineAnswer a;
    try {
      a = answer(r.line, r.too_long);
    } catch (const std::exception& e) {
      // Not a refusal of the line (those are answered by `answer`) but a failure inside, such as
      // running out of memory: this line is answered with it and the others still are.
      a = {error_to_json(std::string("internal error: ") + e.what()), true};
    }
    bool room_made = false;
    {
      std::lock_guard<std::mutex> lock(p.m);
      p.answered.emplace(r.index, std::move(a));
      write_ready(p, out);
      // The reader may wait for room: wake it when half the lines in flight are written, not at
      // every line.
      room_made = p.read - p.written <= p.max_in_flight / 2;
    }
    if (room_made) p.room.notify_one();
  }
}

}  // namespace

bool answer_lines_in_order(std::istream& in, std::ostream& out, int jobs, const AnswerLine& answer) {
  jobs = std::max(jobs, 1);
  Pipeline p;
  // Lines read but not yet written: enough to keep every worker busy while one line is slow,
  // few enough that memory does not grow with the input.
  p.max_in_flight = 4 * static_cast<std::size_t>(jobs);
  std::vector<std::thread> workers;
  for (int i = 0; i < jobs; ++i) workers.emplace_back(work, std::ref(p), std::ref(out), std::cref(answer));

  std::string line;
  bool too_long = false;
  while (read_line_limited(in, line, kMaxLineBytes, too_long)) {
    {
      std::unique_lock<std::mutex> lock(p.m);
      p.room.wait(lock, [&] { return p.read - p.written < p.max_in_flight; });
      p.todo.push_back({p.read++, std::move(line), too_long});
    }
    p.work_ready.notify_one();
  }
  {
    std::lock_guard<std::mutex> lock(p.m);
    p.input_done = true;
  }
  p.work_ready.notify_all();
  for (std::thread& w : workers) w.join();
  out.flush();
  return p.any_failed;
}

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(std::min(n, 8u));
}

}  // namespace gancnmp::cli
