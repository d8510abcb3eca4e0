// The resolved case: what the analyses will actually use, so a user can see every default.
#include "rota/io/resolved_case.hpp"

namespace rota::io {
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
  return {{"rota", c.version}, {"units", c.units}, {"title", c.title},
          {"materials", materials}, {"sections", sections}};
}

}  // namespace rota::io
