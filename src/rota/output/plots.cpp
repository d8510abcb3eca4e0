// Drawing the section plots with the Python tool, without letting it disturb the run.
#include "rota/output/plots.hpp"

#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

extern char** environ;

namespace rota::output {

std::filesystem::path tools_dir() {
  if (const char* env = std::getenv("ROTA_TOOLS_DIR"); env && *env) return env;
  return std::filesystem::path(ROTA_SOURCE_DIR) / "tools";
}

namespace {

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
  // The tool's own output goes to stderr: stdout may carry the JSON result.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  std::vector<std::string> args = {python, script.string()};
  args.insert(args.end(), tool_args.begin(), tool_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    spdlog::warn("plots skipped: cannot start {}", python);
    return false;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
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
