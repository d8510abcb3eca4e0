// The rotor and blade of a case file: each form of station, the defaults, the conversion into the
// structural model's input, and the resolved case printed by `rota check`.
#include <gtest/gtest.h>

#include "rota/beam/beam_section.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/resolved_case.hpp"

namespace {

using namespace rota;

const char* kHeader = R"(rota: 1
units: SI
materials:
  alu: {E: 7.0e10, nu: 0.33, rho: 2700}
sections:
  bar: {type: rectangle, width: 0.1, height: 0.02, material: alu, mesh: {divisions: 4}}
)";

input::Case parse(const std::string& rest, bool with_sections = true) {
  return input::parse_case((with_sections ? std::string(kHeader) : std::string("rota: 1\nunits: SI\n")) + rest,
                        "blade.yaml");
}

input::BladeSpec blade_of(const input::Case& c) {
  auto b = input::read_blade(c);
  if (!b) throw std::runtime_error("no blade");
  return *b;
}

const char* kUniform = R"(rotor: {radius: 4.91, rpm: 425, root_offset: 0.25}
blade:
  uniform: {flap_per_rev: 1.125, lag_per_rev: 0.732, torsion_per_rev: 3.17, mass_per_length: 6.46}
)";

TEST(BladeCase, NoBladeIsNotAnError) {
  const input::Case c = parse("");
  EXPECT_FALSE(c.has_blade());
  EXPECT_FALSE(input::read_blade(c).has_value());
  EXPECT_THROW(input::structural_case(c), InputError);
  const input::Json j = input::resolved_case_json(c);
  EXPECT_FALSE(j.contains("blade"));
  EXPECT_FALSE(j.contains("rotor"));
}

TEST(BladeCase, UniformFormAndEveryDefault) {
  const input::Case c = parse(kUniform, false);  // no materials, no sections: a blade alone is a case
  EXPECT_TRUE(c.sections.empty());
  ASSERT_TRUE(c.has_blade());
  const input::BladeSpec b = blade_of(c);
  EXPECT_EQ(b.rotor.blades, 4);
  EXPECT_DOUBLE_EQ(b.rotor.radius, 4.91);
  EXPECT_DOUBLE_EQ(b.rotor.rpm, 425);
  EXPECT_DOUBLE_EQ(b.rotor.root_offset, 0.25);
  EXPECT_DOUBLE_EQ(b.rotor.precone_deg, 0);
  EXPECT_DOUBLE_EQ(b.rotor.collective_deg, 0);
  EXPECT_EQ(b.blade.elements, 10);
  ASSERT_EQ(b.blade.pretwist.size(), 2u);  // zero pretwist from root to tip
  EXPECT_DOUBLE_EQ(b.blade.pretwist[0].x(), 0.25);
  EXPECT_DOUBLE_EQ(b.blade.pretwist[1].x(), 4.91);
  EXPECT_DOUBLE_EQ(b.blade.pretwist[0].y(), 0.0);
  EXPECT_DOUBLE_EQ(b.blade.pretwist[1].y(), 0.0);
  EXPECT_DOUBLE_EQ(b.blade.tip.length, 0.0);
  EXPECT_EQ(b.blade.tip.elements, 1);
  EXPECT_TRUE(b.blade.root.hingeless());
  EXPECT_TRUE(b.blade.options.exact_root_shear);
  EXPECT_TRUE(b.blade.options.restrained_root_warping);
  EXPECT_TRUE(b.blade.options.continuous_tip_warping);
  EXPECT_TRUE(b.stations.empty());
  ASSERT_TRUE(b.uniform.has_value());
  EXPECT_DOUBLE_EQ(b.uniform->flap_per_rev, 1.125);
  EXPECT_DOUBLE_EQ(b.uniform->lag_per_rev, 0.732);
  EXPECT_DOUBLE_EQ(b.uniform->torsion_per_rev, 3.17);
  EXPECT_DOUBLE_EQ(b.uniform->mass_per_length, 6.46);
  EXPECT_DOUBLE_EQ(b.uniform->radius_of_gyration, input::kDefaultRadiusOfGyration * 4.91);
  EXPECT_DOUBLE_EQ(b.uniform->axial_to_flap, 0.0);
  EXPECT_EQ(b.loads.tip_force, Eigen::Vector3d::Zero());
  EXPECT_EQ(b.loads.tip_moment, Eigen::Vector3d::Zero());
  EXPECT_EQ(b.loads.distributed_force, Eigen::Vector3d::Zero());
  EXPECT_EQ(b.modes.count, 10);
  EXPECT_TRUE(b.modes.gyroscopic);

  const input::Json j = input::resolved_case_json(c);
  EXPECT_EQ(j["rotor"]["blades"], 4);
  EXPECT_EQ(j["blade"]["root"], "hingeless");
  EXPECT_DOUBLE_EQ(j["blade"]["uniform"]["radius_of_gyration"].get<double>(), 0.025 * 4.91);
  EXPECT_EQ(j["blade"]["options"]["tip_warping"], "continuous");
  EXPECT_EQ(j["loads"]["tip"]["force"].size(), 3u);
  EXPECT_EQ(j["modes"]["count"], 10);
  EXPECT_FALSE(j["blade"].contains("stations"));
}

TEST(BladeCase, PropertiesStationBecomesFromEngineering) {
  const input::Case c = parse(R"(rotor: {radius: 5, rpm: 300, root_offset: 0.5}
blade:
  stations:
    - r: 0.5
      properties: {EA: 1.0e8, GJ: 2.0e4, EI_flap: 3.0e4, EI_lag: 4.0e5, mass: 10, k_m1: 0.01, k_m2: 0.05,
                   GA_lag: 1.0e7, mass_centre: [0.02, 0.001], tension_centre: [-0.01, 0], warping_stiffness: 5}
    - {r: 5, properties: {EA: 1.0e8, GJ: 2.0e4, EI_flap: 3.0e4, EI_lag: 4.0e5, mass: 10, k_m1: 0.01, k_m2: 0.05}}
)");
  const input::BladeSpec b = blade_of(c);
  ASSERT_EQ(b.stations.size(), 2u);
  const input::StationSpec& s = b.stations[0];
  EXPECT_EQ(s.form, input::StationSpec::Form::properties);
  EXPECT_EQ(s.where.line, 10);
  EXPECT_DOUBLE_EQ(s.properties.GA_lag, 1.0e7);
  EXPECT_DOUBLE_EQ(s.properties.GA_flap, 0.0);  // default: shear rigid
  EXPECT_DOUBLE_EQ(s.properties.mass_centre.x(), 0.02);
  EXPECT_DOUBLE_EQ(s.properties.tension_centre.x(), -0.01);
  EXPECT_DOUBLE_EQ(s.properties.warping_stiffness, 5);
  EXPECT_EQ(b.stations[1].properties.mass_centre, Eigen::Vector2d::Zero());

  const beam::StructuralCase sc = input::structural_case(c);
  ASSERT_EQ(sc.blade.stations.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.blade.stations[1].r, 5.0);
  const beam::BeamSection expected = beam::from_engineering(s.properties);
  EXPECT_TRUE(sc.blade.stations[0].section.stiffness.isApprox(expected.stiffness));
  EXPECT_DOUBLE_EQ(sc.blade.stations[0].section.mass, 10);
  EXPECT_DOUBLE_EQ(sc.rotor.radius, 5);
  EXPECT_DOUBLE_EQ(sc.rotor.rpm, 300);

  const input::Json j = input::resolved_case_json(c);
  EXPECT_DOUBLE_EQ(j["blade"]["stations"][1]["properties"]["GA_flap"].get<double>(), 0.0);
  EXPECT_EQ(j["blade"]["stations"][1]["properties"]["mass_centre"], input::Json::array({0.0, 0.0}));
}

TEST(BladeCase, MatrixStationIsSymmetrizedAndConverted) {
  const input::Case c = parse(R"(rotor: {radius: 5, rpm: 300}
blade:
  stations:
    - r: 0
      stiffness: [[1.0e8, 0, 0, 0, 0, 0], [0, 1.0e7, 0, 0, 0, 0], [0, 0, 1.0e7, 0, 0, 0],
                  [0, 0, 0, 2.0e4, 0, 100.0001], [0, 0, 0, 0, 3.0e4, 0], [0, 0, 0, 100, 0, 4.0e5]]
      mass_matrix: [[10, 0, 0, 0, 0, -0.2], [0, 10, 0, 0, 0, 0], [0, 0, 10, 0, 0, 0],
                    [0, 0, 0, 0.026, 0, 0], [0, 0, 0, 0, 0.001, 0], [-0.2, 0, 0, 0, 0, 0.025]]
)");
  const input::BladeSpec b = blade_of(c);
  ASSERT_EQ(b.stations.size(), 1u);
  const input::StationSpec& s = b.stations[0];
  EXPECT_EQ(s.form, input::StationSpec::Form::matrices);
  EXPECT_DOUBLE_EQ(s.stiffness(3, 5), s.stiffness(5, 3));  // symmetric within rounding: symmetrized
  EXPECT_NEAR(s.stiffness(3, 5), 100.00005, 1e-9);
  const beam::StructuralCase sc = input::structural_case(c);
  const beam::BeamSection& bs = sc.blade.stations[0].section;
  EXPECT_DOUBLE_EQ(bs.mass, 10);
  EXPECT_NEAR(bs.mass_offset.x(), 0.02, 1e-12);  // M(0,5) = -m eta_m
  EXPECT_DOUBLE_EQ(bs.stiffness(0, 0), 1.0e8);
}

TEST(BladeCase, SectionStationsAnalyseEachSectionOnce) {
  const input::Case c = parse(R"(rotor: {radius: 2, rpm: 300, root_offset: 0.2}
blade:
  elements: 4
  stations:
    - {r: 0.2, section: bar}
    - {r: 2.0, section: bar}
)");
  const input::BladeSpec b = blade_of(c);
  EXPECT_EQ(b.stations[0].form, input::StationSpec::Form::section);
  EXPECT_EQ(b.stations[0].section, "bar");
  const beam::StructuralCase sc = input::structural_case(c);
  ASSERT_EQ(sc.blade.stations.size(), 2u);
  EXPECT_EQ(sc.blade.stations[0].label, "bar");
  // EA of the solid rectangle is E A, whatever the reference point.
  EXPECT_NEAR(sc.blade.stations[0].section.stiffness(0, 0), 7.0e10 * 0.002, 7.0e10 * 0.002 * 1e-9);
  EXPECT_NEAR(sc.blade.stations[0].section.mass, 2700 * 0.002, 1e-9);
  EXPECT_TRUE(sc.blade.stations[0].section.stiffness.isApprox(sc.blade.stations[1].section.stiffness));
}

TEST(BladeCase, PretwistTipRootLoadsModes) {
  const input::Case c = parse(R"(rotor: {blades: 3, radius: 5, rpm: 300, root_offset: 0.5, precone_deg: 2.5, collective_deg: 8}
blade:
  elements: 12
  pretwist_deg: [[0.5, 0], [3, -4], [5, -9]]
  stations:
    - {r: 0.4999999999, section: bar}
  tip: {length: 0.3, sweep_deg: 20, anhedral_deg: -5, elements: 3}
  root: {flap_hinge: {offset: 0.5, spring: 1000, damper: 2}, lag_hinge: {spring: 50}}
  options: {root_shear: simple, root_warping: free, tip_warping: free}
loads: {tip: {force: [1, 2, 3], moment: [4, 5, 6]}, distributed: {force: [0, 0, -9.81]}}
modes: {count: 6, gyroscopic: false}
)");
  const input::BladeSpec b = blade_of(c);
  EXPECT_EQ(b.rotor.blades, 3);
  EXPECT_DOUBLE_EQ(b.rotor.precone_deg, 2.5);
  EXPECT_DOUBLE_EQ(b.rotor.collective_deg, 8);
  EXPECT_DOUBLE_EQ(b.stations[0].r, 0.5);  // within the tolerance: moved onto the root
  ASSERT_EQ(b.blade.pretwist.size(), 3u);
  EXPECT_DOUBLE_EQ(b.blade.pretwist[2].x(), 5.0);  // r is unrolled: up to radius, tip included
  EXPECT_DOUBLE_EQ(b.blade.pretwist[1].y(), -4);
  EXPECT_DOUBLE_EQ(b.blade.tip.length, 0.3);
  EXPECT_DOUBLE_EQ(b.blade.tip.sweep_deg, 20);
  EXPECT_DOUBLE_EQ(b.blade.tip.anhedral_deg, -5);
  EXPECT_EQ(b.blade.tip.elements, 3);
  ASSERT_TRUE(b.blade.root.flap_hinge && b.blade.root.lag_hinge);
  EXPECT_DOUBLE_EQ(b.blade.root.flap_hinge->spring, 1000);
  EXPECT_DOUBLE_EQ(b.blade.root.flap_hinge->damper, 2);
  EXPECT_DOUBLE_EQ(b.blade.root.lag_hinge->spring, 50);
  EXPECT_DOUBLE_EQ(b.blade.root.lag_hinge->damper, 0);
  EXPECT_FALSE(b.blade.options.exact_root_shear);
  EXPECT_FALSE(b.blade.options.restrained_root_warping);
  EXPECT_FALSE(b.blade.options.continuous_tip_warping);
  EXPECT_EQ(b.loads.tip_force, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(b.loads.tip_moment, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(b.loads.distributed_force, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(b.modes.count, 6);
  EXPECT_FALSE(b.modes.gyroscopic);

  const input::Json j = input::resolved_case_json(c);
  EXPECT_DOUBLE_EQ(j["blade"]["root"]["lag_hinge"]["offset"].get<double>(), 0.5);
  EXPECT_EQ(j["blade"]["pretwist_deg"].size(), 3u);
  EXPECT_EQ(j["blade"]["options"]["root_shear"], "simple");

  // The linear form.
  const input::Case lin = parse(R"(rotor: {radius: 5, rpm: 300, root_offset: 0.5}
blade:
  pretwist_deg: {tip: -8}
  stations: [{r: 1, section: bar}]
  root: {flap_hinge: {}}
)");
  const input::BladeSpec bl = blade_of(lin);
  ASSERT_EQ(bl.blade.pretwist.size(), 2u);
  EXPECT_EQ(bl.blade.pretwist[0], Eigen::Vector2d(0.5, 0));
  EXPECT_EQ(bl.blade.pretwist[1], Eigen::Vector2d(5, -8));
  ASSERT_TRUE(bl.blade.root.flap_hinge.has_value());
  EXPECT_FALSE(bl.blade.root.lag_hinge.has_value());
  EXPECT_DOUBLE_EQ(bl.blade.root.flap_hinge->spring, 0);
}

TEST(BladeCase, ErrorsAreLocated) {
  try {
    parse(R"(rotor: {radius: 5, rpm: 300, root_offset: 0.5}
blade:
  stations:
    - {r: 1, section: beam}
)");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "blade.yaml");
    EXPECT_EQ(e.where().line, 10);
    EXPECT_EQ(e.where().column, 23);
    EXPECT_NE(std::string(e.what()).find("blade.stations[1].section: undefined section `beam`; sections of this case: bar"),
              std::string::npos) << e.what();
  }
}

TEST(BladeCase, ExampleCasesResolve) {
  for (const char* name : {"uniform_blade_soft_inplane.yaml", "uniform_blade_stiff_inplane.yaml",
                           "epps_chandra_sweep0.yaml", "epps_chandra_sweep45.yaml"}) {
    SCOPED_TRACE(name);
    const input::Case c = input::load_case(std::string(ROTA_EXAMPLES) + "/" + name);
    const input::BladeSpec b = blade_of(c);
    if (std::string(name).find("epps") == 0) {
      EXPECT_EQ(c.units, "US");
      EXPECT_DOUBLE_EQ(b.rotor.root_offset, 2.5);
      EXPECT_DOUBLE_EQ(b.rotor.radius, 40.0);
      EXPECT_DOUBLE_EQ(b.rotor.radius - b.rotor.root_offset - b.blade.tip.length, 31.5);  // straight part
      EXPECT_DOUBLE_EQ(b.blade.tip.length, 6.0);
      EXPECT_EQ(b.blade.elements + b.blade.tip.elements, 24);
      EXPECT_EQ(b.stations.at(0).section, "strip");
    } else {
      EXPECT_DOUBLE_EQ(b.rotor.radius, 4.91);
      EXPECT_DOUBLE_EQ(b.rotor.rpm, 425);
      ASSERT_TRUE(b.uniform.has_value());
    }
  }
}

}  // namespace
