// `rota trim --sensitivity`: the derivatives in the JSON document, sensitivities.csv and the
// table; several parameters, a tied list; a path that is not in the case is an input error at
// its line and column (exit code 2) before anything is solved; a parameter at a bound of the
// schema is differenced one-sided.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rota::test;

// The small forward-flight case of cli_support.hpp with its weight coefficient written (to be a
// parameter it must be in the file); line numbers below refer to it.
const std::string kWeighed = replace(kFlight, "  trim: propulsive\n", "  weight_coefficient: 0.005\n  trim: propulsive\n");

class SensitivityCli : public CliTest {
 protected:
  SensitivityCli() : CliTest("sensitivity_cli") {}
};

TEST_F(SensitivityCli, TrimWritesTheDerivativesOfEachParameter) {
  const fs::path out = dir_ / "s";
  const Output o = rota("trim --sensitivity blade.stations.0.properties.EI_flap --sensitivity flight.weight_coefficient " +
                        write("s.yaml", kWeighed) + " --threads 2 --json -o '" + out.string() + "' --no-plots");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  const auto& s = j["sensitivities"];
  EXPECT_EQ(s["method"], "direct");
  ASSERT_EQ(s["parameters"].size(), 2u);
  EXPECT_EQ(s["parameters"][0]["name"], "blade.stations.0.properties.EI_flap");
  EXPECT_DOUBLE_EQ(s["parameters"][0]["value"].get<double>(), 74267.6);
  EXPECT_NEAR(s["parameters"][0]["step"].get<double>(), 7.42676, 1e-9);  // 1e-4 of the value
  for (const char* k : {"collective", "cyclic_cos", "cyclic_sin", "shaft_angle", "inflow", "thrust_coefficient",
                        "flap_1c", "flap_1s", "Fx_cos", "Mz_sin", "objective"}) {
    EXPECT_TRUE(s["parameters"][1]["derivatives"].contains(k)) << k;
    EXPECT_TRUE(s["baseline"].contains(k)) << k;
  }
  // the baseline values are the result's own; C_T follows the weight nearly one to one
  EXPECT_DOUBLE_EQ(s["baseline"]["objective"].get<double>(), j["hub_loads"]["objective"].get<double>());
  EXPECT_NEAR(s["parameters"][1]["derivatives"]["thrust_coefficient"].get<double>(), 1.0, 0.01);
  EXPECT_GT(s["parameters"][1]["derivatives"]["collective"].get<double>(), 0.0);
  const std::string csv = slurp(out / "sensitivities.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(0, 32), "parameter,value,step,collective,");
  EXPECT_NE(csv.find("\nflight.weight_coefficient,0.005,"), std::string::npos) << csv;
  // the same run's table
  const Output t = rota("trim --sensitivity flight.weight_coefficient " + write("t.yaml", kWeighed));
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("Sensitivities (direct"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("p1: flight.weight_coefficient = 0.005"), std::string::npos) << t.out;
}

TEST_F(SensitivityCli, APathNotInTheCaseIsAnInputErrorAtItsLine) {
  const Output r = rota("trim --sensitivity blade.stations.0.properties.EI_flop " + write("bad.yaml", kWeighed));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:6:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("EI_flop"), std::string::npos) << r.err;
  const Output m = rota("trim --sensitivity flight.weight_coefficient --sensitivity-method secant " + write("m.yaml", kWeighed));
  EXPECT_EQ(m.code, 2) << m.err;
}

// A parameter at a bound of the schema (a flat-plate area of 0: >= 0) has no central difference;
// the second-order one-sided one takes its place, and the result says so and why (the case's own
// message for the value that left the domain). Checked against the central difference a little
// inside the domain (at 5e-4, five steps in): the derivatives of the controls, smooth in the
// parameter, agree within 1e-3 (seen 2e-4 on the soft-in-plane baseline).
TEST_F(SensitivityCli, AParameterAtABoundIsDifferencedOneSided) {
  auto run = [&](const std::string& value) {
    const std::string c = write("fp" + value + ".yaml", replace(kFlight, "  trim: propulsive\n",
                                                                "  flat_plate_area_ratio: " + value + "\n  trim: propulsive\n"));
    const Output o = rota("trim --sensitivity flight.flat_plate_area_ratio " + c + " --json");
    EXPECT_EQ(o.code, 0) << o.err;
    return nlohmann::json::parse(o.out)["sensitivities"]["parameters"][0];
  };
  const auto at0 = run("0"), inside = run("0.0005");
  EXPECT_EQ(at0["difference"], "forward");
  EXPECT_NE(at0["difference_reason"].get<std::string>().find("must be a non-negative number"), std::string::npos)
      << at0["difference_reason"];
  EXPECT_EQ(inside["difference"], "central");
  EXPECT_FALSE(inside.contains("difference_reason"));
  for (const char* k : {"collective", "shaft_angle"}) {
    const double a = at0["derivatives"][k].get<double>(), b = inside["derivatives"][k].get<double>();
    EXPECT_NEAR(a, b, 1e-3 * std::abs(b)) << k;
  }
  const std::string c = write("t.yaml", replace(kFlight, "  trim: propulsive\n", "  flat_plate_area_ratio: 0\n  trim: propulsive\n"));
  const Output t = rota("trim --sensitivity flight.flat_plate_area_ratio " + c);
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("forward difference (second order, one-sided): flight.flat_plate_area_ratio - 0.0001 is outside"),
            std::string::npos)
      << t.out;
}

}  // namespace
