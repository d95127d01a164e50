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

// What the reader, the workers and the writer share, under one mutex.
struct Pipeline {
  std::mutex m;
  std::condition_variable work_ready, answer_ready, room;
  std::deque<Request> todo;
  std::map<std::size_t, LineAnswer> answered;  // answered but not yet written, by input index
  std::size_t read = 0, written = 0;
  bool input_done = false;
};

void work(Pipeline& p, const AnswerLine& answer) {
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
    {
      std::lock_guard<std::mutex> lock(p.m);
      p.answered.emplace(r.index, std::move(a));
    }
    p.answer_ready.notify_all();
  }
}

// Writes the answers in input order; flushes whenever the next one is not ready yet, so that
// an answer never waits in the buffer for work still being done.
bool write_in_order(Pipeline& p, std::ostream& out) {
  bool any_failed = false;
  for (;;) {
    LineAnswer a;
    {
      std::unique_lock<std::mutex> lock(p.m);
      const auto next_or_end = [&] { return p.answered.count(p.written) || (p.input_done && p.written == p.read); };
      if (!next_or_end()) {
        lock.unlock();
        out.flush();
        lock.lock();
        p.answer_ready.wait(lock, next_or_end);
      }
      const auto it = p.answered.find(p.written);
      if (it == p.answered.end()) break;  // every line read is written
      a = std::move(it->second);
      p.answered.erase(it);
    }
    out << a.text << '\n';
    any_failed = any_failed || a.failed;
    {
      std::lock_guard<std::mutex> lock(p.m);
      ++p.written;
    }
    p.room.notify_one();
  }
  out.flush();
  return any_failed;
}

}  // namespace

bool answer_lines_in_order(std::istream& in, std::ostream& out, int jobs, const AnswerLine& answer) {
  jobs = std::max(jobs, 1);
  // Lines read but not yet written: enough to keep every worker busy while the writer waits for
  // a slow line, few enough that memory does not grow with the input.
  const std::size_t max_in_flight = 4 * static_cast<std::size_t>(jobs);
  // Reading must not flush `out` (std::cin is tied to std::cout): the writer thread owns it.
  std::ostream* const tied = in.tie(nullptr);

  Pipeline p;
  std::vector<std::thread> workers;
  for (int i = 0; i < jobs; ++i) workers.emplace_back(work, std::ref(p), std::cref(answer));
  bool any_failed = false;
  std::thread writer([&] { any_failed = write_in_order(p, out); });

  std::string line;
  bool too_long = false;
  while (read_line_limited(in, line, kMaxLineBytes, too_long)) {
    std::unique_lock<std::mutex> lock(p.m);
    p.room.wait(lock, [&] { return p.read - p.written < max_in_flight; });
    p.todo.push_back({p.read++, std::move(line), too_long});
    line.clear();
    lock.unlock();
    p.work_ready.notify_one();
  }
  {
    std::lock_guard<std::mutex> lock(p.m);
    p.input_done = true;
  }
  p.work_ready.notify_all();
  p.answer_ready.notify_all();
  for (std::thread& w : workers) w.join();
  writer.join();
  in.tie(tied);
  return any_failed;
}

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(std::min(n, 8u));
}

}  // namespace gancnmp::cli
