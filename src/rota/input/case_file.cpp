// Case-file reader: YAML -> Case. Every map is read through the schema (schema.hpp), which
// catches unknown/missing keys, wrong types and bad values; this file adds the rules that involve
// several fields (material kinds, references, geometry that cannot be meshed).
#include "rota/input/case_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "rota/input/blade_case.hpp"
#include "rota/input/schema.hpp"

namespace rota::input {
namespace {

using section::Layup;
using section::MaterialTable;

constexpr std::size_t kMaxPliesPerLayup = 10000;  // guards against `repeat: 1000000000`
constexpr int kMaxSectionElements = 200000;        // estimated before meshing (docs/case-reference.md)

struct Entry {
  std::string name;
  YAML::Node key, value;
};

// The entries of a map of named things (materials, sections), with unique scalar names.
std::vector<Entry> named_entries(const YAML::Node& map, const std::string& path,
                                 const std::string& what, const std::string& file) {
  std::vector<Entry> out;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar() || key.Scalar().empty()) {
      throw InputError(location(key, file),
                       fmt::format("{}: {} names must be plain non-empty names, got {}", path, what,
                                   describe_node(key)));
    }
    for (const Entry& e : out) {
      if (e.name == key.Scalar()) {
        throw InputError(location(key, file),
                         fmt::format("{}: duplicate {} name `{}` (first defined at line {})", path,
                                     what, e.name, location(e.key, file).line));
      }
    }
    out.push_back({key.Scalar(), key, it->second});
  }
  return out;
}

std::string defined_names(const MaterialTable& materials) {
  std::string s;
  for (const auto& [name, m] : materials) s += (s.empty() ? "" : ", ") + name;
  return s;
}

// Reads a `material` field and checks that it names a defined material.
std::string material_ref(const Fields& f, const char* key, const MaterialTable& materials) {
  std::string name = f.string(key);
  if (!materials.count(name)) {
    f.fail(key, fmt::format("undefined material `{}`; defined materials: {}", name,
                            defined_names(materials)));
  }
  return name;
}

// ---- materials ----

section::Material checked(section::Material m, const Fields& f, const std::string& bounds) {
  if (!m.positive_definite()) {
    f.fail("the elastic constants give a stiffness that is not positive definite (no real "
           "material has them); " + bounds);
  }
  return m;
}

section::Material isotropic(const Fields& f, MaterialInput& in) {
  const double E = f.number("E");
  double nu = 0.0;
  if (f.has("nu") && f.has("G")) f.fail("G", "give `nu` or `G`, not both");
  if (f.has("nu")) {
    nu = f.number("nu");
  } else if (f.has("G")) {
    nu = E / (2.0 * f.number("G")) - 1.0;
    if (!(nu > -1.0 && nu < 0.5)) {
      f.fail("G", fmt::format("with E = {} gives nu = E/(2G) - 1 = {:.6g}, outside (-1, 0.5); "
                              "expected E/3 < G < infinity", E, nu));
    }
  } else {
    f.fail("missing `nu` or `G` (isotropic materials need E and one of nu, G)");
  }
  const double rho = f.number("rho");
  in.kind = "isotropic";
  in.constants = {{"E", E}, {"nu", nu}, {"G", E / (2.0 * (1.0 + nu))}, {"rho", rho}};
  return checked(section::Material::isotropic(in.name, E, nu, rho), f, "expected -1 < nu < 0.5");
}

section::Material orthotropic(const Fields& f, MaterialInput& in) {
  const double E1 = f.number("E1"), E2 = f.number("E2");
  const double E3 = f.has("E3") ? f.number("E3") : E2;
  const double G12 = f.number("G12");
  const double G13 = f.has("G13") ? f.number("G13") : G12;
  const double nu12 = f.number("nu12");
  const double nu13 = f.has("nu13") ? f.number("nu13") : nu12;
  double G23 = 0.0, nu23 = 0.0;
  if (f.has("G23") && f.has("nu23")) {
    G23 = f.number("G23");
    nu23 = f.number("nu23");
  } else if (f.has("G23")) {
    G23 = f.number("G23");
    nu23 = E2 / (2.0 * G23) - 1.0;
  } else if (f.has("nu23")) {
    nu23 = f.number("nu23");
    if (!(nu23 > -1.0)) f.fail("nu23", fmt::format("must be > -1 so that G23 = E2/(2(1+nu23)) > 0, got {}", nu23));
    G23 = E2 / (2.0 * (1.0 + nu23));
  } else {
    f.fail("missing `G23` or `nu23` (give one and the other follows from G23 = E2/(2(1+nu23)), or both)");
  }
  const double rho = f.number("rho");
  in.kind = "orthotropic";
  in.constants = {{"E1", E1},   {"E2", E2},     {"E3", E3},     {"G12", G12},   {"G13", G13},
                  {"G23", G23}, {"nu12", nu12}, {"nu13", nu13}, {"nu23", nu23}, {"rho", rho}};
  // The pairwise Poisson bounds name the offending constant; the full check follows.
  struct Bound { const char* key; double nu, Ei, Ej; const char* text; };
  const Bound bounds[] = {{"nu12", nu12, E1, E2, "sqrt(E1/E2)"},
                          {"nu13", nu13, E1, E3, "sqrt(E1/E3)"},
                          {"nu23", nu23, E2, E3, "sqrt(E2/E3)"}};
  for (const Bound& b : bounds) {
    const double limit = std::sqrt(b.Ei / b.Ej);
    if (!(std::abs(b.nu) < limit)) {
      f.fail(f.has(b.key) ? b.key : "nu12",
             fmt::format("{} = {} makes the material not positive definite; expected |{}| < {} = {:.6g}",
                         b.key, b.nu, b.key, b.text, limit));
    }
  }
  return checked(section::Material::orthotropic(in.name, E1, E2, E3, G12, G13, G23, nu12, nu13,
                                                nu23, rho),
                 f, "expected 1 - nu12 nu21 - nu23 nu32 - nu13 nu31 - 2 nu21 nu32 nu13 > 0");
}

void read_materials(const Fields& root, Case& c) {
  for (const Entry& e : named_entries(root.node("materials"), "materials", "material", c.file)) {
    const std::string path = "materials." + e.name;
    if (!e.value.IsMap()) {
      throw InputError(location(e.value, c.file),
                       path + ": must be a map of elastic constants, got " + describe_node(e.value));
    }
    const bool iso = e.value["E"].IsDefined(), ortho = e.value["E1"].IsDefined();
    if (iso == ortho) {
      throw InputError(location(e.value, c.file),
                       path + (iso ? ": has both `E` and `E1`; " : ": cannot tell the kind of material; ") +
                           "give `E` for an isotropic material {E, nu or G, rho} or `E1` for an "
                           "orthotropic one {E1, E2, G12, nu12, G23 and/or nu23, E3, G13, nu13, rho}");
    }
    MaterialInput in{e.name, "", {}, location(e.key, c.file)};
    Fields f(e.value, iso ? "isotropic material" : "orthotropic material", path, c.file);
    section::Material m = iso ? isotropic(f, in) : orthotropic(f, in);
    c.materials.emplace(e.name, std::move(m));
    c.material_inputs.push_back(std::move(in));
  }
}

// ---- layups ----

Layup read_layup(const Fields& parent, const char* key, const MaterialTable& materials) {
  Layup out;
  const YAML::Node list = parent.node(key);
  for (std::size_t i = 0; i < list.size(); ++i) {
    Fields p(list[i], "ply", fmt::format("{}[{}]", parent.path(key), i + 1), parent.file());
    section::Ply ply{material_ref(p, "material", materials), p.number("thickness"), p.number("angle"),
                     p.where()};
    const int repeat = p.integer("repeat");
    if (out.size() + std::size_t(repeat) > kMaxPliesPerLayup) {
      p.fail("repeat", fmt::format("makes more than {} plies in this layup", kMaxPliesPerLayup));
    }
    out.insert(out.end(), std::size_t(repeat), ply);
  }
  return out;
}

double thickness(const Layup& layup) {
  return std::accumulate(layup.begin(), layup.end(), 0.0,
                         [](double t, const section::Ply& p) { return t + p.thickness; });
}

// ---- section types ----

section::BoxSpec read_box(const Fields& f, const MaterialTable& materials) {
  section::BoxSpec box;
  box.width = f.number("width");
  box.height = f.number("height");
  const Fields w(f.node("walls"), "box walls", f.path("walls"), f.file());
  const char* sides[] = {"top", "bottom", "left", "right"};
  Layup* layups[] = {&box.top, &box.bottom, &box.left, &box.right};
  if (w.has("all")) {
    for (const char* s : sides) {
      if (w.has(s)) w.fail(s, "cannot be combined with `all`; give `all` alone or all four walls");
    }
    box.top = box.bottom = box.left = box.right = read_layup(w, "all", materials);
  } else {
    for (int i = 0; i < 4; ++i) {
      if (!w.has(sides[i])) {
        w.fail(fmt::format("missing `{}`; give `all` for the four walls, or each of top, bottom, "
                           "left, right", sides[i]));
      }
      *layups[i] = read_layup(w, sides[i], materials);
    }
  }
  const bool all = w.has("all");
  const double tt = thickness(box.top), tb = thickness(box.bottom);
  const double tl = thickness(box.left), tr = thickness(box.right);
  if (tt + tb >= box.height) {
    w.fail(all ? "all" : "top",
           fmt::format("top and bottom walls are {:g} + {:g} thick, which leaves no room inside the "
                       "box of height {:g}; their sum must be less than the height", tt, tb, box.height));
  }
  if (tl + tr >= box.width) {
    w.fail(all ? "all" : "left",
           fmt::format("left and right walls are {:g} + {:g} thick, which leaves no room inside the "
                       "box of width {:g}; their sum must be less than the width", tl, tr, box.width));
  }
  const double inner_left = -box.width / 2 + tl, inner_right = box.width / 2 - tr;
  const YAML::Node webs = f.node("webs");
  std::vector<std::pair<double, double>> spans;  // (left face, right face) of earlier webs
  for (std::size_t i = 0; i < webs.size(); ++i) {
    const Fields wb(webs[i], "web", fmt::format("{}[{}]", f.path("webs"), i + 1), f.file());
    section::Web web{wb.number("x2"), read_layup(wb, "plies", materials), wb.where()};
    const double half = thickness(web.plies) / 2;
    const double a = web.x2 - half, b = web.x2 + half;
    if (!(a > inner_left && b < inner_right)) {
      wb.fail("x2", fmt::format("the web spans x2 = {:g} to {:g}, outside the inner box (x2 from "
                                "{:g} to {:g}); webs must lie strictly inside, between the side walls",
                                a, b, inner_left, inner_right));
    }
    for (const auto& [l, r] : spans) {
      if (a < r && b > l) {
        wb.fail("x2", fmt::format("the web (x2 = {:g} to {:g}) overlaps another web (x2 = {:g} to {:g})",
                                  a, b, l, r));
      }
    }
    spans.emplace_back(a, b);
    box.webs.push_back(std::move(web));
  }
  return box;
}

section::RectangleSpec read_rectangle(const Fields& f, const MaterialTable& materials) {
  return {f.number("width"), f.number("height"), material_ref(f, "material", materials),
          f.number("angle")};
}

section::TubeSpec read_tube(const Fields& f, const MaterialTable& materials) {
  section::TubeSpec tube{f.number("outer_radius"), read_layup(f, "plies", materials)};
  const double t = thickness(tube.plies);
  if (t >= tube.outer_radius) {
    f.fail("plies", fmt::format("are {:g} thick in total, not less than the outer radius {:g}; the "
                                "tube needs a hole", t, tube.outer_radius));
  }
  return tube;
}

Eigen::Vector2d on_circle(const Eigen::Vector2d& c, double r, double deg) {
  const double a = deg * M_PI / 180.0;
  return c + r * Eigen::Vector2d(std::cos(a), std::sin(a));
}

section::ContourSpec read_contour(const Fields& f, const MaterialTable& materials) {
  section::ContourSpec contour;
  contour.closed = f.boolean("closed");
  const YAML::Node segs = f.node("segments");
  std::vector<Eigen::Vector2d> starts, ends;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Fields sg(segs[i], "contour segment", fmt::format("{}[{}]", f.path("segments"), i + 1), f.file());
    if (sg.has("line") == sg.has("arc")) {
      sg.fail(sg.has("line") ? "has both `line` and `arc`; give exactly one"
                             : "missing `line` or `arc`; give exactly one");
    }
    section::ContourSegment s;
    s.plies = read_layup(sg, "plies", materials);
    s.where = sg.where();
    const double t = thickness(s.plies);
    if (sg.has("line")) {
      const Fields l(sg.node("line"), "line", sg.path("line"), f.file());
      s.kind = section::ContourSegment::Kind::line;
      s.from = l.vec2("from");
      s.to = l.vec2("to");
      const double scale = std::max({s.from.norm(), s.to.norm(), t});
      if (!((s.to - s.from).norm() > 1e-9 * scale)) l.fail("to", "must differ from `from` (zero-length line)");
      starts.push_back(s.from);
      ends.push_back(s.to);
    } else {
      const Fields a(sg.node("arc"), "arc", sg.path("arc"), f.file());
      s.kind = section::ContourSegment::Kind::arc;
      s.center = a.vec2("center");
      s.radius = a.number("radius");
      s.from_deg = a.number("from_deg");
      s.to_deg = a.number("to_deg");
      const double sweep = s.to_deg - s.from_deg;
      if (!(std::abs(sweep) > 1e-9)) a.fail("to_deg", "must differ from `from_deg` (zero sweep)");
      if (std::abs(sweep) > 360.0 + 1e-9) {
        a.fail("to_deg", fmt::format("sweeps {:g} degrees; at most 360 allowed", sweep));
      }
      if (t / 2 >= s.radius) {
        sg.fail("plies", fmt::format("are {:g} thick; half of that must be less than the arc radius {:g}",
                                     t, s.radius));
      }
      starts.push_back(on_circle(s.center, s.radius, s.from_deg));
      ends.push_back(on_circle(s.center, s.radius, s.to_deg));
    }
    contour.segments.push_back(std::move(s));
  }
  // Segments join end to end, within a small fraction of the contour's size (its extent from the
  // first point, or an arc's diameter: a closed full circle starts and ends at one point).
  double extent = 0.0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    extent = std::max({extent, (starts[i] - starts[0]).norm(), (ends[i] - starts[0]).norm()});
    const section::ContourSegment& s = contour.segments[i];
    if (s.kind == section::ContourSegment::Kind::arc) extent = std::max(extent, 2.0 * s.radius);
  }
  const double tol = 1e-6 * extent;
  for (std::size_t i = 1; i < starts.size(); ++i) {
    if ((starts[i] - ends[i - 1]).norm() > tol) {
      const YAML::Node seg = segs[i];
      throw InputError(location(seg, f.file()),
                       fmt::format("{}[{}]: starts at [{:.6g}, {:.6g}] but segment {} ends at "
                                   "[{:.6g}, {:.6g}]; segments must join end to end",
                                   f.path("segments"), i + 1, starts[i].x(), starts[i].y(), i,
                                   ends[i - 1].x(), ends[i - 1].y()));
    }
  }
  if (contour.closed && (ends.back() - starts.front()).norm() > tol) {
    f.fail("closed", fmt::format("the contour is closed but ends at [{:.6g}, {:.6g}], not at its "
                                 "start [{:.6g}, {:.6g}]", ends.back().x(), ends.back().y(),
                                 starts.front().x(), starts.front().y()));
  }
  return contour;
}

section::MeshSpec read_mesh(const Fields& f, const MaterialTable& materials) {
  section::MeshSpec mesh;
  mesh.nodes = f.vec2_list("nodes");
  const int n = int(mesh.nodes.size());
  const YAML::Node elems = f.node("elements");
  for (std::size_t i = 0; i < elems.size(); ++i) {
    const Fields e(elems[i], "mesh element", fmt::format("{}[{}]", f.path("elements"), i + 1), f.file());
    section::MeshElementSpec el{{}, material_ref(e, "material", materials), e.number("angle"), e.where()};
    const std::vector<int> ids = e.integer_list("nodes");
    for (std::size_t j = 0; j < ids.size(); ++j) {
      auto fail = [&](const std::string& m) {
        throw InputError(location(e.node("nodes")[j], f.file()),
                         fmt::format("{}[{}]: {}", e.path("nodes"), j + 1, m));
      };
      if (ids[j] > n) fail(fmt::format("node id {} is out of range; the mesh has {} nodes (ids 1 to {})", ids[j], n, n));
      if (std::count(ids.begin(), ids.begin() + long(j), ids[j])) fail(fmt::format("node id {} appears twice", ids[j]));
      el.nodes.push_back(ids[j] - 1);
    }
    if (!mesh.elements.empty() && el.nodes.size() != mesh.elements.front().nodes.size()) {
      e.fail("nodes", fmt::format("has {} nodes but the first element has {}; all elements of a mesh "
                                  "must have the same number of nodes",
                                  el.nodes.size(), mesh.elements.front().nodes.size()));
    }
    mesh.elements.push_back(std::move(el));
  }
  return mesh;
}

// `extent`: the section's largest dimension, to keep element counts within what can be solved.
section::MeshDensity read_density(const Fields& f, bool user_mesh, int user_nodes, double extent) {
  const Fields m(f.node("mesh"), "mesh density", f.path("mesh"), f.file());
  section::MeshDensity d{m.integer("order"), m.integer("elements_per_ply"), m.number("element_size"),
                         m.integer("divisions")};
  if (d.elements_per_ply > 20) m.fail("elements_per_ply", fmt::format("is {}; at most 20 allowed", d.elements_per_ply));
  if (d.divisions > 1000) m.fail("divisions", fmt::format("is {}; at most 1000 allowed", d.divisions));
  if (d.element_size > 0 && d.element_size < extent / 2000) {
    m.fail("element_size", fmt::format("{:g} would make too many elements; expected at least {:g} "
                                       "(1/2000 of the section size {:g}) or 0 (automatic)",
                                       d.element_size, extent / 2000, extent));
  }
  if (user_mesh) {
    for (const char* k : {"elements_per_ply", "element_size", "divisions"}) {
      if (m.has(k)) m.fail(k, "does not apply to `type: mesh`, whose elements are used as given");
    }
    const int order = user_nodes == 8 ? 2 : 1;
    if (m.has("order") && d.order != order) {
      m.fail("order", fmt::format("is {} but the elements have {} nodes (order {})", d.order, user_nodes, order));
    }
    d.order = order;
  }
  return d;
}

// ---- mesh size, estimated before meshing ----
// The counts follow the element size rules of section/build_*.cpp (automatic size along a wall:
// twice its thickness; at least four elements along a wall; a rectangle: a tenth of its shorter side).

// Element layers through the thickness of walls that share one grid (the union of their ply interfaces).
double layers(const std::vector<const Layup*>& layups, int per_ply) {
  std::vector<double> cuts;
  for (const Layup* l : layups) {
    const double t = thickness(*l);
    double at = 0.0;
    for (const section::Ply& p : *l) cuts.push_back(std::round((at += p.thickness) / t * 1e12));
  }
  std::sort(cuts.begin(), cuts.end());
  return double(std::unique(cuts.begin(), cuts.end()) - cuts.begin()) * per_ply;
}

// Elements along a wall of `length` at element `size` (at least four, as the meshers do).
double along(double length, double size) { return std::max(4.0, std::ceil(length / std::min(size, length / 4) - 1e-9)); }

std::string unit_of_length(const std::string& units) { return units == "US" ? "in" : "m"; }

void check_element_count(const Fields& f, const section::SectionSpec& spec, const std::string& units) {
  const section::MeshDensity& d = spec.mesh;
  const double limit = double(kMaxSectionElements);
  const Fields m(f.node("mesh"), "mesh density", f.path("mesh"), f.file());
  const bool sized = d.element_size > 0;
  auto over = [&](double n) {
    return fmt::format("would make about {:.3g} elements, more than the {} a section may have (the mesh must be "
                       "factored in memory)", n, kMaxSectionElements);
  };
  // `element_size` given: the size that fits (the count varies as 1/size along walls, 1/size^2 in a solid)
  auto fail_size = [&](double n, double power) {
    m.fail("element_size", fmt::format("{:g} {}; expected at least about {:.3g} {}", d.element_size, over(n),
                                       d.element_size * std::pow(n / limit, 1.0 / power), unit_of_length(units)));
  };
  // a length (width, height, radius) that sets the count along a wall at the automatic size 2 t
  auto fail_length = [&](const char* key, double length, double t, double n, double n_along, const char* walls) {
    f.fail(key, fmt::format("{:g} {}: the {} are about {:.3g} elements long at the automatic element size {:g} "
                            "(twice the wall thickness {:g}); at most {} fit, a {} of at most about {:.3g} {} (is "
                            "it in {}? `units: {}`)",
                            length, over(n), walls, n_along, 2 * t, t, kMaxSectionElements, key,
                            length * limit / n, unit_of_length(units), unit_of_length(units), units));
  };
  auto fail_thin = [&](const char* key, double t, double n) {
    f.fail(key, fmt::format("are {:g} thick, so the automatic element size along them (twice the wall thickness) "
                            "is {:g} and the section {}; walls this thin need at least about {:.3g} {} of "
                            "thickness, or a larger `mesh.element_size`",
                            t, 2 * t, over(n), t * n / limit, unit_of_length(units)));
  };
  auto fail_layers = [&](const char* key, double n_layers, double n) {
    f.fail(key, fmt::format("{} element layers through the thickness ({} per ply) {}; use fewer plies or a "
                            "smaller `mesh.elements_per_ply`",
                            n_layers, d.elements_per_ply, over(n)));
  };

  if (const auto* b = std::get_if<section::BoxSpec>(&spec.geometry)) {
    const double tt = thickness(b->top), tb = thickness(b->bottom), tl = thickness(b->left), tr = thickness(b->right);
    const double eta = layers({&b->top, &b->bottom, &b->left, &b->right}, d.elements_per_ply);
    const double wi = b->width - tl - tr, hi = b->height - tt - tb;
    double web_layers = 0.0, n_webs = 0.0, t_web = 1e300;
    for (const section::Web& w : b->webs) {
      const double t = thickness(w.plies);
      const double l = layers({&w.plies}, d.elements_per_ply);
      web_layers += l;
      n_webs += along(hi, sized ? d.element_size : 2 * t) * l;
      t_web = std::min(t_web, t);
    }
    const double top = along(wi, sized ? d.element_size : 2 * tt) + along(wi, sized ? d.element_size : 2 * tb) +
                       2 * web_layers;
    const double side = along(hi, sized ? d.element_size : 2 * tl) + along(hi, sized ? d.element_size : 2 * tr);
    const double n = (top + side) * eta + n_webs;
    if (n <= limit) return;
    if (eta * 16 > limit / 10) fail_layers("walls", eta, n);  // the layers alone take a tenth of the limit
    if (sized) fail_size(n, 1.0);
    if (n_webs > (top + side) * eta) {
      if (t_web < 1e-3 * b->height) fail_thin("webs", t_web, n);
      fail_length("height", b->height, t_web, n, n_webs / std::max(1.0, web_layers), "webs");
    }
    if (top >= side) {
      const double t = std::min(tt, tb);
      if (t < 1e-3 * b->height) fail_thin("walls", t, n);
      fail_length("width", b->width, t, n, top / 2, "top and bottom walls");
    }
    const double t = std::min(tl, tr);
    if (t < 1e-3 * b->width) fail_thin("walls", t, n);
    fail_length("height", b->height, t, n, side / 2, "side walls");
  }
  if (const auto* r = std::get_if<section::RectangleSpec>(&spec.geometry)) {
    if (d.divisions > 0) return;  // at most 1000 x 1000
    const double size = sized ? d.element_size : std::min(r->width, r->height) / 10;
    const double n2 = std::max(1.0, std::ceil(r->width / size - 1e-9)), n3 = std::max(1.0, std::ceil(r->height / size - 1e-9));
    const double n = n2 * n3;
    if (n <= limit) return;
    if (sized) fail_size(n, 2.0);
    const bool wide = r->width >= r->height;
    const double longer = wide ? r->width : r->height;
    f.fail(wide ? "width" : "height",
           fmt::format("{:g} {}: the automatic element size is a tenth of the shorter side, {:g}, which makes {:.3g} "
                       "elements along this side; at most {} fit, a {} of at most about {:.3g} {} (is it in {}? "
                       "`units: {}`), or give `mesh.divisions`",
                       longer, over(n), size, wide ? n2 : n3, kMaxSectionElements, wide ? "width" : "height",
                       longer * limit / n, unit_of_length(units), unit_of_length(units), units));
  }
  if (const auto* t = std::get_if<section::TubeSpec>(&spec.geometry)) {
    const double T = thickness(t->plies);
    const double eta = layers({&t->plies}, d.elements_per_ply);
    const double around =
        sized ? std::max(8.0, std::ceil(2 * M_PI * (t->outer_radius - 0.5 * T) / d.element_size - 1e-9)) : 72.0;
    const double n = around * eta;
    if (n <= limit) return;
    if (!sized || eta * 8 > limit / 10) fail_layers("plies", eta, n);
    fail_size(n, 1.0);
  }
  if (const auto* c = std::get_if<section::ContourSpec>(&spec.geometry)) {
    if (c->segments.empty()) return;
    std::vector<const Layup*> all;
    for (const auto& s : c->segments) all.push_back(&s.plies);
    const double eta = layers(all, d.elements_per_ply);
    const double T = thickness(c->segments.front().plies);
    const double size = sized ? d.element_size : 2 * T;
    double total_along = 0.0, length = 0.0;
    for (const auto& s : c->segments) {
      const bool arc = s.kind == section::ContourSegment::Kind::arc;
      const double l = arc ? s.radius * std::abs(s.to_deg - s.from_deg) * M_PI / 180.0 : (s.to - s.from).norm();
      double a = std::max(4.0, std::ceil(l / size - 1e-9));
      if (arc) a = std::max(a, std::ceil(std::abs(s.to_deg - s.from_deg) / 15.0 - 1e-9));
      total_along += a;
      length += l;
    }
    const double n = total_along * eta;
    if (n <= limit) return;
    if (eta * 4 * double(c->segments.size()) > limit / 10) fail_layers("segments", eta, n);
    if (sized) fail_size(n, 1.0);
    if (T < 1e-6 * length) fail_thin("segments", T, n);
    f.fail("segments", fmt::format("are {:g} {} long in all, which {}: they are about {:.3g} elements long at the "
                                   "automatic element size {:g} (twice the wall thickness {:g}); at most {} fit, "
                                   "about {:.3g} {} of contour (are the coordinates in {}? `units: {}`)",
                                   length, unit_of_length(units), over(n), total_along, 2 * T, T, kMaxSectionElements,
                                   length * limit / n, unit_of_length(units), unit_of_length(units), units));
  }
}

// The bounding box of a section (an estimate for contours: the boxes of their segments); the
// box, rectangle and tube are centred at the origin.
struct Bounds {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  void add(const Eigen::Vector2d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  double size() const { return lo.x() > hi.x() ? 0.0 : (hi - lo).maxCoeff(); }
};

Bounds bounds(const std::variant<section::BoxSpec, section::RectangleSpec, section::TubeSpec,
                                 section::ContourSpec, section::MeshSpec>& g) {
  Bounds b;
  auto centred = [&b](double width, double height) {
    b.add({-width / 2, -height / 2}), b.add({width / 2, height / 2});
  };
  if (const auto* box = std::get_if<section::BoxSpec>(&g)) centred(box->width, box->height);
  if (const auto* r = std::get_if<section::RectangleSpec>(&g)) centred(r->width, r->height);
  if (const auto* t = std::get_if<section::TubeSpec>(&g)) centred(2 * t->outer_radius, 2 * t->outer_radius);
  if (const auto* c = std::get_if<section::ContourSpec>(&g)) {
    for (const auto& s : c->segments) {
      if (s.kind == section::ContourSegment::Kind::line) {
        b.add(s.from);
        b.add(s.to);
      } else {
        b.add(s.center - Eigen::Vector2d::Constant(s.radius));
        b.add(s.center + Eigen::Vector2d::Constant(s.radius));
      }
    }
  }
  if (const auto* m = std::get_if<section::MeshSpec>(&g)) {
    for (const auto& p : m->nodes) b.add(p);
  }
  return b;
}

bool valid_section_name(const std::string& s) {
  if (s.empty() || s.size() > 100 || s[0] == '.') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

Reference read_reference(const Fields& section, const Bounds& box) {
  const Fields f(section.node("reference"), "reference", section.path("reference"), section.file());
  Reference ref;
  if (auto word = f.word("point")) {
    ref.point = *word;
  } else {
    ref.point = "given";
    ref.at = f.vec2("point");
    if (const auto why = far_reference_point(ref, box.lo, box.hi)) f.fail("point", *why);
  }
  if (auto word = f.word("axes")) {
    ref.axes = *word;
  } else {
    ref.axes = "angle";
    ref.angle_deg = f.number("axes");
  }
  return ref;
}

// Reads the section of entry `e` into c.sections and its reference into c.references.
void read_section(const Entry& e, Case& c) {
  const MaterialTable& materials = c.materials;
  const std::string& file = c.file;
  const std::string path = "sections." + e.name;
  if (!valid_section_name(e.name)) {
    throw InputError(location(e.key, file),
                     fmt::format("{}: section names are used in file names: use letters, digits, "
                                 "`_`, `-` and `.` (not first), at most 100 characters", path));
  }
  if (!e.value.IsMap()) {
    throw InputError(location(e.value, file), path + ": must be a map with a `type`, got " + describe_node(e.value));
  }
  static const std::vector<std::string> types = {"box", "rectangle", "tube", "contour", "mesh"};
  const YAML::Node type = e.value["type"];
  if (!type.IsDefined()) {
    throw InputError(location(e.value, file), path + ": missing required key `type` (box, rectangle, tube, contour or mesh)");
  }
  if (!type.IsScalar() || std::find(types.begin(), types.end(), type.Scalar()) == types.end()) {
    throw InputError(location(type, file), path + ".type: must be box, rectangle, tube, contour or mesh, got " +
                                               describe_node(type));
  }
  const std::string& t = type.Scalar();
  const Fields f(e.value, t + " section", path, file);
  section::SectionSpec spec;
  spec.name = e.name;
  spec.where = location(e.key, file);
  if (t == "box") spec.geometry = read_box(f, materials);
  else if (t == "rectangle") spec.geometry = read_rectangle(f, materials);
  else if (t == "tube") spec.geometry = read_tube(f, materials);
  else if (t == "contour") spec.geometry = read_contour(f, materials);
  else spec.geometry = read_mesh(f, materials);
  const auto* mesh = std::get_if<section::MeshSpec>(&spec.geometry);
  const Bounds box = bounds(spec.geometry);
  spec.mesh = read_density(f, mesh != nullptr, mesh ? int(mesh->elements.front().nodes.size()) : 0, box.size());
  check_element_count(f, spec, c.units);
  c.references[spec.name] = read_reference(f, box);
  c.sections.push_back(std::move(spec));
}

Case parse_root(const YAML::Node& root, const std::string& file) {
  const std::string expected = "a case file is a map starting with `rota: 1` and `units: SI` or `units: US`";
  if (!root.IsDefined() || root.IsNull()) throw InputError({file, 1, 1}, "the file is empty; " + expected);
  if (!root.IsMap()) throw InputError(location(root, file), "the file is " + describe_node(root) + "; " + expected);
  // The version comes first: a file of another version is not judged by this schema.
  const YAML::Node version = root["rota"];
  if (!version.IsDefined()) {
    throw InputError(location(root, file), "missing `rota: 1` (the case-file schema version); " + expected);
  }
  if (!version.IsScalar() || version.Scalar() != "1") {
    throw InputError(location(version, file),
                     "rota: unsupported case-file schema version " + describe_node(version) +
                         "; this program reads `rota: 1`");
  }
  const Fields f(root, "case", "", file);
  Case c;
  c.file = file;
  c.version = f.integer("rota");
  c.units = f.string("units");
  c.title = f.string("title");
  read_materials(f, c);
  for (const Entry& e : named_entries(f.node("sections"), "sections", "section", file)) {
    read_section(e, c);
  }
  c.root = root;
  if (!f.has("sections") && !f.has("blade")) {
    f.fail("the case has no `sections` and no `blade`: nothing to analyse; give at least one");
  }
  read_blade(c);  // checks rotor, blade, loads and modes (the result is rebuilt when needed)
  return c;
}

}  // namespace

const section::SectionSpec* Case::find_section(const std::string& name) const {
  for (const auto& s : sections) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

Reference Case::reference(const std::string& name) const {
  const auto it = references.find(name);
  return it == references.end() ? Reference{} : it->second;
}

Case parse_case(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError({file, 1, 1}, "the file is empty; a case file starts with `rota: 1` and `units: SI` or `units: US`");
  }
  if (text.find('\0') != std::string::npos) {
    const auto pos = text.find('\0');
    const int line = 1 + int(std::count(text.begin(), text.begin() + long(pos), '\n'));
    throw InputError({file, line, 1}, "the file contains a NUL byte; a case file is YAML text");
  }
  YAML::Node root;
  try {
    // every document of the stream: a case is one, and a second one would be silently ignored
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (!documents.empty()) root = documents.front();
    for (std::size_t k = 1; k < documents.size(); ++k)
      if (!documents[k].IsNull()) {
        const YAML::Mark m = documents[k].Mark();
        throw InputError({file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0},
                         "a second YAML document (after `---`): a case file holds one case; put each case in its own file");
      }
  } catch (const YAML::DeepRecursion& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1},
                     fmt::format("YAML nested too deeply (more than {} levels)", e.depth() - 1));
  } catch (const YAML::Exception& e) {
    SourceLocation where{file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0};
    throw InputError(where, "YAML syntax error: " + e.msg);
  }
  try {
    return parse_root(root, file);
  } catch (const YAML::Exception& e) {
    // yaml-cpp conversion errors should not occur (the schema checks types first); keep a location anyway.
    SourceLocation where{file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0};
    throw InputError(where, "cannot read this value: " + e.msg);
  }
}

Case load_case(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError({path, 0, 0}, "is a directory, not a case file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the case file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read the case file");
  return parse_case(text.str(), path);
}

}  // namespace rota::input
