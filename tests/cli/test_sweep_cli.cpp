// `rota sweep`: the modes of a blade over the rotor speed (JSON, table, files), the numbers equal
// to `rota modes` on the edited case, failed points (exit 3), and usage errors (exit 2).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rota::test;
using nlohmann::json;

class SweepCli : public CliTest {
 protected:
  SweepCli() : CliTest("sweep_cli") {}

  static fs::path example(const char* name) { return fs::path(ROTA_EXAMPLES) / name; }
  // The example with `from` replaced by `to`, written into the test directory.
  fs::path edited(const char* name, const std::string& from, const std::string& to) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << replace(slurp(example(name)), from, to);
    return p;
  }
  // The frequencies in Hz of `rota modes` on a case file.
  std::vector<double> modes_hz(const fs::path& file) const {
    const Output o = rota("modes " + quoted(file) + " --json");
    EXPECT_EQ(o.code, 0) << o.err;
    const json doc = json::parse(o.out);  // named: a range-for would not keep a temporary alive
    std::vector<double> hz;
    for (const auto& m : doc["modes"]) hz.push_back(m["frequency_hz"].get<double>());
    return hz;
  }

};

const json* branch(const json& doc, const std::string& label) {
  for (const auto& b : doc["branches"])
    if (b["label"] == label) return &b;
  return nullptr;
}

bool have_matplotlib() { return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0; }

constexpr const char* kStrip = "epps_chandra_sweep0.yaml";  // sections analysed at each point
constexpr const char* kUniform = "uniform_blade_soft_inplane.yaml";

TEST_F(SweepCli, ModesOverRotorSpeedMatchRotaModes) {
  const Output o = rota("sweep " + quoted(example(kStrip)) + " --param rotor.rpm --values 0:400:5 --analysis modes --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const json j = json::parse(o.out);  // stdout is exactly the JSON document
  EXPECT_EQ(j["command"], "sweep");
  EXPECT_EQ(j["param"], "rotor.rpm");
  EXPECT_EQ(j["param_in_case"], 750);
  EXPECT_EQ(j["analysis"], "modes");
  EXPECT_EQ(j["values"], json({0, 100, 200, 300, 400}));
  ASSERT_EQ(j["points"].size(), 5u);
  for (const auto& p : j["points"]) {
    EXPECT_TRUE(p["ok"].get<bool>());
    EXPECT_FALSE(p.contains("error"));
    EXPECT_EQ(p["scalars"].size(), 4u);
  }
  EXPECT_GT(j["points"][4]["scalars"]["tip_u1"].get<double>(), j["points"][1]["scalars"]["tip_u1"].get<double>());
  ASSERT_EQ(j["branches"].size(), 8u);
  const json* flap = branch(j, "1F");
  ASSERT_NE(flap, nullptr);

  // imag is in Hz at rest, per rev when turning: 1F stiffens with the speed
  std::vector<double> hz;
  for (std::size_t k = 0; k < 5; ++k) {
    const double rpm = j["values"][k], imag = (*flap)["imag_per_rev"][k];
    hz.push_back(rpm > 0 ? imag * rpm / 60 : imag);
    EXPECT_EQ((*flap)["real_per_rev"][k].get<double>(), 0.0);
    EXPECT_GT((*flap)["mac"][k].get<double>(), 0.99);
  }
  for (std::size_t k = 1; k < 5; ++k) EXPECT_GT(hz[k], hz[k - 1] * 1.01) << "point " << k;

  // the first point is `rota modes` on the case at 0 rpm, the third at 200 rpm (per rev)
  const std::vector<double> at_rest = modes_hz(edited(kStrip, "rpm: 750", "rpm: 0"));
  ASSERT_FALSE(at_rest.empty());
  EXPECT_NEAR(hz[0], at_rest[0], 1e-9 * at_rest[0]);  // 1F is the lowest mode of the strip
  const std::vector<double> at_200 = modes_hz(edited(kStrip, "rpm: 750", "rpm: 200"));
  EXPECT_NEAR(hz[2], at_200[0], 1e-9 * at_200[0]);
}

TEST_F(SweepCli, TableAndFiles) {
  const fs::path out = dir_ / "out";
  Output o = rota("sweep " + quoted(example(kStrip)) + " --param blade.tip.sweep_deg --values 0:45:4 -o " + quoted(out));
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* k : {"Sweep of blade.tip.sweep_deg", "tip_u1", "1F_imag", "Lowest correlation"}) {
    EXPECT_NE(o.out.find(k), std::string::npos) << k << "\n" << o.out;
  }
  EXPECT_EQ(o.out.find("1F_real"), std::string::npos);  // undamped: no real columns in the table
  EXPECT_EQ(o.out.find("info:"), std::string::npos);    // logs and progress go to stderr
  EXPECT_NE(o.err.find("sweep 4/4"), std::string::npos) << o.err;

  const json j = json::parse(slurp(out / "result.json"));
  EXPECT_EQ(j["values"], json({0, 15, 30, 45}));
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_EQ(csv.rfind("value,ok,tip_u1,tip_u2,tip_u3,tip_twist,1F_real,1F_imag,1F_zeta,1F_mode,1L_real,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  if (have_matplotlib()) {
    for (const char* png : {"sweep_real.png", "sweep_imag.png", "root_locus.png"}) {
      EXPECT_TRUE(fs::exists(out / png)) << png << "\n" << o.err;
    }
  }
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left-over " << e.path();
  }
}

TEST_F(SweepCli, StaticAnalysisPlotsItsScalars) {
  const fs::path out = dir_ / "static";
  const Output o = rota("sweep " + quoted(example(kUniform)) + " --param rotor.precone_deg --values 0:4:3 --analysis static --threads 1 -o " + quoted(out));
  ASSERT_EQ(o.code, 0) << o.err;
  const json j = json::parse(slurp(out / "result.json"));
  EXPECT_TRUE(j["branches"].empty());
  const auto& p = j["points"];
  ASSERT_EQ(p.size(), 3u);
  for (const char* k : {"tip_u1", "tip_u2", "tip_u3", "tip_twist", "tip_slope_flap", "tip_slope_lag", "iterations"}) {
    EXPECT_TRUE(p[0]["scalars"].contains(k)) << k;
  }
  // the centrifugal force pulls a coned blade back toward the plane of rotation: in the blade
  // frame, which cones with it, the tip goes down, the more so the larger the precone
  const double u3[] = {p[0]["scalars"]["tip_u3"], p[1]["scalars"]["tip_u3"], p[2]["scalars"]["tip_u3"]};
  EXPECT_NEAR(u3[0], 0.0, 1e-12);
  EXPECT_LT(u3[1], 0.0);
  EXPECT_LT(u3[2], 1.5 * u3[1]);
  if (have_matplotlib()) {
    EXPECT_TRUE(fs::exists(out / "sweep_scalars.png")) << o.err;
  }
}

// A uniform blade is tuned to its frequencies per rev at rotor.rpm: swept over the speed it is
// re-tuned at every value, and cannot be at 0 rpm. That point fails and the others go on.
TEST_F(SweepCli, FailedPointsAreReportedWithExitCode3) {
  const fs::path out = dir_ / "uniform";
  const Output o = rota("sweep " + quoted(example(kUniform)) + " --param rotor.rpm --values 0:400:5 --analysis modes --json -o " + quoted(out));
  EXPECT_EQ(o.code, 3) << o.err;
  const json j = json::parse(o.out);
  ASSERT_EQ(j["points"].size(), 5u);
  EXPECT_FALSE(j["points"][0]["ok"].get<bool>());
  EXPECT_NE(j["points"][0]["error"].get<std::string>().find("needs rpm > 0"), std::string::npos);
  EXPECT_NE(o.err.find("point 1 of 5, rotor.rpm = 0, failed"), std::string::npos) << o.err;
  const json* flap = branch(j, "1F");
  ASSERT_NE(flap, nullptr);
  EXPECT_TRUE((*flap)["imag_per_rev"][0].is_null());
  for (std::size_t k = 1; k < 5; ++k) EXPECT_NEAR((*flap)["imag_per_rev"][k].get<double>(), 1.125, 1e-6);
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, 6), "0,0,,,") << csv;  // the failed row: value, ok = 0, no numbers
  // the point at 100 rpm is `rota modes` on the case at 100 rpm
  const std::vector<double> hz = modes_hz(edited(kUniform, "rpm: 425", "rpm: 100"));
  const json* lag = branch(j, "1L");
  ASSERT_NE(lag, nullptr);
  EXPECT_NEAR((*lag)["imag_per_rev"][1].get<double>() * 100 / 60, hz[0], 1e-9 * hz[0]);
}

TEST_F(SweepCli, BadParameterPathExits2) {
  const std::string c = quoted(example(kUniform));
  Output o = rota("sweep " + c + " --param rotor.rmp --values 0:400:5");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("uniform_blade_soft_inplane.yaml:9:8: rotor.rmp: `rotor` has no key `rmp`"), std::string::npos)
      << o.err;
  o = rota("sweep " + c + " --param blade.uniform --values 0:1:2");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("blade.uniform: is a map, not a number"), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty());
}

TEST_F(SweepCli, BadValuesExit2) {
  const std::string c = quoted(example(kUniform)) + " --param rotor.rpm --values ";
  for (const char* bad : {"0:400", "0:400:0", "a:400:5", "0:400:2.5", "0:400:10001", "0:400:5:1", ""}) {
    const Output o = rota("sweep " + c + "'" + bad + "'");
    EXPECT_EQ(o.code, 2) << bad;
    EXPECT_NE(o.err.find("--values"), std::string::npos) << bad << ": " << o.err;
  }
  const Output o = rota("sweep " + c + "0:400:0");
  EXPECT_NE(o.err.find("N `0` must be a whole number >= 1"), std::string::npos) << o.err;
  EXPECT_EQ(rota("sweep " + quoted(example(kUniform)) + " --param rotor.rpm --values 1:2:2 --analysis nope").code, 2);
}

}  // namespace

namespace {
// The points' numbers of a sweep's JSON document (its timings left out).
json without_times(json j) {
  j.erase("wall_time_s");
  for (auto& p : j["points"]) p.erase("seconds");
  return j;
}
}  // namespace

// A sweep of a case whose stations are cross sections gives the same numbers bit for bit on one
// thread and on two, run after run: each point's spar is analysed again (a ply angle), two of them
// at once on two threads. (They differed at 1e-12 while concurrent METIS orderings shared its
// random-number state; tests/unit/test_section_threads.cpp.)
TEST_F(SweepCli, ASweepWithCrossSectionsIsTheSameOnAnyThreadCount) {
  const std::string c = quoted(example("hover/composite_single_cell_hover.yaml"));
  const std::string args = " --param 'sections.spar.walls.top.*.angle' --values 0:30:4 --analysis modes --json";
  const Output one = rota("sweep " + c + args + " --threads 1");
  ASSERT_EQ(one.code, 0) << one.err;
  const json reference = without_times(json::parse(one.out));
  for (int run = 0; run < 2; ++run) {
    const Output two = rota("sweep " + c + args + " --threads 2");
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_EQ(without_times(json::parse(two.out)), reference) << "run " << run;
  }
}
