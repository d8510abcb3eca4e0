// Bad input caught before it costs, in the program's words: a sweep path past the end of a list,
// text that is not UTF-8 in the JSON results, sizes that cannot fit (section meshes, azimuths,
// Floquet samples) refused before anything is allocated, a blade without mass, and memory that
// runs out all the same. Each runs the built `rota` and checks the exit code and the message.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rota::test;

class InputLimits : public CliTest {
 protected:
  InputLimits() : CliTest("input_limits") {}

  // `rota ARGS` on `text` written to NAME.yaml; the seconds it took in `seconds`.
  Output run_on(const std::string& command, const std::string& name, const std::string& text,
                const std::string& extra = "", double* seconds = nullptr) {
    const std::string file = write(name + ".yaml", text);
    const auto t0 = std::chrono::steady_clock::now();
    Output o = rota(command + " " + file + " " + extra);
    if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return o;
  }

  // Exit code 2 and `error: FILE:LINE:COL: ...` with LINE the line of `at` in `text`, and `fragment`.
  void expect_located(const Output& o, const std::string& name, const std::string& text, const std::string& at,
                      const std::string& fragment) {
    EXPECT_EQ(o.code, 2) << o.err;
    const std::string prefix = "error: " + (dir_ / (name + ".yaml")).string() + ":";
    // the error line (log lines such as `info: blade: section bar analysed` may come first)
    const auto at_pos = o.err.find(prefix);
    ASSERT_NE(at_pos, std::string::npos) << o.err;
    ASSERT_TRUE(at_pos == 0 || o.err[at_pos - 1] == '\n') << o.err;
    int line = 0, column = 0;
    char colon = 0;
    std::istringstream rest(o.err.substr(at_pos + prefix.size()));
    rest >> line >> colon >> column;
    EXPECT_EQ(colon, ':') << o.err;
    EXPECT_GT(column, 0) << o.err;
    EXPECT_EQ(line, line_of(text, at)) << o.err;
    EXPECT_NE(o.err.find(fragment), std::string::npos) << "expected '" << fragment << "' in " << o.err;
  }

  static int line_of(const std::string& text, const std::string& at) {
    const auto pos = text.find(at);
    if (pos == std::string::npos) throw std::logic_error("test text lacks: " + at);
    return 1 + int(std::count(text.begin(), text.begin() + long(pos), '\n'));
  }
};

TEST_F(InputLimits, SweepIndexPastTheListNamesThePathAndTheValidRange) {
  const std::string text = kFlight;  // blade.stations: one item
  for (const std::string index : {"999999999", "1", "99999999999999999999999"}) {
    SCOPED_TRACE(index);
    const Output o = run_on("sweep", "index", text, "--param blade.stations." + index + ".r --values 0:1:3");
    expect_located(o, "index", text, "stations:",
                   "blade.stations." + index + ".r: `blade.stations` is a list of 1 item, numbered from 0: index " +
                       index + " is out of range (valid indices: 0 to 0)");
  }
  // an item by a name no item has (the stations have no `name` key at all)
  const Output n = run_on("sweep", "index", text, "--param blade.stations.tip.r --values 0:1:3");
  expect_located(n, "index", text, "stations:", "no item is named `tip`");
}

TEST_F(InputLimits, TextThatIsNotUtf8IsWrittenWithReplacementCharacters) {
  const std::string bad = "caf\xe9 \xff";  // Latin-1 and a byte that is never UTF-8
  const std::string text = "rota: 1\nunits: SI\ntitle: " + bad + "\nmaterials:\n  st" + bad +
                           ": {E: 2.0e11, nu: 0.3, rho: 7800}\nsections:\n  bar: {type: rectangle, width: 0.1, "
                           "height: 0.05, material: st" + bad + "}\n";
  const Output c = run_on("check", "utf8", text);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("caf\xEF\xBF\xBD \xEF\xBF\xBD"), std::string::npos) << c.out;
  const fs::path out = dir_ / "out";
  const Output s = run_on("section", "utf8", text, "--json --no-plots -o '" + out.string() + "'");
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_TRUE(fs::exists(out / "result.json"));
  // a case file whose own name is not UTF-8
  const std::string name = "f\xe9";
  std::ofstream(dir_ / (name + ".yaml"), std::ios::binary) << kFlight;
  const Output m = rota("modes '" + (dir_ / (name + ".yaml")).string() + "' --json");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("f\xEF\xBF\xBD.yaml"), std::string::npos) << m.out.substr(0, 400);
}

// An SI box section typed in millimetres: 100 (m) wide with walls 0.76 mm thick.
const std::string kWideBox = R"(rota: 1
units: SI
materials:
  as4: {E1: 1.42e11, E2: 9.79e9, G12: 6.0e9, G23: 4.8e9, nu12: 0.30, rho: 1600}
sections:
  cus15:
    type: box
    width: 100
    height: 0.0135
    walls:
      all: [{material: as4, thickness: 0.000127, angle: 15, repeat: 6}]
)";

TEST_F(InputLimits, SectionMeshTooLargeIsRefusedAtTheLengthThatDrivesIt) {
  double seconds = 0;
  Output o = run_on("section", "wide", kWideBox, "--no-plots", &seconds);
  expect_located(o, "wide", kWideBox, "width: 100",
                 "sections.cus15.width: 100 would make about 7.87e+05 elements, more than the 200000");
  EXPECT_NE(o.err.find("a width of at most about 25.4 m"), std::string::npos) << o.err;
  EXPECT_LT(seconds, 10.0);  // refused before meshing

  // a wall of one ply 1e-9 thick: the automatic element size along it is 2e-9
  const std::string thin = replace(replace(kWideBox, "width: 100", "width: 0.2"),
                                   "thickness: 0.000127, angle: 15, repeat: 6", "thickness: 1e-9");
  o = run_on("section", "thin", thin, "--no-plots", &seconds);
  expect_located(o, "thin", thin, "all:", "sections.cus15.walls: are 1e-09 thick");
  EXPECT_LT(seconds, 10.0);

  // a given element size too small for the section
  const std::string sized =
      replace(kWideBox, "width: 100", "width: 20") + "    mesh: {element_size: 0.01, elements_per_ply: 20}\n";
  o = run_on("check", "sized", sized);
  expect_located(o, "sized", sized, "mesh:", "sections.cus15.mesh.element_size: 0.01 would make about");

  // a solid rectangle typed in millimetres
  const std::string rect = "rota: 1\nunits: SI\nmaterials:\n  steel: {E: 2.0e11, nu: 0.3, rho: 7800}\n"
                           "sections:\n  bar: {type: rectangle, width: 500, height: 0.05, material: steel}\n";
  o = run_on("section", "rect", rect, "--no-plots");
  expect_located(o, "rect", rect, "bar:", "sections.bar.width: 500 would make about 1e+06 elements");
}

TEST_F(InputLimits, AzimuthsAndFloquetSizesAreRefusedBeforeAllocating) {
  const std::string solution = "solution: {modes: 5, harmonics: 4}";
  struct Case {
    std::string name, solution, fragment;
  };
  const std::vector<Case> cases = {
      {"azimuths", "solution: {modes: 5, harmonics: 4, azimuths: 100000000}",
       "solution.azimuths: is 100000000; at most 10000 allowed"},
      {"azimuths_blades", "solution: {modes: 5, harmonics: 4, azimuths: 30}",
       "solution.azimuths: is 30; it must be a multiple of the 4 blades"},
      {"samples", "solution: {modes: 5, harmonics: 4, floquet_samples: 1000000000}",
       "solution.floquet_samples: is 1000000000; at most 10000 allowed"},
      {"steps", "solution: {modes: 5, harmonics: 4, floquet_steps: 1000000000}",
       "solution.floquet_steps: is 1000000000; at most 100000"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string text = replace(kFlight, solution, c.solution);
    double seconds = 0;
    const Output o = run_on("floquet", c.name, text, "", &seconds);
    expect_located(o, c.name, text, "solution:", c.fragment);
    EXPECT_LT(seconds, 10.0);
  }
}

TEST_F(InputLimits, BladeWithoutMassIsAnInputError) {
  // engineering properties: a mass per length of 1e-20 kg/m
  const std::string props = replace(kFlight, "mass: 6.46", "mass: 1.0e-20");
  Output o = run_on("modes", "props", props);
  expect_located(o, "props", props, "mass: 1.0e-20", "mass: the mass per length 1e-20 is zero for practical purposes");

  // a station by a section whose material has no density (rho defaults to 0)
  const std::string section = "rota: 1\nunits: SI\nmaterials:\n  steel: {E: 2.0e11, nu: 0.3}\nsections:\n"
                              "  bar: {type: rectangle, width: 0.2, height: 0.02, material: steel}\n"
                              "rotor: {blades: 4, radius: 5, rpm: 300}\nblade:\n  elements: 4\n"
                              "  stations: [{r: 0, section: bar}]\n";
  o = run_on("modes", "nomass", section);
  expect_located(o, "nomass", section, "{r: 0, section: bar}", "section `bar`: the mass per length is 0");
}

TEST_F(InputLimits, MemoryThatRunsOutIsReportedInTheProgramsWords) {
  // a section within the element limit, in an address space too small for it
  const std::string text = replace(kWideBox, "width: 100", "width: 20");
  const fs::path file = dir_ / "big.yaml", err = dir_ / "err.txt";
  std::ofstream(file) << text;
  const std::string cmd = "(ulimit -v 400000; '" + std::string(ROTA_EXE) + "' section '" + file.string() +
                          "' --no-plots) >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Output o{WIFEXITED(status) ? WEXITSTATUS(status) : -1, "", slurp(err)};
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("error: "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("out of memory"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("std::bad_alloc"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("CHOLMOD"), std::string::npos) << o.err;
}

}  // namespace

// Allowed-looking values that would run for minutes are refused at their key, with the limit the
// schema documents: a million blades (the balance samples a multiple of the blade count) and a
// structural damping of 1e6 (a fraction of critical, at most 1; the likely slip is a percentage).
namespace {
class RunawayRuns : public CliTest {
 protected:
  RunawayRuns() : CliTest("runaway_runs") {}
};
}  // namespace

TEST_F(RunawayRuns, BladeCountAndStructuralDampingHaveUpperLimits) {
  const std::string blades = replace(kFlight, "rotor: {blades: 4,", "rotor: {blades: 1000000,");
  const Output b = rota("trim " + write("blades.yaml", blades));
  EXPECT_EQ(b.code, 2) << b.err;
  EXPECT_NE(b.err.find("blades.yaml:3:"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("rotor.blades: is 1000000; at most 64 allowed"), std::string::npos) << b.err;
  const std::string damped = replace(kFlight, "solution: {modes: 5, harmonics: 4}",
                                     "solution: {modes: 5, harmonics: 4, structural_damping: 1e6}");
  const Output f = rota("floquet " + write("damped.yaml", damped));
  EXPECT_EQ(f.code, 2) << f.err;
  EXPECT_NE(f.err.find("solution.structural_damping: is 1000000; at most 1"), std::string::npos) << f.err;
  const Output h = rota("hover " + write("modal.yaml", replace(kHover, "stability: {method: modal, modes: 6}",
                                                               "stability: {method: modal, modes: 6, structural_damping: 2}")));
  EXPECT_EQ(h.code, 2) << h.err;
  EXPECT_NE(h.err.find("stability.structural_damping: is 2; at most 1"), std::string::npos) << h.err;
}

// A fine mesh (170 elements, 2043 dofs: the tuning, equilibrium and modal stability take ~15 s) is
// announced with its size and what it costs, each phase is named as it starts and its Newton
// iterations are logged (a quick run stays quiet: the small hover case logs none of it).
TEST_F(RunawayRuns, AFineMeshSaysWhatItCostsAndReportsItsIterations) {
  const Output h = rota("hover " + write("fine.yaml", replace(kHover, "elements: 6", "elements: 170")));
  ASSERT_EQ(h.code, 0) << h.err;
  EXPECT_NE(h.err.find("degrees of freedom: each tangent (K, C, M) is a dense"), std::string::npos) << h.err;
  for (const char* line : {"blade: tuning the uniform blade's stiffnesses", "static equilibrium: iteration 1,",
                           "coupled equilibrium: iteration 1,", "the modal stability about it (2043 dofs)"})
    EXPECT_NE(h.err.find(line), std::string::npos) << line << " in " << h.err;
  const Output q = rota("hover " + write("quick.yaml", kHover));
  ASSERT_EQ(q.code, 0) << q.err;
  EXPECT_EQ(q.err.find("equilibrium: iteration"), std::string::npos) << q.err;
  EXPECT_EQ(q.err.find("degrees of freedom: each tangent"), std::string::npos) << q.err;
}
