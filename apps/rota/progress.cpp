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

QuietLogs::QuietLogs() : level_(int(spdlog::default_logger()->level())) {
  spdlog::default_logger()->set_level(spdlog::level::warn);
}

QuietLogs::~QuietLogs() { spdlog::default_logger()->set_level(spdlog::level::level_enum(level_)); }

}  // namespace rota::app
