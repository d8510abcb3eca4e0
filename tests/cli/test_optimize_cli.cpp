// `rota optimize` from the command line: a small optimization (tip sweep and anhedral of a
// uniform hingeless blade with a swept-tip element, mu = 0.3, J1, a torsion-frequency window and
// the Floquet constraint) run whole; interrupted by SIGINT and resumed, ending at the same optimum
// bit for bit; and the bad inputs of the `optimization` section, each an exit 2 at its line.
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace rota::test {
namespace {

// tests/data/optimization/swept_tip_blade.yaml; its line numbers are referred to below (design
// variables on lines 15-16, the frequency mode on 19).
const std::string kOptimize = slurp(std::string(ROTA_TEST_DATA) + "/optimization/swept_tip_blade.yaml");

class OptimizeCli : public CliTest {
 protected:
  OptimizeCli() : CliTest("optimize_cli") {}
  nlohmann::json result(const fs::path& dir) const { return nlohmann::json::parse(slurp(dir / "result.json")); }
};

TEST_F(OptimizeCli, ARunReducesTheObjectiveAndWritesItsFiles) {
  const fs::path out = dir_ / "run";
  const Output r = rota("optimize " + write("o.yaml", kOptimize) + " -o " + quoted(out));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = result(out);
  EXPECT_EQ(j["command"], "optimize");
  EXPECT_DOUBLE_EQ(j["baseline"]["objective"].get<double>(), 1.0);
  EXPECT_TRUE(j["baseline"]["feasible"].get<bool>());
  // the swept, drooped tip lowers the 4/rev shears (docs/optimization.md): SLSQP converges at J = 0.805
  EXPECT_TRUE(j["converged"].get<bool>()) << j["reason"];
  EXPECT_LT(j["optimum"]["objective"].get<double>(), 0.85);
  EXPECT_TRUE(j["optimum"]["feasible"].get<bool>());
  EXPECT_EQ(j["history"].size(), j["iterations"].get<std::size_t>());
  EXPECT_EQ(j["optimum"]["constraints"].size(), 2u);
  for (const char* k : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) EXPECT_TRUE(j["optimum"]["hub_loads"].contains(k)) << k;
  for (const char* f : {"history.csv", "checkpoint.json", "history.png", "design.png", "hub_loads.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(r.err.find("info: iteration   1  J 1.000000"), std::string::npos) << r.err;
}

// An interrupt (SIGINT as soon as the first checkpoint is written) stops the run after that
// iteration with its checkpoint and exit 130; --resume replays the saved evaluations and ends
// at the design of an uninterrupted run, bit for bit.
TEST_F(OptimizeCli, AnInterruptedRunResumesToTheSameOptimum) {
  const std::string c = write("o.yaml", kOptimize);
  const fs::path whole = dir_ / "whole", parts = dir_ / "parts";
  ASSERT_EQ(rota("optimize " + c + " -o " + quoted(whole)).code, 0);
  const fs::path code = dir_ / "code.txt";
  // the run writes into its new directory PARTS.tmp-PID until it ends
  const std::string script = "'" + std::string(ROTA_EXE) + "' optimize " + c + " -o " + quoted(parts) +
                             " >/dev/null 2>&1 & p=$!; while [ ! -f " + quoted(parts) +
                             ".tmp-$p/checkpoint.json ]; do sleep 0.02; done; kill -INT $p; wait $p; echo $? > " +
                             quoted(code);
  ASSERT_EQ(std::system(script.c_str()), 0);  // std::system runs it with sh
  ASSERT_EQ(slurp(code), "130\n");
  EXPECT_LT(result(parts)["iterations"].get<int>(), result(whole)["iterations"].get<int>());
  const Output r = rota("optimize " + c + " --resume " + quoted(parts));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json a = result(whole), b = result(parts);
  EXPECT_GT(b["evaluations_replayed"].get<int>(), 0);
  EXPECT_EQ(b["iterations"], a["iterations"]);
  EXPECT_EQ(b["optimum"]["design"].dump(), a["optimum"]["design"].dump());
  EXPECT_EQ(b["optimum"]["objective"].get<double>(), a["optimum"]["objective"].get<double>());
}

TEST_F(OptimizeCli, ACheckpointOfAnotherCaseIsRefused) {
  const fs::path out = dir_ / "other";
  fs::create_directories(out);
  std::ofstream(out / "checkpoint.json") << R"({"input_sha256": "0000", "log": {}})";
  const Output r = rota("optimize " + write("o.yaml", kOptimize) + " --resume " + quoted(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("another case file"), std::string::npos) << r.err;
}

struct BadInput {
  const char* what;
  const char* from;
  const char* to;
  const char* where;    // file:line: of the error
  const char* message;  // a word of it
};

TEST_F(OptimizeCli, BadInputsAreInputErrorsAtTheirLine) {
  const BadInput cases[] = {
      {"unknown path", "path: blade.tip.sweep_deg", "path: blade.tip.sweep_degree", "bad.yaml:15:", "sweep_degree"},
      {"lower above upper", "lower: -10, upper: 10", "lower: 10, upper: -10", "bad.yaml:16:", "above lower"},
      {"initial outside the bounds", "lower: 0, upper: 30}", "lower: 0, upper: 30, initial: 45}", "bad.yaml:15:",
       "outside the bounds"},
      {"unknown mode", "mode: 1T,", "mode: 7T,", "bad.yaml:19:", "no mode `7T`"},
      {"unknown algorithm", "algorithm: slsqp", "algorithm: simplex", "bad.yaml:21:", "simplex"},
      {"two kinds in one constraint", "- {floquet: {max_real_per_rev: -0.005}}",
       "- {floquet: {max_real_per_rev: -0.005}, frequency: {mode: 1L, lower_per_rev: 0.5}}", "bad.yaml:20:",
       "exactly one"},
  };
  for (const BadInput& b : cases) {
    const Output r = rota("optimize " + write("bad.yaml", replace(kOptimize, b.from, b.to)));
    EXPECT_EQ(r.code, 2) << b.what << ": " << r.err;
    EXPECT_NE(r.err.find(b.where), std::string::npos) << b.what << ": " << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.what << ": " << r.err;
  }
  // an empty list of design variables
  const std::string empty = delete_lines(replace(kOptimize, "  design_variables:\n", "  design_variables: []\n"), 15, 16);
  const Output e = rota("optimize " + write("bad.yaml", empty));
  EXPECT_EQ(e.code, 2) << e.err;
  EXPECT_NE(e.err.find("bad.yaml:14:"), std::string::npos) << e.err;
  // no optimization section at all
  const std::string none = kOptimize.substr(0, kOptimize.find("optimization:"));
  const Output n = rota("optimize " + write("bad.yaml", none));
  EXPECT_EQ(n.code, 2) << n.err;
  EXPECT_NE(n.err.find("no `optimization`"), std::string::npos) << n.err;
}

}  // namespace
}  // namespace rota::test
