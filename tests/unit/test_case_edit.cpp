// Editing one number of a case file for a sweep (input/case_edit.hpp): nested keys, list indices,
// named list items, the ply angle of a section, text kept as it was around the number, and bad
// paths reported at the deepest node that exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <variant>

#include "rota/input/blade_case.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/input/case_file.hpp"

namespace {

using namespace rota;

// Line numbers below refer to this text.
const std::string kCase = R"(rota: 1
units: US
materials:
  as4: {E1: 20.59e6, E2: 1.42e6, G12: 0.87e6, G23: 0.696e6, nu12: 0.30, nu23: 0.34, rho: 1.44e-4}
sections:
  cus15:
    type: box
    width: 0.953
    height: 0.530
    walls:
      all: [{material: as4, thickness: 0.005, angle: 15, repeat: 6}]
rotor: {blades: 4, radius: 40, rpm: 425, root_offset: 2}   # nominal speed
blade:
  elements: 6
  stations:
    - {r: 2, section: cus15}
    - r: 20
      properties: {EA: 1.0e7, GJ: 2.0e4, EI_flap: 3.0e4, EI_lag: 4.0e5, mass: 1.0e-3, k_m1: 0.01, k_m2: 0.05}
  tip: {length: 4, sweep_deg: 20, anhedral_deg: 0, elements: 2}
)";

input::BladeSpec blade(const std::string& text) { return input::required_blade(input::parse_case(text, "case.yaml")); }

// The InputError of `f`, which must throw one.
template <class F>
InputError input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "");
}

InputError bad_path(const std::string& path) {
  return input_error([&] { input::parameter_value(kCase, "case.yaml", path); });
}

TEST(CaseEdit, ReadsNumbersAtNestedKeysAndIndices) {
  EXPECT_EQ(input::parameter_value(kCase, "case.yaml", "rotor.rpm"), 425);
  EXPECT_EQ(input::parameter_value(kCase, "case.yaml", "blade.tip.sweep_deg"), 20);
  EXPECT_EQ(input::parameter_value(kCase, "case.yaml", "blade.stations.0.r"), 2);
  EXPECT_EQ(input::parameter_value(kCase, "case.yaml", "blade.stations.1.properties.EI_flap"), 3.0e4);
  EXPECT_EQ(input::parameter_value(kCase, "case.yaml", "sections.cus15.walls.all.0.angle"), 15);
  EXPECT_EQ(input::parameter_value(kCase, "case.yaml", "materials.as4.E1"), 20.59e6);
}

TEST(CaseEdit, ChangesOnlyTheNumber) {
  const std::string edited = input::with_parameter(kCase, "case.yaml", "rotor.rpm", 300);
  const std::string expected = "rotor: {blades: 4, radius: 40, rpm: 300, root_offset: 2}   # nominal speed\n";
  EXPECT_NE(edited.find(expected), std::string::npos) << edited;
  EXPECT_EQ(std::count(edited.begin(), edited.end(), '\n'), std::count(kCase.begin(), kCase.end(), '\n'));
  EXPECT_EQ(blade(edited).rotor.rpm, 300);
  EXPECT_EQ(blade(kCase).rotor.rpm, 425);  // the input is left alone
}

TEST(CaseEdit, NestedKeyAndListIndexReachTheModel) {
  EXPECT_EQ(blade(input::with_parameter(kCase, "case.yaml", "blade.tip.sweep_deg", 35.5)).blade.tip.sweep_deg, 35.5);
  const input::BladeSpec s = blade(input::with_parameter(kCase, "case.yaml", "blade.stations.1.r", 12.25));
  ASSERT_EQ(s.stations.size(), 2u);
  EXPECT_EQ(s.stations[1].r, 12.25);
  EXPECT_EQ(s.stations[0].r, 2);
  const input::BladeSpec p = blade(input::with_parameter(kCase, "case.yaml", "blade.stations.1.properties.GJ", 7.5e4));
  EXPECT_EQ(p.stations[1].properties.GJ, 7.5e4);
}

TEST(CaseEdit, PlyAngleOfASectionChangesEveryRepeatedPly) {
  const input::Case c = input::parse_case(input::with_parameter(kCase, "case.yaml", "sections.cus15.walls.all.0.angle", -30),
                                    "case.yaml");
  const auto& box = std::get<section::BoxSpec>(c.find_section("cus15")->geometry);
  ASSERT_EQ(box.top.size(), 6u);
  for (const auto* wall : {&box.top, &box.bottom, &box.left, &box.right}) {
    for (const section::Ply& p : *wall) EXPECT_EQ(p.angle_deg, -30);
  }
}

TEST(CaseEdit, ValuesRoundTripExactly) {
  for (double v : {0.1, 1.0 / 3.0, 1e-5, 123456789.125, 2.5e20}) {
    const std::string e = input::with_parameter(kCase, "case.yaml", "materials.as4.rho", v);
    EXPECT_EQ(input::parameter_value(e, "case.yaml", "materials.as4.rho"), v);
  }
  // an integer key takes an integer value written as one
  const std::string e = input::with_parameter(kCase, "case.yaml", "blade.elements", 9);
  EXPECT_NE(e.find("  elements: 9\n"), std::string::npos);
  EXPECT_EQ(blade(e).blade.elements, 9);
}

// yaml-cpp marks an anchored node at its anchor, not at its text: the document is written anew.
TEST(CaseEdit, AnchoredNumberIsStillEdited) {
  std::string text = kCase;
  text.replace(text.find("radius: 40"), 10, "radius: &R 40");
  const std::string edited = input::with_parameter(text, "case.yaml", "rotor.radius", 41.5);
  EXPECT_EQ(blade(edited).rotor.radius, 41.5);
  EXPECT_EQ(blade(edited).rotor.rpm, 425);
}

TEST(CaseEdit, ListItemsByName) {
  const std::string doc = "airfoils:\n  - {name: root, cl_alpha: 5.7}\n  - {name: tip, cl_alpha: 6.1}\n";
  EXPECT_EQ(input::parameter_value(doc, "a.yaml", "airfoils.tip.cl_alpha"), 6.1);
  EXPECT_EQ(input::parameter_value(doc, "a.yaml", "airfoils.0.cl_alpha"), 5.7);
  const InputError e = input_error([&] { input::parameter_value(doc, "a.yaml", "airfoils.mid.cl_alpha"); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 3);
  EXPECT_NE(e.message().find("airfoils.mid.cl_alpha: `airfoils` is a list of 2 items"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("no item is named `mid`"), std::string::npos) << e.what();
}

TEST(CaseEdit, MissingKeyIsReportedAtTheDeepestExistingNode) {
  const InputError e = bad_path("rotor.rmp");
  EXPECT_EQ(e.where().file, "case.yaml");
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.where().column, 8);  // the rotor map
  EXPECT_NE(e.message().find("rotor.rmp: `rotor` has no key `rmp` (its keys: blades, radius, rpm, root_offset)"),
            std::string::npos)
      << e.what();
  const InputError top = bad_path("hover.collective_deg");
  EXPECT_EQ(top.where().line, 1);
  EXPECT_NE(top.message().find("the case file has no key `hover`"), std::string::npos) << top.what();
  // a key left to its default is not in the file
  const InputError def = bad_path("rotor.precone_deg");
  EXPECT_NE(def.message().find("must be written in the file"), std::string::npos) << def.what();
}

TEST(CaseEdit, BadIndicesAndNonNumbers) {
  const InputError index = bad_path("blade.stations.2.r");
  EXPECT_EQ(index.where().line, 16);
  EXPECT_EQ(index.where().column, 5);
  EXPECT_NE(index.message().find("blade.stations.2.r: `blade.stations` is a list of 2 items, numbered from 0"),
            std::string::npos)
      << index.what();

  const InputError beyond = bad_path("rotor.rpm.max");
  EXPECT_EQ(beyond.where().line, 12);
  EXPECT_EQ(beyond.where().column, 37);  // the number 425
  EXPECT_NE(beyond.message().find("`rotor.rpm` is `425`, it has no `max`"), std::string::npos) << beyond.what();

  const InputError word = bad_path("sections.cus15.type");
  EXPECT_EQ(word.where().line, 7);
  EXPECT_EQ(word.where().column, 11);
  EXPECT_NE(word.message().find("sections.cus15.type: is `box`, not a number"), std::string::npos) << word.what();

  const InputError map = bad_path("blade.tip");
  EXPECT_EQ(map.where().line, 19);
  EXPECT_NE(map.message().find("is a map, not a number"), std::string::npos) << map.what();

  const InputError empty = bad_path("rotor..rpm");
  EXPECT_NE(empty.message().find("rotor..rpm: empty part in the path"), std::string::npos) << empty.what();
}

TEST(CaseEdit, EditedCaseIsValidatedWhole) {
  const InputError e = input_error([] { input::with_parameter(kCase, "case.yaml", "rotor.rpm", -5); });
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.where().column, 37);
  EXPECT_NE(e.message().find("rotor.rpm"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find(">= 0"), std::string::npos) << e.what();
  const InputError integer = input_error([] { input::with_parameter(kCase, "case.yaml", "blade.elements", 6.5); });
  EXPECT_EQ(integer.where().line, 14);
}

}  // namespace

// A design parameter that is several numbers: `*` for every list item, `-` for the opposite sign
// (the horizontal-wall ply angle of a box: top +L, bottom -L).
TEST(CaseEdit, TiedNumbersWithWildcardsAndSigns) {
  std::string doc = kCase;  // the box with its walls one by one (line 11 on) and a web
  doc.replace(doc.find("      all:"), doc.find("rotor:") - doc.find("      all:"),
              "      top: [{material: as4, thickness: 0.005, angle: 0}, {material: as4, thickness: 0.005, angle: 0, repeat: 3}]\n"
              "      bottom: [{material: as4, thickness: 0.005, angle: 0}, {material: as4, thickness: 0.005, angle: 5}]\n"
              "      left: [{material: as4, thickness: 0.005, angle: 0}]\n"
              "      right: [{material: as4, thickness: 0.005, angle: 0}]\n"
              "    webs:\n"
              "      - {x2: 0.1, plies: [{material: as4, thickness: 0.005, angle: 1}]}\n");
  const std::string spec = "sections.cus15.walls.top.*.angle,-sections.cus15.walls.bottom.*.angle";
  const std::string e = input::with_parameter(doc, "case.yaml", spec, 15);
  EXPECT_EQ(input::parameter_value(e, "case.yaml", "sections.cus15.walls.top.0.angle"), 15);
  EXPECT_EQ(input::parameter_value(e, "case.yaml", "sections.cus15.walls.top.1.angle"), 15);
  EXPECT_EQ(input::parameter_value(e, "case.yaml", "sections.cus15.walls.bottom.0.angle"), -15);
  EXPECT_EQ(input::parameter_value(e, "case.yaml", "sections.cus15.walls.bottom.1.angle"), -15);
  EXPECT_EQ(input::parameter_value(e, "case.yaml", "sections.cus15.webs.0.plies.0.angle"), 1);  // not named
  EXPECT_EQ(input::parameter_value(e, "case.yaml", spec), 15);
  EXPECT_EQ(input::parameter_value(e, "case.yaml", "-" + spec), -15);
  // only the numbers changed: the same lines, the other keys as written
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), std::count(doc.begin(), doc.end(), '\n'));
  EXPECT_NE(e.find("thickness: 0.005, angle: -15}]"), std::string::npos) << e;
  // a `*` that reaches something that is not a number names the item
  const InputError bad = input_error([&] { input::parameter_value(doc, "case.yaml", "sections.cus15.walls.top.*.repeat"); });
  EXPECT_NE(bad.message().find("`sections.cus15.walls.top.0` has no key `repeat`"), std::string::npos) << bad.what();
  // a number named by two terms is refused when the parameter is first read, before any edit
  const std::string overlapping = "sections.cus15.walls.top.0.angle,sections.cus15.walls.top.*.angle";
  for (const InputError& twice :
       {input_error([&] { input::parameter_value(doc, "case.yaml", overlapping); }),
        input_error([&] { input::with_parameter(doc, "case.yaml", overlapping, 1); })}) {
    EXPECT_EQ(twice.where().line, 11);
    EXPECT_NE(twice.message().find("the terms `sections.cus15.walls.top.0.angle` and `sections.cus15.walls.top.*.angle` "
                                   "of the parameter name the same number"),
              std::string::npos)
        << twice.what();
  }
  const InputError empty = input_error([&] { input::parameter_value(doc, "case.yaml", "sections.cus15.walls.top.0.angle,"); });
  EXPECT_NE(empty.message().find("empty term"), std::string::npos) << empty.what();
}
