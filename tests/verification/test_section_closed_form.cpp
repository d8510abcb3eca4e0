// Verification of the section solver against closed-form limits (tests/data/closed_form.md):
// exact Saint-Venant results for homogeneous isotropic sections, the thin-wall formulas they
// converge to as t/size -> 0 (Bredt-Batho torsion), shear coefficients, and shear centres.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"

using namespace rota;
using namespace rota::section;

namespace {
const double E = 70e9, nu = 0.3, G = E / (2 * (1 + nu));
const Material kAl = Material::isotropic("al", E, nu, 2700.0);

Layup one_ply(double t) { return {Ply{"al", t, 0.0, {}}}; }

SectionResult box(double b, double h, double t, int order = 2) {
  SectionSpec spec;
  spec.name = "box";
  BoxSpec g;
  g.width = b;
  g.height = h;
  g.top = g.bottom = g.left = g.right = one_ply(t);
  spec.geometry = g;
  spec.mesh.order = order;
  return analyze_section(build_section_mesh(spec, {{"al", kAl}}));
}

SectionResult tube(double ro, const Layup& plies, const Material& m = kAl) {
  SectionSpec spec;
  spec.name = "tube";
  TubeSpec g;
  g.outer_radius = ro;
  g.plies = plies;
  spec.geometry = g;
  return analyze_section(build_section_mesh(spec, {{"al", m}}));
}

SectionResult open_contour(std::vector<ContourSegment> segments) {
  SectionSpec spec;
  spec.name = "open";
  ContourSpec g;
  g.closed = false;
  g.segments = std::move(segments);
  spec.geometry = g;
  return analyze_section(build_section_mesh(spec, {{"al", kAl}}));
}

ContourSegment line(Eigen::Vector2d a, Eigen::Vector2d b, double t) {
  ContourSegment s;
  s.kind = ContourSegment::Kind::line;
  s.from = a;
  s.to = b;
  s.plies = one_ply(t);
  return s;
}
}  // namespace

TEST(ClosedFormBox, ExtensionAndBendingAreExactForAnyWallThickness) {
  // Homogeneous isotropic section: Saint-Venant gives EA and EI exactly. The in-plane Poisson
  // contraction is quadratic; 8-node elements carry it exactly on rectangles but not on the
  // trapezoids of the mitred corners, which leaves about 1e-6: held to 1e-5.
  const double b = 1.0, h = 0.6;
  for (double t : {0.1, 0.02}) {
    const SectionResult r = box(b, h, t);
    const double bi = b - 2 * t, hi = h - 2 * t;
    EXPECT_LT(test::rel_err(r.stiffness(0, 0), E * (b * h - bi * hi)), 1e-9);
    EXPECT_LT(test::rel_err(r.stiffness(4, 4), E * (b * h * h * h - bi * hi * hi * hi) / 12), 1e-5);
    EXPECT_LT(test::rel_err(r.stiffness(5, 5), E * (h * b * b * b - hi * bi * bi * bi) / 12), 1e-5);
    EXPECT_LT(test::rel_err(r.mass_per_length, 2700.0 * (b * h - bi * hi)), 1e-12);
  }
}

TEST(ClosedFormBox, TorsionConvergesToBredtBathoAsTheWallThins) {
  // Bredt-Batho: GJ = 4 A_e^2 G t / perimeter, on the wall mid-line. The difference is the
  // thin-wall approximation itself, O(t/size); it must shrink in proportion as t halves.
  const double b = 1.0, h = 0.6;
  double previous = 1.0;
  for (double t : {0.04, 0.02, 0.01}) {
    const double bm = b - t, hm = h - t;
    const double bredt = 4 * std::pow(bm * hm, 2) * G * t / (2 * (bm + hm));
    const double err = test::rel_err(box(b, h, t).stiffness(3, 3), bredt);
    EXPECT_LT(err, 0.6 * previous) << "t = " << t;
    previous = err;
  }
  EXPECT_LT(previous, 0.01);
}

TEST(ClosedFormTube, ExactStiffnessOfAThickTubeAndThinWallLimit) {
  // Circular tube: no warping, EA, EI and GJ exact for any thickness (8-node elements on the
  // arcs: geometry to about 1e-7).
  const double ro = 1.0;
  double previous_err = 1.0;
  for (double t : {0.2, 0.1, 0.05}) {
    const double ri = ro - t, rm = ro - t / 2;
    const SectionResult r = tube(ro, one_ply(t));
    const double I = M_PI * (std::pow(ro, 4) - std::pow(ri, 4)) / 4;
    EXPECT_LT(test::rel_err(r.stiffness(0, 0), E * M_PI * (ro * ro - ri * ri)), 1e-5);
    EXPECT_LT(test::rel_err(r.stiffness(4, 4), E * I), 1e-5);
    EXPECT_LT(test::rel_err(r.stiffness(5, 5), E * I), 1e-5);
    EXPECT_LT(test::rel_err(r.stiffness(3, 3), 2 * G * I), 1e-5);
    // Thin-wall (Bredt-Batho) GJ = 2 pi rm^3 t G differs by (t / 2 rm)^2: second order.
    const double err = test::rel_err(r.stiffness(3, 3), 2 * M_PI * std::pow(rm, 3) * t * G);
    EXPECT_NEAR(err, std::pow(t / (2 * rm), 2), 1e-5);
    EXPECT_LT(err, 0.3 * previous_err);
    previous_err = err;
    EXPECT_LT(r.shear_center.norm(), 1e-9);
  }
}

TEST(ClosedFormSolid, CircleTorsionAndShearCoefficient) {
  // A solid circle, meshed as a tube with a pin hole (r_i = 1e-3 r, graded plies toward the
  // centre): GJ = G pi r^4 / 2. With nu = 0 the energy shear coefficient is exactly 6/7.
  const double r = 1.0;
  Layup plies;
  double depth = 0.0;
  for (double t : {0.2, 0.2, 0.2, 0.15, 0.1, 0.06, 0.04, 0.02, 0.015, 0.008, 0.004, 0.002}) {
    plies.push_back(Ply{"al", t, 0.0, {}});
    depth += t;
  }
  ASSERT_NEAR(depth, 0.999, 1e-12);
  const SectionResult res = tube(r, plies);
  EXPECT_LT(test::rel_err(res.stiffness(3, 3), G * M_PI / 2), 1e-4);

  const SectionResult s = tube(r, plies, Material::isotropic("al", E, 0.0, 1.0));
  const double GA = E / 2 * M_PI * r * r;
  EXPECT_LT(test::rel_err(s.stiffness(1, 1) / GA, 6.0 / 7.0), 2e-4);
  EXPECT_LT(test::rel_err(s.stiffness(2, 2) / GA, 6.0 / 7.0), 2e-4);
}

TEST(ClosedFormSolid, SquareTorsionAndRectangleShearCoefficient) {
  // Saint-Venant square: GJ = 0.1405770 G a^4 (series solution). With nu = 0 the shear stress
  // of a rectangle is exactly parabolic: k = 5/6. Its warping is cubic, which 8-node elements
  // approximate (1.7e-5 on a 10x10 mesh): held to 1e-4.
  const SectionResult sq = analyze_section(test::rectangle_mesh(1.0, 1.0, kAl, 0.0, 20, 2));
  EXPECT_LT(test::rel_err(sq.stiffness(3, 3), 0.1405770 * G), 1e-5);
  const Material nu0 = Material::isotropic("m", 1.0, 0.0, 1.0);
  const SectionResult re = analyze_section(test::rectangle_mesh(0.4, 0.1, nu0, 0.0, 10, 2));
  const double GA = 0.5 * 0.04;
  EXPECT_LT(test::rel_err(re.stiffness(1, 1) / GA, 5.0 / 6.0), 1e-4);
  EXPECT_LT(test::rel_err(re.stiffness(2, 2) / GA, 5.0 / 6.0), 1e-4);
}

TEST(ShearCenter, ChannelSectionMatchesThinWalledTheory) {
  // Channel opening toward +x2, web on x2 = 0, flanges of width b, height h between flange
  // mid-lines, equal thickness: thin-walled theory puts the shear centre at e = 3 b^2 / (h + 6 b)
  // behind the web, on the symmetry axis.
  const double b = 0.5, h = 1.0, t = 0.005;
  const SectionResult r = open_contour({line({b, h / 2}, {0, h / 2}, t), line({0, h / 2}, {0, -h / 2}, t),
                                        line({0, -h / 2}, {b, -h / 2}, t)});
  EXPECT_NEAR(r.shear_center(1), 0.0, 1e-8);
  EXPECT_NEAR(r.tension_center(1), 0.0, 1e-8);
  const double e = 3 * b * b / (h + 6 * b);
  EXPECT_LT(test::rel_err(-r.shear_center(0), e), 0.01) << r.shear_center.transpose();
}

TEST(ShearCenter, OpenSemicircleMatchesThinWalledTheory) {
  // Thin open semicircle of radius R (arc from 90 to 270 deg): shear centre 4R/pi from the
  // centre of curvature on the side of the arc, on the symmetry axis.
  const double R = 0.095, t = 0.0005;
  ContourSegment arc;
  arc.kind = ContourSegment::Kind::arc;
  arc.center = {0, 0};
  arc.radius = R;
  arc.from_deg = 90;
  arc.to_deg = 270;
  arc.plies = one_ply(t);
  const SectionResult r = open_contour({arc});
  EXPECT_NEAR(r.shear_center(1), 0.0, 1e-8);
  EXPECT_LT(test::rel_err(-r.shear_center(0), 4 * R / M_PI), 0.01) << r.shear_center.transpose();
}

TEST(ShearCenter, SymmetricTwoCellBoxHasItsCentresOnTheSymmetryAxis) {
  SectionSpec spec;
  spec.name = "two_cell";
  BoxSpec g;
  g.width = 1.0;
  g.height = 0.4;
  g.top = g.bottom = g.left = g.right = one_ply(0.02);
  Web w;
  w.x2 = -0.2;
  w.plies = one_ply(0.03);
  g.webs = {w};
  spec.geometry = g;
  const SectionResult r = analyze_section(build_section_mesh(spec, {{"al", kAl}}));
  EXPECT_NEAR(r.shear_center(1), 0.0, 1e-8);
  EXPECT_NEAR(r.tension_center(1), 0.0, 1e-8);
  EXPECT_NEAR(r.mass_center(1), 0.0, 1e-10);
  EXPECT_LT(r.tension_center(0), 0.0);  // the web pulls the centres toward it
  EXPECT_LT(r.shear_center(0), 0.0);
}
