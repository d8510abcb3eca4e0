// The convergence block of every solver's JSON document: `rota static`, `rota hover`, `rota trim`
// (and its sensitivities) say with what residual, round-off floor and tolerance, after how many
// iterations, and by which rule each solution was accepted.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rota::test;


class ConvergenceCli : public CliTest {
 protected:
  ConvergenceCli() : CliTest("convergence_cli") {}
};

void expect_convergence_block(const nlohmann::json& c, const std::string& where) {
  for (const char* k : {"residual", "floor", "tolerance", "iterations", "accepted_by"})
    EXPECT_TRUE(c.contains(k)) << where << ": " << k;
  if (!c.contains("accepted_by")) return;
  const std::string by = c["accepted_by"].get<std::string>();
  EXPECT_TRUE(by == "tolerance" || by == "floor") << where << ": " << by;
  EXPECT_GT(c["floor"].get<double>(), 0.0) << where;
  EXPECT_GT(c["tolerance"].get<double>(), 0.0) << where;
  EXPECT_GE(c["residual"].get<double>(), 0.0) << where;
  if (by == "tolerance") {
    EXPECT_LE(c["residual"].get<double>(), c["tolerance"].get<double>()) << where;
  }
}

}  // namespace

TEST_F(ConvergenceCli, StaticHoverAndTrimJsonCarryTheConvergenceBlock) {
  const Output s = rota("static " + quoted(fs::path(ROTA_EXAMPLES) / "uniform_blade_soft_inplane.yaml") + " --json");
  ASSERT_EQ(s.code, 0) << s.err;
  const auto js = nlohmann::json::parse(s.out);
  expect_convergence_block(js["convergence"], "static");
  EXPECT_EQ(js["convergence"]["iterations"].get<int>(), js["iterations"].get<int>());
  EXPECT_DOUBLE_EQ(js["convergence"]["tolerance"].get<double>(), 1e-9);

  const Output h = rota("hover " + write("hover.yaml", kHover) + " --json --no-plots");
  ASSERT_EQ(h.code, 0) << h.err;
  expect_convergence_block(nlohmann::json::parse(h.out)["convergence"], "hover");

  const std::string weighed = replace(kFlight, "  trim: propulsive\n", "  weight_coefficient: 0.005\n  trim: propulsive\n");
  const Output t = rota("trim --sensitivity flight.weight_coefficient --sensitivity-method fixed-basis-fd " +
                        write("trim.yaml", weighed) + " --json --no-plots");
  ASSERT_EQ(t.code, 0) << t.err;
  const auto jt = nlohmann::json::parse(t.out);
  expect_convergence_block(jt["convergence"], "trim");
  EXPECT_TRUE(jt["convergence"].contains("residual_history"));  // the history stays beside it
  expect_convergence_block(jt["sensitivities"]["convergence"], "sensitivity baseline");
  expect_convergence_block(jt["sensitivities"]["parameters"][0]["convergence"], "sensitivity re-solve");
}
