// Hover sweeps by continuation (hover::hover_continuation): each equilibrium started from the
// previous converged one. The same equilibria and eigenvalues as points solved from the
// undeformed blade, to the equilibrium's tolerance, on one and two threads; fewer iterations; a
// collective sweep (the V1 blade, examples/hover/hover_isotropic... via examples/hover/) and a
// thrust sweep (collective trimmed, started from the neighbour's collective).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rota/hover/hover_analysis.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"

using namespace rota;

namespace {

struct Case {
  input::BladeSpec spec;
  beam::StructuralCase structure;
};

Case load(const std::string& name) {
  const input::Case file = input::load_case(std::string(ROTA_EXAMPLES) + "/hover/" + name);
  Case c;
  c.spec = input::required_blade(file);
  c.structure = input::aeroelastic_case(file, c.spec);
  return c;
}

// the largest difference of two points' equilibria (tip deflections, relative to the tip flap),
// collectives and eigenvalues (relative to the largest)
double difference(const hover::HoverAnalysis& a, const hover::HoverAnalysis& b) {
  const auto& ta = a.equilibrium.equilibrium.tip;
  const auto& tb = b.equilibrium.equilibrium.tip;
  const double scale = std::max(std::abs(ta.u3), 1e-3);
  double d = std::max({std::abs(ta.u2 - tb.u2), std::abs(ta.u3 - tb.u3), std::abs(ta.twist - tb.twist)}) / scale;
  d = std::max(d, std::abs(a.equilibrium.collective_deg - b.equilibrium.collective_deg) /
                      std::max(1.0, std::abs(b.equilibrium.collective_deg)));
  EXPECT_EQ(a.stability.eigenvalues.size(), b.stability.eigenvalues.size());
  double top = 0.0;
  for (const auto& e : b.stability.eigenvalues) top = std::max(top, std::abs(e.s));
  for (std::size_t k = 0; k < a.stability.eigenvalues.size() && k < b.stability.eigenvalues.size(); ++k)
    d = std::max(d, std::abs(a.stability.eigenvalues[k].s - b.stability.eigenvalues[k].s) / top);
  return d;
}

}  // namespace

TEST(HoverContinuation, CollectiveSweepMatchesIndependentPointsOnOneAndTwoThreads) {
  const Case c = load("hodges_ormiston_stiff_inplane.yaml");
  hover::StabilityOptions so = c.spec.aero.stability;
  so.method = hover::StabilityMethod::modal;
  so.modes = 6;
  std::vector<hover::HoverOptions> points;
  for (int k = 0; k < 8; ++k) {
    hover::HoverOptions o = c.spec.aero.hover;
    o.ct_over_sigma.reset();
    o.collective_deg = 2.0 * k;  // 0 to 14 deg
    points.push_back(o);
  }
  const auto one = hover::hover_continuation(c.structure, points, so, 1);
  const auto two = hover::hover_continuation(c.structure, points, so, 2);
  int cold_iterations = 0, warm_iterations = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    ASSERT_TRUE(one[k].ok) << one[k].error;
    ASSERT_TRUE(two[k].ok) << two[k].error;
    const hover::HoverAnalysis cold = hover::hover_analysis(c.structure, points[k], so);
    // the equilibrium is converged to 1e-9 of the load scale: the solutions agree far below 1e-6
    EXPECT_LT(difference(one[k].analysis, cold), 1e-6) << "point " << k;
    EXPECT_LT(difference(two[k].analysis, cold), 1e-6) << "point " << k;
    cold_iterations += cold.equilibrium.equilibrium.iterations;
    warm_iterations += one[k].analysis.equilibrium.equilibrium.iterations;
  }
  EXPECT_LT(warm_iterations, cold_iterations);  // the point of continuation
}

TEST(HoverContinuation, ThrustSweepStartsFromTheNeighboursCollective) {
  const Case c = load("composite_single_cell_hover.yaml");
  std::vector<hover::HoverOptions> points;
  for (double t : {0.02, 0.04, 0.06, 0.08}) {
    hover::HoverOptions o = c.spec.aero.hover;
    o.collective_deg.reset();
    o.ct_over_sigma = t;
    points.push_back(o);
  }
  const auto sweep = hover::hover_continuation(c.structure, points, c.spec.aero.stability, 1);
  for (std::size_t k = 0; k < points.size(); ++k) {
    ASSERT_TRUE(sweep[k].ok) << sweep[k].error;
    EXPECT_NEAR(sweep[k].analysis.equilibrium.ct_over_sigma, *points[k].ct_over_sigma, 1e-10);
    const hover::HoverAnalysis cold = hover::hover_analysis(c.structure, points[k], c.spec.aero.stability);
    EXPECT_LT(difference(sweep[k].analysis, cold), 1e-6) << "point " << k;
  }
}
