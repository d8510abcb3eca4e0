// The hover result cases of the report (the report's case list: V1-V4, H3-H7; NASA CR-4665, Chapters VIII
// and IX) against the report's stated qualitative findings, with the shipped examples
// examples/hover/*.yaml (parameters and their provenance in each file's header; the plots and
// tables in examples/hover/results/, docs/hover-cases.md). Each test runs a few points of the
// shipped sweeps through the C++ API (input::load_case, input::aeroelastic_case,
// hover::hover_analysis), changing the swept quantity in the structural case (collective,
// thrust, tip sweep, anhedral) or in the section (ply angles, study::with_wall_angles) rather
// than re-reading edited files, so that a uniform blade is tuned once.
//
// The numbers quoted in the comments are the model's at the time of writing (the shipped CSVs).
// The tolerances are margins on trends: each is stated with the value it guards.
//
// Identifying modes. In hover the kinetic-energy labels mislead (docs/hover-cases.md, "Mode
// labels"): a torsion mode that drives a large flap response is labelled F, a 1L with a large
// flap share at high thrust 1F. The tests therefore pick eigenvalues by frequency window and
// participation, not by label.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rota/hover/hover_analysis.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/study/composite_study.hpp"

using namespace rota;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct HoverCase {
  input::Case file;
  input::BladeSpec spec;
  beam::StructuralCase structure;  // airloads enabled, uniform blade tuned
};

HoverCase load(const std::string& name) {
  HoverCase h{input::load_case(std::string(ROTA_EXAMPLES) + "/hover/" + name), {}, {}};
  h.spec = input::required_blade(h.file);
  h.structure = input::aeroelastic_case(h.file, h.spec);
  return h;
}

// The case with the ply angles of one wall family of its box section replaced (layup convention
// of with_wall_angles: top +Lh / bottom -Lh; right +Lv / left -Lv / webs +Lv).
beam::StructuralCase with_plies(const HoverCase& h, std::optional<double> lambda_h, std::optional<double> lambda_v) {
  input::Case c = h.file;
  section::SectionSpec& s = c.sections.at(0);
  s.geometry = study::with_wall_angles(std::get<section::BoxSpec>(s.geometry), lambda_h, lambda_v);
  return input::aeroelastic_case(c, h.spec);
}

hover::HoverAnalysis hover_point(const beam::StructuralCase& c, const HoverCase& h) {
  return hover::hover_analysis(c, h.spec.aero.hover, h.spec.aero.stability);
}

hover::HoverAnalysis at_collective(const HoverCase& h, double rad) {
  hover::HoverOptions o = h.spec.aero.hover;
  o.collective_deg = rad / kDeg;
  o.ct_over_sigma.reset();
  return hover::hover_analysis(h.structure, o, h.spec.aero.stability);
}

hover::HoverAnalysis at_thrust(const beam::StructuralCase& c, const HoverCase& h, double ct_over_sigma) {
  hover::HoverOptions o = h.spec.aero.hover;
  o.collective_deg.reset();
  o.ct_over_sigma = ct_over_sigma;
  return hover::hover_analysis(c, o, h.spec.aero.stability);
}

beam::StructuralCase with_tip(const HoverCase& h, double sweep_deg, double anhedral_deg) {
  beam::StructuralCase c = h.structure;
  c.blade.tip.sweep_deg = sweep_deg;
  c.blade.tip.anhedral_deg = anhedral_deg;
  return c;
}

using Pick = std::function<bool(const hover::Eigenvalue&)>;

std::vector<hover::Eigenvalue> select(const hover::HoverAnalysis& a, const Pick& pick) {
  std::vector<hover::Eigenvalue> out;
  for (const auto& e : a.stability.eigenvalues)
    if (pick(e)) out.push_back(e);
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.s.imag() < y.s.imag(); });
  return out;
}

double max_real(const std::vector<hover::Eigenvalue>& ev) {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& e : ev) m = std::max(m, e.s.real());
  return m;
}

// Oscillatory modes (Im > 0.05/rev) in a frequency window, optionally not lag-dominated.
Pick window(double lo, double hi, bool no_lag = false) {
  return [=](const hover::Eigenvalue& e) {
    return e.s.imag() > 0.05 && e.s.imag() >= lo && e.s.imag() <= hi && (!no_lag || e.participation.lag < 0.5);
  };
}

// The first lag mode of a soft-in-plane blade: the lowest oscillatory eigenvalue (below 1F; at
// high thrust its flap share can exceed its lag share, so it is picked by frequency alone).
hover::Eigenvalue first_lag(const hover::HoverAnalysis& a) {
  const auto ev = select(a, window(0.3, 0.95));
  if (ev.empty()) throw std::runtime_error("no 1L between 0.3 and 0.95/rev");
  return ev.front();
}

// The lag-dominated eigenvalue of a window (2L).
hover::Eigenvalue lag_mode(const hover::HoverAnalysis& a, double lo, double hi) {
  const auto ev = select(a, window(lo, hi));
  auto it = std::max_element(ev.begin(), ev.end(),
                             [](const auto& x, const auto& y) { return x.participation.lag < y.participation.lag; });
  if (it == ev.end() || it->participation.lag < 0.5) throw std::runtime_error("no lag mode in the window");
  return *it;
}

// The first lag mode of the stiff-in-plane Hodges-Ormiston blade (near 1.5/rev; lag share 0.77
// or more over the collectives).
hover::Eigenvalue stiff_lag(const hover::HoverAnalysis& a) { return lag_mode(a, 1.3, 1.8); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// V1, V2 (Figs. 8.1-8.3): the Hodges-Ormiston stiff-in-plane blade against collective 0-0.4 rad.
// Model: w/R 0, 0.023, 0.058, 0.099, 0.144; twist 0 to -0.0147 rad; v/R -0.0005 to -0.0019;
// 1F real -0.328 -> -0.217, 1L real -0.001 -> -0.080, 1T real -0.344 -> -0.327 per rev.
TEST(HoverCases, V1V2IsotropicBladeAgainstCollective) {
  const HoverCase h = load("hodges_ormiston_stiff_inplane.yaml");
  const double R = h.structure.rotor.radius;
  std::vector<hover::HoverAnalysis> a;
  for (double th : {0.0, 0.1, 0.2, 0.3, 0.4}) a.push_back(at_collective(h, th));

  for (std::size_t k = 1; k < a.size(); ++k) {
    const auto& t0 = a[k - 1].equilibrium.equilibrium.tip;
    const auto& t1 = a[k].equilibrium.equilibrium.tip;
    // V1: the tip flap deflection grows monotonically with the collective (thrust), each 0.1 rad
    // step adding at least 0.015 R (the smallest step, 0-0.1 rad, adds 0.023 R); the elastic
    // twist grows nose-down (the lift's moment about the elastic axis is zero at x_A = 0, so it
    // is the propeller moment and the flap-lag-torsion coupling; -0.0155 rad at 0.4 rad).
    EXPECT_GT(t1.u3 - t0.u3, 0.015 * R) << k;
    EXPECT_LT(t1.twist, t0.twist) << k;
    // The blade lags (profile and induced drag) at every collective: v < 0.
    EXPECT_LT(t1.u2, 0.0) << k;
    // V2: the 1L damping grows with the collective (induced-drag damping); the 1F damping
    // falls (the flap-lag coupling takes from it): monotone, with no branch crossing zero.
    EXPECT_LT(stiff_lag(a[k]).s.real(), stiff_lag(a[k - 1]).s.real()) << k;
    EXPECT_GT(select(a[k], window(0.9, 1.3, true)).at(0).s.real(),
              select(a[k - 1], window(0.9, 1.3, true)).at(0).s.real()) << k;
  }
  // At 0.4 rad against the rigid blade on a root spring of the same flap frequency: coning
  // beta0 = gamma / nu^2 (theta / 8 - lambda / 6) = 0.122 rad with the model's inflow 0.107. The
  // elastic blade's tip deflection exceeds R beta0 by the curvature of its first mode (the model:
  // w/R = 0.144, 1.18 beta0): bounds 1.0-1.35 beta0.
  {
    const double lambda = a.back().equilibrium.inflow, nu = 1.15;
    const double beta0 = 5.0 / (nu * nu) * (0.4 / 8.0 - lambda / 6.0);
    const double ratio = a.back().equilibrium.equilibrium.tip.u3 / R / beta0;
    EXPECT_GT(ratio, 1.0);
    EXPECT_LT(ratio, 1.35);
  }
  // Zero collective: the flap damping of the elastic 1F is near the rigid blade's -gamma/16 =
  // -0.3125 (the model: -0.328; the elastic mode's aerodynamic damping integral differs from the
  // rigid r^3 weighting by a few per cent): 10 %.
  const auto f0 = select(a.front(), window(0.95, 1.3, true));
  ASSERT_EQ(f0.size(), 1u);
  EXPECT_NEAR(f0[0].s.real(), -5.0 / 16.0, 0.1 * 5.0 / 16.0);
  for (const auto& p : a) {
    // lag, flap and torsion (the modes of Figs. 8.2-8.3, below 6/rev) stay stable
    EXPECT_LT(max_real(select(p, window(0.0, 6.0))), -1e-4);
    // the frequency levels legible in the report (Fig. 8.5): lag near 1.5, flap ~1, torsion 4-6
    EXPECT_NEAR(stiff_lag(p).s.imag(), 1.55, 0.12);  // 1.500 -> 1.645 over the collectives
    EXPECT_EQ(select(p, window(4.0, 6.0, true)).size(), 1u);  // 1T: 4.93 -> 5.05
  }
}

// V1 soft in-plane variant: the lag deflection is larger (the model at 0.4 rad: v/R -0.0095
// against -0.0018, 5.4 times), the flap deflection nearly the same (within 5 %: 0.146 against
// 0.144 R).
TEST(HoverCases, V1SoftInPlaneBladeLagsMore) {
  const HoverCase stiff = load("hodges_ormiston_stiff_inplane.yaml");
  const HoverCase soft = load("hodges_ormiston_soft_inplane.yaml");
  const auto s = at_collective(stiff, 0.4).equilibrium.equilibrium.tip;
  const auto f = at_collective(soft, 0.4).equilibrium.equilibrium.tip;
  EXPECT_LT(f.u2, 3.0 * s.u2);  // both negative: the soft blade lags more than 3 times as far
  EXPECT_NEAR(f.u3 / s.u3, 1.0, 0.05);
}

// V3 (Figs. 8.4-8.6): modal stability with substitution, axial mode used / not used.
// ROTA solves the equilibrium on the full finite-element model whatever the stability options,
// so Fig. 8.4's comparison is identity here (relative 1e-12: the same computation). The
// eigenvalues: with the axial mode the six-mode solution is the full one (model, 0.4 rad:
// 1F -0.2165 vs -0.2165, 1L -0.0829 vs -0.0828, 1T -0.3267 vs -0.3267); without it the 1F damping
// is overestimated by 0.07/rev at 0.4 rad (-0.287), 1L underestimated by 0.014 (-0.069), and the
// difference vanishes at zero thrust (no equilibrium deflection to couple through: < 1e-3).
TEST(HoverCases, V3AxialModeMattersForTheEigenvaluesNotTheEquilibrium) {
  const HoverCase used = load("hodges_ormiston_axial_mode_used.yaml");
  const HoverCase not_used = load("hodges_ormiston_axial_mode_not_used.yaml");
  const HoverCase full = load("hodges_ormiston_stiff_inplane.yaml");
  for (double th : {0.0, 0.4}) {
    const auto u = at_collective(used, th), n = at_collective(not_used, th), f = at_collective(full, th);
    const auto& tu = u.equilibrium.equilibrium.tip;
    const auto& tn = n.equilibrium.equilibrium.tip;
    EXPECT_NEAR(tu.u3, tn.u3, 1e-12 * std::max(1.0, std::abs(tu.u3)));
    EXPECT_NEAR(tu.twist, tn.twist, 1e-12);
    // 1F between 0.85 and 1.3 /rev (0.896 /rev at 0.4 rad without the axial mode, converged in the mesh)
    auto flap = [](const hover::HoverAnalysis& a) { return select(a, window(0.85, 1.3, true)).at(0).s; };
    auto tors = [](const hover::HoverAnalysis& a) { return select(a, window(4.0, 6.0, true)).at(0).s; };
    // axial mode used: the full solution within 2e-3 per rev (model: < 5e-4)
    EXPECT_LT(std::abs(flap(u) - flap(f)), 2e-3) << th;
    EXPECT_LT(std::abs(stiff_lag(u).s - stiff_lag(f).s), 2e-3) << th;
    EXPECT_LT(std::abs(tors(u) - tors(f)), 2e-3) << th;
    if (th == 0.0) {
      EXPECT_LT(std::abs(flap(n) - flap(f)), 1e-3);
      EXPECT_LT(std::abs(stiff_lag(n).s - stiff_lag(f).s), 1e-3);
    } else {
      EXPECT_LT(flap(n).real(), flap(f).real() - 0.04);  // -0.287 vs -0.217
      EXPECT_GT(stiff_lag(n).s.real(), stiff_lag(f).s.real() + 0.007);  // -0.069 vs -0.083
      // the frequencies move much less than the real parts (Fig. 8.5 vs 8.6): < 0.02/rev
      EXPECT_LT(std::abs(flap(n).imag() - flap(f).imag()), 0.02);
    }
  }
}

// V4 (Fig. 8.8): lag damping of the single-cell composite blade against C_T/sigma for
// vertical-wall ply angles -30, 0, +30 deg. Model (real part of 1L at C_T/sigma 0 / 0.05 / 0.1):
//   -30: -0.0012 / -0.030 / -0.055;  0: -0.0012 / -0.026 / -0.069;  +30: -0.0012 / +0.012 / +0.007
// (the report's axis runs from +0.05 to -0.15: a curve above zero is part of its figure).
// The lag-torsion coupling of the vertical walls is the pitch-lag coupling whose sign decides:
// one sign stabilizes the lag mode with thrust, the other destabilizes it.
TEST(HoverCases, V4LagDampingOfTheSingleCellBladeDependsOnTheVerticalPlySign) {
  const HoverCase h = load("composite_single_cell_hover.yaml");
  std::map<int, std::vector<double>> re;  // by ply angle: at C_T/sigma 0, 0.05, 0.1
  for (int lv : {-30, 0, 30}) {
    const beam::StructuralCase c = with_plies(h, std::nullopt, double(lv));
    for (double ct : {0.0, 0.05, 0.1}) re[lv].push_back(first_lag(at_thrust(c, h, ct)).s.real());
  }
  for (int lv : {-30, 0, 30}) {
    // zero thrust: profile-drag damping only, the same for every ply angle (model -0.0012)
    EXPECT_NEAR(re[lv][0], -0.0012, 0.001) << lv;
  }
  for (int lv : {-30, 0}) {  // stabilized by thrust, monotonically, to below -0.03 at 0.1
    EXPECT_LT(re[lv][1], re[lv][0]) << lv;
    EXPECT_LT(re[lv][2], re[lv][1]) << lv;
    EXPECT_LT(re[lv][2], -0.03) << lv;
  }
  // +30: unstable lag mode with thrust (+0.012, +0.007; margin 0.003)
  EXPECT_GT(re[30][1], 0.003);
  EXPECT_GT(re[30][2], 0.003);
}

// H3 (Figs. 9.7-9.10): tip sweep 0-40 deg, isotropic soft-in-plane blade at C_T/sigma = 0.07.
// Modified torsion frequency 3.263/rev (next to 2F, 3.362/rev in vacuo): the 1T-2F pair near
// 3.3/rev coalesces (frequency gap 0.150/rev at 0 deg, 0.001 at 8 deg, 0.006 at 10 deg) and the
// 1T branch goes unstable from about 15 deg (real part -0.197 at 0, -0.038 at 10, +0.022 at 20,
// +0.039 at 30, +0.017 at 40 deg) while its partner is damped more (-0.27 -> -0.50).
// Baseline torsion 5.0/rev: no flap-torsion mode comes near zero (pair below -0.15 over the
// sweep, the least damped mode of the lowest six 2L at -0.0044).
TEST(HoverCases, H3SweepCausesFlapTorsionCoalescenceAndInstabilityWithTheModifiedTorsion) {
  const HoverCase mod = load("uniform_soft_inplane_torsion_3263.yaml");
  auto pair = [](const hover::HoverAnalysis& a) { return select(a, window(2.8, 3.8, true)); };
  std::map<int, std::vector<hover::Eigenvalue>> p;
  for (int sw : {0, 10, 20, 40}) {
    p[sw] = pair(hover_point(with_tip(mod, sw, 0), mod));
    ASSERT_EQ(p[sw].size(), 2u) << sw;
  }
  auto gap = [&](int sw) { return std::abs(p[sw][1].s.imag() - p[sw][0].s.imag()); };
  EXPECT_GT(gap(0), 0.1);              // 0.150
  EXPECT_LT(gap(10), 0.15 * gap(0));   // 0.006: coalescence (the report's "X" markers)
  EXPECT_LT(max_real(p[0]), -0.1);     // -0.197: stable without sweep
  EXPECT_LT(max_real(p[10]), -0.01);   // -0.038: still stable at 10 deg
  EXPECT_GT(max_real(p[20]), 0.01);    // +0.022: sweep-induced instability
  EXPECT_GT(max_real(p[40]), 0.005);   // +0.017
  // the coalesced pair splits in damping: the partner is damped far more than either at 0 deg
  EXPECT_LT(std::min(p[20][0].s.real(), p[20][1].s.real()), -0.4);  // -0.49

  const HoverCase base = load("uniform_soft_inplane_baseline.yaml");
  for (int sw : {0, 20, 40}) {
    const auto a = hover_point(with_tip(base, sw, 0), base);
    EXPECT_LT(max_real(select(a, window(2.5, 6.0, true))), -0.15) << sw;  // 2F, 1T: -0.17 to -0.28
    EXPECT_LT(max_real(select(a, window(0.0, 6.0))), -0.002) << sw;       // all six: 2L -0.0044..-0.0082
  }
}

// H4 (Figs. 9.11-9.14): tip anhedral -20..20 deg. Modified torsion 4.340/rev, next to 2L
// (4.442/rev): at zero anhedral the 2L mode is unstable (model +0.0057; ζ = -0.13 %), anhedral of
// either sign separates 1T from 2L (frequency gap 0.14 -> 0.33/rev at +-20 deg) and stabilizes it
// (-0.037 at -20, -0.033 at +20 deg). Baseline (5.0/rev): stable at every anhedral (the least
// damped, 2L, -0.0033 at -5 deg, -0.0044 at 0).
TEST(HoverCases, H4AnhedralRemovesTheLagTorsionInstabilityOfTheModifiedTorsion) {
  const HoverCase mod = load("uniform_soft_inplane_torsion_4340.yaml");
  std::map<int, hover::HoverAnalysis> a;
  for (int an : {-20, 0, 20}) a[an] = hover_point(with_tip(mod, 0, an), mod);
  EXPECT_GT(lag_mode(a[0], 4.0, 4.8).s.real(), 0.002);
  for (int an : {-20, 20}) {
    EXPECT_LT(lag_mode(a[an], 4.0, 4.8).s.real(), -0.02) << an;
    EXPECT_LT(max_real(select(a[an], window(0.0, 6.0))), -0.002) << an;  // nothing else unstable
  }
  // the torsion mode (the non-lag mode between 3.8 and 4.8/rev) moves away from 2L
  auto split = [&](int an) {
    return lag_mode(a[an], 4.0, 4.8).s.imag() - select(a[an], window(3.8, 4.8, true)).at(0).s.imag();
  };
  EXPECT_GT(split(-20), 1.8 * split(0));  // 0.33 vs 0.14
  EXPECT_GT(split(20), 1.8 * split(0));

  const HoverCase base = load("uniform_soft_inplane_baseline.yaml");
  for (int an : {-20, 0, 20})
    EXPECT_LT(max_real(select(hover_point(with_tip(base, 0, an), base), window(0.0, 6.0))), -0.002) << an;
}

// H6 (Figs. 9.21-9.22): tip sweep, two-cell composite blade (zero ply angle), C_T/sigma 0.07.
// The heavily damped torsion mode (1T: real -1.32 at 3.55/rev at 0 deg; the box spar's small
// polar inertia, docs/hover-cases.md) comes down through 2F (2.90/rev) as the sweep grows and the
// coalesced flap-torsion pair destabilizes 2F from about 16 deg: real part -0.326 at 0, +0.068
// at 20, +0.222 at 40 deg.
TEST(HoverCases, H6TipSweepDestabilizesTheTwoCellBlade) {
  const HoverCase h = load("composite_two_cell_hover.yaml");
  const std::map<int, double> bound = {{0, -0.2}, {20, 0.03}, {40, 0.1}};
  for (const auto& [sw, b] : bound) {
    const double m = max_real(select(hover_point(with_tip(h, sw, 0), h), window(2.0, 6.0, true)));
    if (sw == 0)
      EXPECT_LT(m, b) << sw;
    else
      EXPECT_GT(m, b) << sw;
  }
}

// H7 (Figs. 9.26-9.29; the report's stated trends): at 20 deg of sweep the flap-torsion pair of the two-cell
// blade is unstable for horizontal-wall ply angles near zero and stable for others: ply
// orientation removes the sweep-induced instability. Model, largest real part of the flap and
// torsion modes between 2 and 6/rev at sweep 20 deg: Lambda_h = -20: -0.163, -10: +0.078,
// 0: +0.068, +10: -0.219 (the weak 2L instability, +0.005..+0.015, is a lag mode and is not part
// of the claim; docs/hover-cases.md). Without sweep, Lambda_h = 0 is stable (-0.326).
TEST(HoverCases, H7HorizontalPlyAngleRemovesTheSweepInducedInstability) {
  const HoverCase h = load("composite_two_cell_hover_sweep20.yaml");
  ASSERT_EQ(h.structure.blade.tip.sweep_deg, 20.0);
  auto worst = [&](double lh) {
    return max_real(select(hover_point(with_plies(h, lh, std::nullopt), h), window(2.0, 6.0, true)));
  };
  EXPECT_GT(worst(0.0), 0.03);
  EXPECT_LT(worst(-20.0), -0.05);
  EXPECT_LT(worst(10.0), -0.05);
  // the instability is the sweep's: the same blade with the tip straight is stable (-0.326)
  beam::StructuralCase straight = with_plies(h, 0.0, std::nullopt);
  straight.blade.tip.sweep_deg = 0.0;
  EXPECT_LT(max_real(select(hover_point(straight, h), window(2.0, 6.0, true))), -0.2);
}

// H5 (Figs. 9.15-9.20): the single-cell composite blade at C_T/sigma = 0.07 against the ply
// angles. The report's stated trends: "ply orientation strongly affects blade stability" and "horizontal-wall
// ply angles change the flap and torsion frequencies much more than vertical-wall ply angles do".
// Model: the 1T frequency (the most damped mode below 7/rev, real part -1.6 to -1.7: the box
// spar's small polar inertia) spans 3.80-5.74/rev over Lambda_h = -30, 0, 30 and 3.80-4.15 over
// Lambda_v (1.95 against 0.35/rev); the flap-torsion coupling of Lambda_h = +12.5 deg is strong enough to make
// 1F overdamped (two negative real roots, -0.51 and -0.34); the lag-torsion coupling of Lambda_v
// decides the lag damping by its sign (1L real part +0.027 at Lambda_v = +15, -0.060 at -15).
TEST(HoverCases, H5PlyAnglesOfTheSingleCellBlade) {
  const HoverCase h = load("composite_single_cell_hover.yaml");
  auto torsion = [](const hover::HoverAnalysis& a) {
    const auto ev = select(a, window(2.0, 7.0));
    return *std::min_element(ev.begin(), ev.end(), [](const auto& x, const auto& y) { return x.s.real() < y.s.real(); });
  };
  auto span = [&](bool horizontal) {
    double lo = 1e9, hi = -1e9;
    for (double l : {-30.0, 0.0, 30.0}) {
      const auto c = horizontal ? with_plies(h, l, std::nullopt) : with_plies(h, std::nullopt, l);
      const auto t = torsion(hover_point(c, h));
      EXPECT_LT(t.s.real(), -1.0) << l;  // the heavily damped torsion mode is the one picked
      lo = std::min(lo, t.s.imag());
      hi = std::max(hi, t.s.imag());
    }
    return hi - lo;
  };
  EXPECT_GT(span(true), 3.0 * span(false));  // 1.95 vs 0.35 per rev: margin 1.8

  const auto overdamped = hover_point(with_plies(h, 12.5, std::nullopt), h);
  int real_roots = 0;
  for (const auto& e : overdamped.stability.eigenvalues)
    if (std::abs(e.s.imag()) < 1e-9 && std::abs(e.s.real()) < 2.0) {
      ++real_roots;
      EXPECT_LT(e.s.real(), -0.1);  // stable: no divergence
    }
  EXPECT_EQ(real_roots, 2);
  EXPECT_TRUE(select(overdamped, window(0.8, 1.6, true)).empty());  // no oscillatory 1F left

  EXPECT_GT(first_lag(hover_point(with_plies(h, std::nullopt, 15.0), h)).s.real(), 0.01);
  EXPECT_LT(first_lag(hover_point(with_plies(h, std::nullopt, -15.0), h)).s.real(), -0.03);
}
