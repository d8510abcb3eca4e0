// The resolved case: what the analyses will actually use, so a user can see every default.
#include "rota/input/resolved_case.hpp"

#include "rota/input/blade_case.hpp"

namespace rota::input {
namespace {

using namespace rota::section;

Json point(const Eigen::Vector2d& p) { return Json::array({p.x(), p.y()}); }

Json layup(const Layup& plies) {
  Json a = Json::array();
  for (const Ply& p : plies) {
    a.push_back({{"material", p.material}, {"thickness", p.thickness}, {"angle", p.angle_deg}});
  }
  return a;
}

Json geometry(const BoxSpec& b) {
  Json webs = Json::array();
  for (const Web& w : b.webs) webs.push_back({{"x2", w.x2}, {"plies", layup(w.plies)}});
  return {{"type", "box"}, {"width", b.width}, {"height", b.height},
          {"walls", {{"top", layup(b.top)}, {"bottom", layup(b.bottom)},
                     {"left", layup(b.left)}, {"right", layup(b.right)}}},
          {"webs", webs}};
}

Json geometry(const RectangleSpec& r) {
  return {{"type", "rectangle"}, {"width", r.width}, {"height", r.height},
          {"material", r.material}, {"angle", r.angle_deg}};
}

Json geometry(const TubeSpec& t) {
  return {{"type", "tube"}, {"outer_radius", t.outer_radius}, {"plies", layup(t.plies)}};
}

Json geometry(const ContourSpec& c) {
  Json segs = Json::array();
  for (const ContourSegment& s : c.segments) {
    Json j;
    if (s.kind == ContourSegment::Kind::line) {
      j["line"] = {{"from", point(s.from)}, {"to", point(s.to)}};
    } else {
      j["arc"] = {{"center", point(s.center)}, {"radius", s.radius},
                  {"from_deg", s.from_deg}, {"to_deg", s.to_deg}};
    }
    j["plies"] = layup(s.plies);
    segs.push_back(j);
  }
  return {{"type", "contour"}, {"closed", c.closed}, {"segments", segs}};
}

Json geometry(const MeshSpec& m) {
  Json nodes = Json::array(), elements = Json::array();
  for (const auto& p : m.nodes) nodes.push_back(point(p));
  for (const MeshElementSpec& e : m.elements) {
    Json ids = Json::array();
    for (int n : e.nodes) ids.push_back(n + 1);  // 1-based, as in the file
    elements.push_back({{"nodes", ids}, {"material", e.material}, {"angle", e.angle_deg}});
  }
  return {{"type", "mesh"}, {"nodes", nodes}, {"elements", elements}};
}

template <typename M>
Json rows(const M& m) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    a.push_back(row);
  }
  return a;
}

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json station(const StationSpec& s) {
  Json j = {{"r", s.r}};
  switch (s.form) {
    case StationSpec::Form::section:
      j["section"] = s.section;
      break;
    case StationSpec::Form::properties: {
      const beam::EngineeringProperties& p = s.properties;
      j["properties"] = {{"EA", p.EA}, {"GJ", p.GJ}, {"EI_flap", p.EI_flap}, {"EI_lag", p.EI_lag},
                         {"mass", p.mass}, {"k_m1", p.k_m1}, {"k_m2", p.k_m2}, {"GA_lag", p.GA_lag},
                         {"GA_flap", p.GA_flap}, {"mass_centre", point(p.mass_centre)},
                         {"tension_centre", point(p.tension_centre)},
                         {"warping_stiffness", p.warping_stiffness}};
      break;
    }
    case StationSpec::Form::matrices:
      j["stiffness"] = rows(s.stiffness);
      j["mass_matrix"] = rows(s.mass_matrix);
      break;
  }
  return j;
}

Json hinge(const std::optional<beam::HingeInput>& h, double offset) {
  if (!h) return nullptr;
  return {{"offset", offset}, {"spring", h->spring}, {"damper", h->damper}};
}

// The aero, hover and stability keys, resolved: the chord or solidity and the air density or Lock
// number as given (the other of each pair needs the structural model: `rota hover` reports it).
void add_aero(Json& doc, const AeroSpecs& s) {
  const aero::AeroInput& a = s.aero->aero;
  Json j = Json::object();
  if (s.aero->solidity) j["solidity"] = *s.aero->solidity;
  else if (s.aero->chord_over_radius) j["chord_over_radius"] = *s.aero->chord_over_radius;
  else j["chord"] = 2.0 * a.airfoil.semichord;
  if (s.aero->lock_number) j["lock_number"] = *s.aero->lock_number; else j["air_density"] = a.air_density;
  j["lift_slope"] = a.airfoil.lift_slope;
  j["drag_coefficient"] = a.airfoil.drag_coefficient;
  j["moment_coefficient"] = a.airfoil.moment_coefficient;
  j["ac_offset"] = a.airfoil.ac_offset;
  j["reverse_flow"] = a.reverse_flow == aero::ReverseFlow::circle ? "circle" : a.reverse_flow == aero::ReverseFlow::none ? "none" : "pointwise";
  j["apparent_mass"] = a.apparent_mass;
  doc["aero"] = j;
  const hover::HoverOptions& h = s.hover;
  Json hv = Json::object();
  if (h.ct_over_sigma) hv["ct_over_sigma"] = *h.ct_over_sigma;
  else if (h.thrust_coefficient) hv["thrust_coefficient"] = *h.thrust_coefficient;
  else hv["collective_deg"] = *h.collective_deg;
  hv["inflow"] = h.inflow == hover::InflowModel::prescribed ? "prescribed"
                 : h.inflow == hover::InflowModel::linear   ? "linear"
                                                                : "momentum";
  if (h.inflow == hover::InflowModel::prescribed) hv["inflow_ratio"] = h.prescribed_inflow;
  hv["max_iterations"] = h.max_iterations;
  doc["hover"] = hv;
  const hover::StabilityOptions& st = s.stability;
  Json sj = {{"method", st.method == hover::StabilityMethod::modal ? "modal" : "full"},
             {"axial", st.axial == hover::AxialTreatment::substitution ? "substitution" : "kept"}};
  if (st.method == hover::StabilityMethod::modal) {
    sj["modes"] = st.modes;
    sj["axial_modes"] = st.axial_modes;
    sj["structural_damping"] = st.structural_damping;
  }
  doc["stability"] = sj;
}

// The rotor, blade, loads and modes keys, resolved (pretwist always as its table).
void add_blade(const BladeSpec& s, Json& doc) {
  const beam::RotorInput& r = s.rotor;
  doc["rotor"] = {{"blades", r.blades}, {"radius", r.radius}, {"rpm", r.rpm}, {"precone_deg", r.precone_deg},
                  {"root_offset", r.root_offset}, {"collective_deg", r.collective_deg}};
  const beam::BladeInput& b = s.blade;
  Json blade = {{"elements", b.elements}};
  Json twist = Json::array();
  for (const auto& p : b.pretwist) twist.push_back(point(p));
  blade["pretwist_deg"] = twist;
  if (s.uniform) {
    const structure::UniformTarget& u = *s.uniform;
    blade["uniform"] = {{"flap_per_rev", u.flap_per_rev}, {"lag_per_rev", u.lag_per_rev},
                        {"torsion_per_rev", u.torsion_per_rev}, {"mass_per_length", u.mass_per_length},
                        {"radius_of_gyration", u.radius_of_gyration}, {"axial_to_flap", u.axial_to_flap}};
  } else {
    Json stations = Json::array();
    for (const StationSpec& st : s.stations) stations.push_back(station(st));
    blade["stations"] = stations;
  }
  blade["tip"] = {{"length", b.tip.length}, {"sweep_deg", b.tip.sweep_deg},
                  {"anhedral_deg", b.tip.anhedral_deg}, {"elements", b.tip.elements}};
  blade["root"] = b.root.hingeless() ? Json("hingeless")
                                     : Json{{"flap_hinge", hinge(b.root.flap_hinge, r.root_offset)},
                                            {"lag_hinge", hinge(b.root.lag_hinge, r.root_offset)}};
  blade["options"] = {{"root_shear", b.options.exact_root_shear ? "exact" : "simple"},
                      {"root_warping", b.options.restrained_root_warping ? "restrained" : "free"},
                      {"tip_warping", b.options.continuous_tip_warping ? "continuous" : "free"}};
  doc["blade"] = blade;
  doc["loads"] = {{"tip", {{"force", vec3(s.loads.tip_force)}, {"moment", vec3(s.loads.tip_moment)}}},
                  {"distributed", {{"force", vec3(s.loads.distributed_force)}}}};
  doc["modes"] = {{"count", s.modes.count}, {"gyroscopic", s.modes.gyroscopic}};
  if (s.aero.aero) add_aero(doc, s.aero);
}

}  // namespace

Json resolved_case_json(const Case& c) {
  Json materials = Json::object();
  for (const MaterialInput& m : c.material_inputs) {
    Json j = {{"kind", m.kind}};
    for (const auto& [key, value] : m.constants) j[key] = value;
    materials[m.name] = j;
  }
  Json sections = Json::object();
  for (const SectionSpec& s : c.sections) {
    Json j = std::visit([](const auto& g) { return geometry(g); }, s.geometry);
    j["mesh"] = {{"order", s.mesh.order}, {"elements_per_ply", s.mesh.elements_per_ply},
                 {"element_size", s.mesh.element_size}, {"divisions", s.mesh.divisions}};
    const Reference ref = c.reference(s.name);
    j["reference"] = {{"point", ref.point == "given" ? point(ref.at) : Json(ref.point)},
                      {"axes", ref.axes == "angle" ? Json(ref.angle_deg) : Json(ref.axes)}};
    sections[s.name] = j;
  }
  Json doc = {{"rota", c.version}, {"units", c.units}, {"title", c.title},
              {"materials", materials}, {"sections", sections}};
  if (const auto blade = read_blade(c)) add_blade(*blade, doc);
  return doc;
}

}  // namespace rota::input
