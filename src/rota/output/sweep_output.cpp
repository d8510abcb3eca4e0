#include "rota/output/sweep_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rota/output/section_output.hpp"

namespace rota::output {
namespace {

input::Json number_or_null(double x) { return std::isfinite(x) ? input::Json(x) : input::Json(nullptr); }

input::Json series(const std::vector<double>& xs) {
  input::Json out = input::Json::array();
  for (double x : xs) out.push_back(number_or_null(x));
  return out;
}

input::Json point_json(const study::SweepPoint& p) {
  input::Json out = {{"value", p.value}, {"ok", p.ok}};
  if (!p.ok) out["error"] = p.error;
  input::Json scalars = input::Json::object();
  for (const auto& [name, value] : p.scalars) scalars[name] = number_or_null(value);
  out["scalars"] = scalars;
  return out;
}

std::string cell(double x) { return std::isfinite(x) ? fmt::format("{:.12g}", x) : ""; }

// A header field: quoted when it holds a separator or a quote.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

input::Json sweep_result_json(const std::vector<study::SweepPoint>& points,
                       const std::vector<study::SweepBranch>& branches) {
  input::Json values = input::Json::array(), pts = input::Json::array(), brs = input::Json::array();
  for (const study::SweepPoint& p : points) {
    values.push_back(p.value);
    pts.push_back(point_json(p));
  }
  for (const study::SweepBranch& b : branches) {
    brs.push_back({{"label", b.label},
                   {"real_per_rev", series(b.real_per_rev)},
                   {"imag_per_rev", series(b.imag_per_rev)},
                   {"damping_ratio", series(b.damping_ratio)},
                   {"mac", series(b.mac)},
                   {"mode_label", b.mode_label}});
  }
  return {{"values", values}, {"points", pts}, {"branches", brs}};
}

void write_sweep_csv(const std::filesystem::path& dir, const std::vector<study::SweepPoint>& points,
                     const std::vector<study::SweepBranch>& branches) {
  const std::vector<std::string> names = study::scalar_names(points);
  std::string t = "value,ok";
  for (const std::string& n : names) t += "," + field(n);
  for (const study::SweepBranch& b : branches) {
    t += fmt::format(",{},{},{},{}", field(b.label + "_real"), field(b.label + "_imag"), field(b.label + "_zeta"),
                     field(b.label + "_mode"));
  }
  t += "\n";
  for (std::size_t k = 0; k < points.size(); ++k) {
    const study::SweepPoint& p = points[k];
    t += fmt::format("{},{}", cell(p.value), p.ok ? 1 : 0);
    for (const std::string& n : names) t += "," + cell(study::scalar(p, n));
    for (const study::SweepBranch& b : branches) {
      t += fmt::format(",{},{},{},{}", cell(b.real_per_rev[k]), cell(b.imag_per_rev[k]), cell(b.damping_ratio[k]),
                       k < b.mode_label.size() ? field(b.mode_label[k]) : std::string());
    }
    t += "\n";
  }
  write_file_atomic(dir / "sweep.csv", t);
}

}  // namespace rota::output
