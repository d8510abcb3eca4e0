// The forward-flight solution across the optimizer's design space: 40 designs of the shipped
// two-cell composite blade at mu = 0.3 (examples/forward_flight/composite_two_cell_baseline.yaml),
// a fixed-seed Latin hypercube over Lambda_h, Lambda_v in [-90, 90] deg, the tip sweep in
// [0, 40] deg and the tip anhedral in [-20, 20] deg. Every design must trim, or stop with a
// message naming a physical reason (a static divergence, a trim that cannot be reached); at least
// 95 % must trim. The outcomes (and their times, bench/bench_design_space.cpp) are tabled in
// docs/validation.md.
// Seen: 39 trimmed; (43.0, -84.9, 0.55, 12.7) is at the edge of a static aeroelastic divergence
// (its hover reference's tangent stiffness has omega^2 = -0.0012 Omega^2 where Newton stops; the
// design rounded to two decimals trims).
#include <gtest/gtest.h>

#include <cstdio>
#include <iomanip>
#include <string>

#include "rota/core/error.hpp"
#include "rota/flight/forward_flight.hpp"
#include "../design_space.hpp"
#include "../optimization/optimization_support.hpp"

using namespace rota;


TEST(DesignSpaceTrim, FortyDesignsOfTheTwoCellBladeTrimOrSayWhy) {
  const std::string file = std::string(ROTA_EXAMPLES) + "/forward_flight/composite_two_cell_baseline.yaml";
  const std::string text = test::read_text(file);
  const optimize::DesignBuilder build = input::design_builder(text, file, test::design_space_variables());
  const input::Case c = input::parse_case(text, file);
  const flight::ForwardFlightOptions fo = input::required_blade(c).flight.solution;
  int trimmed = 0, explained = 0;
  for (const Eigen::Vector4d& x : test::design_space_latin_hypercube(40)) {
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
