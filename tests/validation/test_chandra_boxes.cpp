// Validation against the Chandra-Stemple-Chopra graphite/epoxy box beams: the CUS (15)6 box
// against VABS (Yu, Hodges & Ho 2012) and the CAS (15) box against NABSA.
// Data: tests/data/sections/chandra_box_beams.json. Cases: examples/chandra_cus15.yaml,
// examples/chandra_cas15.yaml (the shipped examples are the validated configurations).
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "rota/input/case_file.hpp"

using namespace rota;
using namespace rota::section;

namespace {
SectionResult analyze_example(const std::string& file, int order = 2) {
  const input::Case c = input::load_case(std::string(ROTA_EXAMPLES) + "/" + file);
  SectionSpec spec = c.sections.at(0);
  spec.mesh.order = order;
  return analyze_section(build_section_mesh(spec, c.materials));
}

SectionResult analyze_cus(double angle_sign) {
  input::Case c = input::load_case(std::string(ROTA_EXAMPLES) + "/chandra_cus15.yaml");
  SectionSpec spec = c.sections.at(0);
  auto& box = std::get<BoxSpec>(spec.geometry);
  for (Layup* wall : {&box.top, &box.bottom, &box.left, &box.right})
    for (Ply& p : *wall) p.angle_deg *= angle_sign;
  return analyze_section(build_section_mesh(spec, c.materials));
}
}  // namespace

// VABS order equals ROTA's order: [extension, shear 2, shear 3, torsion, bending 2, bending 3].
TEST(ChandraCUS15, DiagonalAndCouplingsWithinTwoPercentOfVABS) {
  const auto ref = test::load_json("sections/chandra_box_beams.json")["CUS_15_6_VABS"];
  const SectionResult r = analyze_cus(1.0);
  const Matrix6& K = r.stiffness;
  const char* diag[6] = {"S11", "S22", "S33", "S44", "S55", "S66"};
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(test::rel_err(K(i, i), ref[diag[i]].get<double>()), 0.02)
        << diag[i] << ": ROTA " << K(i, i) << ", VABS " << ref[diag[i]].get<double>();
  EXPECT_LT(test::rel_err(std::abs(K(0, 3)), ref["S14_magnitude"].get<double>()), 0.02) << K(0, 3);
  EXPECT_LT(test::rel_err(std::abs(K(1, 4)), ref["S25_magnitude"].get<double>()), 0.02) << K(1, 4);
  EXPECT_LT(test::rel_err(std::abs(K(2, 5)), ref["S36_magnitude"].get<double>()), 0.02) << K(2, 5);
  // Sign pattern common to both published VABS runs: S25 and S36 alike, S14 opposite to S25.
  EXPECT_GT(K(1, 4) * K(2, 5), 0.0);
  EXPECT_LT(K(0, 3) * K(1, 4), 0.0);
  // ROTA's convention (ply angle from x1 toward the counter-clockwise s): a CUS box of positive
  // angles has a positive extension-twist stiffness term (docs/conventions.md).
  EXPECT_GT(K(0, 3), 0.0);
  // The classical 4x4 [extension, torsion, bending 2, bending 3].
  const auto& c4 = ref["classical_4x4_[extension,torsion,bend5,bend6]"];
  EXPECT_LT(test::rel_err(r.stiffness_4x4(0, 0), c4["K11"].get<double>()), 0.02);
  EXPECT_LT(test::rel_err(std::abs(r.stiffness_4x4(0, 1)), c4["K12_magnitude"].get<double>()), 0.02);
  EXPECT_LT(test::rel_err(r.stiffness_4x4(1, 1), c4["K22"].get<double>()), 0.02);
  EXPECT_LT(test::rel_err(r.stiffness_4x4(2, 2), c4["K33"].get<double>()), 0.02);
  EXPECT_LT(test::rel_err(r.stiffness_4x4(3, 3), c4["K44"].get<double>()), 0.02);
  // Geometry and centres: a doubly symmetric box has its centres at the origin.
  EXPECT_LT(test::rel_err(r.area, ref["area"].get<double>()), 1e-6);
  EXPECT_LT(r.shear_center.norm(), 1e-8);
  EXPECT_LT(r.tension_center.norm(), 1e-8);
}

TEST(ChandraCUS15, ReversingEveryPlyAngleReversesTheCouplingsAndKeepsTheDiagonal) {
  const SectionResult p = analyze_cus(1.0), m = analyze_cus(-1.0);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(p.stiffness(i, i), m.stiffness(i, i), 1e-9 * p.stiffness(i, i));
  EXPECT_NEAR(p.stiffness(0, 3), -m.stiffness(0, 3), 1e-9 * std::abs(p.stiffness(0, 3)));
  EXPECT_NEAR(p.stiffness(1, 4), -m.stiffness(1, 4), 1e-9 * std::abs(p.stiffness(1, 4)));
  EXPECT_NEAR(p.stiffness(2, 5), -m.stiffness(2, 5), 1e-9 * std::abs(p.stiffness(2, 5)));
}

// NABSA order [Fx width, Fy height, Fz axial, Mx flapwise, My chordwise, Mz torsion].
TEST(ChandraCAS15, DiagonalWithinThreePercentAndFlapTorsionWithinFivePercentOfNABSA) {
  const auto ref = test::load_json("sections/chandra_box_beams.json")["CAS_15_NABSA"];
  const SectionResult r = analyze_example("chandra_cas15.yaml");
  const Matrix6& K = r.stiffness;
  const int map[6] = {1, 2, 0, 4, 5, 3};
  const char* diag[6] = {"K11", "K22", "K33", "K44", "K55", "K66"};
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(test::rel_err(K(map[i], map[i]), ref[diag[i]].get<double>()), 0.03)
        << diag[i] << ": ROTA " << K(map[i], map[i]) << ", NABSA " << ref[diag[i]].get<double>();
  EXPECT_LT(test::rel_err(std::abs(K(4, 3)), ref["K46_flap_torsion_magnitude"].get<double>()), 0.05) << K(4, 3);
  EXPECT_LT(test::rel_err(std::abs(K(0, 1)), ref["K13_magnitude"].get<double>()), 0.05) << K(0, 1);
  // CAS: no extension-twist beyond the small one of the unsymmetric (15/-15)3 side-wall
  // laminates (under 1 % of the geometric mean, against 18 % for the CUS box).
  EXPECT_LT(std::abs(K(0, 3)), 0.01 * std::sqrt(K(0, 0) * K(3, 3)));
}
