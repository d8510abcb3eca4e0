// Sections that are hard for a solver: a very thin ply and a very soft ply inside a laminate
// still solve, give a positive-definite stiffness, and the expected limit.
#include <gtest/gtest.h>

#include "../test_support.hpp"

using namespace rota;
using namespace rota::section;

namespace {
const Material kAS4 = Material::orthotropic("as4", 20.59e6, 1.42e6, 1.42e6, 0.87e6, 0.87e6, 0.696e6, 0.30, 0.30,
                                            0.34, 1.44e-4);

SectionResult cus_box_with(const Ply& extra, const MaterialTable& mats) {
  SectionSpec spec;
  spec.name = "box";
  BoxSpec g;
  g.width = 0.953;
  g.height = 0.530;
  Layup wall(6, Ply{"as4", 0.005, 15.0, {}});
  wall.insert(wall.begin() + 3, extra);
  g.top = g.bottom = g.left = g.right = wall;
  spec.geometry = g;
  return analyze_section(build_section_mesh(spec, mats));
}

bool positive_definite(const Matrix6& K) {
  Eigen::SelfAdjointEigenSolver<Matrix6> eig(K);
  return eig.eigenvalues().minCoeff() > 0.0 && K.allFinite();
}
}  // namespace

TEST(SectionRobustness, VeryThinPlyChangesNothingMeasurable) {
  const SectionResult base = cus_box_with(Ply{"as4", 1e-9, 15.0, {}}, {{"as4", kAS4}});
  const SectionResult thin = cus_box_with(Ply{"as4", 1e-6, -45.0, {}}, {{"as4", kAS4}});
  ASSERT_TRUE(positive_definite(thin.stiffness));
  for (int i = 0; i < 6; ++i) EXPECT_LT(test::rel_err(thin.stiffness(i, i), base.stiffness(i, i)), 1e-3);
}

TEST(SectionRobustness, VerySoftPlyActsAsAGap) {
  // A ply a million times softer than the rest carries nothing: EA is that of the stiff plies.
  const Material soft = Material::isotropic("soft", 1.0, 0.3, 1e-9);
  const SectionResult r = cus_box_with(Ply{"soft", 0.005, 0.0, {}}, {{"as4", kAS4}, {"soft", soft}});
  ASSERT_TRUE(positive_definite(r.stiffness));
  const SectionResult ref = cus_box_with(Ply{"as4", 0.005, 15.0, {}}, {{"as4", kAS4}});
  EXPECT_LT(r.stiffness(0, 0), ref.stiffness(0, 0));
  EXPECT_GT(r.stiffness(0, 0), 0.8 * ref.stiffness(0, 0));
  EXPECT_GT(r.stiffness(3, 3), 0.0);
}
