#include "rota/output/hover_output.hpp"

#include <fmt/format.h>

#include "rota/output/blade_output.hpp"
#include "rota/output/section_output.hpp"

namespace rota::output {

input::Json hover_result_json(const hover::HoverAnalysis& h) {
  const hover::HoverResult& e = h.equilibrium;
  input::Json eig = input::Json::array();
  for (std::size_t i = 0; i < h.stability.eigenvalues.size(); ++i) {
    const hover::Eigenvalue& v = h.stability.eigenvalues[i];
    eig.push_back({{"index", i + 1},
                   {"label", v.label},
                   {"real_per_rev", v.s.real()},
                   {"imag_per_rev", v.s.imag()},
                   {"damping_ratio", v.damping_ratio},
                   {"frequency_hz", v.frequency_hz},
                   {"participation",
                    {{"flap", v.participation.flap},
                     {"lag", v.participation.lag},
                     {"torsion", v.participation.torsion},
                     {"axial", v.participation.axial}}}});
  }
  input::Json j = static_result_json(e.equilibrium);
  input::Json out = {{"collective_deg", e.collective_deg},
              {"thrust_coefficient", e.thrust_coefficient},
              {"ct_over_sigma", e.ct_over_sigma},
              {"torque_coefficient", e.torque_coefficient},
              {"inflow", e.inflow},
              {"max_angle_of_attack_deg", e.max_angle_of_attack_deg},
              {"rotor",
               {{"solidity", e.rotor.solidity},
                {"lock_number", e.rotor.lock_number},
                {"chord_over_radius", e.rotor.chord_over_radius},
                {"flap_inertia", e.rotor.flap_inertia}}}};
  for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = it.value();
  out["coupled_iterations"] = e.coupled_iterations;
  out["method"] = h.stability.method;
  out["basis"] = h.stability.basis;
  out["solver"] = h.stability.solver;
  if (h.stability.solver == "arnoldi") out["complete_below_per_rev"] = h.stability.complete_below;
  if (!h.stability.fallback.empty()) out["solver_fallback"] = h.stability.fallback;
  out["stable"] = h.stability.stable();
  out["eigenvalues"] = eig;
  return out;
}

void write_hover_csvs(const std::filesystem::path& dir, const hover::HoverAnalysis& h) {
  write_static_csvs(dir, h.equilibrium.equilibrium);
  std::string csv = "index,label,real_per_rev,imag_per_rev,damping_ratio,frequency_hz,flap,lag,torsion,axial\n";
  for (std::size_t i = 0; i < h.stability.eigenvalues.size(); ++i) {
    const hover::Eigenvalue& v = h.stability.eigenvalues[i];
    const structure::Participation& p = v.participation;
    csv += fmt::format("{},\"{}\",{:.12g},{:.12g},{:.12g},{:.12g},{:.6g},{:.6g},{:.6g},{:.6g}\n", i + 1, v.label,
                       v.s.real(), v.s.imag(), v.damping_ratio, v.frequency_hz, p.flap, p.lag, p.torsion, p.axial);
  }
  write_file_atomic(dir / "eigenvalues.csv", csv);
}

}  // namespace rota::output
