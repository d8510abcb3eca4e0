#include "rota/input/optimization_case.hpp"

#include <fmt/format.h>

#include "rota/input/case_edit.hpp"
#include "rota/input/flight_case.hpp"

namespace rota::input {
namespace {

bool plain_name(const std::string& s) {
  for (char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) return false;
  return !s.empty();
}

optimize::DesignVariable read_variable(const Fields& f, const std::string& text) {
  optimize::DesignVariable v;
  v.name = f.string("name");
  if (!plain_name(v.name)) f.fail("name", fmt::format("`{}`: use letters, digits, `_` and `-`", v.name));
  v.path = f.string("path");
  v.lower = f.number("lower");
  v.upper = f.number("upper");
  if (!(v.lower < v.upper)) f.fail("upper", fmt::format("is {:g}; it must be above lower ({:g})", v.upper, v.lower));
  double value = 0.0;
  try {
    value = parameter_value(text, f.file(), v.path);
  } catch (const InputError& e) {
    f.fail("path", e.message());
  }
  v.initial = f.has("initial") ? f.number("initial") : value;
  if (v.initial < v.lower || v.initial > v.upper)
    f.fail(f.has("initial") ? "initial" : "path",
           fmt::format("the initial value {:g} is outside the bounds [{:g}, {:g}]", v.initial, v.lower, v.upper));
  v.scale = f.has("scale") ? f.number("scale") : (v.upper - v.lower) / 10.0;
  return v;
}

optimize::VibrationObjective read_objective(const Fields& f, const std::string& file) {
  optimize::VibrationObjective o;
  if (const auto word = f.word("hub_loads")) {
    o.norm = *word == "J2" ? optimize::HubLoadNorm::j2 : optimize::HubLoadNorm::j1;
  } else {
    const YAML::Node h = f.node("hub_loads");
    if (!h.IsMap() || h.size() != 1 || h.begin()->first.as<std::string>() != "weights")
      f.fail("hub_loads", "expected `J1`, `J2` or `{weights: {Fx: ..., ...}}`");
    const Fields w(h.begin()->second, "hub-load weights", f.path("hub_loads") + ".weights", file);
    const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
    double sum = 0.0;
    for (int k = 0; k < 6; ++k) sum += o.weights[std::size_t(k)] = w.number(names[k]);
    if (!(sum > 0)) w.fail("at least one weight must be positive");
    o.norm = optimize::HubLoadNorm::weighted;
  }
  if (f.has("harmonic")) o.harmonic = f.integer("harmonic");
  return o;
}

// A condition: the case's `flight` map with the condition's keys put in its place.
optimize::FlightPoint read_condition(const Fields& f, const YAML::Node& case_flight) {
  optimize::FlightPoint p;
  YAML::Node merged = YAML::Clone(case_flight);
  const YAML::Node over = f.node("flight");
  if (!over.IsMap()) f.fail("flight", "expected a map of `flight` keys, e.g. {advance_ratio: 0.2}");
  for (const auto& kv : over) merged[kv.first.as<std::string>()] = kv.second;
  p.flight = read_flight_condition(Fields(merged, "flight", f.path("flight"), f.file()));
  p.weight = f.number("weight");
  return p;
}

}  // namespace

OptimizationSpec read_optimization(const Case& c, const std::string& text, const BladeSpec& spec) {
  const Fields root(c.root, "case", "", c.file);
  if (!root.has("optimization"))
    root.fail("the case has no `optimization` (design variables, objective, constraints): `rota optimize` needs one");
  if (!spec.flight.flight) root.fail("optimization", "needs the case's `flight` (the condition the objective is at)");
  const Fields o(root.node("optimization"), "optimization", "optimization", c.file);
  OptimizationSpec out;
  optimize::BladeDesignProblem& p = out.problem;

  const YAML::Node vars = o.node("design_variables");
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Fields f(vars[i], "design variable", fmt::format("{}.{}", o.path("design_variables"), i), c.file);
    p.variables.push_back(read_variable(f, text));
    out.variable_paths.push_back(f.where("path"));
    for (std::size_t j = 0; j + 1 < p.variables.size(); ++j)
      if (p.variables[j].name == p.variables.back().name)
        f.fail("name", fmt::format("`{}` names another design variable too", p.variables.back().name));
  }

  const Fields obj(o.node("objective"), "objective", o.path("objective"), c.file);
  p.objective = read_objective(obj, c.file);
  const YAML::Node conds = obj.node("conditions");
  for (std::size_t i = 0; i < conds.size(); ++i)
    p.conditions.push_back(read_condition(
        Fields(conds[i], "optimization condition", fmt::format("{}.{}", obj.path("conditions"), i), c.file),
        c.root["flight"]));
  if (p.conditions.empty()) p.conditions.push_back({*spec.flight.flight, 1.0});

  const YAML::Node cons = o.node("constraints");
  for (std::size_t i = 0; i < cons.size(); ++i) {
    const Fields f(cons[i], "constraint", fmt::format("{}.{}", o.path("constraints"), i), c.file);
    if (f.map().size() != 1) f.fail("expected exactly one of `frequency`, `floquet`, `hover_stability`");
    if (f.has("frequency")) {
      const Fields g(f.node("frequency"), "frequency constraint", f.path("frequency"), c.file);
      optimize::FrequencyConstraint fc;
      fc.mode = g.string("mode");
      if (g.has("lower_per_rev")) fc.lower_per_rev = g.number("lower_per_rev");
      if (g.has("upper_per_rev")) fc.upper_per_rev = g.number("upper_per_rev");
      if (!fc.lower_per_rev && !fc.upper_per_rev) g.fail("give `lower_per_rev`, `upper_per_rev` or both");
      if (fc.lower_per_rev && fc.upper_per_rev && !(*fc.lower_per_rev < *fc.upper_per_rev))
        g.fail("upper_per_rev", "must be above lower_per_rev");
      p.constraints.frequencies.push_back(fc);
      out.frequency_modes.push_back(g.where("mode"));
    } else if (f.has("floquet")) {
      if (p.constraints.floquet) f.fail("floquet", "is given twice");
      const Fields g(f.node("floquet"), "floquet constraint", f.path("floquet"), c.file);
      p.constraints.floquet = optimize::StabilityConstraint{g.number("max_real_per_rev")};
    } else {
      if (p.constraints.hover) f.fail("hover_stability", "is given twice");
      const Fields g(f.node("hover_stability"), "hover stability constraint", f.path("hover_stability"), c.file);
      p.constraints.hover = optimize::HoverStabilityConstraint{g.number("ct_over_sigma"), g.number("max_real_per_rev")};
    }
  }

  const Fields opt(o.node("optimizer"), "optimizer", o.path("optimizer"), c.file);
  p.optimizer.algorithm = opt.string("algorithm");
  p.optimizer.max_iterations = opt.integer("max_iterations");
  if (p.optimizer.max_iterations > 10000)
    opt.fail("max_iterations", fmt::format("is {}; at most 10000 allowed", p.optimizer.max_iterations));
  p.optimizer.tolerance = opt.number("tolerance");
  p.optimizer.move_limit = opt.number("move_limit");
  p.optimizer.move_floor = opt.number("move_floor");
  p.ks_rho = opt.number("ks_rho");

  optimize::AnalysisSettings& s = p.settings;
  s.flight = spec.flight.solution;
  s.floquet.steps_per_rev = spec.flight.floquet_steps;
  s.floquet.coefficient_samples = spec.flight.floquet_samples;
  s.floquet.integrator = spec.flight.floquet_integrator;
  s.modes = spec.modes;
  s.hover = spec.aero.hover;
  s.stability = spec.aero.stability;
  return out;
}

}  // namespace rota::input
