// Geometry builders of the section analysis: areas, conformity, counts, wall and ply angles.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rota/section/mesh_tools.hpp"
#include "rota/section/section_mesh.hpp"
#include "rota/section/section_spec.hpp"

namespace rota::section {
namespace {

constexpr double kPi = std::numbers::pi;

MaterialTable test_materials() {
  MaterialTable t;
  for (const char* name : {"carbon", "glass", "steel"}) {
    Material m;
    m.name = name;
    m.stiffness = Matrix6::Identity();
    m.density = 1.0;
    t[name] = m;
  }
  return t;
}

Ply ply(double thickness, double angle, const std::string& material = "carbon") {
  Ply p;
  p.material = material;
  p.thickness = thickness;
  p.angle_deg = angle;
  return p;
}

double mesh_area(const SectionMesh& m) {
  double a = 0.0;
  for (const auto& e : m.elements) a += element_area(m, e);
  return a;
}

double boundary_length(const SectionMesh& m) {
  double l = 0.0;
  for (const auto& e : boundary_edges(m)) l += (m.nodes[e.a] - m.nodes[e.b]).norm();
  return l;
}

Eigen::Vector2d centroid(const SectionMesh& m, const SectionElement& e) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int k = 0; k < 4; ++k) c += m.nodes[e.nodes[k]];
  return c / 4;
}

int region_of(const SectionMesh& m, const std::string& name) {
  for (size_t i = 0; i < m.regions.size(); ++i)
    if (m.regions[i] == name) return int(i);
  ADD_FAILURE() << "no region " << name;
  return -1;
}

// Fibre direction in section axes (x1, x2, x3) from the element's wall and ply angles.
Eigen::Vector3d fibre(const SectionElement& e) {
  const double w = e.wall_angle_deg * kPi / 180, p = e.ply_angle_deg * kPi / 180;
  return Eigen::Vector3d(std::cos(p), std::sin(p) * std::cos(w), std::sin(p) * std::sin(w));
}

void expect_conforming(const SectionMesh& m) {
  const Conformity c = check_conformity(m);
  EXPECT_EQ(c.unmatched_edges, 0);
  EXPECT_GT(c.interior_edges, 0);
  for (const auto& e : m.elements)
    for (const auto& [r, s] : {std::pair(-1, -1), {1, -1}, {1, 1}, {-1, 1}, {0, 0}})
      EXPECT_GT(jacobian_determinant(m, e, r, s), 0.0);
}

SectionSpec box_spec(double width, double height, double t, int order, double element_size) {
  BoxSpec box;
  box.width = width;
  box.height = height;
  box.top = box.bottom = box.left = box.right = {ply(t, 0)};
  SectionSpec spec;
  spec.geometry = box;
  spec.mesh.order = order;
  spec.mesh.element_size = element_size;
  return spec;
}

// ---------------------------------------------------------------------------------------- box

TEST(BoxMesh, UniformWallsAreaCountsConformity) {
  const double b = 0.2, h = 0.1, t = 0.005;
  for (int order : {1, 2}) {
    const SectionMesh m = build_section_mesh(box_spec(b, h, t, order, 0.012), test_materials());
    EXPECT_NEAR(mesh_area(m), b * h - (b - 2 * t) * (h - 2 * t), 1e-14);
    // Inner lengths 0.19 and 0.09 at 0.012: 16 elements on top and bottom, 8 on the sides.
    EXPECT_EQ(m.elements.size(), 48u);
    EXPECT_EQ(m.nodes.size(), order == 1 ? 96u : 240u);
    EXPECT_EQ(m.nodes_per_element(), order == 1 ? 4 : 8);
    expect_conforming(m);
    const Conformity c = check_conformity(m);
    EXPECT_EQ(c.boundary_edges, 96);
    EXPECT_EQ(c.interior_edges, 48);
    EXPECT_NEAR(boundary_length(m), 2 * (b + h) + 2 * (b - 2 * t + h - 2 * t), 1e-12);
    EXPECT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.regions.size(), 4u);
  }
}

TEST(BoxMesh, AutomaticElementSizeGivesAtLeastFourPerWall) {
  const SectionMesh m = build_section_mesh(box_spec(0.1, 0.04, 0.008, 2, 0.0), test_materials());
  std::vector<int> per_region(4, 0);
  for (const auto& e : m.elements) ++per_region[e.region];
  for (int n : per_region) EXPECT_GE(n, 4);
  expect_conforming(m);
}

TEST(BoxMesh, WallAnglesFollowCounterClockwiseS) {
  const SectionMesh m = build_section_mesh(box_spec(0.2, 0.1, 0.005, 2, 0.01), test_materials());
  const std::map<std::string, double> expected = {
      {"top wall", 180}, {"left wall", 270}, {"bottom wall", 0}, {"right wall", 90}};
  for (const auto& e : m.elements) EXPECT_NEAR(e.wall_angle_deg, expected.at(m.regions[e.region]), 1e-9);
}

TEST(BoxMesh, CusAndCasLayups) {
  const double theta = 20;
  // CUS: the same angle toward the counter-clockwise s on all four walls.
  SectionSpec cus = box_spec(0.2, 0.1, 0.004, 2, 0.01);
  auto& box = std::get<BoxSpec>(cus.geometry);
  box.top = box.bottom = box.left = box.right = {ply(0.002, theta), ply(0.002, theta)};
  SectionMesh m = build_section_mesh(cus, test_materials());
  for (const auto& e : m.elements) EXPECT_DOUBLE_EQ(e.ply_angle_deg, theta);
  // In section axes the top and bottom fibres are mirror images (opposite x2 components).
  const SectionElement* top = nullptr;
  const SectionElement* bottom = nullptr;
  for (const auto& e : m.elements) {
    if (m.regions[e.region] == "top wall") top = &e;
    if (m.regions[e.region] == "bottom wall") bottom = &e;
  }
  EXPECT_NEAR(fibre(*top).y(), -fibre(*bottom).y(), 1e-12);

  // CAS: top +theta, bottom -theta, left -theta, right +theta: top and bottom fibres are parallel.
  SectionSpec cas = cus;
  auto& cbox = std::get<BoxSpec>(cas.geometry);
  cbox.top = cbox.right = {ply(0.004, theta)};
  cbox.bottom = cbox.left = {ply(0.004, -theta)};
  m = build_section_mesh(cas, test_materials());
  std::map<std::string, double> expected = {
      {"top wall", theta}, {"left wall", -theta}, {"bottom wall", -theta}, {"right wall", theta}};
  for (const auto& e : m.elements) EXPECT_DOUBLE_EQ(e.ply_angle_deg, expected.at(m.regions[e.region]));
  for (const auto& e : m.elements) {
    if (m.regions[e.region] == "top wall") top = &e;
    if (m.regions[e.region] == "bottom wall") bottom = &e;
  }
  EXPECT_NEAR((fibre(*top) - fibre(*bottom)).norm(), 0.0, 1e-12);
}

TEST(BoxMesh, PliesOuterFirstAndUnionOfInterfaceFractions) {
  const double b = 0.2, h = 0.1;
  SectionSpec spec = box_spec(b, h, 0.004, 1, 0.01);
  auto& box = std::get<BoxSpec>(spec.geometry);
  box.top = {ply(0.001, 45, "glass"), ply(0.003, -45)};  // interface at 1/4
  box.right = {ply(0.002, 30), ply(0.002, 0)};           // interface at 1/2
  const SectionMesh m = build_section_mesh(spec, test_materials());
  EXPECT_NEAR(mesh_area(m), b * h - (b - 0.008) * (h - 0.008), 1e-14);
  expect_conforming(m);
  // Every wall has three sub-layers (fractions 0, 1/4, 1/2, 1); inner lengths 0.192 and 0.092
  // give 20 + 20 + 10 + 10 along.
  EXPECT_EQ(m.elements.size(), 3u * 60u);
  EXPECT_EQ(m.materials.size(), 2u);
  for (const auto& e : m.elements) {
    const Eigen::Vector2d c = centroid(m, e);
    const std::string& wall = m.regions[e.region];
    if (wall == "top wall") {
      const bool outer = c.y() > h / 2 - 0.001;
      EXPECT_EQ(m.materials[e.material].name, outer ? "glass" : "carbon");
      EXPECT_EQ(e.ply_angle_deg, outer ? 45 : -45);
    } else if (wall == "right wall") {
      EXPECT_EQ(e.ply_angle_deg, c.x() > b / 2 - 0.002 ? 30 : 0);
    }
  }
}

TEST(BoxMesh, MultiCellWithWebs) {
  const double b = 0.3, h = 0.12, tt = 0.004, tb = 0.006, tl = 0.005, tr = 0.003;
  for (int order : {1, 2}) {
    BoxSpec box;
    box.width = b;
    box.height = h;
    box.top = {ply(tt / 2, 45), ply(tt / 2, -45)};
    box.bottom = {ply(tb, 0)};
    box.left = {ply(tl, 0)};
    box.right = {ply(tr, 0)};
    Web w1, w2;
    w1.x2 = -0.05;
    w1.plies = {ply(0.002, 45), ply(0.001, 0, "glass"), ply(0.002, -45)};
    w2.x2 = 0.07;
    w2.plies = {ply(0.003, 90)};
    box.webs = {w2, w1};  // any order
    SectionSpec spec;
    spec.geometry = box;
    spec.mesh.order = order;
    spec.mesh.elements_per_ply = 2;
    const SectionMesh m = build_section_mesh(spec, test_materials());
    const double web_height = h - tt - tb;
    const double exact = b * h - (b - tl - tr) * web_height + (0.005 + 0.003) * web_height;
    EXPECT_NEAR(mesh_area(m), exact, 1e-14);
    expect_conforming(m);
    // Boundary: the outer rectangle and the three cells (the web-wall junctions are interior).
    const double inner_width = b - tl - tr - 0.005 - 0.003;
    EXPECT_NEAR(boundary_length(m), 2 * (b + h) + 2 * inner_width + 6 * web_height, 1e-12);
    for (const auto& e : m.elements) {
      const std::string& r = m.regions[e.region];
      if (r.rfind("web", 0) == 0) {
        EXPECT_NEAR(e.wall_angle_deg, 90, 1e-9);
      }
    }
    // Web 1 is the input's first web (at x2 = 0.07), whatever the order along x2.
    for (const auto& e : m.elements)
      if (e.region == region_of(m, "web 1")) {
        EXPECT_NEAR(centroid(m, e).x(), 0.07, 0.0015 + 1e-12);
      }
    // Ply order of web 2 from its left face: 45, 0 (glass), -45.
    for (const auto& e : m.elements) {
      if (e.region != region_of(m, "web 2")) continue;
      const double x = centroid(m, e).x() - (-0.05 - 0.0025);
      EXPECT_EQ(e.ply_angle_deg, x < 0.002 ? 45 : x < 0.003 ? 0 : -45);
    }
  }
}

TEST(BoxMesh, Errors) {
  const MaterialTable mats = test_materials();
  auto with_web = [](double x2, double t) {
    SectionSpec spec = box_spec(0.2, 0.1, 0.005, 2, 0.0);
    Web w;
    w.x2 = x2;
    w.plies = {ply(t, 0)};
    w.where = {"case.yaml", 12, 5};
    std::get<BoxSpec>(spec.geometry).webs.push_back(w);
    return spec;
  };
  EXPECT_THROW(build_section_mesh(with_web(0.12, 0.002), mats), InputError);  // outside the box
  EXPECT_THROW(build_section_mesh(with_web(0.094, 0.002), mats), InputError);  // into the right wall
  try {
    build_section_mesh(with_web(-0.3, 0.002), mats);
    FAIL() << "web outside the box accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 12);
  }
  SectionSpec two = with_web(0.0, 0.004);
  Web other = std::get<BoxSpec>(two.geometry).webs[0];
  other.x2 = 0.003;
  std::get<BoxSpec>(two.geometry).webs.push_back(other);
  EXPECT_THROW(build_section_mesh(two, mats), InputError);  // webs overlap

  EXPECT_THROW(build_section_mesh(box_spec(0.2, 0.1, 0.05, 2, 0.0), mats), InputError);  // t = h/2
  EXPECT_THROW(build_section_mesh(box_spec(0.2, 0.1, 0.06, 2, 0.0), mats), InputError);
  SectionSpec empty = box_spec(0.2, 0.1, 0.005, 2, 0.0);
  std::get<BoxSpec>(empty.geometry).left.clear();
  EXPECT_THROW(build_section_mesh(empty, mats), InputError);
  SectionSpec unknown = box_spec(0.2, 0.1, 0.005, 2, 0.0);
  std::get<BoxSpec>(unknown.geometry).top = {ply(0.005, 0, "unobtainium")};
  EXPECT_THROW(build_section_mesh(unknown, mats), InputError);
  SectionSpec bad_order = box_spec(0.2, 0.1, 0.005, 3, 0.0);
  EXPECT_THROW(build_section_mesh(bad_order, mats), InputError);
}

// --------------------------------------------------------------------------------------- tube

SectionSpec tube_spec(double R, const Layup& plies, int order) {
  TubeSpec tube;
  tube.outer_radius = R;
  tube.plies = plies;
  SectionSpec spec;
  spec.geometry = tube;
  spec.mesh.order = order;
  return spec;
}

TEST(TubeMesh, AreaCountsAndArcNodes) {
  const double ro = 0.05, ri = 0.046;
  const Layup plies = {ply(0.002, 30), ply(0.002, -30)};
  // Order 1: a 72-gon annulus, exactly.
  SectionMesh m = build_section_mesh(tube_spec(ro, plies, 1), test_materials());
  EXPECT_NEAR(mesh_area(m), 36 * std::sin(2 * kPi / 72) * (ro * ro - ri * ri), 1e-14);
  EXPECT_EQ(m.elements.size(), 144u);
  EXPECT_EQ(m.nodes.size(), 216u);
  expect_conforming(m);
  // Order 2: the quadratic arcs of 5 degrees give the area to about 1e-7 relative.
  m = build_section_mesh(tube_spec(ro, plies, 2), test_materials());
  const double exact = kPi * (ro * ro - ri * ri);
  EXPECT_NEAR(mesh_area(m), exact, 3e-7 * exact);
  EXPECT_EQ(m.nodes.size(), 72u * 8u);
  expect_conforming(m);
  EXPECT_NEAR(boundary_length(m), 144 * std::sin(kPi / 72) * (ro + ri), 1e-12);  // corner chords
  // Every node, mid-side ones included, lies on one of the circles of the radial grid.
  for (const auto& p : m.nodes) {
    const double r = p.norm();
    const double steps = (ro - r) / 0.001;  // grid lines every 1 mm (mid-sides included)
    EXPECT_NEAR(steps, std::round(steps), 1e-9);
  }
  for (const auto& e : m.elements) {
    const Eigen::Vector2d c = centroid(m, e);
    const double expected = std::fmod(std::atan2(c.y(), c.x()) * 180 / kPi + 90 + 360, 360);
    EXPECT_NEAR(std::remainder(e.wall_angle_deg - expected, 360), 0, 1e-6);
    EXPECT_EQ(e.ply_angle_deg, c.norm() > 0.048 ? 30 : -30);  // outer ply first
  }
}

TEST(TubeMesh, ElementSizeAndErrors) {
  SectionSpec spec = tube_spec(0.05, {ply(0.004, 0)}, 2);
  spec.mesh.element_size = 0.01;
  EXPECT_EQ(build_section_mesh(spec, test_materials()).elements.size(), 31u);  // 2 pi 0.048 / 0.01
  EXPECT_THROW(build_section_mesh(tube_spec(0.05, {ply(0.05, 0)}, 2), test_materials()), InputError);
  EXPECT_THROW(build_section_mesh(tube_spec(0.05, {}, 2), test_materials()), InputError);
}

// ------------------------------------------------------------------------------------ contour

ContourSegment line(Eigen::Vector2d from, Eigen::Vector2d to, const Layup& plies) {
  ContourSegment s;
  s.kind = ContourSegment::Kind::line;
  s.from = from;
  s.to = to;
  s.plies = plies;
  return s;
}

ContourSegment arc(Eigen::Vector2d center, double radius, double from_deg, double to_deg,
                   const Layup& plies) {
  ContourSegment s;
  s.kind = ContourSegment::Kind::arc;
  s.center = center;
  s.radius = radius;
  s.from_deg = from_deg;
  s.to_deg = to_deg;
  s.plies = plies;
  return s;
}

SectionSpec contour_spec(bool closed, std::vector<ContourSegment> segments, int order = 2) {
  ContourSpec c;
  c.closed = closed;
  c.segments = std::move(segments);
  SectionSpec spec;
  spec.geometry = c;
  spec.mesh.order = order;
  return spec;
}

TEST(ContourMesh, HalfCircleArea) {
  const double R = 0.05, T = 0.004;
  const Layup plies = {ply(0.001, 45), ply(0.003, 0)};
  const SectionMesh m =
      build_section_mesh(contour_spec(false, {arc({0, 0}, R, -90, 90, plies)}), test_materials());
  EXPECT_NEAR(mesh_area(m), kPi * R * T, 3e-6 * kPi * R * T);  // quadratic arcs of 9 degrees
  expect_conforming(m);
  // Square end cuts and concentric arcs: every node on a circle of the through-thickness grid.
  for (const auto& p : m.nodes) {
    const double steps = (p.norm() - (R - T / 2)) / 0.0005;  // grid lines every 0.5 mm
    EXPECT_NEAR(steps, std::round(steps), 1e-9);
  }
  // Right-hand side of a counter-clockwise arc is the outside: the first ply there.
  for (const auto& e : m.elements) EXPECT_EQ(e.ply_angle_deg, centroid(m, e).norm() > R + T / 2 - 0.001 ? 45 : 0);
}

TEST(ContourMesh, ClosedSquareMatchesBoxAndIsConforming) {
  const double a = 0.1, T = 0.004;
  const Layup plies = {ply(T, 10)};
  const double h = a / 2;
  const SectionMesh m = build_section_mesh(
      contour_spec(true, {line({h, h}, {-h, h}, plies), line({-h, h}, {-h, -h}, plies),
                          line({-h, -h}, {h, -h}, plies), line({h, -h}, {h, h}, plies)}),
      test_materials());
  EXPECT_NEAR(mesh_area(m), 4 * a * T, 1e-14);
  expect_conforming(m);
  EXPECT_NEAR(boundary_length(m), 4 * (a + T) + 4 * (a - T), 1e-12);
  const std::map<std::string, double> expected = {
      {"segment 1", 180}, {"segment 2", 270}, {"segment 3", 0}, {"segment 4", 90}};
  for (const auto& e : m.elements) EXPECT_NEAR(e.wall_angle_deg, expected.at(m.regions[e.region]), 1e-9);
}

// D-spar: a half circle in front, a straight web behind.
std::vector<ContourSegment> d_spar(bool counter_clockwise, const Layup& plies) {
  const double R = 0.04;
  if (counter_clockwise) return {arc({0, 0}, R, -90, 90, plies), line({0, R}, {0, -R}, plies)};
  return {line({0, -R}, {0, R}, plies), arc({0, 0}, R, 90, -90, plies)};
}

TEST(ContourMesh, ClockwiseClosedContourSameAsCounterClockwise) {
  const Layup plies = {ply(0.001, 30, "glass"), ply(0.002, -15)};  // outer first, both ways
  const SectionMesh ccw = build_section_mesh(contour_spec(true, d_spar(true, plies)), test_materials());
  const SectionMesh cw = build_section_mesh(contour_spec(true, d_spar(false, plies)), test_materials());
  ASSERT_EQ(ccw.elements.size(), cw.elements.size());
  expect_conforming(ccw);
  expect_conforming(cw);
  EXPECT_NEAR(mesh_area(ccw), mesh_area(cw), 1e-15);
  // The walls meet exactly at the kinks next to the arc: the area is the outer disk right of
  // x2 = -T/2 less the inner disk right of x2 = T/2, and every arc node is on its circle.
  const double R = 0.04, T = 0.003, ro = R + T / 2, ri = R - T / 2;
  auto cut_disk = [](double r, double a) { return r * r * std::acos(a / r) - a * std::sqrt(r * r - a * a); };
  const double exact = cut_disk(ro, -T / 2) - cut_disk(ri, T / 2);
  EXPECT_NEAR(mesh_area(ccw), exact, 3e-6 * exact);
  for (const auto& p : ccw.nodes) {
    if (p.x() < T) continue;  // the straight web
    const double steps = (ro - p.norm()) / 0.0005;  // grid circles every 0.5 mm
    EXPECT_NEAR(steps, std::round(steps), 1e-9);
  }
  for (const auto& e : ccw.elements) {
    const Eigen::Vector2d c = centroid(ccw, e);
    const SectionElement* match = nullptr;
    for (const auto& f : cw.elements)
      if ((centroid(cw, f) - c).norm() < 1e-9) match = &f;
    ASSERT_NE(match, nullptr) << "no element of the clockwise mesh at " << c.transpose();
    EXPECT_NEAR(std::remainder(match->wall_angle_deg - e.wall_angle_deg, 360), 0, 1e-6);
    EXPECT_EQ(match->ply_angle_deg, e.ply_angle_deg);
    EXPECT_EQ(cw.materials[match->material].name, ccw.materials[e.material].name);
  }
  // The outer ply (glass, 30) is on the outside of the half circle; the straight web's wall
  // direction is -x3 (counter-clockwise), with the outer ply on the side of smaller x2.
  for (const auto& e : ccw.elements) {
    const Eigen::Vector2d c = centroid(ccw, e);
    if (ccw.regions[e.region] == "segment 2") {
      EXPECT_NEAR(e.wall_angle_deg, 270, 1e-9);
      EXPECT_EQ(e.ply_angle_deg, c.x() < -0.0005 ? 30 : -15);
    } else if (c.x() > 0.005) {
      EXPECT_EQ(e.ply_angle_deg, c.norm() > 0.0405 ? 30 : -15);
    }
  }
}

TEST(ContourMesh, Errors) {
  const Layup plies = {ply(0.002, 0)};
  // Gap between the segments.
  EXPECT_THROW(build_section_mesh(contour_spec(false, {line({0, 0}, {1, 0}, plies),
                                                       line({1, 0.01}, {1, 1}, plies)}),
                                  test_materials()),
               InputError);
  // Closed but not closing.
  EXPECT_THROW(build_section_mesh(contour_spec(true, {line({0, 0}, {1, 0}, plies),
                                                      line({1, 0}, {1, 1}, plies)}),
                                  test_materials()),
               InputError);
  // Different total thickness.
  EXPECT_THROW(build_section_mesh(contour_spec(false, {line({0, 0}, {1, 0}, plies),
                                                       line({1, 0}, {1, 1}, {ply(0.003, 0)})}),
                                  test_materials()),
               InputError);
  // Open L-shaped contour with mixed plies is fine and conforming.
  const SectionMesh m = build_section_mesh(
      contour_spec(false, {line({0, 0}, {0.1, 0}, {ply(0.001, 0), ply(0.001, 45)}),
                           line({0.1, 0}, {0.1, 0.1}, {ply(0.0005, 0), ply(0.0015, 90)})}),
      test_materials());
  expect_conforming(m);
  EXPECT_NEAR(mesh_area(m), 0.2 * 0.002, 1e-15);  // the mitre keeps the mid-line length
}

// ---------------------------------------------------------------------------- rectangle, mesh

TEST(RectangleMesh, AreaCountsAngles) {
  RectangleSpec r;
  r.width = 0.2;
  r.height = 0.1;
  r.material = "steel";
  r.angle_deg = 25;
  SectionSpec spec;
  spec.geometry = r;
  SectionMesh m = build_section_mesh(spec, test_materials());
  EXPECT_NEAR(mesh_area(m), 0.02, 1e-15);
  EXPECT_EQ(m.elements.size(), 200u);  // 10 along the shorter side, 20 along the longer
  EXPECT_EQ(m.nodes.size(), 41u * 21u - 200u);
  expect_conforming(m);
  for (const auto& e : m.elements) {
    EXPECT_NEAR(e.wall_angle_deg, 0, 1e-9);
    EXPECT_EQ(e.ply_angle_deg, 25);
  }
  spec.mesh.divisions = 5;
  spec.mesh.order = 1;
  m = build_section_mesh(spec, test_materials());
  EXPECT_EQ(m.elements.size(), 25u);
  EXPECT_EQ(m.nodes.size(), 36u);
}

TEST(UserMesh, ReordersClockwiseAndChecks) {
  MeshSpec user;
  user.nodes = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}, {5, 5}};  // the last is unused
  MeshElementSpec a, b;
  a.nodes = {0, 1, 4, 3};  // counter-clockwise
  a.material = "steel";
  b.nodes = {1, 4, 5, 2};  // clockwise
  b.material = "glass";
  b.angle_deg = 10;
  user.elements = {a, b};
  SectionSpec spec;
  spec.geometry = user;
  SectionMesh m = build_section_mesh(spec, test_materials());
  EXPECT_EQ(m.nodes.size(), 6u);
  EXPECT_NEAR(mesh_area(m), 2.0, 1e-15);
  expect_conforming(m);
  EXPECT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.elements[1].ply_angle_deg, 10);

  MeshSpec bad = user;
  bad.elements[0].nodes = {0, 1, 1, 3};
  bad.elements[0].where = {"case.yaml", 40, 3};
  spec.geometry = bad;
  try {
    build_section_mesh(spec, test_materials());
    FAIL() << "degenerate element accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 40);
  }
  bad = user;
  bad.elements[0].nodes = {0, 4, 1, 3};  // folded (bow tie)
  spec.geometry = bad;
  EXPECT_THROW(build_section_mesh(spec, test_materials()), InputError);
  bad = user;
  bad.elements[1].material = "wood";
  spec.geometry = bad;
  EXPECT_THROW(build_section_mesh(spec, test_materials()), InputError);
  bad = user;
  bad.elements[1].nodes = {1, 4, 5, 9};
  spec.geometry = bad;
  EXPECT_THROW(build_section_mesh(spec, test_materials()), InputError);
}

TEST(MeshTools, HangingNodeIsUnmatched) {
  // One element on the left, two stacked on the right: the middle right node hangs.
  SectionMesh m;
  m.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}, {2, 0.5}, {1, 0.5}, {2, 1}};
  SectionElement e;
  e.nodes = {0, 1, 2, 3};
  m.elements.push_back(e);
  e.nodes = {1, 4, 5, 6};
  m.elements.push_back(e);
  e.nodes = {6, 5, 7, 2};
  m.elements.push_back(e);
  EXPECT_GT(check_conformity(m).unmatched_edges, 0);
}

}  // namespace
}  // namespace rota::section
