// Case-file parsing: every section type and material kind, defaults, repeat expansion, locations.
#include <gtest/gtest.h>

#include "rota/input/case_file.hpp"
#include "rota/input/resolved_case.hpp"
#include "rota/input/schema.hpp"

namespace {

using namespace rota;
using namespace rota::section;

const char* kMaterials = R"(rota: 1
units: US
materials:
  as4: {E1: 20.59e6, E2: 1.42e6, G12: 0.87e6, G23: 0.696e6, nu12: 0.30, nu23: 0.34, rho: 1.44e-4}
  alu: {E: 1.06e7, nu: 0.325, rho: 2.51e-4}
)";

input::Case parse(const std::string& sections) {
  return input::parse_case(std::string(kMaterials) + "sections:\n" + sections, "test.yaml");
}

const input::MaterialInput& input(const input::Case& c, const std::string& name) {
  for (const auto& m : c.material_inputs) {
    if (m.name == name) return m;
  }
  throw std::runtime_error("no material " + name);
}

double constant(const input::MaterialInput& m, const std::string& key) {
  for (const auto& [k, v] : m.constants) {
    if (k == key) return v;
  }
  throw std::runtime_error("no constant " + key);
}

TEST(CaseFile, HeaderAndMaterials) {
  const input::Case c = parse("  bar: {type: rectangle, width: 1, height: 2, material: alu}\n");
  EXPECT_EQ(c.version, 1);
  EXPECT_EQ(c.units, "US");
  EXPECT_EQ(c.file, "test.yaml");
  ASSERT_EQ(c.material_inputs.size(), 2u);
  EXPECT_EQ(c.material_inputs[0].name, "as4");  // file order
  EXPECT_EQ(c.material_inputs[0].kind, "orthotropic");
  EXPECT_EQ(c.material_inputs[1].kind, "isotropic");
  EXPECT_EQ(c.material_inputs[0].where.line, 4);
  EXPECT_EQ(c.materials.size(), 2u);
  EXPECT_DOUBLE_EQ(c.materials.at("alu").density, 2.51e-4);
}

TEST(CaseFile, OrthotropicDefaultsAreTransverselyIsotropic) {
  const input::Case c = parse("  bar: {type: rectangle, width: 1, height: 2, material: as4}\n");
  const input::MaterialInput& m = input(c, "as4");
  EXPECT_DOUBLE_EQ(constant(m, "E3"), 1.42e6);
  EXPECT_DOUBLE_EQ(constant(m, "G13"), 0.87e6);
  EXPECT_DOUBLE_EQ(constant(m, "nu13"), 0.30);
  EXPECT_DOUBLE_EQ(constant(m, "G23"), 0.696e6);  // both given: used as given
  EXPECT_DOUBLE_EQ(constant(m, "nu23"), 0.34);
  const Material ref = Material::orthotropic("as4", 20.59e6, 1.42e6, 1.42e6, 0.87e6, 0.87e6, 0.696e6,
                                             0.30, 0.30, 0.34, 1.44e-4);
  EXPECT_TRUE(c.materials.at("as4").stiffness.isApprox(ref.stiffness, 1e-14));
}

TEST(CaseFile, OrthotropicDerivesG23OrNu23) {
  const std::string head = "rota: 1\nunits: SI\nmaterials:\n";
  const std::string tail = "sections:\n  r: {type: rectangle, width: 1, height: 1, material: a}\n";
  input::Case c = input::parse_case(head + "  a: {E1: 100, E2: 10, G12: 5, nu12: 0.3, nu23: 0.25}\n" + tail, "t");
  EXPECT_DOUBLE_EQ(constant(input(c, "a"), "G23"), 10.0 / (2 * 1.25));
  EXPECT_DOUBLE_EQ(constant(input(c, "a"), "rho"), 0.0);  // documented default
  c = input::parse_case(head + "  a: {E1: 100, E2: 10, G12: 5, nu12: 0.3, G23: 4, E3: 12, G13: 6, nu13: 0.2}\n" + tail, "t");
  EXPECT_DOUBLE_EQ(constant(input(c, "a"), "nu23"), 10.0 / 8.0 - 1.0);
  EXPECT_DOUBLE_EQ(constant(input(c, "a"), "E3"), 12.0);
  EXPECT_DOUBLE_EQ(constant(input(c, "a"), "G13"), 6.0);
  EXPECT_DOUBLE_EQ(constant(input(c, "a"), "nu13"), 0.2);
}

TEST(CaseFile, IsotropicFromEAndG) {
  const input::Case c = input::parse_case(
      "rota: 1\nunits: SI\nmaterials:\n  s: {E: 210e9, G: 80e9}\n"
      "sections:\n  r: {type: rectangle, width: 1, height: 1, material: s}\n", "t");
  EXPECT_NEAR(constant(input(c, "s"), "nu"), 210.0 / 160.0 - 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(constant(input(c, "s"), "rho"), 0.0);
}

TEST(CaseFile, BoxWithAllWallsExpandsRepeat) {
  const input::Case c = parse(R"(  cus15:
    type: box
    width: 0.953
    height: 0.530
    walls:
      all: [{material: as4, thickness: 0.005, angle: 15, repeat: 6}]
)");
  ASSERT_EQ(c.sections.size(), 1u);
  const SectionSpec& s = c.sections[0];
  EXPECT_EQ(s.name, "cus15");
  EXPECT_EQ(s.where.line, 7);
  const auto& box = std::get<BoxSpec>(s.geometry);
  EXPECT_DOUBLE_EQ(box.width, 0.953);
  EXPECT_DOUBLE_EQ(box.height, 0.530);
  for (const Layup* l : {&box.top, &box.bottom, &box.left, &box.right}) {
    ASSERT_EQ(l->size(), 6u);
    for (const Ply& p : *l) {
      EXPECT_EQ(p.material, "as4");
      EXPECT_DOUBLE_EQ(p.thickness, 0.005);
      EXPECT_DOUBLE_EQ(p.angle_deg, 15.0);
      EXPECT_EQ(p.where.line, 12);
    }
  }
  EXPECT_TRUE(box.webs.empty());
  // Mesh density defaults.
  EXPECT_EQ(s.mesh.order, 2);
  EXPECT_EQ(s.mesh.elements_per_ply, 1);
  EXPECT_DOUBLE_EQ(s.mesh.element_size, 0.0);
  EXPECT_EQ(s.mesh.divisions, 0);
}

TEST(CaseFile, BoxWithSeparateWallsAndWebs) {
  const input::Case c = parse(R"(  spar:
    type: box
    width: 1.0
    height: 0.4
    walls:
      top: [{material: as4, thickness: 0.01, angle: 20}, {material: alu, thickness: 0.02}]
      bottom: [{material: as4, thickness: 0.01, angle: -20}]
      left: [{material: alu, thickness: 0.03}]
      right: [{material: alu, thickness: 0.04, repeat: 2}]
    webs:
      - {x2: -0.1, plies: [{material: alu, thickness: 0.02}]}
      - {x2: 0.2, plies: [{material: as4, thickness: 0.01, repeat: 3}]}
    mesh: {order: 1, elements_per_ply: 2, element_size: 0.05}
)");
  const auto& box = std::get<BoxSpec>(c.sections[0].geometry);
  ASSERT_EQ(box.top.size(), 2u);
  EXPECT_DOUBLE_EQ(box.top[0].angle_deg, 20.0);
  EXPECT_DOUBLE_EQ(box.top[1].angle_deg, 0.0);  // default angle
  EXPECT_EQ(box.top[1].material, "alu");
  EXPECT_DOUBLE_EQ(box.bottom[0].angle_deg, -20.0);
  EXPECT_EQ(box.left.size(), 1u);
  EXPECT_EQ(box.right.size(), 2u);
  ASSERT_EQ(box.webs.size(), 2u);
  EXPECT_DOUBLE_EQ(box.webs[0].x2, -0.1);
  EXPECT_EQ(box.webs[0].where.line, 17);
  EXPECT_EQ(box.webs[1].plies.size(), 3u);
  EXPECT_EQ(c.sections[0].mesh.order, 1);
  EXPECT_EQ(c.sections[0].mesh.elements_per_ply, 2);
  EXPECT_DOUBLE_EQ(c.sections[0].mesh.element_size, 0.05);
}

TEST(CaseFile, RectangleTubeContourMesh) {
  const input::Case c = parse(R"(  bar: {type: rectangle, width: 0.1, height: 0.2, material: as4, angle: 30, mesh: {divisions: 12}}
  pipe: {type: tube, outer_radius: 0.3, plies: [{material: alu, thickness: 0.02}]}
  half:
    type: contour
    segments:
      - arc: {center: [0, 0], radius: 0.095, from_deg: 90, to_deg: 270}
        plies: [{material: alu, thickness: 0.01}]
      - line: {from: [0, -0.095], to: [0, 0.095]}
        plies: [{material: alu, thickness: 0.01}]
    closed: true
  quad8:
    type: mesh
    nodes: [[0, 0], [2, 0], [2, 1], [0, 1], [1, 0], [2, 0.5], [1, 1], [0, 0.5]]
    elements:
      - {nodes: [1, 2, 3, 4, 5, 6, 7, 8], material: as4, angle: 45}
)");
  ASSERT_EQ(c.sections.size(), 4u);
  EXPECT_EQ(c.sections[0].name, "bar");  // file order
  const auto& r = std::get<RectangleSpec>(c.sections[0].geometry);
  EXPECT_EQ(r.material, "as4");
  EXPECT_DOUBLE_EQ(r.angle_deg, 30.0);
  EXPECT_EQ(c.sections[0].mesh.divisions, 12);
  const auto& t = std::get<TubeSpec>(c.sections[1].geometry);
  EXPECT_DOUBLE_EQ(t.outer_radius, 0.3);
  ASSERT_EQ(t.plies.size(), 1u);
  const auto& k = std::get<ContourSpec>(c.sections[2].geometry);
  EXPECT_TRUE(k.closed);
  ASSERT_EQ(k.segments.size(), 2u);
  EXPECT_EQ(k.segments[0].kind, ContourSegment::Kind::arc);
  EXPECT_DOUBLE_EQ(k.segments[0].radius, 0.095);
  EXPECT_DOUBLE_EQ(k.segments[0].to_deg, 270.0);
  EXPECT_EQ(k.segments[1].kind, ContourSegment::Kind::line);
  EXPECT_DOUBLE_EQ(k.segments[1].to.y(), 0.095);
  EXPECT_EQ(k.segments[1].where.line, 14);
  const auto& m = std::get<MeshSpec>(c.sections[3].geometry);
  ASSERT_EQ(m.nodes.size(), 8u);
  EXPECT_DOUBLE_EQ(m.nodes[5].y(), 0.5);
  ASSERT_EQ(m.elements.size(), 1u);
  EXPECT_EQ(m.elements[0].nodes, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));  // 0-based
  EXPECT_DOUBLE_EQ(m.elements[0].angle_deg, 45.0);
  EXPECT_EQ(c.sections[3].mesh.order, 2);  // from the element's node count
}

TEST(CaseFile, ContourOpenByDefault) {
  const input::Case c = parse(
      "  c: {type: contour, segments: [{line: {from: [0, 0], to: [1, 0]}, plies: [{material: alu, thickness: 0.1}]}]}\n");
  EXPECT_FALSE(std::get<ContourSpec>(c.sections[0].geometry).closed);
  const auto* s = c.find_section("c");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(c.find_section("nope"), nullptr);
}

TEST(CaseFile, ErrorsCarryLocationAndPath) {
  try {
    parse("  bar: {type: rectangle, width: 1, height: -2, material: alu}\n");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "test.yaml");
    EXPECT_EQ(e.where().line, 7);
    EXPECT_EQ(e.where().column, 44);
    EXPECT_EQ(e.message(), "sections.bar.height: must be a positive number, got -2");
  }
}

TEST(CaseFile, ResolvedCaseFillsDefaults) {
  const input::Case c = parse(
      "  b: {type: box, width: 1, height: 1, walls: {all: [{material: as4, thickness: 0.01, repeat: 2}]}}\n");
  const input::Json j = input::resolved_case_json(c);
  EXPECT_EQ(j["rota"], 1);
  EXPECT_DOUBLE_EQ(j["materials"]["as4"]["E3"].get<double>(), 1.42e6);
  const auto& b = j["sections"]["b"];
  EXPECT_EQ(b["type"], "box");
  EXPECT_EQ(b["walls"]["left"].size(), 2u);
  EXPECT_EQ(b["walls"]["left"][1]["angle"], 0.0);
  EXPECT_EQ(b["mesh"]["order"], 2);
  EXPECT_TRUE(b["webs"].is_array());
}

TEST(Schema, MarkdownListsEveryKind) {
  const std::string md = input::schema_markdown();
  for (const auto& s : input::schemas()) {
    EXPECT_NE(md.find("## " + s.kind), std::string::npos) << s.kind;
    for (const auto& f : s.fields) EXPECT_NE(md.find("`" + f.key + "`"), std::string::npos) << f.key;
  }
  EXPECT_THROW(input::schema("no such kind"), std::logic_error);
}

}  // namespace
