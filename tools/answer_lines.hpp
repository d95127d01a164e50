// Answers JSON Lines requests on several threads and writes the answers in input order.
//
// Why: a batch of 2,000 strokes on the command line is bound by the correction's arithmetic
// (about 330 us a stroke on one core), and the strokes are independent, so the machine's other
// cores are the one large saving left. The answers are the same bytes as one thread's: each is a
// pure function of its own line (the core's working buffers are per thread).
//
// Each answer is written as soon as every answer before it is: a program that sends one line and
// waits for its answer gets it at once, as it did when the lines were answered one by one.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace gancnmp::cli {

struct LineAnswer {
  std::string text;     // one JSON line, without its newline
  bool failed = false;  // the line was refused (an {"error": ...} answer)
};

// Called on a worker thread for each input line (`too_long`: the line was cut at the length limit).
using AnswerLine = std::function<LineAnswer(const std::string& line, bool too_long)>;

// Reads `in` to its end, answering each line with `answer` on `jobs` threads (>= 1), and writes
// the answers to `out` in input order, one per line. Returns whether any line failed. At most a
// few lines per thread are held at once, so memory does not grow with the input.
bool answer_lines_in_order(std::istream& in, std::ostream& out, int jobs, const AnswerLine& answer);

// The default --jobs: this machine's hardware threads (1 when it cannot tell), at most 8.
int default_jobs();

}  // namespace gancnmp::cli
