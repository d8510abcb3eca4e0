#pragma once
// What the command-line tests share: running the `rota` program and editing case-file text.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rota::test {

namespace fs = std::filesystem;

struct Output {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `rota ARGS` with stdout and stderr captured in files of `dir`; the exit code, or -1 when
// the program did not exit normally (a crash).
inline Output run_rota(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "out.txt", err = dir / "err.txt";
  const std::string cmd =
      std::string("'") + ROTA_EXE + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// The program, quoted for a shell command line.
inline std::string rota_command() { return std::string("'") + ROTA_EXE + "'"; }

// Runs the shell command line `script` (rota_command() in it) with its stdout and stderr captured
// in files of `dir`, unless the script redirects them itself; the exit code as run_rota.
inline Output run_shell(const std::string& script, const fs::path& dir) {
  const fs::path out = dir / "out.txt", err = dir / "err.txt";
  const std::string cmd = "(" + script + ") >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// One small section, quick to solve (for the tests of outputs and exit codes).
inline const char* const kBar = R"(rota: 1
units: SI
materials:
  alu: {E: 7.0e10, nu: 0.33, rho: 2700}
sections:
  bar: {type: rectangle, width: 0.1, height: 0.05, material: alu}
)";

// A small valid forward-flight case (a uniform soft-in-plane blade, mu = 0.25, propulsive trim)
// for the flight commands' tests.
inline const std::string kFlight = R"(rota: 1
units: SI
rotor: {blades: 4, radius: 4.91, rpm: 425}
blade:
  elements: 5
  stations: [{r: 0, properties: {EA: 1.0e8, GJ: 44809.3, EI_flap: 74267.6, EI_lag: 225086.0, mass: 6.46, k_m1: 0.0, k_m2: 0.12275}}]
aero: {solidity: 0.07, lock_number: 5.5}
flight:
  advance_ratio: 0.25
  trim: propulsive
solution: {modes: 5, harmonics: 4}
)";

// A small valid hover case (a uniform blade tuned to its frequencies, modal stability); tests
// refer to its line numbers.
inline const std::string kHover = R"(rota: 1
units: SI
rotor: {blades: 4, radius: 5.0, rpm: 300, root_offset: 0.25}
blade:
  elements: 6
  uniform: {flap_per_rev: 1.12, lag_per_rev: 0.73, torsion_per_rev: 4.0, mass_per_length: 10}
aero: {chord: 0.3, air_density: 1.225}
hover: {collective_deg: 8}
stability: {method: modal, modes: 6}
)";

// A command-line test with a scratch directory of its own (named after the fixture and the process,
// removed afterwards) in which `rota` runs and the cases are written.
class CliTest : public ::testing::Test {
 protected:
  explicit CliTest(const std::string& name) : name_(name) {}
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rota_" + name_ + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Output rota(const std::string& args) const { return run_rota(args, dir_); }
  static std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
  // `text` written to `name` in the directory; its path, quoted for the command line
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return quoted(p);
  }
  fs::path dir_;

 private:
  std::string name_;
};

// `s` with its one occurrence of `from` replaced (a test text without it, or with it twice, is a
// mistake in the test).
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::logic_error("test text lacks: " + from);
  if (s.find(from, pos + 1) != std::string::npos) throw std::logic_error("test text has twice: " + from);
  return s.replace(pos, from.size(), to);
}
// Line `line` (1-based) replaced by `text`; an empty text deletes the line.
inline std::string set_line(const std::string& s, int line, const std::string& text) {
  std::istringstream in(s);
  std::string out, l;
  for (int i = 1; std::getline(in, l); ++i) {
    if (i == line) {
      if (!text.empty()) out += text + "\n";
    } else {
      out += l + "\n";
    }
  }
  return out;
}
inline std::string delete_lines(const std::string& s, int first, int last) {
  std::string t = s;
  for (int i = last; i >= first; --i) t = set_line(t, i, "");
  return t;
}
inline std::string insert_after(const std::string& s, int line, const std::string& text) {
  std::istringstream in(s);
  std::string out, l;
  for (int i = 1; std::getline(in, l); ++i) {
    out += l + "\n";
    if (i == line) out += text + "\n";
  }
  return out;
}

}  // namespace rota::test
