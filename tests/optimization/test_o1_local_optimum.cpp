// The shipped O1 optimum (examples/optimization/results/o1_j1/result.json, written by
// `rota optimize examples/optimization/o1_j1.yaml`) is a local optimum: re-analysed, the design
// is what the file says, and no feasible design 1 deg away in any one variable (inside the
// bounds) has an objective lower by more than the optimizer's tolerance.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "optimization_support.hpp"

using namespace rota;

TEST(OptimizationCases, O1WithJ1EndsAtALocalOptimum) {
  const std::string file = test::optimization_case("o1_j1.yaml");
  const std::string text = test::read_text(file);
  const nlohmann::json result =
      nlohmann::json::parse(test::read_text(std::string(ROTA_EXAMPLES) + "/optimization/results/o1_j1/result.json"));
  const auto ev = test::design_evaluator(text, file, 2);
  const std::vector<optimize::DesignVariable>& vars = ev->problem().variables;
  Eigen::VectorXd x(Eigen::Index(vars.size()));
  for (std::size_t i = 0; i < vars.size(); ++i) x(Eigen::Index(i)) = result["optimum"]["design"][vars[i].name].get<double>();

  const optimize::DesignReport at = ev->evaluate(x, false);
  ASSERT_TRUE(at.ok) << at.failure;
  ASSERT_TRUE(at.feasible());
  // the same analysis as the run's, to its convergence (1e-9 of the loads)
  EXPECT_NEAR(at.objective, result["optimum"]["objective"].get<double>(), 1e-6);

  const double tolerance = ev->problem().optimizer.tolerance * at.objective;
  for (std::size_t i = 0; i < vars.size(); ++i)
    for (double d : {-1.0, 1.0}) {
      Eigen::VectorXd y = x;
      y(Eigen::Index(i)) += d;
      if (y(Eigen::Index(i)) < vars[i].lower || y(Eigen::Index(i)) > vars[i].upper) continue;
      const optimize::DesignReport r = ev->evaluate(y, false);
      if (!r.ok || !r.feasible()) continue;  // infeasible neighbours do not count
      EXPECT_GE(r.objective, at.objective - tolerance) << vars[i].name << " " << (d > 0 ? "+1" : "-1") << " deg";
    }
}
