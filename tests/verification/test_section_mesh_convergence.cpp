// Mesh convergence of the Chandra CUS (15)6 box (examples/chandra_cus15.yaml): each stiffness term
// under uniform refinement (element length along the walls and elements per ply both halved).
//
// Theory: for a smooth solution the stiffness (an energy) converges as h^(2p), p the element
// order. The inner corners of a box are re-entrant (270 deg of material), where the out-of-plane
// warping of shear and torsion is singular like r^(2/3); the energy error is then O(h^(4/3)) for
// both element orders. Extension and extension-twist hardly feel it and are converged at the
// coarsest mesh; the bending terms of this box couple with shear and follow the shear terms.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rota/input/case_file.hpp"

using namespace rota;
using namespace rota::section;

namespace {
std::vector<Matrix6> refine(int order, int levels) {
  const input::Case c = input::load_case(std::string(ROTA_EXAMPLES) + "/chandra_cus15.yaml");
  std::vector<Matrix6> out;
  for (int level = 0; level < levels; ++level) {
    SectionSpec spec = c.sections.at(0);
    spec.mesh.order = order;
    spec.mesh.element_size = 0.06 / (1 << level);  // the default is twice the wall thickness
    spec.mesh.elements_per_ply = 1 << level;
    SolverOptions o;
    o.compute_constants = false;
    out.push_back(analyze_section(build_section_mesh(spec, c.materials), o).stiffness);
  }
  return out;
}

const double kSingularRatio = std::pow(2.0, 4.0 / 3.0);
const std::pair<int, int> kSingularTerms[] = {{1, 1}, {2, 2}, {3, 3}, {1, 4}, {2, 5}};
const std::pair<int, int> kSmoothTerms[] = {{0, 0}, {0, 3}};

void check_rates(const std::vector<Matrix6>& K) {
  const size_t n = K.size();
  for (auto [i, j] : kSingularTerms) {
    const double d1 = K[n - 3](i, j) - K[n - 2](i, j), d2 = K[n - 2](i, j) - K[n - 1](i, j);
    const double rate = std::log2(d1 / d2);
    EXPECT_GT(rate, 1.2) << "term (" << i << "," << j << ")";
    EXPECT_LT(rate, 2.0) << "term (" << i << "," << j << ")";
  }
  for (auto [i, j] : kSmoothTerms)
    EXPECT_LT(test::rel_err(K[0](i, j), K[n - 1](i, j)), 2e-4) << "term (" << i << "," << j << ")";
}
}  // namespace

TEST(MeshConvergenceCUS15, QuadraticElementsConvergeAtTheCornerSingularityRateAndTheDefaultIsWithinHalfAPercent) {
  const std::vector<Matrix6> K = refine(2, 4);
  check_rates(K);
  // Richardson extrapolation with the theoretical ratio; the default mesh (level 0) must be
  // within 0.5 % of the converged value for every term.
  const Matrix6 limit = K[3] + (K[3] - K[2]) / (kSingularRatio - 1.0);
  for (int i = 0; i < 6; ++i) EXPECT_LT(test::rel_err(K[0](i, i), limit(i, i)), 0.005) << "diagonal " << i;
  for (auto [i, j] : {std::pair{0, 3}, {1, 4}, {2, 5}})
    EXPECT_LT(test::rel_err(K[0](i, j), limit(i, j)), 0.005) << "coupling " << i << j;
}

TEST(MeshConvergenceCUS15, LinearElementsConvergeToTheSameLimit) {
  const std::vector<Matrix6> K1 = refine(1, 4), K2 = refine(2, 3);
  check_rates(K1);
  // Both element orders approach one limit: the finest linear mesh is within 0.1 % of the
  // quadratic one for every diagonal term.
  for (int i = 0; i < 6; ++i) EXPECT_LT(test::rel_err(K1[3](i, i), K2[2](i, i)), 1e-3) << "diagonal " << i;
}
