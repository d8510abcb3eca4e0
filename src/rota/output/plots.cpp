// Drawing the plots with the Python tools, without letting them disturb the run: a plot script
// runs as a child process that dies with rota and is killed when it takes too long.
#include "rota/output/plots.hpp"

#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

namespace rota::output {

std::filesystem::path tools_dir() {
  if (const char* env = std::getenv("ROTA_TOOLS_DIR"); env && *env) return env;
  return std::filesystem::path(ROTA_SOURCE_DIR) / "tools";
}

double plot_timeout_s() {
  const char* env = std::getenv("ROTA_PLOT_TIMEOUT");
  if (!env || !*env) return kDefaultPlotTimeoutS;
  char* end = nullptr;
  const double t = std::strtod(env, &end);
  if (*end != '\0' || !std::isfinite(t) || !(t > 0)) {
    spdlog::warn("ROTA_PLOT_TIMEOUT={} is not a positive number of seconds; the plots may take {:g} s", env,
                 kDefaultPlotTimeoutS);
    return kDefaultPlotTimeoutS;
  }
  return t;
}

namespace {

constexpr int kExecFailed = 127;  // the child's exit status when python3 could not be started

// Starts `argv` (argv[0] the program) with its stdout sent to stderr; its id, or -1.
pid_t start_child(std::vector<char*>& argv) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // In the child only system calls until exec (the parent may have other threads).
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);    // rota ended, by a signal or otherwise: the plot ends too
  if (::getppid() != parent) ::_exit(kExecFailed);  // it ended before prctl took effect
  ::dup2(STDERR_FILENO, STDOUT_FILENO);  // stdout may carry the JSON result
  ::execv(argv[0], argv.data());
  ::_exit(kExecFailed);
}

enum class Finish { exited, killed_at_timeout, lost };

// Waits for the child, at most `timeout_s`; then kills it.
Finish wait_child(pid_t pid, double timeout_s, int& status) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return Finish::exited;
    if (r < 0 && errno != EINTR) return Finish::lost;
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return Finish::killed_at_timeout;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// Runs /usr/bin/python3 SCRIPT ARGS..., its output sent to stderr; `what` names the plots in warnings.
bool run_tool(const std::string& script_name, std::vector<std::string> tool_args, const std::string& what) {
  const std::string python = "/usr/bin/python3";
  const std::filesystem::path script = tools_dir() / script_name;
  std::error_code ec;
  if (!std::filesystem::exists(python, ec)) {
    spdlog::warn("plots skipped: {} not found", python);
    return false;
  }
  if (!std::filesystem::exists(script, ec)) {
    spdlog::warn("plots skipped: {} not found (set ROTA_TOOLS_DIR)", script.string());
    return false;
  }
  const double timeout = plot_timeout_s();
  std::vector<std::string> args = {python, script.string()};
  args.insert(args.end(), tool_args.begin(), tool_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = start_child(argv);
  if (pid < 0) {
    spdlog::warn("plots skipped: cannot start {}: {}", python, std::strerror(errno));
    return false;
  }
  int status = 0;
  switch (wait_child(pid, timeout, status)) {
    case Finish::killed_at_timeout:
      spdlog::warn("plots skipped: the plot script did not finish in {:g} s ({} for {}, killed; ROTA_PLOT_TIMEOUT "
                   "sets the limit); results are written",
                   timeout, script.filename().string(), what);
      return false;
    case Finish::lost:
      spdlog::warn("plots of {}: lost track of {} ({}); results are written", what, script.filename().string(),
                   std::strerror(errno));
      return false;
    case Finish::exited:
      break;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExecFailed) {
    spdlog::warn("plots skipped: cannot start {}", python);
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    spdlog::warn("plots of {} failed ({} exited abnormally); results are written", what,
                 script.filename().string());
    return false;
  }
  return true;
}

}  // namespace

bool draw_section_plots(const std::filesystem::path& dir, const std::string& name) {
  return run_tool("plot_section.py", {dir.string(), name}, "section " + name);
}

bool draw_blade_plots(const std::filesystem::path& dir, const std::string& kind) {
  return run_tool("plot_blade.py", {kind, dir.string()}, "the " + kind + " analysis");
}

bool draw_sweep_plots(const std::filesystem::path& dir) {
  return run_tool("plot_sweep.py", {dir.string()}, "the sweep");
}

bool draw_optimization_plots(const std::filesystem::path& dir) {
  return run_tool("plot_optimization.py", {dir.string()}, "the optimization");
}

}  // namespace rota::output
