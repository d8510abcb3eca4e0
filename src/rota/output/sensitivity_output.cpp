#include "rota/output/sensitivity_output.hpp"

#include <fmt/format.h>

#include "rota/output/blade_output.hpp"
#include "rota/output/section_output.hpp"

namespace rota::output {
namespace {

input::Json named(const flight::FlightOutputs& o) {
  const std::vector<std::string>& names = flight::FlightOutputs::names();
  const Eigen::VectorXd v = o.vector();
  input::Json j;
  for (std::size_t i = 0; i < names.size(); ++i) j[names[i]] = v(Eigen::Index(i));
  return j;
}

// A CSV field: quoted when the name has a comma (a tied list of paths) or a quote.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

input::Json sensitivity_json(const flight::FlightSensitivity& s) {
  input::Json params = input::Json::array();
  for (const flight::ParameterSensitivity& p : s.parameters) {
    input::Json pj = {{"name", p.name},
               {"value", p.value},
               {"step", p.step},
               {"difference", p.difference},
               {"seconds", p.seconds},
               {"derivatives", named(p.derivative)}};
    if (p.convergence) pj["convergence"] = convergence_json(*p.convergence);
    if (!p.difference_reason.empty()) pj["difference_reason"] = p.difference_reason;
    params.push_back(pj);
  }
  return {{"method", flight::sensitivity_method_name(s.method)},
          {"units",
           "per unit of the parameter as written in the case; controls (collective, cyclic, shaft angle) in rad, "
           "inflow ratio, C_T, tip flapping / (R - e); N_b/rev hub loads (fixed frame) over m0 Omega^2 R^2 "
           "(forces) and m0 Omega^2 R^3 (moments); objective = flight::vibration_objective"},
          {"baseline", named(s.baseline)},
          {"convergence", convergence_json(s.convergence)},
          {"setup_s", s.setup_seconds},
          {"wall_time_s", s.seconds},
          {"parameters", params}};
}

void write_sensitivity_csv(const std::filesystem::path& dir, const flight::FlightSensitivity& s) {
  std::string csv = "parameter,value,step";
  for (const std::string& n : flight::FlightOutputs::names()) csv += "," + n;
  csv += "\n";
  for (const flight::ParameterSensitivity& p : s.parameters) {
    csv += fmt::format("{},{:.12g},{:.6g}", csv_field(p.name), p.value, p.step);
    const Eigen::VectorXd d = p.derivative.vector();
    for (Eigen::Index i = 0; i < d.size(); ++i) csv += fmt::format(",{:.9g}", d(i));
    csv += "\n";
  }
  write_file_atomic(dir / "sensitivities.csv", csv);
}

}  // namespace rota::output
