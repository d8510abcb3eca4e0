#pragma once
// Shared helpers of the test suite: reference data and small section builders.
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "rota/section/section_mesh.hpp"
#include "rota/section/section_solver.hpp"
#include "rota/section/section_spec.hpp"

namespace rota::test {

inline nlohmann::json load_json(const std::string& relative) {
  std::ifstream in(std::string(ROTA_TEST_DATA) + "/" + relative);
  if (!in) throw std::runtime_error("missing test data " + relative);
  return nlohmann::json::parse(in);
}

inline double rel_err(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

// Solid rectangle of one material as the case file would describe it.
inline section::SectionMesh rectangle_mesh(double width, double height, const section::Material& m,
                                           double angle_deg, int divisions, int order) {
  section::SectionSpec spec;
  spec.name = "rectangle";
  section::RectangleSpec r;
  r.width = width;
  r.height = height;
  r.material = m.name;
  r.angle_deg = angle_deg;
  spec.geometry = r;
  spec.mesh.order = order;
  spec.mesh.divisions = divisions;
  return section::build_section_mesh(spec, {{m.name, m}});
}

// n x n grid over a square of side a centred at the origin, with the material chosen per element
// by a function of the element centre (for multi-material sections given as a user mesh).
template <class Pick>
section::SectionMesh square_user_mesh(double a, int n, const section::MaterialTable& mats, Pick pick) {
  section::SectionSpec spec;
  spec.name = "square";
  section::MeshSpec m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.nodes.emplace_back(-a / 2 + a * i / n, -a / 2 + a * j / n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      section::MeshElementSpec e;
      const int n0 = j * (n + 1) + i;
      e.nodes = {n0, n0 + 1, n0 + n + 2, n0 + n + 1};
      e.material = pick(-a / 2 + a * (i + 0.5) / n, -a / 2 + a * (j + 0.5) / n);
      m.elements.push_back(e);
    }
  spec.geometry = m;
  spec.mesh.order = 1;
  return section::build_section_mesh(spec, mats);
}

}  // namespace rota::test
