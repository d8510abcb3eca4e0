// Helpers shared by the subcommands.
#include "cmd_common.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "rota/core/error.hpp"
#include "rota/core/version.hpp"
#include "rota/io/blade_output.hpp"
#include "rota/io/section_output.hpp"

namespace rota::app {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the case file (missing or unreadable)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// FIPS 180-4. Small enough to carry here rather than depend on a crypto library for one hash.
std::string sha256_hex(const std::string& data) {
  static constexpr std::array<std::uint32_t, 64> k = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
      0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
      0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
      0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
      0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
      0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
      0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
  std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string msg = data;
  const std::uint64_t bits = std::uint64_t(data.size()) * 8;
  msg += char(0x80);
  while (msg.size() % 64 != 56) msg += char(0);
  for (int i = 7; i >= 0; --i) msg += char((bits >> (8 * i)) & 0xff);
  auto rotr = [](std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  for (std::size_t block = 0; block < msg.size(); block += 64) {
    std::array<std::uint32_t, 64> w{};
    for (int i = 0; i < 16; ++i) {
      for (int b = 0; b < 4; ++b) w[i] = (w[i] << 8) | std::uint8_t(msg[block + 4 * i + b]);
    }
    for (int i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    auto v = h;
    for (int i = 0; i < 64; ++i) {
      const std::uint32_t S1 = rotr(v[4], 6) ^ rotr(v[4], 11) ^ rotr(v[4], 25);
      const std::uint32_t ch = (v[4] & v[5]) ^ (~v[4] & v[6]);
      const std::uint32_t t1 = v[7] + S1 + ch + k[i] + w[i];
      const std::uint32_t S0 = rotr(v[0], 2) ^ rotr(v[0], 13) ^ rotr(v[0], 22);
      const std::uint32_t maj = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
      const std::uint32_t t2 = S0 + maj;
      v = {t1 + t2, v[0], v[1], v[2], v[3] + t1, v[4], v[5], v[6]};
    }
    for (int i = 0; i < 8; ++i) h[i] += v[i];
  }
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (std::uint32_t x : h) {
    for (int i = 28; i >= 0; i -= 4) out += hex[(x >> i) & 0xf];
  }
  return out;
}

BladeRun read_blade_run(const std::string& case_file) {
  BladeRun run;
  run.text = read_file(case_file);
  run.c = io::load_case(case_file);
  run.spec = io::required_blade(run.c);
  return run;
}

void resolve(BladeRun& run) { run.structure = io::structural_case(run.c, run.spec); }

BladeRun load_blade_run(const std::string& case_file) {
  BladeRun run = read_blade_run(case_file);
  resolve(run);
  return run;
}

BladeRun parse_blade_run(const std::string& text, const std::string& file) {
  BladeRun run;
  run.text = text;
  run.c = io::parse_case(text, file);
  run.spec = io::required_blade(run.c);
  return run;
}

io::Json result_document(const std::string& command, const BladeRun& run, double wall_time_s,
                         const io::Json& body) {
  const beam::RotorInput& r = run.structure.rotor;
  io::Json doc = {{"rota_version", kVersion},
                  {"command", command},
                  {"case", run.c.file},
                  {"input_sha256", sha256_hex(run.text)},
                  {"units", io::blade_units_json(run.c.units)},
                  {"wall_time_s", wall_time_s},
                  {"rotor", {{"rpm", r.rpm}, {"omega_rad_s", r.omega()}, {"radius", r.radius},
                             {"root_offset", r.root_offset}}}};
  for (const auto& [key, value] : body.items()) doc[key] = value;
  return doc;
}

void print_blade_header(const std::string& title, const BladeRun& run) {
  const beam::StructuralCase& s = run.structure;
  const io::UnitLabels u = io::unit_labels(run.c.units);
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
