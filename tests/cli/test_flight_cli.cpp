// `rota trim` and `rota floquet` end to end: a small forward-flight case (text, JSON, files),
// broken flight inputs (exit code 2 at the offending line), and a trim that is not reached
// (exit code 3, no result written).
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

// kFlight (cli_support.hpp): a valid forward-flight case; the line numbers below refer to it.

class FlightCli : public CliTest {
 protected:
  FlightCli() : CliTest("flight_cli") {}
};

TEST_F(FlightCli, FloquetGivesTrimHubLoadsTipResponseAndExponents) {
  const fs::path out = dir_ / "ff";
  const Output o = rota("floquet " + write("ff.yaml", kFlight) + " --json -o '" + out.string() + "' --no-plots");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["command"], "floquet");
  // the integration of the monodromy reports its progress too (a large basis takes minutes there)
  EXPECT_NE(o.err.find("info: monodromy "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(" (100 %)"), std::string::npos) << o.err;
  for (const char* k : {"collective_deg", "cyclic_cos_deg", "cyclic_sin_deg", "shaft_angle_deg", "inflow"})
    EXPECT_TRUE(j["trim"].contains(k)) << k;
  // trimmed to the default weight coefficient
  EXPECT_NEAR(j["thrust_coefficient"].get<double>(), 0.005, 2e-4);
  const auto& h = j["hub_loads"]["harmonics"];
  ASSERT_GE(h.size(), 4u);
  for (const char* k : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) {
    EXPECT_TRUE(h[3][k].contains("amplitude_nondimensional")) << k;
    EXPECT_GT(h[3][k]["amplitude"].get<double>(), 0.0) << k;                         // 4/rev
    EXPECT_LT(h[0][k]["amplitude"].get<double>(), 1e-9 * h[3][k]["amplitude"].get<double>() + 1e-9) << k;  // 1/rev
  }
  EXPECT_GT(j["hub_loads"]["objective"].get<double>(), 0.0);
  EXPECT_EQ(j["tip_response"].size(), 72u);
  ASSERT_FALSE(j["floquet"].empty());
  for (const auto& e : j["floquet"]) {
    EXPECT_TRUE(e.contains("label"));
    EXPECT_LT(e["real_per_rev"].get<double>(), 0.0);  // the baseline is stable
  }
  for (const char* f : {"result.json", "tip_response.csv", "hub_loads.csv", "hub_history.csv", "modal_response.csv",
                        "floquet.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

// A torsional stiffness typed 1e-12 trims, at a collective and an elastic twist no rotor has: the
// run says so (warnings on stderr and in the JSON); the baseline case has no warning, and its
// largest angle of attack over the disk is a plausible one.
TEST_F(FlightCli, ImplausibleTrimsAreWarnedAbout) {
  const Output base = rota("trim " + write("ff.yaml", kFlight) + " --json");
  ASSERT_EQ(base.code, 0) << base.err;
  const auto b = nlohmann::json::parse(base.out);
  EXPECT_TRUE(b["warnings"].empty()) << b["warnings"].dump();
  EXPECT_GT(b["max_angle_of_attack_deg"].get<double>(), 3.0);
  EXPECT_LT(b["max_angle_of_attack_deg"].get<double>(), 12.0);
  const Output o = rota("trim " + write("gj.yaml", replace(kFlight, "GJ: 44809.3", "GJ: 1.0e-12")) + " --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["warnings"].size(), 3u) << j["warnings"].dump();
  EXPECT_NE(o.err.find("warning: the trimmed collective is"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("check the torsional stiffness (GJ)"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("the linear lift has no stall"), std::string::npos) << o.err;
}

// A Floquet step count too small for RK4 (24 per rev here, where the automatic rule asks for
// several hundred) is refined until the Liouville check passes, with a warning, and the verdict
// is the automatic one's; the JSON names the steps asked and the check.
TEST_F(FlightCli, TooFewFloquetStepsAreRefinedNotReported) {
  const Output automatic = rota("floquet " + write("ff.yaml", kFlight) + " --json");
  ASSERT_EQ(automatic.code, 0) << automatic.err;
  const std::string few = replace(kFlight, "solution: {modes: 5, harmonics: 4}",
                                  "solution: {modes: 5, harmonics: 4, floquet_steps: 24}");
  const Output o = rota("floquet " + write("few.yaml", few) + " --json");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("24 RK4 steps per rev fail the Liouville check; refined to"), std::string::npos) << o.err;
  const auto j = nlohmann::json::parse(o.out), a = nlohmann::json::parse(automatic.out);
  const auto& check = j["floquet_check"];
  EXPECT_EQ(check["requested_steps_per_rev"].get<int>(), 24);
  EXPECT_GT(check["steps_per_rev"].get<int>(), 24);
  EXPECT_TRUE(check["liouville_passed"].get<bool>());
  EXPECT_LE(check["liouville_error"].get<double>(), check["liouville_tolerance"].get<double>());
  EXPECT_EQ(check["stable"], a["floquet_check"]["stable"]);
  // the least-damped exponent within the coarser grid's RK4 error (a few per cent of |s|)
  const double s = a["floquet"][0]["real_per_rev"].get<double>(), w = a["floquet"][0]["imag_per_rev"].get<double>();
  EXPECT_NEAR(j["floquet"][0]["real_per_rev"].get<double>(), s, 0.03 * std::hypot(s, w) + 1e-3);
}

// `--method time-marching`: the periodic response by shooting (the default) to its 1e-9, reported
// with its convergence record; the marched loads of the four blades cancel but for the 4/rev
// (their accuracy against the balance: HarmonicBalanceVsTimeMarching; this case's 4 harmonics
// leave the balance itself 10 % short at 4/rev).
TEST_F(FlightCli, TimeMarchingByShootingReportsItsPeriodicity) {
  const std::string c = write("ff.yaml", kFlight);
  const Output o = rota("trim " + c + " --json --method time-marching");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_NE(j["method"].get<std::string>().find("shooting"), std::string::npos) << j["method"];
  EXPECT_LE(j["periodicity_convergence"]["residual"].get<double>(), 1e-9);
  EXPECT_LE(j["periodicity_convergence"]["iterations"].get<int>(), 8);
  const auto& h = j["hub_loads"]["harmonics"];
  for (const char* k : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) {
    EXPECT_GT(h[3][k]["amplitude"].get<double>(), 0.0) << k;
    EXPECT_LT(h[0][k]["amplitude"].get<double>(), 1e-9 * h[3][k]["amplitude"].get<double>() + 1e-9) << k;
  }
  const Output bad = rota("trim " + c + " --method time-marching --periodic-solver newton");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("periodic-solver"), std::string::npos) << bad.err;
}

TEST_F(FlightCli, BrokenFlightInputsGiveExitCode2AtTheirLine) {
  struct Case {
    std::string name, text;
    int line;
    std::string fragment;
  };
  const std::string& f = kFlight;
  const std::vector<Case> cases{
      {"negative_mu", replace(f, "advance_ratio: 0.25", "advance_ratio: -0.1"), 9, "advance_ratio"},
      {"huge_mu", replace(f, "advance_ratio: 0.25", "advance_ratio: 1.5"), 9, "at most 1"},
      {"unknown_trim", replace(f, "trim: propulsive", "trim: {glide: {}}"), 10, "unknown trim"},
      {"trim_word", replace(f, "trim: propulsive", "trim: wind_tunnel"), 10, "trim"},
      {"tunnel_without_thrust", replace(f, "trim: propulsive", "trim: {wind_tunnel: {shaft_deg: 2}}"), 10, "ct_over_sigma"},
      {"unknown_flight_key", replace(f, "advance_ratio: 0.25", "advance_ratio: 0.25\n  speed: 70"), 10, "speed"},
      {"few_azimuths", replace(f, "harmonics: 4}", "harmonics: 4, azimuths: 8}"), 11, "azimuths"},
      {"flight_without_aero", replace(f, "aero: {solidity: 0.07, lock_number: 5.5}\n", ""), 8, "aero"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Output r = rota("trim " + write(c.name + ".yaml", c.text));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(c.name + ".yaml:" + std::to_string(c.line) + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
  }
  // a case without `flight`
  const Output r = rota("trim " + write("no_flight.yaml", delete_lines(f, 8, 10)));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("flight"), std::string::npos) << r.err;
}

// One Newton iteration cannot reach the trim: reported as not converged (exit 3), nothing written.
TEST_F(FlightCli, TrimNotReachedExitsWith3) {
  const fs::path out = dir_ / "nc";
  const std::string text = replace(kFlight, "harmonics: 4}", "harmonics: 4, max_iterations: 1, continuation: false}");
  const Output r = rota("trim " + write("nc.yaml", text) + " -o '" + out.string() + "'");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("no coupled trim"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "result.json"));
}

}  // namespace

// mu = 1 cannot be trimmed (the propulsive trim's collective climbs past 30 deg by mu = 0.6): the
// direct solution stalls twice, then the continuation in mu steps up from hover. Each of its
// steps runs on a basis built about its own advance ratio's rigid-blade reference (on mu = 1's
// basis throughout, its first step at mu = 0.05 stalled for 30 iterations, where a direct solve at
// 0.05 converges in 6); it gets as far as the trim goes and the error names the advance ratio
// asked for first, then how far the continuation got and where it stopped.
TEST_F(FlightCli, AnUntrimmableAdvanceRatioSaysHowFarTheContinuationGot) {
  const Output o = rota("trim " + write("mu1.yaml", replace(kFlight, "advance_ratio: 0.25", "advance_ratio: 1.0")));
  EXPECT_EQ(o.code, 3) << o.err;
  const std::string& e = o.err;
  EXPECT_NE(e.find("error: forward flight at mu = 1.000: no trim."), std::string::npos) << e;
  EXPECT_NE(e.find("the continuation in mu from hover reached mu = 0.600"), std::string::npos) << e;
  EXPECT_NE(e.find("then failed at mu = 0.650"), std::string::npos) << e;
  int first_step = 0;
  for (std::size_t at = e.find("mu 0.050  iteration"); at != std::string::npos; at = e.find("mu 0.050  iteration", at + 1))
    ++first_step;
  EXPECT_GE(first_step, 2);
  EXPECT_LE(first_step, 9);  // iterations 0..8
}

// The Magnus integrator asked for on a basis it cannot integrate (60 modes of a 10-element blade:
// fast mesh modes whose periodic coefficients vary too much over its step) stops with exit 3 and
// says so, never a non-finite verdict; chosen automatically, RK4 would take over (not run here:
// RK4 needs 5e5 steps per rev on this basis, minutes).
TEST_F(FlightCli, AMagnusMonodromyThatOverflowsIsReportedNotReturned) {
  const std::string c = write("m60.yaml", replace(replace(kFlight, "elements: 5", "elements: 10"),
                                                  "solution: {modes: 5, harmonics: 4}",
                                                  "solution: {modes: 60, harmonics: 4, floquet_integrator: magnus}"));
  const Output o = rota("floquet " + c);
  EXPECT_EQ(o.code, 3) << o.err;
  EXPECT_NE(o.err.find("the Magnus monodromy overflows at step"), std::string::npos) << o.err;
}
