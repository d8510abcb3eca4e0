// The forward-flight solution across the optimizer's design space: 40 designs of the shipped
// two-cell composite blade at mu = 0.3 (examples/forward_flight/composite_two_cell_baseline.yaml),
// a fixed-seed Latin hypercube over Lambda_h, Lambda_v in [-90, 90] deg, the tip sweep in
// [0, 40] deg and the tip anhedral in [-20, 20] deg. Every design must trim, or stop with a
// message naming a physical reason (a static divergence, a trim that cannot be reached); at least
// 95 % must trim. The outcomes (and their times, measured apart) are tabled in docs/validation.md.
// Seen: 39 trimmed; (43.0, -84.9, 0.55, 12.7) is at the edge of a static aeroelastic divergence
// (its hover reference's tangent stiffness has omega^2 = -0.0012 Omega^2 where Newton stops; the
// design rounded to two decimals trims).
#include <gtest/gtest.h>

#include <algorithm>
#include <iomanip>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/flight/forward_flight.hpp"
#include "../optimization/optimization_support.hpp"

using namespace rota;

namespace {

// Each column a random permutation of the 40 strata, each point uniform in its stratum.
std::vector<Eigen::Vector4d> latin_hypercube(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector4d lo(-90, -90, 0, -20), hi(90, 90, 40, 20);
  std::vector<Eigen::Vector4d> x(static_cast<std::size_t>(n));
  for (int j = 0; j < 4; ++j) {
    std::vector<int> perm(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) perm[std::size_t(i)] = i;
    std::shuffle(perm.begin(), perm.end(), rng);
    for (int i = 0; i < n; ++i) x[std::size_t(i)](j) = lo(j) + (hi(j) - lo(j)) * (perm[std::size_t(i)] + u(rng)) / n;
  }
  return x;
}

}  // namespace

TEST(DesignSpaceTrim, FortyDesignsOfTheTwoCellBladeTrimOrSayWhy) {
  const std::string file = std::string(ROTA_EXAMPLES) + "/forward_flight/composite_two_cell_baseline.yaml";
  const std::string text = test::read_text(file);
  std::vector<optimize::DesignVariable> vars = {
      {"lambda_h", "sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle", -90, 90, 0, 18},
      {"lambda_v", "sections.spar.walls.right.1.angle,-sections.spar.walls.left.1.angle,sections.spar.webs.0.plies.*.angle",
       -90, 90, 0, 18},
      {"sweep", "blade.tip.sweep_deg", 0, 40, 0, 4},
      {"anhedral", "blade.tip.anhedral_deg", -20, 20, 0, 4}};
  const optimize::DesignBuilder build = input::design_builder(text, file, vars);
  const input::Case c = input::parse_case(text, file);
  const flight::ForwardFlightOptions fo = input::required_blade(c).flight.solution;
  int trimmed = 0, explained = 0;
  for (const Eigen::Vector4d& x : latin_hypercube(40, 20261219)) {
    std::string outcome = "trimmed";
    try {
      const flight::DesignPoint d = build(x);
      const flight::ForwardFlightResult r = flight::solve_forward_flight(d.structure, d.flight, fo);
      ++trimmed;
      outcome += " in " + std::to_string(r.iterations) + " iterations";
    } catch (const ConvergenceError& e) {
      outcome = e.what();
      const bool physical = outcome.find("diverge") != std::string::npos || outcome.find("cannot") != std::string::npos;
      explained += physical ? 1 : 0;
      if (!physical) ADD_FAILURE() << "no physical reason given: " << outcome << std::setprecision(17) << " x = " << x.transpose();
    }
    std::printf("design (%7.2f, %7.2f, %6.2f, %6.2f): %s\n", x(0), x(1), x(2), x(3), outcome.substr(0, 160).c_str());
  }
  EXPECT_GE(trimmed, 38);  // 95 %
  EXPECT_EQ(trimmed + explained, 40);
}
