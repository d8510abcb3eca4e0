// Helpers shared by the subcommands.
#include "cmd_common.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "checked_stdout.hpp"
#include "rota/core/error.hpp"
#include "rota/core/version.hpp"
#include "rota/output/blade_output.hpp"
#include "rota/output/section_output.hpp"

namespace rota::app {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the case file (missing or unreadable)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<output::OutputSet> open_outputs(const std::string& out_dir) {
  if (out_dir.empty()) return std::nullopt;
  return std::optional<output::OutputSet>(std::in_place, out_dir);  // a prvalue: the set is never moved
}

void commit_outputs(std::optional<output::OutputSet>& outputs) {
  check_stdout();  // a run whose printed results were lost does not replace DIR
  if (!outputs) return;
  outputs->commit();
  spdlog::info("results written to {}", outputs->target().string());
}

BladeRun read_blade_run(const std::string& case_file) {
  BladeRun run;
  run.text = read_file(case_file);
  run.c = input::load_case(case_file);
  run.spec = input::required_blade(run.c);
  return run;
}

void resolve(BladeRun& run) { run.structure = input::structural_case(run.c, run.spec); }

BladeRun load_blade_run(const std::string& case_file) {
  BladeRun run = read_blade_run(case_file);
  resolve(run);
  return run;
}

BladeRun parse_blade_run(const std::string& text, const std::string& file) {
  BladeRun run;
  run.text = text;
  run.c = input::parse_case(text, file);
  run.spec = input::required_blade(run.c);
  return run;
}

input::Json result_document(const std::string& command, const BladeRun& run, double wall_time_s,
                         const input::Json& body) {
  const beam::RotorInput& r = run.structure.rotor;
  input::Json doc = {{"rota_version", kVersion},
                  {"command", command},
                  {"case", run.c.file},
                  {"input_sha256", sha256_hex(run.text)},
                  {"units", output::blade_units_json(run.c.units)},
                  {"wall_time_s", wall_time_s},
                  {"rotor", {{"rpm", r.rpm}, {"omega_rad_s", r.omega()}, {"radius", r.radius},
                             {"root_offset", r.root_offset}}}};
  for (const auto& [key, value] : body.items()) doc[key] = value;
  return doc;
}

void print_blade_header(const std::string& title, const BladeRun& run) {
  const beam::StructuralCase& s = run.structure;
  const output::UnitLabels u = output::unit_labels(run.c.units);
  std::string tip;
  if (s.blade.tip.length > 0) {
    tip = fmt::format(" + swept tip {:g} {} ({} elements, sweep {:g} deg, anhedral {:g} deg)", s.blade.tip.length,
                      u.length, s.blade.tip.elements, s.blade.tip.sweep_deg, s.blade.tip.anhedral_deg);
  }
  std::cout << fmt::format("{} of {}\n", title, run.c.file);
  std::cout << fmt::format("Rotor: R = {:g} {}, root offset {:g} {}, {:g} rpm ({:.6g} rad/s); blade: {} "
                           "elements{}; root {}\n",
                           s.rotor.radius, u.length, s.rotor.root_offset, u.length, s.rotor.rpm,
                           s.rotor.omega(), s.blade.elements, tip,
                           s.blade.root.hingeless() ? "hingeless" : "hinged");
  std::cout << fmt::format("Units {}: force {}, length {}, mass {}; angles in rad, frequencies in Hz.\n\n",
                           run.c.units, u.force, u.length, u.mass);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

namespace {

// A whole finite number, or nothing.
std::optional<double> parse_number(const std::string& s) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace

std::vector<double> parse_rpm_range(const std::string& text) {
  const std::string form = "expected START:STOP:STEP in rpm, e.g. 0:750:25";
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t colon; (colon = text.find(':', start)) != std::string::npos; start = colon + 1) {
    parts.push_back(text.substr(start, colon - start));
  }
  parts.push_back(text.substr(start));
  if (parts.size() != 3) throw std::invalid_argument(fmt::format("`{}`: {}", text, form));
  double v[3];
  const char* names[] = {"START", "STOP", "STEP"};
  for (int i = 0; i < 3; ++i) {
    const auto x = parse_number(parts[std::size_t(i)]);
    if (!x) throw std::invalid_argument(fmt::format("`{}`: {} `{}` is not a number; {}", text, names[i], parts[std::size_t(i)], form));
    v[i] = *x;
  }
  if (!(v[0] >= 0)) throw std::invalid_argument(fmt::format("`{}`: START must be >= 0", text));
  if (!(v[1] >= v[0])) throw std::invalid_argument(fmt::format("`{}`: STOP must be >= START", text));
  if (!(v[2] > 0)) throw std::invalid_argument(fmt::format("`{}`: STEP must be > 0", text));
  const double n = std::floor((v[1] - v[0]) / v[2] + 1e-9) + 1;
  if (n > kMaxFanSpeeds) {
    throw std::invalid_argument(fmt::format("`{}`: {:.0f} speeds; at most {} allowed", text, n, kMaxFanSpeeds));
  }
  std::vector<double> out;
  for (int k = 0; k < int(n); ++k) out.push_back(v[0] + k * v[2]);
  return out;
}

std::vector<double> parse_sweep_values(const std::string& text) {
  const std::string form = "expected A:B:N, N equally spaced values from A to B, e.g. 0:400:5";
  const std::size_t first = text.find(':'), second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos) {
    throw std::invalid_argument(fmt::format("`{}`: {}", text, form));
  }
  const std::string a_text = text.substr(0, first), b_text = text.substr(first + 1, second - first - 1);
  const std::string n_text = text.substr(second + 1);
  const auto a = parse_number(a_text), b = parse_number(b_text), n = parse_number(n_text);
  if (!a) throw std::invalid_argument(fmt::format("`{}`: A `{}` is not a number; {}", text, a_text, form));
  if (!b) throw std::invalid_argument(fmt::format("`{}`: B `{}` is not a number; {}", text, b_text, form));
  if (!n || *n != std::floor(*n) || *n < 1) {
    throw std::invalid_argument(fmt::format("`{}`: N `{}` must be a whole number >= 1; {}", text, n_text, form));
  }
  if (*n > kMaxSweepPoints) {
    throw std::invalid_argument(fmt::format("`{}`: {} values; at most {} allowed", text, n_text, kMaxSweepPoints));
  }
  const int count = int(*n);
  std::vector<double> out;
  for (int k = 0; k < count; ++k) out.push_back(count == 1 ? *a : *a + (*b - *a) * k / (count - 1));
  if (count > 1) out.back() = *b;  // exactly B, whatever the rounding
  return out;
}

}  // namespace rota::app
