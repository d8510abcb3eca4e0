// Validation against the BECAS User Guide cross-section examples S1-S3 (10x10 four-node meshes,
// as the reference used). Data: tests/data/sections/becas_cases.json.
//
// BECAS order [shear x, shear y, axial, bending Mx, bending My, torsion] maps to ROTA's
// [extension, shear x2, shear x3, torsion, bending x2, bending x3] with x = x2, y = x3.
#include <gtest/gtest.h>

#include "../test_support.hpp"

using namespace rota;
using namespace rota::section;

namespace {
const int kBecasToRota[6] = {1, 2, 0, 4, 5, 3};

double term(const Matrix6& K, const std::string& key) {  // key like "K13"
  const int i = key[1] - '1', j = key[2] - '1';
  return K(kBecasToRota[i], kBecasToRota[j]);
}

void expect_terms(const Matrix6& K, const nlohmann::json& ref, double tol) {
  for (auto& [key, value] : ref.items()) {
    const double r = value.get<double>();
    EXPECT_LT(test::rel_err(term(K, key), r), tol) << key << ": ROTA " << term(K, key) << ", BECAS " << r;
  }
}
}  // namespace

TEST(BecasS1, IsotropicSquareEveryTermWithinTenthPercent) {
  const auto data = test::load_json("sections/becas_cases.json")["cases"]["S1_isotropic_square"];
  const Material m = Material::isotropic("iso", 100.0, 0.2, 1.0);
  const SectionResult r = analyze_section(test::rectangle_mesh(0.1, 0.1, m, 0.0, 10, 1));
  expect_terms(r.stiffness, data["K"], 1e-3);
  EXPECT_LT(r.shear_center.norm(), 1e-8);
  EXPECT_LT(r.tension_center.norm(), 1e-8);
}

TEST(BecasS2, TwoMaterialSquareWithinOnePercentIncludingCouplingSigns) {
  const auto data = test::load_json("sections/becas_cases.json")["cases"]["S2_two_materials"];
  const Material stiff = Material::isotropic("stiff", 100.0, 0.2, 1.0);
  const Material soft = Material::isotropic("soft", 10.0, 0.2, 1.0);
  const SectionMesh mesh = test::square_user_mesh(0.1, 10, {{"stiff", stiff}, {"soft", soft}},
                                                  [](double x2, double) { return x2 < 0 ? "stiff" : "soft"; });
  const SectionResult r = analyze_section(mesh);
  expect_terms(r.stiffness, data["K"], 1e-2);  // the reference lists 3 significant digits
}

TEST(BecasS3, OrthotropicSquareAtThreeFibreAnglesWithinTenthPercent) {
  const auto data = test::load_json("sections/becas_cases.json")["cases"]["S3_orthotropic_square"];
  const auto& p = data["material"];
  const Material m = Material::orthotropic("ortho", p["E1"], p["E2"], p["E3"], p["G12"], p["G13"], p["G23"],
                                           p["nu12"], p["nu13"], p["nu23"], 1.0);
  for (const auto& [angle, key] : {std::pair{0.0, "K_at_0deg"}, {22.5, "K_at_22.5deg"}, {90.0, "K_at_90deg"}}) {
    SCOPED_TRACE(key);
    const SectionResult r = analyze_section(test::rectangle_mesh(0.1, 0.1, m, angle, 10, 1));
    expect_terms(r.stiffness, data[key], 1e-3);
    EXPECT_LT(r.shear_center.norm(), 1e-8);
    EXPECT_LT(r.tension_center.norm(), 1e-8);
  }
}
