// A near-rigid blade on a flap hinge (how a rigid blade is modelled): bending and torsion
// stiffness S m Omega^2 R^4 with S from 1e5 to 1e8, EA = 100 EI / R^2. The static equilibrium and
// the hover equilibrium converge at every S (from rest, the centrifugal tension is set up before
// the first Newton step: the hinge has no other flap stiffness), and they give the rigid blade's
// answers independently of S: the rotating flap frequency of the rigid blade with hinge offset e,
// nu^2 = 1 + 3 e / (2 (R - e)), and the same coning, flap damping and damped flap frequency in hover.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_support.hpp"

using namespace rota::test;

namespace {

class NearRigidCli : public CliTest {
 protected:
  NearRigidCli() : CliTest("near_rigid_cli") {}
  std::string near_rigid(double S, const std::string& flight = "") const {
    const double m = 30, omega = 300 * M_PI / 30, R = 5, EI = S * m * omega * omega * std::pow(R, 4);
    char props[256];
    std::snprintf(props, sizeof props, "{EA: %.6e, GJ: %.6e, EI_flap: %.6e, EI_lag: %.6e, mass: 30, k_m1: 0.02, k_m2: 0.02}",
                  100 * EI / (R * R), EI, EI, EI);
    return write("near_rigid.yaml", std::string(R"(rota: 1
units: SI
rotor: {blades: 4, radius: 5.0, rpm: 300, root_offset: 0.25}
blade:
  elements: 8
  stations: [{r: 0.25, properties: )") + props + R"(}]
  root: {flap_hinge: {spring: 0}}
aero: {solidity: 0.07, lock_number: 8}
hover: {collective_deg: 8}
)" + flight);
  }
};

}  // namespace

TEST_F(NearRigidCli, HingedBladeConvergesAndIsTheRigidBladeFrom1e5To1e8) {
  const double e = 0.25 / 5.0, nu = std::sqrt(1 + 1.5 * e / (1 - e));
  std::vector<double> coning, damping, frequency;
  for (double S : {1e5, 1e6, 1e7, 1e8}) {
    const std::string c = near_rigid(S);
    const Output m = rota("modes " + c + " --json");
    ASSERT_EQ(m.code, 0) << S << ": " << m.err;
    const auto jm = nlohmann::json::parse(m.out);
    EXPECT_NEAR(jm["modes"][0]["frequency_per_rev"].get<double>(), nu, 2e-4 * nu) << S;
    const Output h = rota("hover " + c + " --json");
    ASSERT_EQ(h.code, 0) << S << ": " << h.err;
    const auto jh = nlohmann::json::parse(h.out);
    EXPECT_LE(jh["iterations"].get<int>(), 10) << S;
    coning.push_back(jh["tip"]["slope_flap"].get<double>());
    damping.push_back(jh["eigenvalues"][0]["real_per_rev"].get<double>());
    frequency.push_back(jh["eigenvalues"][0]["imag_per_rev"].get<double>());
    EXPECT_EQ(jh["eigenvalues"][0]["label"], "1F");
  }
  for (size_t i = 1; i < coning.size(); ++i) {
    EXPECT_NEAR(coning[i], coning[0], 1e-6 * std::abs(coning[0]));
    EXPECT_NEAR(damping[i], damping[0], 1e-4 * std::abs(damping[0]));
    // the dense solve of the inverted first-order matrix; on the direct one the frequency drifted
    // by 4 % at 1e8. What is left at 1e8 (1.4e-4) is the linearization's round-off, eps S^2.
    EXPECT_NEAR(frequency[i], frequency[0], 5e-4 * frequency[0]) << i;
  }
}

// The same blade in forward flight (mu = 0.3, propulsive trim, 6 modes): it trims at every S, and
// its Floquet analysis, whose basis carries the clamped lag and the axial modes at 1.2e3 to 1.9e6
// per rev, takes the Magnus integrator (RK4 would need 2e6 to 6e8 steps per rev; at 1e5 it took 68 s
// and gave the 1F real part -0.4905242, the Magnus one's to 1e-7). The rigid flap's real part is
// independent of S (1e-5 relative); its frequency (Im s) drifts by 3e-3 at 1e8, the linearization's
// round-off (the modal M^-1 K holds entries of 1e13 there).
TEST_F(NearRigidCli, HingedBladeTrimsInForwardFlightAndItsFloquetIsTheRigidBladesFrom1e5To1e8) {
  std::vector<double> real, imag;
  for (double S : {1e5, 1e8}) {
    const std::string c = near_rigid(S, "flight: {advance_ratio: 0.3, weight_coefficient: 0.005, flat_plate_area_ratio: 0.01}\n"
                                        "solution: {modes: 6, harmonics: 6}\n");
    const Output f = rota("floquet " + c + " --json");
    ASSERT_EQ(f.code, 0) << S << ": " << f.err;
    const auto j = nlohmann::json::parse(f.out);
    EXPECT_EQ(j["floquet_check"]["integrator"], "magnus") << S;
    EXPECT_TRUE(j["floquet_check"]["liouville_passed"].get<bool>()) << S;
    for (const auto& e : j["floquet"])
      if (e["label"] == "1F") real.push_back(e["real_per_rev"].get<double>()), imag.push_back(e["imag_per_rev"].get<double>());
    ASSERT_EQ(real.size(), imag.size());
  }
  ASSERT_EQ(real.size(), 2u);
  EXPECT_NEAR(real[0], -0.4905242, 1e-5);
  EXPECT_NEAR(real[1], real[0], 1e-5 * std::abs(real[0]));
  EXPECT_NEAR(imag[1], imag[0], 5e-3 * imag[0]);
}
