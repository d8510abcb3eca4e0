#pragma once
// Progress of a long run, on stderr (stdout carries only results): on a terminal one line
// redrawn in place, `sweep [#####.....] 12/40  3.1 s`; otherwise, in a log, a line about every
// 10 % so that a log file stays short.
#include <functional>
#include <string>

namespace rota::app {

// A progress(done, total) callback that reports under the name `what`. It logs through its own
// copy of the default logger, so that it keeps reporting while QuietLogs holds the others back.
std::function<void(int done, int total)> progress_reporter(const std::string& what);

// A progress(line) callback for the iteration and phase lines of a solve of a blade of `dofs`
// dofs, through the default logger: every line for a large blade (kLargeModelDofs or more: seconds
// per Newton iteration), else only from its first second on (a quick run stays quiet).
std::function<void(const std::string& line)> run_lines(int dofs);

// A note before a solve of a large blade (dense tangents of kLargeModelDofs or more): its size and
// what it costs.
inline constexpr int kLargeModelDofs = 2000;
void note_model_size(int dofs);

// While alive, the default logger shows warnings and errors only: the info lines of every point
// of a parallel run would bury the progress and break the bar.
class QuietLogs {
 public:
  QuietLogs();
  ~QuietLogs();
  QuietLogs(const QuietLogs&) = delete;
  QuietLogs& operator=(const QuietLogs&) = delete;

 private:
  int level_;
};

}  // namespace rota::app
