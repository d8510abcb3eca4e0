#include "rota/output/flight_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rota/flight/trim_equations.hpp"
#include "rota/output/blade_output.hpp"
#include "rota/output/section_output.hpp"

namespace rota::output {
namespace {

constexpr double kDeg = M_PI / 180.0;
const char* const kLoadNames[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

const char* trim_kind(flight::TrimKind k) {
  switch (k) {
    case flight::TrimKind::propulsive: return "propulsive";
    case flight::TrimKind::wind_tunnel: return "wind_tunnel";
    case flight::TrimKind::controls: return "controls";
  }
  return "";
}

input::Json controls_json(const flight::Controls& u) {
  return {{"collective_deg", u.collective / kDeg}, {"cyclic_cos_deg", u.cyclic_cos / kDeg},
          {"cyclic_sin_deg", u.cyclic_sin / kDeg}, {"shaft_angle_deg", u.shaft_angle / kDeg},
          {"inflow", u.inflow}};
}

double scale(const flight::ForwardFlightResult& r, int k) { return k < 3 ? r.force_scale : r.moment_scale; }

}  // namespace

// The mean hub loads in trim-coefficient form: by rho pi R^2 (Omega R)^2 and that times R.
flight::Load6 hub_coefficients(const flight::ForwardFlightResult& r) {
  const beam::StructuralCase& c = r.blade->model().input();
  const double R = c.rotor.radius, OR = r.blade->omega() * R;
  const double force = c.aero.air_density * M_PI * R * R * OR * OR;
  flight::Load6 C;
  C << r.hub.mean.head<3>() / force, r.hub.mean.tail<3>() / (force * R);
  return C;
}


input::Json flight_result_json(const flight::ForwardFlightResult& r, const flight::FloquetResult* fl) {
  input::Json out;
  out["advance_ratio"] = r.condition.advance_ratio;
  input::Json trim = controls_json(r.controls);
  trim["kind"] = trim_kind(r.condition.trim);
  if (r.condition.trim == flight::TrimKind::propulsive)
    trim["lateral_tilt_deg"] = flight::lateral_tilt(r.condition, r.controls.shaft_angle, hub_coefficients(r)) / kDeg;
  out["trim"] = trim;
  out["rigid_start"] = controls_json(r.rigid_start);
  out["thrust_coefficient"] = r.thrust_coefficient;
  out["ct_over_sigma"] = r.ct_over_sigma;
  out["max_angle_of_attack_deg"] = r.max_angle_of_attack_deg;
  out["warnings"] = flight::flight_warnings(r);
  out["flapping"] = {{"cos", r.flap_1c}, {"sin", r.flap_1s}};
  out["rotor"] = {{"blades", r.hub.blades},
                  {"solidity", r.rotor.solidity},
                  {"lock_number", r.rotor.lock_number},
                  {"chord_over_radius", r.rotor.chord_over_radius}};
  const flight::ModalBasis& b = r.blade->basis();
  input::Json freq = input::Json::array(), labels = input::Json::array();
  for (int j = 0; j < b.mode_count; ++j) freq.push_back(b.frequency_per_rev(j)), labels.push_back(b.labels[j]);
  out["basis"] = {{"modes", b.mode_count},
                  {"axial_dofs", b.size() - b.mode_count},
                  {"labels", labels},
                  {"frequency_per_rev", freq},
                  {"harmonics", r.harmonics},
                  {"azimuths", r.azimuths}};
  input::Json mean;
  for (int k = 0; k < 6; ++k) mean[kLoadNames[k]] = {{"value", r.hub.mean(k)}, {"nondimensional", r.hub.mean(k) / scale(r, k)}};
  input::Json harmonics = input::Json::array();
  for (const flight::HubLoadHarmonic& h : r.hub.harmonics) {
    input::Json hj = {{"harmonic", h.harmonic}};
    const flight::Load6 a = h.amplitude();
    for (int k = 0; k < 6; ++k)
      hj[kLoadNames[k]] = {{"cos", h.cosine(k)},
                           {"sin", h.sine(k)},
                           {"amplitude", a(k)},
                           {"amplitude_nondimensional", a(k) / scale(r, k)}};
    harmonics.push_back(hj);
  }
  out["hub_loads"] = {{"frame", "hub, nonrotating: x aft, y to the advancing side, z up the shaft"},
                      {"mean", mean},
                      {"harmonics", harmonics},
                      {"reference_mass_per_length", r.reference_mass_per_length},
                      {"force_scale", r.force_scale},
                      {"moment_scale", r.moment_scale},
                      {"objective", flight::vibration_objective(r)}};
  input::Json tip = input::Json::array();
  for (const flight::TipSample& t : r.tip)
    tip.push_back({{"psi_deg", t.psi / kDeg}, {"lag", t.lag}, {"flap", t.flap}, {"twist", t.twist}});
  out["tip_response"] = tip;
  input::Json conv = convergence_json(r.convergence);
  conv["iterations"] = r.iterations;
  conv["continuation_steps"] = r.continuation_steps;
  conv["residual_history"] = r.residual_history;
  conv["trim_residual_history"] = r.trim_residual_history;
  out["convergence"] = conv;
  if (fl) {
    input::Json fj = input::Json::array();
    for (const flight::FloquetExponent& e : fl->exponents)
      fj.push_back({{"label", e.label},
                    {"real_per_rev", e.s.real()},
                    {"imag_per_rev", e.s.imag()},
                    {"damping_ratio", e.damping_ratio},
                    {"frequency_hz", e.frequency_hz},
                    {"multiplier_abs", std::abs(e.multiplier)},
                    {"unstable", e.unstable()},
                    {"resolved", e.resolved}});
    out["floquet"] = fj;
    out["floquet_check"] = {{"exponent_sum", fl->exponent_sum},
                            {"mean_trace", fl->mean_trace},
                            {"liouville_error", fl->liouville_error},
                            {"liouville_tolerance", fl->liouville_tolerance},
                            {"liouville_passed", fl->liouville_passed},
                            {"steps_per_rev", fl->steps_per_rev},
                            {"integrator", fl->integrator},
                            {"stable", fl->stable()}};
    if (fl->requested_steps_per_rev > 0) out["floquet_check"]["requested_steps_per_rev"] = fl->requested_steps_per_rev;
    if (fl->integrator == "magnus") out["floquet_check"]["step_change"] = fl->step_change;
    if (!fl->integrator_fallback.empty()) out["floquet_check"]["integrator_fallback"] = fl->integrator_fallback;
  }
  return out;
}

void write_flight_csvs(const std::filesystem::path& dir, const flight::ForwardFlightResult& r,
                       const flight::FloquetResult* fl) {
  std::string tip = "psi_deg,lag,flap,twist\n";
  for (const flight::TipSample& t : r.tip) tip += fmt::format("{:.6g},{:.9g},{:.9g},{:.9g}\n", t.psi / kDeg, t.lag, t.flap, t.twist);
  write_file_atomic(dir / "tip_response.csv", tip);
  std::string h = "harmonic,load,cos,sin,amplitude,amplitude_nondimensional\n";
  for (const flight::HubLoadHarmonic& hh : r.hub.harmonics) {
    const flight::Load6 a = hh.amplitude();
    for (int k = 0; k < 6; ++k)
      h += fmt::format("{},{},{:.9g},{:.9g},{:.9g},{:.9g}\n", hh.harmonic, kLoadNames[k], hh.cosine(k), hh.sine(k), a(k),
                       a(k) / scale(r, k));
  }
  write_file_atomic(dir / "hub_loads.csv", h);
  std::string hist = "psi_deg,Fx,Fy,Fz,Mx,My,Mz\n";
  for (std::size_t i = 0; i < r.hub.history.size(); ++i) {
    hist += fmt::format("{:.6g}", r.hub.azimuth[i] / kDeg);
    for (int k = 0; k < 6; ++k) hist += fmt::format(",{:.9g}", r.hub.history[i](k));
    hist += "\n";
  }
  write_file_atomic(dir / "hub_history.csv", hist);
  std::string modal = "coordinate,label";
  const flight::FourierSeries& s = r.response;
  for (int c = 0; c < s.coefficients.cols(); ++c)
    modal += c == 0 ? ",mean" : fmt::format(",{}{}", (c + 1) / 2, c % 2 ? "c" : "s");
  modal += "\n";
  for (int j = 0; j < s.components(); ++j) {
    modal += fmt::format("{},{}", j + 1, r.blade->basis().labels[j]);
    for (int c = 0; c < s.coefficients.cols(); ++c) modal += fmt::format(",{:.9g}", s.coefficients(j, c));
    modal += "\n";
  }
  write_file_atomic(dir / "modal_response.csv", modal);
  if (!fl) return;
  std::string f = "index,label,real_per_rev,imag_per_rev,damping_ratio,frequency_hz\n";
  for (std::size_t i = 0; i < fl->exponents.size(); ++i) {
    const flight::FloquetExponent& e = fl->exponents[i];
    f += fmt::format("{},\"{}\",{:.12g},{:.12g},{:.12g},{:.12g}\n", i + 1, e.label, e.s.real(), e.s.imag(),
                     e.damping_ratio, e.frequency_hz);
  }
  write_file_atomic(dir / "floquet.csv", f);
}

}  // namespace rota::output
