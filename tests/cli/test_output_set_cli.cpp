// The files of a run as a set: `-o DIR` is replaced whole by a run that succeeds and left as it
// was by one that fails; the plot scripts are child processes with a time limit that die with
// rota; `rota sweep -o` checks DIR before any point is solved.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rota::test;

class OutputSetCli : public CliTest {
 protected:
  OutputSetCli() : CliTest("output_set") {}

  // The names in `dir`, sorted, for comparing a directory before and after.
  static std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  // No DIR.tmp-* or DIR.old-* left beside `dir`.
  void expect_no_siblings(const fs::path& dir) const {
    for (const auto& e : fs::directory_iterator(dir.parent_path())) {
      const std::string n = e.path().filename().string(), d = dir.filename().string();
      EXPECT_NE(n.rfind(d + ".tmp-", 0), 0u) << "left over: " << e.path();
      EXPECT_NE(n.rfind(d + ".old-", 0), 0u) << "left over: " << e.path();
    }
  }
  // A tools directory whose plot_section.py writes its process id to `pid_file`, then sleeps.
  fs::path hanging_tools(const fs::path& pid_file) const {
    const fs::path tools = dir_ / "tools";
    fs::create_directories(tools);
    std::ofstream(tools / "plot_section.py") << "import os, time\nopen('" << pid_file.string()
                                             << "', 'w').write(str(os.getpid()))\ntime.sleep(100000)\n";
    return tools;
  }
};

// A process that has ended (gone, or a zombie nobody reaps in this container).
bool ended(const std::string& pid) {
  const fs::path stat = fs::path("/proc") / pid / "stat";
  if (!fs::exists(stat)) return true;
  const std::string s = slurp(stat);
  const auto paren = s.rfind(')');
  return paren != std::string::npos && paren + 2 < s.size() && s[paren + 2] == 'Z';
}

TEST_F(OutputSetCli, ASuccessfulRunReplacesTheDirectoryWhole) {
  const fs::path out = dir_ / "out";
  const std::string c = write("bar.yaml", kBar);
  ASSERT_EQ(rota("section " + c + " --no-plots -o " + quoted(out)).code, 0);
  std::ofstream(out / "marker.txt") << "from before\n";
  const Output o = rota("section " + c + " --no-plots -o " + quoted(out));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(names(out), (std::vector<std::string>{"bar_elements.csv", "bar_nodes.csv", "bar_stiffness.csv",
                                                  "result.json"}));
  EXPECT_NE(o.err.find("info: results written to " + out.string()), std::string::npos) << o.err;
  expect_no_siblings(out);
}

// A run that fails half-way through writing its files (an output file past the file-size limit,
// after the first tables are written) leaves DIR exactly as it was: no new table beside the old
// result.json.
TEST_F(OutputSetCli, ARunThatFailsWritingLeavesTheDirectoryAsItWas) {
  const fs::path out = dir_ / "out";
  const std::string cus15 = "'" + std::string(ROTA_EXAMPLES) + "/chandra_cus15.yaml'";
  ASSERT_EQ(rota("section " + cus15 + " --about 0.1,0 --no-plots -o " + quoted(out)).code, 0);
  std::ofstream(out / "marker.txt") << "from before\n";
  const std::vector<std::string> before = names(out);
  const std::string stiffness = slurp(out / "cus15_stiffness.csv"), result = slurp(out / "result.json");

  // the stiffness table (about the origin now) fits in 64 blocks of 512 bytes, the node table does not
  const Output o = run_shell("ulimit -f 64; " + rota_command() + " section " + cus15 + " --no-plots -o " + quoted(out),
                             dir_);
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("cus15_nodes.csv: File too large"), std::string::npos) << o.err;
  EXPECT_EQ(names(out), before);
  EXPECT_EQ(slurp(out / "cus15_stiffness.csv"), stiffness);
  EXPECT_EQ(slurp(out / "result.json"), result);
  expect_no_siblings(out);
}

// A run that does not converge (exit 3) leaves DIR as it was too.
TEST_F(OutputSetCli, ARunThatDoesNotConvergeLeavesTheDirectoryAsItWas) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(rota("section " + write("bar.yaml", kBar) + " --no-plots -o " + quoted(out)).code, 0);
  std::ofstream(out / "marker.txt") << "from before\n";
  const std::vector<std::string> before = names(out);
  const std::string text = replace(kFlight, "harmonics: 4}", "harmonics: 4, max_iterations: 1, continuation: false}");
  const Output o = rota("trim " + write("nc.yaml", text) + " --no-plots -o " + quoted(out));
  EXPECT_EQ(o.code, 3) << o.err;
  EXPECT_NE(o.err.find("no coupled trim"), std::string::npos) << o.err;
  EXPECT_EQ(names(out), before);
  expect_no_siblings(out);
}

// A directory of the user's own files is never replaced.
TEST_F(OutputSetCli, ADirectoryOfOtherFilesIsRefused) {
  const fs::path mine = dir_ / "mine";
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "keep\n";
  const Output o = rota("section " + write("bar.yaml", kBar) + " --no-plots -o " + quoted(mine));
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("error: the output directory " + mine.string() + " holds files of its own (no result.json or "
                       "checkpoint.json of a rota run)"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(names(mine), std::vector<std::string>{"notes.txt"});
  expect_no_siblings(mine);
}

TEST_F(OutputSetCli, AHungPlotScriptIsKilledAtItsTimeLimit) {
  const fs::path pid_file = dir_ / "plot.pid", out = dir_ / "out";
  const fs::path tools = hanging_tools(pid_file);
  const auto t0 = std::chrono::steady_clock::now();
  const Output o = run_shell("ROTA_TOOLS_DIR=" + quoted(tools) + " ROTA_PLOT_TIMEOUT=1 " + rota_command() +
                                 " section " + write("bar.yaml", kBar) + " -o " + quoted(out),
                             dir_);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("warning: plots skipped: the plot script did not finish in 1 s"), std::string::npos) << o.err;
  EXPECT_LT(seconds, 30);
  EXPECT_TRUE(fs::exists(out / "result.json"));
  EXPECT_TRUE(fs::exists(out / "bar_nodes.csv"));
  ASSERT_TRUE(fs::exists(pid_file)) << o.err;
  EXPECT_TRUE(ended(slurp(pid_file)));
  expect_no_siblings(out);
}

// SIGTERM while a plot is drawn ends the plot too, and removes the run's new directory.
TEST_F(OutputSetCli, ATerminatedRunTakesItsPlotProcessWithIt) {
  const fs::path pid_file = dir_ / "plot.pid", out = dir_ / "out", code = dir_ / "code.txt";
  const fs::path tools = hanging_tools(pid_file);
  const std::string script = "ROTA_TOOLS_DIR=" + quoted(tools) + " ROTA_PLOT_TIMEOUT=600 " + rota_command() +
                             " section " + write("bar.yaml", kBar) + " -o " + quoted(out) + " & p=$!; i=0; while [ ! -s " +
                             quoted(pid_file) + " ] && [ $i -lt 1200 ]; do sleep 0.05; i=$((i+1)); done; kill -TERM $p; "
                             "wait $p; echo $? > " + quoted(code);
  run_shell(script, dir_);
  EXPECT_EQ(slurp(code), "143\n");  // ended by the signal, as without a handler
  ASSERT_TRUE(fs::exists(pid_file));
  const std::string plot = slurp(pid_file);
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = ended(plot);
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(gone) << "the plot process " << plot << " outlived rota";
  EXPECT_FALSE(fs::exists(out));
  expect_no_siblings(out);
}

// `rota sweep -o` checks DIR before the first point, as the other commands do.
TEST_F(OutputSetCli, SweepChecksItsOutputDirectoryFirst) {
  const std::string uniform = "'" + std::string(ROTA_EXAMPLES) + "/uniform_blade_soft_inplane.yaml'";
  const Output o = rota("sweep " + uniform + " --param rotor.precone_deg --values 0:4:3 --analysis static -o /dev/null/x");
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("error: cannot create the output directory /dev/null/x: Not a directory"), std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find("sweep of"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("sweep 1/"), std::string::npos) << o.err;
  EXPECT_EQ(o.out, "");
}

}  // namespace
