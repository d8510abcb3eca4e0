// JSON and CSV outputs of the blade analyses.
#include "rota/output/blade_output.hpp"

#include <fmt/format.h>

#include "rota/output/section_output.hpp"

namespace rota::output {
namespace {

std::string num(double x) { return fmt::format("{:.12g}", x); }

// A CSV text field: quoted, with inner quotes doubled.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

input::Json numbers(const std::vector<double>& v) {
  input::Json a = input::Json::array();
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace

input::Json blade_units_json(const std::string& units) {
  const UnitLabels u = unit_labels(units);
  return {{"system", units}, {"force", u.force}, {"length", u.length}, {"mass", u.mass},
          {"angle", "rad"},  {"frequency", "Hz"},  {"speed", "rpm"}};
}

input::Json deflection_json(const beam::NodeDeflection& d, bool position) {
  input::Json j = input::Json::object();
  if (position) {
    j["r"] = d.r;
    j["s"] = d.s;
    j["tip_part"] = d.tip_part;
  }
  j["u1"] = d.u1;
  j["u2"] = d.u2;
  j["u3"] = d.u3;
  j["twist"] = d.twist;
  j["slope_flap"] = d.slope_flap;
  j["slope_lag"] = d.slope_lag;
  return j;
}

input::Json convergence_json(const numerics::Convergence& c) {
  return {{"residual", c.residual},
          {"floor", c.floor},
          {"tolerance", c.tolerance},
          {"iterations", c.iterations},
          {"accepted_by", numerics::accepted_by_name(c.accepted_by)}};
}

input::Json static_result_json(const structure::StaticResult& r) {
  input::Json stations = input::Json::array();
  for (const auto& d : r.stations) stations.push_back(deflection_json(d, true));
  return {{"tip", deflection_json(r.tip, false)},
          {"stations", stations},
          {"iterations", r.iterations},
          {"residual_norm", r.residual_norm},
          {"residual_history", numbers(r.residual_history)},
          {"load_steps", r.load_steps},
          {"convergence", convergence_json(r.convergence)}};
}

input::Json equilibrium_summary_json(const structure::StaticResult& r) {
  return {{"tip", deflection_json(r.tip, false)},
          {"iterations", r.iterations},
          {"residual_norm", r.residual_norm},
          {"load_steps", r.load_steps},
          {"convergence", convergence_json(r.convergence)}};
}

input::Json modes_result_json(const structure::ModesResult& r) {
  input::Json modes = input::Json::array();
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const structure::Mode& m = r.modes[i];
    input::Json shape = {{"r", input::Json::array()}, {"s", input::Json::array()}, {"flap", input::Json::array()},
                  {"lag", input::Json::array()}, {"torsion", input::Json::array()}, {"axial", input::Json::array()}};
    for (const auto& n : m.nodes) {
      shape["r"].push_back(n.r);
      shape["s"].push_back(n.s);
      shape["flap"].push_back(n.flap);
      shape["lag"].push_back(n.lag);
      shape["torsion"].push_back(n.torsion);
      shape["axial"].push_back(n.axial);
    }
    const structure::Participation& p = m.participation;
    modes.push_back({{"index", i + 1},
                     {"label", m.label},
                     {"frequency_hz", m.frequency_hz},
                     {"frequency_per_rev", m.frequency_per_rev},
                     {"participation", {{"flap", p.flap}, {"lag", p.lag}, {"torsion", p.torsion}, {"axial", p.axial}}},
                     {"shape", shape}});
  }
  return {{"equilibrium", equilibrium_summary_json(r.equilibrium)}, {"modes", modes}};
}

input::Json fan_result_json(const structure::FanResult& r) {
  input::Json branches = input::Json::array();
  for (const auto& b : r.branches) {
    branches.push_back({{"label", b.label}, {"frequency_hz", numbers(b.frequency_hz)}, {"mac", numbers(b.mac)},
                        {"mode_label", b.mode_label}});
  }
  return {{"rpm", numbers(r.rpm)}, {"branches", branches}};
}

void write_static_csvs(const std::filesystem::path& dir, const structure::StaticResult& r) {
  std::string t = "node,r,s,tip_part,u1,u2,u3,twist,slope_flap,slope_lag\n";
  for (std::size_t i = 0; i < r.stations.size(); ++i) {
    const auto& d = r.stations[i];
    t += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", i + 1, num(d.r), num(d.s), d.tip_part ? 1 : 0,
                     num(d.u1), num(d.u2), num(d.u3), num(d.twist), num(d.slope_flap), num(d.slope_lag));
  }
  write_file_atomic(dir / "deflections.csv", t);
}

void write_modes_csvs(const std::filesystem::path& dir, const structure::ModesResult& r) {
  std::string t = "index,label,frequency_hz,frequency_per_rev,flap,lag,torsion,axial\n";
  std::string s = "mode,label,node,r,s,flap,lag,torsion,axial\n";
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const structure::Mode& m = r.modes[i];
    const structure::Participation& p = m.participation;
    t += fmt::format("{},{},{},{},{},{},{},{}\n", i + 1, quoted(m.label), num(m.frequency_hz),
                     num(m.frequency_per_rev), num(p.flap), num(p.lag), num(p.torsion), num(p.axial));
    for (std::size_t k = 0; k < m.nodes.size(); ++k) {
      const auto& n = m.nodes[k];
      s += fmt::format("{},{},{},{},{},{},{},{},{}\n", i + 1, quoted(m.label), k + 1, num(n.r), num(n.s),
                       num(n.flap), num(n.lag), num(n.torsion), num(n.axial));
    }
  }
  write_file_atomic(dir / "modes.csv", t);
  write_file_atomic(dir / "mode_shapes.csv", s);
}

void write_fan_csv(const std::filesystem::path& dir, const structure::FanResult& r) {
  std::string t = "branch,label,rpm,frequency_hz,frequency_per_rev,mac,mode_label\n";
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    const auto& br = r.branches[b];
    for (std::size_t k = 0; k < r.rpm.size() && k < br.frequency_hz.size(); ++k) {
      const double rpm = r.rpm[k], f = br.frequency_hz[k];
      const std::string per_rev = rpm > 0 ? num(f / (rpm / 60.0)) : "";
      const std::string mac = k < br.mac.size() ? num(br.mac[k]) : "";
      const std::string mode = k < br.mode_label.size() ? quoted(br.mode_label[k]) : "";
      t += fmt::format("{},{},{},{},{},{},{}\n", b + 1, quoted(br.label), num(rpm), num(f), per_rev, mac, mode);
    }
  }
  write_file_atomic(dir / "fan.csv", t);
}

}  // namespace rota::output
