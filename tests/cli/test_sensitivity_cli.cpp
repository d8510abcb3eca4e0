// `rota trim --sensitivity`: the derivatives in the JSON document, sensitivities.csv and the
// table; several parameters, a tied list; a path that is not in the case is an input error at
// its line and column (exit code 2) before anything is solved.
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

}  // namespace
