// Validation against ANBA4's isotropic unit square (quadratic elements, 10x10 mesh).
// Data: tests/data/sections/anba4_unit_square.json.
// ANBA4 order [shear x, shear y, axial, bending x, bending y, torsion]; its mass matrix is
// conjugate to [u_x, u_y, u_z, theta_x, theta_y, theta_z].
#include <gtest/gtest.h>

#include "../test_support.hpp"

using namespace rota;
using namespace rota::section;

TEST(Anba4UnitSquare, StiffnessAndMassDiagonals) {
  const auto data = test::load_json("sections/anba4_unit_square.json");
  const Material m = Material::isotropic("iso", 1.0, 0.33, 1.0);
  const SectionResult r = analyze_section(test::rectangle_mesh(1.0, 1.0, m, 0.0, 10, 2));
  const int stiff_map[6] = {1, 2, 0, 4, 5, 3};
  const double K_ref[6] = {data["stiffness_diagonal"][0], data["stiffness_diagonal"][1],
                           data["stiffness_diagonal"][2], data["stiffness_diagonal"][3],
                           data["stiffness_diagonal"][4], data["stiffness_diagonal"][5]};
  for (int i = 0; i < 5; ++i)
    EXPECT_LT(test::rel_err(r.stiffness(stiff_map[i], stiff_map[i]), K_ref[i]), 1e-4) << "term " << i;
  // Torsion: ANBA4's value sits 1.4e-4 above the exact Saint-Venant constant 0.140577 G a^4
  // (its own discretization error; the 10x10 8-node mesh of ROTA is 4e-5 above exact), so it
  // is held to 2e-4, and the exact constant to 5e-5.
  EXPECT_LT(test::rel_err(r.stiffness(3, 3), K_ref[5]), 2e-4);
  const double G = 1.0 / (2.0 * 1.33);
  EXPECT_LT(test::rel_err(r.stiffness(3, 3), 0.1405770 * G), 5e-5);

  // Mass matrix conjugate to [u1, u2, u3, theta1, theta2, theta3] in ROTA's order.
  const int mass_map[6] = {1, 2, 0, 4, 5, 3};
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(test::rel_err(r.mass_matrix(mass_map[i], mass_map[i]), data["mass_diagonal"][i].get<double>()), 1e-4)
        << "mass term " << i;
}
