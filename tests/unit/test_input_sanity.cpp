// Inputs that parse but make no sense are refused at their line instead of running: a second YAML
// document (ignored by a plain load), a contour whose mid-line crosses itself, a chord larger
// than half the radius (millimetres in an SI case); and what looks odd but is valid is accepted:
// a closed contour of one full-circle arc, whose start and end are the same point.
#include <gtest/gtest.h>

#include <string>

#include "rota/core/error.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/section/section_mesh.hpp"

namespace {

using namespace rota;

const std::string kHeader = R"(rota: 1
units: SI
materials:
  alu: {E: 7.0e10, nu: 0.33, rho: 2700}
)";
const std::string kBar = "sections:\n  bar: {type: rectangle, width: 0.1, height: 0.02, material: alu}\n";

InputError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no input error";
  return InputError({}, "");
}

TEST(InputSanity, ASecondYamlDocumentIsRefusedAtItsStart) {
  const InputError e = error_of([] { input::parse_case(kHeader + kBar + "---\nrota: 1\nunits: US\n", "two.yaml"); });
  EXPECT_EQ(e.where().file, "two.yaml");
  EXPECT_EQ(e.where().line, 8);
  EXPECT_NE(e.message().find("a second YAML document"), std::string::npos) << e.message();
  // an empty document after the marker holds nothing to ignore
  EXPECT_NO_THROW(input::parse_case(kHeader + kBar + "---\n", "one.yaml"));
}

// A closed contour of one 360 deg arc: start and end are one point (up to 2e-17 of round-off),
// which the closure check measures against the arc's diameter.
TEST(InputSanity, AClosedFullCircleArcIsAValidContour) {
  const std::string c = kHeader + R"(sections:
  ring:
    type: contour
    closed: true
    segments:
      - {arc: {center: [0.1, 0.2], radius: 0.05, from_deg: 30, to_deg: 390}, plies: [{material: alu, thickness: 0.002}]}
)";
  const input::Case parsed = input::parse_case(c, "ring.yaml");
  const section::SectionMesh mesh = section::build_section_mesh(parsed.sections.at(0), parsed.materials);
  EXPECT_GT(mesh.elements.size(), 0u);
  // a real gap is still refused
  const std::string open = kHeader + R"(sections:
  ring:
    type: contour
    closed: true
    segments:
      - {arc: {center: [0.1, 0.2], radius: 0.05, from_deg: 30, to_deg: 380}, plies: [{material: alu, thickness: 0.002}]}
)";
  const InputError e = error_of([&] { input::parse_case(open, "gap.yaml"); });
  EXPECT_NE(e.message().find("is closed but ends at"), std::string::npos) << e.message();
}

// A figure eight: the mid-line's first and third segments cross at (0.5, 0.5).
TEST(InputSanity, AContourWhoseMidLineCrossesItselfIsRefused) {
  const std::string c = kHeader + R"(sections:
  eight:
    type: contour
    closed: true
    segments:
      - {line: {from: [0, 0], to: [1, 1]}, plies: [{material: alu, thickness: 0.01}]}
      - {line: {from: [1, 1], to: [1, 0]}, plies: [{material: alu, thickness: 0.01}]}
      - {line: {from: [1, 0], to: [0, 1]}, plies: [{material: alu, thickness: 0.01}]}
      - {line: {from: [0, 1], to: [0, 0]}, plies: [{material: alu, thickness: 0.01}]}
)";
  const input::Case parsed = input::parse_case(c, "eight.yaml");
  const InputError e =
      error_of([&] { section::build_section_mesh(parsed.sections.at(0), parsed.materials); });
  EXPECT_EQ(e.where().line, 12);  // the third segment
  EXPECT_NE(e.message().find("contour segment 3 crosses or touches segment 1"), std::string::npos) << e.message();
  // the same four points in the order of a square are a valid closed contour
  const std::string square = kHeader + R"(sections:
  square:
    type: contour
    closed: true
    segments:
      - {line: {from: [0, 0], to: [1, 0]}, plies: [{material: alu, thickness: 0.01}]}
      - {line: {from: [1, 0], to: [1, 1]}, plies: [{material: alu, thickness: 0.01}]}
      - {line: {from: [1, 1], to: [0, 1]}, plies: [{material: alu, thickness: 0.01}]}
      - {line: {from: [0, 1], to: [0, 0]}, plies: [{material: alu, thickness: 0.01}]}
)";
  const input::Case ok = input::parse_case(square, "square.yaml");
  EXPECT_NO_THROW(section::build_section_mesh(ok.sections.at(0), ok.materials));
}

// A chord of 1000 (millimetres typed in an SI case) on a 5 m rotor.
TEST(InputSanity, AChordOfMoreThanHalfTheRadiusIsRefusedAtItsKey) {
  const std::string c = R"(rota: 1
units: SI
rotor: {blades: 4, radius: 5, rpm: 400}
blade:
  elements: 4
  stations: [{r: 0, properties: {EA: 1.0e8, GJ: 4.0e4, EI_flap: 7.0e4, EI_lag: 2.0e5, mass: 6.5, k_m1: 0.0, k_m2: 0.12}}]
aero: {chord: 1000, air_density: 1.225}
hover: {}
)";
  const input::Case parsed = input::parse_case(c, "chord.yaml");
  const InputError e = error_of([&] {
    const input::BladeSpec spec = input::required_blade(parsed);
    input::aeroelastic_case(parsed, spec);
  });
  EXPECT_EQ(e.where().line, 7);
  EXPECT_EQ(e.where().column, 15);
  EXPECT_NE(e.message().find("aero.chord: gives a chord of 1000 on a rotor of radius 5"), std::string::npos)
      << e.message();
  EXPECT_NE(e.message().find("check the units"), std::string::npos) << e.message();
}

}  // namespace
