// The free-vibration trends of the composite blades against the report's stated trends (NASA CR-4665,
// Chapter IX, cases H1 and H2): the single-cell and two-cell blades of
// examples/composite_blade_{single_cell,two_cell}.yaml, built as apps/rota_study builds them
// (study::run_parametric_study, study/composite_study.hpp), with the ply angles of one wall family varied (layup convention:
// study::with_wall_angles, docs/studies.md).
//
// Numbers of the model (rota_study, examples/studies/*.csv), ranges over Lambda = -90..90 deg:
//                       1F over Lh / Lv      1T over Lh / Lv     1L over Lh / Lv   (per rev)
//   single-cell         0.0415 / 0.0041      1.759 / 0.325       0.111 / 0.128
//   two-cell            0.0407 / 0.0052      1.743 / 0.257       0.116 / 0.156
// The section meshes are the case files' (8-node quadrilaterals, one element per 1 mm ply group):
// coarse, but the frequencies are within 0.2 % of a mesh 9 times finer (checked for the
// single-cell blade at Lambda_h = 30 deg, where the couplings are strongest). The ply angles
// are sampled at 0, 15, 30, 45, 60, 90 deg only (the frequencies are even in Lambda for the
// single-cell box, checked below; the extremes of the full tables fall on these values), to keep
// the test near 5 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/study/composite_study.hpp"

using namespace rota;

namespace {

struct Blade {
  input::Case file;
  section::SectionSpec spec;
  study::BladeLayout layout;
  beam::BeamSection baseline;
};

Blade load(const std::string& name) {
  Blade b{input::load_case(std::string(ROTA_EXAMPLES) + "/" + name), {}, {}, {}};
  b.spec = b.file.sections.at(0);
  b.layout = study::blade_layout(input::structural_case(b.file));
  b.baseline = study::analyse_section(b.spec, b.file.materials);
  return b;
}

section::SectionSpec with_angles(const Blade& b, double lambda_h, double lambda_v) {
  section::SectionSpec s = b.spec;
  s.geometry = study::with_wall_angles(std::get<section::BoxSpec>(b.spec.geometry), lambda_h, lambda_v);
  return s;
}

study::ParametricStudy ply_study(const Blade& b, bool horizontal, const std::vector<double>& angles) {
  return study::run_parametric_study(horizontal ? "lambda_h_deg" : "lambda_v_deg", angles, [&](double a) {
    const section::SectionSpec s = horizontal ? with_angles(b, a, 0.0) : with_angles(b, 0.0, a);
    return study::uniform_blade_case(b.layout, study::analyse_section(s, b.file.materials));
  });
}

study::ParametricStudy tip_study(const Blade& b, bool sweep, const std::vector<double>& angles) {
  return study::run_parametric_study(sweep ? "sweep_deg" : "anhedral_deg", angles, [&](double a) {
    study::BladeLayout l = b.layout;
    (sweep ? l.tip.sweep_deg : l.tip.anhedral_deg) = a;
    return study::uniform_blade_case(l, b.baseline);
  });
}

const study::StudyBranch& branch(const study::ParametricStudy& s, const std::string& label) {
  const study::StudyBranch* b = s.branch(label);
  if (!b) throw std::runtime_error("no branch " + label + " in " + s.parameter);
  return *b;
}

// Everything the tests look at, computed once per blade.
struct Results {
  Blade blade;
  study::ParametricStudy h, v, sweep, anhedral;
};

const Results& results(const std::string& name) {
  static std::map<std::string, Results> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Results r{load(name), {}, {}, {}, {}};
    const std::vector<double> plies = {0, 15, 30, 45, 60, 90};
    r.h = ply_study(r.blade, true, plies);
    r.v = ply_study(r.blade, false, plies);
    r.sweep = tip_study(r.blade, true, {0, 10, 20, 30, 40});
    r.anhedral = tip_study(r.blade, false, {-20, -10, 0, 10, 20});
    it = cache.emplace(name, std::move(r)).first;
  }
  return it->second;
}

const char* kBlades[] = {"composite_blade_single_cell.yaml", "composite_blade_two_cell.yaml"};

}  // namespace

// The baseline (zero ply angle) blades are soft-in-plane hingeless blades with the frequency
// placement of the literature baseline (omega_F ~ 1.12, omega_L ~ 0.73, omega_T ~ 3-5 /rev). Hand bounds
// for 1F (single cell): EI = 2.65e4 N m^2, m = 6.34 kg/m, L = 4.714 m give the non-rotating
// cantilever 3.516 sqrt(EI / m L^4) = 10.2 rad/s = 0.23/rev. Southwell's lower bound adds the
// rotating string's fundamental (EI = 0), between 1 and 1.03/rev (the rigid mode's Rayleigh
// quotient with the offset, sqrt(1 + 1.5 e / L)): sqrt(0.23^2 + 1.0^2...1.03^2) = 1.03-1.06.
// Rayleigh's quotient with the cantilever shape (centrifugal coefficient 1.193 + 1.571 e / L =
// 1.259) bounds it from above: sqrt(0.23^2 + 1.259) = 1.145. The model gives 1.100.
TEST(CompositeBlades, BaselineFrequenciesAreThoseOfASoftInPlaneHinglessBlade) {
  for (const char* name : kBlades) {
    const auto& s = results(name).h;  // reference value Lambda_h = 0: the baseline
    const int k = s.reference_index;
    ASSERT_EQ(s.values[k], 0.0);
    EXPECT_NEAR(branch(s, "1L").per_rev[k], 0.745, 0.05) << name;
    EXPECT_NEAR(branch(s, "1F").per_rev[k], 1.10, 0.02) << name;
    EXPECT_NEAR(branch(s, "2F").per_rev[k], 2.96, 0.1) << name;
    EXPECT_NEAR(branch(s, "1T").per_rev[k], 4.2, 0.4) << name;
    EXPECT_GT(s.min_mac(), 0.8) << name;
  }
}

// The layup convention: fibres of opposite walls parallel in space. The horizontal walls then
// couple flap bending with torsion and not lag; the vertical walls lag bending with torsion.
TEST(CompositeBlades, HorizontalWallsCoupleFlapTorsionVerticalWallsLagTorsion) {
  for (const char* name : kBlades) {
    const Blade& b = results(name).blade;
    const beam::BeamSection h = study::analyse_section(with_angles(b, 30, 0), b.file.materials);
    const beam::BeamSection v = study::analyse_section(with_angles(b, 0, 30), b.file.materials);
    auto coupling = [](const beam::BeamSection& s, int i) {  // i = 4: flap, 5: lag
      return s.stiffness(3, i) / std::sqrt(s.stiffness(3, 3) * s.stiffness(i, i));
    };
    EXPECT_GT(std::abs(coupling(h, 4)), 0.3) << name;   // about 0.53
    EXPECT_LT(std::abs(coupling(h, 5)), 0.02) << name;
    EXPECT_GT(std::abs(coupling(v, 5)), 0.08) << name;  // about 0.12
    EXPECT_LT(std::abs(coupling(v, 4)), 0.02) << name;
    EXPECT_LT(std::abs(coupling(b.baseline, 4)) + std::abs(coupling(b.baseline, 5)), 1e-6) << name;
  }
}

// The single-cell box is symmetric about x2 = 0: reversing a wall family's angle mirrors the
// section, so the frequencies of the untwisted blade are even in Lambda.
TEST(CompositeBlades, SingleCellFrequenciesAreEvenInThePlyAngle) {
  const Results& r = results(kBlades[0]);
  for (bool horizontal : {true, false}) {
    const auto s = ply_study(r.blade, horizontal, {-30, 30});
    for (const auto& b : s.branches)
      EXPECT_NEAR(b.per_rev[0], b.per_rev[1], 1e-6 * b.per_rev[1]) << b.label << (horizontal ? " h" : " v");
  }
}

// the report's stated trends: "horizontal-wall ply angles change the flap and torsion frequencies much more
// than vertical-wall ply angles do" (the report's axis spans: torsion about 0.8/rev against
// 0.1/rev, two-cell blade, Figs. 9.24-9.28). Criterion: the range of 1F and of 1T over Lambda_h is
// at least 3 times their range over Lambda_v. Justification: the horizontal walls carry nearly
// all the flap stiffness (w h^2 against h^3 / 3 per unit thickness) and, being the long sides of
// the flat box, most of the torsional compliance (Bredt: sum of l / (G t)), and they alone couple
// flap with torsion; the model gives about 10 times for 1F and 5.4 to 6.8 times for 1T, so 3 leaves
// margin while still failing if the two families acted alike.
TEST(CompositeBlades, HorizontalWallsMoveFlapAndTorsionMuchMoreThanVerticalWalls) {
  for (const char* name : kBlades) {
    const Results& r = results(name);
    for (const char* mode : {"1F", "1T"}) {
      const double h = branch(r.h, mode).range(), v = branch(r.v, mode).range();
      EXPECT_GT(h, 3.0 * v) << name << " " << mode << ": range over Lambda_h " << h << ", over Lambda_v " << v;
    }
    // 1T is raised by the horizontal walls' ply angle (shear stiffness of the walls) by over 1/rev.
    EXPECT_GT(branch(r.h, "1T").range(), 1.0) << name;
  }
}

// The lag frequencies are moved more by the vertical walls' ply angle. This is not in the report:
// it holds because, in these spars, the vertical walls (8 mm, at the box's front and rear) carry
// the larger share of the lag bending stiffness; checked here too (EI_lag lost when the family's
// fibres turn to 90 deg). A flat box whose horizontal walls carry most of EI_lag reverses it (a
// 0.10 x 0.032 m two-cell box with 5 mm horizontal and 6 mm vertical walls: 1L range 0.135/rev
// over Lambda_h, 0.125 over Lambda_v).
TEST(CompositeBlades, VerticalWallsMoveTheLagFrequenciesMore) {
  for (const char* name : kBlades) {
    const Results& r = results(name);
    const Blade& b = r.blade;
    const double EI = b.baseline.stiffness(5, 5);
    const double lost_h = 1 - study::analyse_section(with_angles(b, 90, 0), b.file.materials).stiffness(5, 5) / EI;
    const double lost_v = 1 - study::analyse_section(with_angles(b, 0, 90), b.file.materials).stiffness(5, 5) / EI;
    EXPECT_GT(lost_v, lost_h) << name;
    for (const char* mode : {"1L", "2L"}) {
      const double h = branch(r.h, mode).range(), v = branch(r.v, mode).range();
      EXPECT_GT(v, 1.1 * h) << name << " " << mode << ": range over Lambda_v " << v << ", over Lambda_h " << h;
    }
  }
}

// A tip of zero sweep and zero anhedral is the straight blade: the same blade meshed without a
// tip (12 straight elements at the same nodes: the tip is as long as a straight element).
TEST(CompositeBlades, ZeroSweepAndAnhedralIsTheStraightBlade) {
  for (const char* name : kBlades) {
    const Results& r = results(name);
    study::BladeLayout straight = r.blade.layout;
    ASSERT_NEAR(straight.tip.length, (straight.rotor.radius - straight.rotor.root_offset) / (straight.elements + 1),
                1e-9);
    straight.elements += straight.tip.elements;
    straight.tip = {};
    const auto s = study::run_parametric_study("none", {0.0}, [&](double) {
      return study::uniform_blade_case(straight, r.blade.baseline);
    });
    const auto& swept = r.sweep;
    ASSERT_EQ(swept.values[swept.reference_index], 0.0);
    for (std::size_t i = 0; i < s.branches.size(); ++i) {
      EXPECT_EQ(s.branches[i].label, swept.branches[i].label) << name;
      EXPECT_NEAR(s.branches[i].per_rev[0], swept.branches[i].per_rev[swept.reference_index],
                  1e-8 * s.branches[i].per_rev[0])
          << name << " " << s.branches[i].label;
    }
  }
}

// Tip sweep (aft, 0 to 40 deg, tip 8 % R) couples the tip's flap with the blade's torsion: 1T
// falls steeply (by about a quarter at 40 deg: the swept tip adds pitch inertia that the
// centrifugal field does not restore) toward 2F, which falls too, while 3F rises; 1L and 1F hardly
// move. These signs, monotonic over 0..40 deg, are what the test holds (the report's stated trends: sweep
// couples flap and torsion and brings 1T toward a flap mode; the report's coalescence needs its
// aerodynamic loads).
TEST(CompositeBlades, TipSweepLowersTorsionAndSecondFlapRaisesThirdFlap) {
  for (const char* name : kBlades) {
    const auto& s = results(name).sweep;
    auto monotonic = [&](const std::string& mode, int sign) {
      const auto& f = branch(s, mode).per_rev;
      for (std::size_t k = 1; k < f.size(); ++k) EXPECT_GT(sign * (f[k] - f[k - 1]), 0.0) << name << " " << mode << " k=" << k;
    };
    monotonic("1T", -1);
    monotonic("2F", -1);
    monotonic("3F", +1);
    const std::size_t last = s.values.size() - 1;  // 40 deg
    EXPECT_LT(branch(s, "1T").per_rev[last], 0.85 * branch(s, "1T").per_rev[0]) << name;
    EXPECT_LT(branch(s, "2F").per_rev[last], 0.92 * branch(s, "2F").per_rev[0]) << name;
    EXPECT_GT(branch(s, "3F").per_rev[last], 1.05 * branch(s, "3F").per_rev[0]) << name;
    for (const char* mode : {"1L", "1F"})
      EXPECT_NEAR(branch(s, mode).per_rev[last], branch(s, mode).per_rev[0], 0.005 * branch(s, mode).per_rev[0])
          << name << " " << mode;
    EXPECT_GT(s.min_mac(), 0.8) << name;
  }
}

// Tip anhedral (-20 to 20 deg) couples the tip's lag with the blade's torsion. In vacuo the
// frequencies are even in the anhedral; 1L, 1F and 2F hardly move, and the close pair 2L-1T
// (4.15 and 4.38/rev single-cell, 4.07 and 4.47 two-cell) is pushed apart: its lower member falls
// by 12-13 % at 20 deg (held: more than 8 %).
TEST(CompositeBlades, TipAnhedralSplitsTheLagTorsionPair) {
  for (const char* name : kBlades) {
    const auto& s = results(name).anhedral;
    const int k0 = s.reference_index, up = int(s.values.size()) - 1, down = 0;  // 0, +20, -20 deg
    for (const auto& b : s.branches) EXPECT_NEAR(b.per_rev[up], b.per_rev[down], 1e-5 * b.per_rev[k0]) << name << " " << b.label;
    for (const char* mode : {"1L", "1F", "2F"})
      EXPECT_NEAR(branch(s, mode).per_rev[up], branch(s, mode).per_rev[k0], 0.005 * branch(s, mode).per_rev[k0])
          << name << " " << mode;
    const auto& l2 = branch(s, "2L").per_rev;
    const auto& t1 = branch(s, "1T").per_rev;
    const double low0 = std::min(l2[k0], t1[k0]), low20 = std::min(l2[up], t1[up]);
    const double high0 = std::max(l2[k0], t1[k0]), high20 = std::max(l2[up], t1[up]);
    EXPECT_LT(low20, 0.92 * low0) << name;
    EXPECT_GT(high20 - low20, high0 - low0 + 0.3) << name;
  }
}
