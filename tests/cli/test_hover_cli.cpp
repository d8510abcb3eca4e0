// `rota hover` end to end: the shipped isotropic hover example (text, JSON, files), and broken
// aerodynamic inputs (exit code 2 at the offending line).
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


class HoverCli : public CliTest {
 protected:
  HoverCli() : CliTest("hover_cli") {}
};

TEST_F(HoverCli, ShippedExampleGivesTrimDeflectionsAndLabelledEigenvalues) {
  const std::string example = "'" + (fs::path(ROTA_EXAMPLES) / "hover_isotropic_stiff_inplane.yaml").string() + "'";
  const Output o = rota("hover " + example + " --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["command"], "hover");
  for (const char* k : {"collective_deg", "thrust_coefficient", "ct_over_sigma", "inflow", "tip", "stations",
                        "eigenvalues", "method", "rotor", "stable"})
    EXPECT_TRUE(j.contains(k)) << k;
  // the literature blade's parameters come back as given (Lock number 5, solidity 0.1)
  EXPECT_NEAR(j["rotor"]["lock_number"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(j["rotor"]["solidity"].get<double>(), 0.1, 1e-8);
  EXPECT_NEAR(j["collective_deg"].get<double>(), 11.46, 1e-12);
  // momentum inflow of the thrust it produces
  EXPECT_NEAR(j["inflow"].get<double>(), std::sqrt(j["thrust_coefficient"].get<double>() / 2), 1e-10);
  EXPECT_GT(j["tip"]["u3"].get<double>(), 0.0);  // flaps up under thrust
  const auto& ev = j["eigenvalues"];
  ASSERT_GE(ev.size(), 6u);
  EXPECT_EQ(ev[0]["label"], "1F");
  EXPECT_EQ(ev[1]["label"], "1L");
  // 1F damping near the rigid-blade -gamma/16 = -0.3125 (the elastic blade at 0.2 rad: within 15 %)
  EXPECT_NEAR(ev[0]["real_per_rev"].get<double>(), -0.3125, 0.15 * 0.3125);
  EXPECT_NEAR(ev[1]["imag_per_rev"].get<double>(), 1.5, 0.1);
  // the verdict is the sign of the largest real part; the second lag mode (no structural damping,
  // next to no aerodynamic damping) is neutral, +6e-5 /rev at 8 elements as at 32
  double largest = -1e300;
  for (const auto& e : ev) largest = std::max(largest, e["real_per_rev"].get<double>());
  EXPECT_EQ(j["stable"].get<bool>(), largest < 0.0);
  EXPECT_EQ(ev[5]["label"], "2L");
  EXPECT_LT(std::abs(ev[5]["real_per_rev"].get<double>()), 1e-3);

  const Output f = rota("hover " + example + " -o '" + (dir_ / "out").string() + "'");
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_NE(f.out.find("Stability (full system"), std::string::npos);
  for (const char* file : {"result.json", "deflections.csv", "eigenvalues.csv", "deflection.png", "eigenvalues.png"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / file)) << file;
}

TEST_F(HoverCli, TrimToAThrustCoefficient) {
  const Output o = rota("hover " + write("trim.yaml", replace(kHover, "hover: {collective_deg: 8}", "hover: {ct_over_sigma: 0.06}")) + " --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_NEAR(j["ct_over_sigma"].get<double>(), 0.06, 1e-10);
  EXPECT_EQ(j["method"], "modal");
  EXPECT_EQ(j["basis"], 6);
}

// The full system by Arnoldi from the case keys: at least the eigenvalues asked, every one below
// the radius it reports, and the solver named in the result.
TEST_F(HoverCli, ArnoldiSolverFromTheCaseKeys) {
  const std::string text = replace(kHover, "method: modal, modes: 6", "method: full, solver: arnoldi, eigenvalues: 8");
  const Output o = rota("hover " + write("arnoldi.yaml", text) + " --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["method"], "full");
  EXPECT_EQ(j["solver"], "arnoldi");
  EXPECT_FALSE(j.contains("solver_fallback"));
  const auto& ev = j["eigenvalues"];
  ASSERT_GE(ev.size(), 8u);
  const double last = std::hypot(ev.back()["real_per_rev"].get<double>(), ev.back()["imag_per_rev"].get<double>());
  EXPECT_LT(last, j["complete_below_per_rev"].get<double>());
  const Output d = rota("hover " + write("dense.yaml", replace(text, "solver: arnoldi, eigenvalues: 8", "solver: dense")) +
                        " --json");
  ASSERT_EQ(d.code, 0) << d.err;
  const auto jd = nlohmann::json::parse(d.out);
  EXPECT_EQ(jd["solver"], "dense");
  EXPECT_FALSE(jd.contains("complete_below_per_rev"));
  ASSERT_GT(jd["eigenvalues"].size(), ev.size());
  for (std::size_t i = 0; i < ev.size(); ++i) EXPECT_EQ(ev[i]["label"], jd["eigenvalues"][i]["label"]) << i;
}

// The literature's way: chord by c/R, thrust by C_T. And a coupled Newton that cannot converge in
// the iterations allowed is reported with exit code 3 and the residuals, not as a result.
TEST_F(HoverCli, NondimensionalInputsAndNonConvergence) {
  const std::string nd = replace(replace(kHover, "chord: 0.3", "chord_over_radius: 0.06"), "collective_deg: 8",
                                 "thrust_coefficient: 0.005");
  const Output o = rota("hover " + write("nd.yaml", nd) + " --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_NEAR(j["rotor"]["chord_over_radius"].get<double>(), 0.06, 1e-12);
  EXPECT_NEAR(j["thrust_coefficient"].get<double>(), 0.005, 1e-11);
  EXPECT_GT(j["max_angle_of_attack_deg"].get<double>(), 0.0);
  const Output f = rota("hover " + write("stuck.yaml", replace(kHover, "collective_deg: 8", "collective_deg: 8, max_iterations: 1")));
  EXPECT_EQ(f.code, 3) << f.err;
  EXPECT_NE(f.err.find("no aeroelastic equilibrium after 1 coupled Newton iterations"), std::string::npos) << f.err;
}

TEST_F(HoverCli, BrokenAerodynamicInputsGiveExitCode2AtTheirLine) {
  struct Broken {
    std::string name, text;
    int line;
    std::string fragment;
  };
  const std::string& h = kHover;
  const std::vector<Broken> cases = {
      {"no_aero", set_line(set_line(h, 9, ""), 7, ""), 7, "needs the blade's `aero`"},
      {"chord_and_solidity", replace(h, "chord: 0.3,", "chord: 0.3, solidity: 0.07,"), 7, "exactly one of `chord`, `solidity`"},
      {"no_chord", replace(h, "chord: 0.3, ", ""), 7, "exactly one of `chord`, `solidity`"},
      {"thrust_and_ct_over_sigma", replace(h, "collective_deg: 8", "thrust_coefficient: 0.005, ct_over_sigma: 0.07"), 8, "cannot be combined"},
      {"density_and_lock", replace(h, "air_density: 1.225", "air_density: 1.225, lock_number: 5"), 7, "cannot be combined"},
      {"negative_chord", replace(h, "chord: 0.3", "chord: -0.3"), 7, "must be a positive number"},
      {"bad_reverse_flow", replace(h, "air_density: 1.225", "air_density: 1.225, reverse_flow: nowhere"), 7, "pointwise, circle or none"},
      {"collective_and_thrust", replace(h, "collective_deg: 8", "collective_deg: 8, ct_over_sigma: 0.07"), 8, "cannot be combined"},
      {"collective_huge", replace(h, "collective_deg: 8", "collective_deg: 75"), 8, "less than 60"},
      {"prescribed_without_ratio", replace(h, "collective_deg: 8", "collective_deg: 8, inflow: prescribed"), 8, "inflow_ratio"},
      {"ratio_without_prescribed", replace(h, "collective_deg: 8", "collective_deg: 8, inflow_ratio: 0.05"), 8, "inflow_ratio"},
      {"hover_unknown_key", replace(h, "collective_deg: 8", "collective: 8"), 8, "unknown key `collective`"},
      {"modes_with_full", replace(h, "method: modal", "method: full"), 9, "`method: modal` only"},
      {"bad_method", replace(h, "method: modal", "method: floquet"), 9, "full or modal"},
      {"modes_zero", replace(h, "modes: 6", "modes: 0"), 9, ">= 1"},
      {"solver_with_modal", replace(h, "modes: 6}", "modes: 6, solver: arnoldi}"), 9, "`method: full` only"},
      {"count_with_dense", replace(h, "method: modal, modes: 6", "method: full, solver: dense, eigenvalues: 20"), 9,
       "Arnoldi solver only"},
      {"bad_solver", replace(h, "method: modal, modes: 6", "method: full, solver: lanczos"), 9, "arnoldi"},
      {"aero_without_blade",
       "rota: 1\nunits: SI\nmaterials: {alu: {E: 7.0e10, nu: 0.3}}\n"
       "sections: {bar: {type: rectangle, width: 0.1, height: 0.02, material: alu}}\n"
       "aero: {chord: 0.3, air_density: 1.2}\n",
       5, "without a `blade`"},
  };
  for (const Broken& c : cases) {
    SCOPED_TRACE(c.name);
    for (const std::string command : {"check", "hover --no-plots"}) {
      const Output r = rota(command + " " + write(c.name + ".yaml", c.text));
      EXPECT_EQ(r.code, 2) << command << ": " << r.err;
      EXPECT_NE(r.err.find(c.name + ".yaml:" + std::to_string(c.line) + ":"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
    }
  }
  // more axial modes than the 6-element blade has: found only once it is built, still exit code 2
  // at the line that asked for them
  const Output ax = rota("hover --no-plots " + write("axial.yaml", replace(h, "modes: 6}", "modes: 6, axial_modes: 20}")));
  EXPECT_EQ(ax.code, 2) << ax.err;
  EXPECT_NE(ax.err.find("axial.yaml:9:"), std::string::npos) << ax.err;
  EXPECT_NE(ax.err.find("axial mode(s) asked for the modal basis"), std::string::npos) << ax.err;
  // a structural case without `aero`: hover says what it needs
  const Output r = rota("hover " + write("plain.yaml", set_line(set_line(set_line(h, 9, ""), 8, ""), 7, "")));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("has no `aero`"), std::string::npos) << r.err;
}

}  // namespace
