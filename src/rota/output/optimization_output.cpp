#include "rota/output/optimization_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "rota/output/section_output.hpp"

namespace rota::output {
namespace {

constexpr double kDeg = M_PI / 180.0;
const char* const kLoadNames[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

input::Json design_json(const Eigen::VectorXd& x, const std::vector<optimize::DesignVariable>& variables) {
  input::Json d = input::Json::object();
  for (std::size_t i = 0; i < variables.size() && Eigen::Index(i) < x.size(); ++i)
    d[variables[i].name] = x(Eigen::Index(i));
  return d;
}

// A number, or null where it is not finite (a failed trial's objective).
input::Json number(double v) { return std::isfinite(v) ? input::Json(v) : input::Json(); }

input::Json loads_json(const flight::Load6& a) {
  input::Json j = input::Json::object();
  for (int k = 0; k < 6; ++k) j[kLoadNames[k]] = a(k);
  return j;
}

}  // namespace

input::Json design_report_json(const optimize::DesignReport& r, const std::vector<optimize::DesignVariable>& variables) {
  input::Json j = {{"design", design_json(r.x, variables)}};
  if (!r.ok) {
    j["ok"] = false;
    j["failure"] = r.failure;
    return j;
  }
  j["objective"] = r.objective;
  j["feasible"] = r.feasible();
  j["hub_loads"] = loads_json(r.conditions.front().amplitude());
  input::Json conds = input::Json::array();
  for (const optimize::ConditionResult& c : r.conditions) {
    input::Json cj = {{"advance_ratio", c.advance_ratio},
               {"weight", c.weight},
               {"measure", c.measure},
               {"hub_loads", loads_json(c.amplitude())},
               {"controls_deg",
                {{"collective", c.controls.collective / kDeg},
                 {"cyclic_cos", c.controls.cyclic_cos / kDeg},
                 {"cyclic_sin", c.controls.cyclic_sin / kDeg},
                 {"shaft", c.controls.shaft_angle / kDeg}}}};
    if (c.least_damped_real)
      cj["least_damped"] = {{"real_per_rev", *c.least_damped_real}, {"label", c.least_damped_label},
                            {"envelope", *c.envelope}};
    conds.push_back(cj);
  }
  j["conditions"] = conds;
  input::Json cons = input::Json::array();
  for (const optimize::ConstraintValue& c : r.constraints)
    cons.push_back({{"name", c.name}, {"value", c.value}, {"limit", c.limit}, {"g", c.g}, {"satisfied", c.satisfied}});
  j["constraints"] = cons;
  input::Json freqs = input::Json::array();
  for (const optimize::TrackedFrequency& f : r.frequencies)
    freqs.push_back({{"mode", f.mode}, {"label", f.label}, {"per_rev", f.per_rev}, {"mac", f.mac}});
  j["frequencies"] = freqs;
  if (r.hover_least_damped) j["hover_least_damped_real"] = *r.hover_least_damped;
  return j;
}

input::Json history_json(const std::vector<optimize::Iteration>& history,
                  const std::vector<optimize::DesignVariable>& variables) {
  input::Json h = input::Json::array();
  for (const optimize::Iteration& it : history)
    h.push_back({{"iteration", it.iteration},
                 {"design", design_json(it.x, variables)},
                 {"objective", number(it.objective)},
                 {"max_constraint", number(it.max_constraint)},
                 {"step", number(it.step)},
                 {"evaluations", it.evaluations},
                 {"failed", it.failed_trial},
                 {"accepted", it.accepted},
                 {"note", it.note}});
  return h;
}

void write_history_csv(const std::filesystem::path& path, const std::vector<optimize::Iteration>& history,
                       const std::vector<optimize::DesignVariable>& variables) {
  std::ostringstream s;
  s << "iteration,evaluations,objective,max_constraint,step,failed,accepted";
  for (const optimize::DesignVariable& v : variables) s << "," << v.name;
  s << "\n";
  for (const optimize::Iteration& it : history) {
    s << fmt::format("{},{},{:.10g},{:.10g},{:.6g},{},{}", it.iteration, it.evaluations, it.objective,
                     it.max_constraint, it.step, it.failed_trial ? 1 : 0, it.accepted ? 1 : 0);
    for (Eigen::Index i = 0; i < it.x.size(); ++i) s << fmt::format(",{:.10g}", it.x(i));
    s << "\n";
  }
  write_file_atomic(path, s.str());
}

}  // namespace rota::output
