#include "progress.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

namespace rota::app {
namespace {

constexpr int kBarWidth = 30;
constexpr int kLogSteps = 10;  // log lines per run when stderr is not a terminal

struct Progress {
  std::string what;
  bool tty = false;
  std::chrono::steady_clock::time_point t0;
  std::shared_ptr<spdlog::logger> log;
  int logged = 0;  // tenths reported so far

  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

  void draw(int done, int total) const {
    const int filled = total > 0 ? kBarWidth * done / total : kBarWidth;
    std::fprintf(stderr, "\r%s [%s%s] %d/%d  %.1f s", what.c_str(), std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(kBarWidth - filled), '.').c_str(), done, total, seconds());
    if (done >= total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

  void write_log(int done, int total) {
    const int tenth = total > 0 ? kLogSteps * done / total : kLogSteps;
    if (tenth <= logged && done < total) return;
    logged = tenth;
    log->info("{} {}/{} ({:.0f} %), {:.1f} s", what, done, total, total > 0 ? 100.0 * done / total : 100.0, seconds());
  }
};

}  // namespace

std::function<void(int, int)> progress_reporter(const std::string& what) {
  auto p = std::make_shared<Progress>();
  p->what = what;
  p->tty = ::isatty(STDERR_FILENO) == 1;
  p->t0 = std::chrono::steady_clock::now();
  p->log = spdlog::default_logger()->clone(what);
  p->log->set_level(spdlog::level::info);
  return [p](int done, int total) {
    if (p->tty) {
      p->draw(done, total);
    } else {
      p->write_log(done, total);
    }
  };
}

std::function<void(const std::string&)> run_lines(int dofs) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool large = dofs >= kLargeModelDofs;
  return [t0, large](const std::string& line) {
    if (large || std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= 1.0)
      spdlog::info("{}", line);
  };
}

void note_model_size(int dofs) {
  // the tangents are assembled dense (n x n doubles each); above ~2000 dofs that dominates
  if (dofs < kLargeModelDofs) return;
  spdlog::info("the blade has {} degrees of freedom: each tangent (K, C, M) is a dense {} x {} matrix of {:.0f} MB, "
               "so each Newton iteration takes about a second or more (500 elements: 1-3 s on the machine of docs/performance.md)",
               dofs, dofs, dofs, 8.0 * double(dofs) * double(dofs) / 1e6);
}

QuietLogs::QuietLogs() : level_(int(spdlog::default_logger()->level())) {
  spdlog::default_logger()->set_level(spdlog::level::warn);
}

QuietLogs::~QuietLogs() { spdlog::default_logger()->set_level(spdlog::level::level_enum(level_)); }

}  // namespace rota::app
