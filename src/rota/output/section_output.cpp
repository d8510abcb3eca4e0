// JSON and CSV outputs of a section analysis.
#include "rota/output/section_output.hpp"

#include <fmt/format.h>

namespace rota::output {
namespace {

using namespace rota::section;

template <typename M>
input::Json rows(const M& m) {
  input::Json a = input::Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    input::Json row = input::Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    a.push_back(row);
  }
  return a;
}

input::Json point(const Eigen::Vector2d& p) { return input::Json::array({p.x(), p.y()}); }

// A CSV text field: quoted, with inner quotes doubled (names may hold commas).
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string num(double x) { return fmt::format("{:.12g}", x); }

bool warping_matches(const SectionMesh& mesh, const SectionResult& r) {
  for (const auto& w : r.warping) {
    if (w.rows() != Eigen::Index(mesh.nodes.size())) return false;
  }
  return true;
}

}  // namespace

UnitLabels unit_labels(const std::string& units) {
  if (units == "US") return {"lb", "in", "lb s^2/in"};
  return {"N", "m", "kg"};
}

input::Json section_result_json(const SectionMesh& mesh, const SectionResult& r, const input::MatricesAbout& about,
                         const std::string& units) {
  const UnitLabels u = unit_labels(units);
  input::Json order = input::Json::array();
  for (const char* n : kComponentNames) order.push_back(n);
  input::Json constants = input::Json::object();
  for (const auto& [name, value] : r.constants) constants[name] = value;
  const input::ResolvedReference& ref = about.reference;
  return {
      {"stiffness", rows(about.stiffness)},
      {"compliance", rows(about.compliance)},
      {"stiffness_4x4", rows(about.stiffness_4x4)},
      {"shear_center", point(r.shear_center)},
      {"tension_center", point(r.tension_center)},
      {"mass_center", point(r.mass_center)},
      {"mass_per_length", r.mass_per_length},
      {"mass_matrix", rows(about.mass_matrix)},
      {"area", r.area},
      {"principal_axis_deg", r.principal_axis_deg},
      {"mesh", {{"nodes", mesh.nodes.size()}, {"elements", mesh.elements.size()},
                {"order", mesh.nodes_per_element() == 8 ? 2 : 1}}},
      {"order", order},
      {"stiffness_4x4_order", {"extension", "torsion", "bending_x2", "bending_x3"}},
      {"mass_matrix_order", {"u1", "u2", "u3", "theta1", "theta2", "theta3"}},
      {"constants", constants},
      {"reference_point", {{"name", ref.name}, {"x2", ref.point.x()}, {"x3", ref.point.y()},
                           {"axes_deg", ref.axes_deg}}},
      {"centres_frame", "section"},
      {"units", {{"system", units}, {"force", u.force}, {"length", u.length}, {"mass", u.mass}}},
  };
}

void write_section_csvs(const std::filesystem::path& dir, const std::string& name,
                        const SectionMesh& mesh, const SectionResult& r, const input::MatricesAbout& about) {
  std::string k = "";
  for (const char* c : kComponentNames) k += std::string(",") + c;
  k += "\n";
  for (int i = 0; i < 6; ++i) {
    k += kComponentNames[i];
    for (int j = 0; j < 6; ++j) k += "," + num(about.stiffness(i, j));
    k += "\n";
  }
  write_file_atomic(dir / (name + "_stiffness.csv"), k);

  const bool warping = warping_matches(mesh, r);
  std::string n = "node,x2,x3";
  if (warping) {
    for (const char* c : kComponentNames) n += fmt::format(",u1_{0},u2_{0},u3_{0}", c);
  }
  n += "\n";
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    n += fmt::format("{},{},{}", i + 1, num(mesh.nodes[i].x()), num(mesh.nodes[i].y()));
    if (warping) {
      for (const auto& w : r.warping) {
        for (int d = 0; d < 3; ++d) n += "," + num(w(Eigen::Index(i), d));
      }
    }
    n += "\n";
  }
  write_file_atomic(dir / (name + "_nodes.csv"), n);

  const int per = mesh.nodes_per_element();
  std::string e = "element";
  for (int j = 1; j <= per; ++j) e += fmt::format(",n{}", j);
  e += ",material,ply_angle_deg,wall_angle_deg,region\n";
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const SectionElement& el = mesh.elements[i];
    e += fmt::format("{}", i + 1);
    for (int id : el.nodes) e += fmt::format(",{}", id + 1);
    const std::string material = el.material < int(mesh.materials.size()) ? mesh.materials[el.material].name : "";
    const std::string region = el.region < int(mesh.regions.size()) ? mesh.regions[el.region] : "";
    e += fmt::format(",{},{},{},{}\n", quoted(material), num(el.ply_angle_deg), num(el.wall_angle_deg),
                     quoted(region));
  }
  write_file_atomic(dir / (name + "_elements.csv"), e);
}

}  // namespace rota::output
