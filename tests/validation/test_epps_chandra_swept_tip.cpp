// Validation of the blade structural model in free vibration against the Epps & Chandra (JAHS
// 41(1), 1996) rotating aluminium strip with a swept tip: measured natural frequencies at 0, 500
// and 750 rpm for the straight (0 deg) and the 45 deg swept tip.
// Data: tests/data/beams/epps_chandra_swept_tip.json.
//
// Model. Strip 1.0 in wide (chordwise, in the plane of rotation) and 0.063 in thick (flapwise),
// E 1.06e7 psi, nu 0.325, rho 2.51e-4 lb s^2/in^4; clamped at 2.5 in from the rotation axis,
// 31.5 in straight and a 6 in tip swept in the plane of rotation (sweep_deg, aft), so that the
// measured bending modes are the out-of-plane (flap) modes. Section from the section solver
// (8-node elements of t/4, 4 through the thickness), beam::from_section_result; 20 straight and
// 4 tip elements. US units (lb, in, s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "../beam_support.hpp"
#include "../test_support.hpp"
#include "rota/beam/section_link.hpp"
#include "rota/structure/free_vibration.hpp"

using namespace rota;

namespace {

constexpr double kE = 1.06e7, kNu = 0.325, kRho = 2.51e-4;
constexpr double kWidth = 1.0, kThick = 0.063;
constexpr double kRoot = 2.5, kStraight = 31.5, kTip = 6.0;

section::SectionResult strip_result(double element_size = kThick / 4) {
  const section::Material al = section::Material::isotropic("aluminium", kE, kNu, kRho);
  section::SectionSpec spec;
  spec.name = "strip";
  section::RectangleSpec r;
  r.width = kWidth;    // x2 = eta, chordwise (in the plane of rotation)
  r.height = kThick;   // x3 = zeta, flapwise
  r.material = al.name;
  spec.geometry = r;
  spec.mesh.order = 2;
  spec.mesh.element_size = element_size;
  return section::analyze_section(section::build_section_mesh(spec, {{al.name, al}}));
}

const beam::BeamSection& strip_section() {
  static const beam::BeamSection s = beam::from_section_result(strip_result());
  return s;
}

// The equivalent beam of the public models (GXBeam example, Hodges-Shang-Cesnik): shear areas
// A/1.2 in plane and A/14.625 out of plane, J = (Iyy + Izz)/65.852, diagonal mass.
beam::BeamSection public_equivalent_beam() {
  const double A = kWidth * kThick, Iflap = kWidth * std::pow(kThick, 3) / 12, Ilag = std::pow(kWidth, 3) * kThick / 12;
  const double J = Iflap + Ilag, G = kE / (2 * (1 + kNu));
  beam::Matrix6 K = beam::Matrix6::Zero(), M = beam::Matrix6::Zero();
  K.diagonal() << kE * A, G * A / 1.2000001839588001, G * A / 14.625127919304001, G * J / 65.85255016982444, kE * Iflap,
      kE * Ilag;
  M.diagonal() << kRho * A, kRho * A, kRho * A, kRho * J, kRho * Iflap, kRho * Ilag;
  return beam::from_matrices(K, M);
}

beam::StructuralCase epps_case(const beam::BeamSection& s, double sweep_deg, double rpm, int tip_elements = 4) {
  beam::StructuralCase c = test::uniform_blade(s, kRoot, kRoot + kStraight + kTip, 20, rpm);
  c.blade.tip.length = kTip;
  c.blade.tip.sweep_deg = sweep_deg;
  c.blade.tip.elements = tip_elements;
  return c;
}

struct Solved {
  std::vector<structure::Mode> modes;
  Eigen::MatrixXd M;  // mass matrix at the equilibrium (for the MAC)
};

Solved solve(const beam::StructuralCase& c, int count = 12) {
  const beam::BladeModel model(c);
  structure::ModesOptions o;
  o.count = count;
  structure::ModesResult r = structure::solve_modes(model, o);
  return {r.modes, model.tangents(r.equilibrium.q).M};
}

const structure::Mode& by_label(const std::vector<structure::Mode>& modes, const std::string& label) {
  for (const auto& m : modes)
    if (m.label == label) return m;
  throw std::runtime_error("no mode " + label);
}

bool flap_torsion(const structure::Mode& m) { return m.participation.lag + m.participation.axial < 0.5; }

// Index of the flap-torsion mode nearest in frequency to f.
int nearest_flap_torsion(const std::vector<structure::Mode>& modes, double f) {
  int best = -1;
  for (int i = 0; i < int(modes.size()); ++i)
    if (flap_torsion(modes[i]) && (best < 0 || std::abs(modes[i].frequency_hz - f) < std::abs(modes[best].frequency_hz - f)))
      best = i;
  return best;
}

const char* kBending[3] = {"1st_bending", "2nd_bending", "3rd_bending"};
const char* kCoupled[3] = {"1T/5B", "5B/1T", "4B/1T"};
const double kRpm[3] = {0, 500, 750};

// Flap modes 1F-3F of both sweeps at the three speeds: [sweep 0|45][rpm][mode].
struct BendingTable {
  double f[2][3][3];
};
const BendingTable& bending(int tip_elements = 4) {
  static std::map<int, BendingTable> cache;
  auto it = cache.find(tip_elements);
  if (it != cache.end()) return it->second;
  BendingTable t{};
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 3; ++j) {
      const Solved r = solve(epps_case(strip_section(), 45.0 * s, kRpm[j], tip_elements));
      for (int k = 0; k < 3; ++k) {
        const structure::Mode& m = by_label(r.modes, std::to_string(k + 1) + "F");
        EXPECT_GT(m.participation.flap, 0.9) << m.label << " sweep " << 45 * s << " rpm " << kRpm[j];
        t.f[s][j][k] = m.frequency_hz;
      }
    }
  return cache.emplace(tip_elements, t).first->second;
}

// The three coupled modes at 750 rpm followed from the straight blade to the 45 deg tip in steps
// of 2.5 deg by the mass-weighted MAC (the identification is documented at the test).
struct Coupled {
  double f0[3], f45[3];            // Hz
  double torsion0[3], torsion45[3];  // kinetic-energy torsion participation
  double worst_mac = 1.0;          // smallest MAC between successive steps
  bool nearest45[3];               // the tracked mode is also the nearest in frequency at 45 deg
};
const Coupled& coupled(int tip_elements = 4) {
  static std::map<int, Coupled> cache;
  auto it = cache.find(tip_elements);
  if (it != cache.end()) return it->second;
  const auto data = test::load_json("beams/epps_chandra_swept_tip.json")["frequencies_Hz"];
  Coupled c{};
  Solved prev = solve(epps_case(strip_section(), 0.0, 750.0, tip_elements));
  int idx[3];
  for (int k = 0; k < 3; ++k) {
    idx[k] = nearest_flap_torsion(prev.modes, data["sweep_0"]["coupled_at_750rpm"][kCoupled[k]].get<double>());
    c.f0[k] = prev.modes[idx[k]].frequency_hz;
    c.torsion0[k] = prev.modes[idx[k]].participation.torsion;
  }
  for (int step = 1; step <= 18; ++step) {
    Solved next = solve(epps_case(strip_section(), 2.5 * step, 750.0, tip_elements));
    for (int k = 0; k < 3; ++k) {
      int best = -1;
      double best_mac = -1.0;
      for (int i = 0; i < int(next.modes.size()); ++i) {
        const double v = test::mac(prev.modes[idx[k]].shape, next.modes[i].shape, next.M);
        if (v > best_mac) best_mac = v, best = i;
      }
      idx[k] = best;
      c.worst_mac = std::min(c.worst_mac, best_mac);
    }
    prev = std::move(next);
  }
  for (int k = 0; k < 3; ++k) {
    c.f45[k] = prev.modes[idx[k]].frequency_hz;
    c.torsion45[k] = prev.modes[idx[k]].participation.torsion;
    c.nearest45[k] =
        idx[k] == nearest_flap_torsion(prev.modes, data["sweep_45"]["coupled_at_750rpm"][kCoupled[k]].get<double>());
  }
  return cache.emplace(tip_elements, c).first->second;
}

}  // namespace

// The section: a thin strip (b/t = 15.9). Torsion constant against Saint-Venant's thin-strip
// value J = b t^3/3 (1 - 0.63 t/b), which is within 2e-5 of the exact series for this b/t
// (1 - 0.6302 t/b); with 4 elements of 8 nodes through the thickness the solver is within
// 2e-5 of it (2 through: 4e-4). Tolerance 1e-4. Bending exact; the shear stiffnesses are the
// public models' A/1.2 (in plane) and A/14.625 (out of plane, the Poisson anticlastic effect of
// a wide strip), within 1e-4.
TEST(EppsChandraSweptTip, StripSectionMatchesTheThinStripTorsionConstant) {
  const section::SectionResult r = strip_result();
  const double G = kE / (2 * (1 + kNu)), A = kWidth * kThick;
  const double J = kWidth * std::pow(kThick, 3) / 3 * (1 - 0.63 * kThick / kWidth);
  std::printf("  GJ solver %.6g, thin strip %.6g (ratio %.6f); GA_eta %.6g (A/1.2: %.6g), GA_zeta %.6g (A/14.625: %.6g)\n",
              r.stiffness(3, 3), G * J, r.stiffness(3, 3) / (G * J), r.stiffness(1, 1), G * A / 1.2, r.stiffness(2, 2),
              G * A / 14.625127919304001);
  EXPECT_LT(test::rel_err(r.stiffness(3, 3), G * J), 1e-4);
  EXPECT_LT(test::rel_err(r.stiffness(4, 4), kE * kWidth * std::pow(kThick, 3) / 12), 1e-6);
  EXPECT_LT(test::rel_err(r.stiffness(5, 5), kE * std::pow(kWidth, 3) * kThick / 12), 1e-6);
  EXPECT_LT(test::rel_err(r.stiffness(1, 1), G * A / 1.2000001839588001), 1e-4);
  EXPECT_LT(test::rel_err(r.stiffness(2, 2), G * A / 14.625127919304001), 1e-4);
  EXPECT_LT(test::rel_err(strip_section().mass, kRho * A), 1e-9);
}

// The three flap modes at 0, 500 and 750 rpm for both sweeps within 10 % of the measurements
// (the level the published beam models reach, data note). ROTA is low by 0 to 10 % nearly
// everywhere (first mode at 500 rpm: -9.9 % and -9.8 %, the worst): the equivalent beam of the
// public models gives the same flap frequencies within 0.51 % (last test), and the model's
// rotating uniform cantilever matches Wright et al. to 4 digits (test_rotating_uniform_
// cantilever.cpp), so the gap is the experiment's (its nonrotating 2nd mode, 10.3 Hz, is 10 %
// above the Euler-Bernoulli value of this strip, 9.32 Hz).
TEST(EppsChandraSweptTip, BendingModesWithinTenPercentOfTheMeasurements) {
  const auto data = test::load_json("beams/epps_chandra_swept_tip.json")["frequencies_Hz"];
  const BendingTable& t = bending();
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) {
        const double measured = data[s == 0 ? "sweep_0" : "sweep_45"][kBending[k]][j].get<double>();
        const double rota = t.f[s][j][k];
        std::printf("  sweep %2d  %-11s %3.0f rpm: measured %5.1f Hz, ROTA %7.3f Hz, %+5.1f %%\n", 45 * s, kBending[k],
                    kRpm[j], measured, rota, 100 * (rota / measured - 1));
        EXPECT_LT(test::rel_err(rota, measured), 0.10) << kBending[k] << " sweep " << 45 * s << " rpm " << kRpm[j];
      }
}

// The sweep trend: the sign of the change from 0 to 45 deg where the measured change exceeds
// the scatter of the two measurements, 2 x max(0.2 Hz, 5 %) (0.2 Hz: the spread of the first
// nonrotating mode over the four specimens of the experiment, 1.4 to 1.8 Hz, which barely
// depends on the sweep; 5 %: the relative scatter). Where the measured change is within it, the
// computed change must be within it too.
TEST(EppsChandraSweptTip, SweepTrendOfEachModeReproduced) {
  const auto data = test::load_json("beams/epps_chandra_swept_tip.json")["frequencies_Hz"];
  const BendingTable& t = bending();
  const Coupled& c = coupled();
  auto check = [](const std::string& what, double m0, double m45, double r0, double r45) {
    const double band = 2 * std::max(0.2, 0.05 * std::max(m0, m45));
    const double dm = m45 - m0, dr = r45 - r0;
    std::printf("  %-26s measured %+6.1f Hz, ROTA %+7.2f Hz (band %.2f)%s\n", what.c_str(), dm, dr, band,
                std::abs(dm) > band ? "" : "  within scatter");
    if (std::abs(dm) > band)
      EXPECT_GT(dm * dr, 0.0) << what << ": measured change " << dm << ", ROTA " << dr;
    else
      EXPECT_LT(std::abs(dr), band) << what << ": measured change " << dm << " (within scatter), ROTA " << dr;
  };
  int significant = 0;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) {
      const double m0 = data["sweep_0"][kBending[k]][j], m45 = data["sweep_45"][kBending[k]][j];
      check(std::string(kBending[k]) + " " + std::to_string(int(kRpm[j])) + " rpm", m0, m45, t.f[0][j][k], t.f[1][j][k]);
      significant += std::abs(m45 - m0) > 2 * std::max(0.2, 0.05 * std::max(m0, m45));
    }
  for (int k = 0; k < 3; ++k) {
    const double m0 = data["sweep_0"]["coupled_at_750rpm"][kCoupled[k]], m45 = data["sweep_45"]["coupled_at_750rpm"][kCoupled[k]];
    check(std::string(kCoupled[k]) + " 750 rpm", m0, m45, c.f0[k], c.f45[k]);
    significant += std::abs(m45 - m0) > 2 * std::max(0.2, 0.05 * std::max(m0, m45));
  }
  // 2nd and 3rd bending rotating, 3rd at rest, "1T/5B" and "4B/1T"; "5B/1T" changes by +11.1 Hz
  // against a band of 11.8 Hz (ROTA +9.9 Hz, inside the band as required)
  EXPECT_EQ(significant, 7);
}

// The coupled modes at 750 rpm within 12 %. Identification: on the straight blade flap and
// torsion are uncoupled (doubly symmetric strip), and the flap-torsion modes nearest the three
// measured frequencies are 4F (for "1T/5B", 95.4 Hz), the pure 1T (torsion participation 1, for
// "5B/1T", 106.6 Hz) and 5F ("4B/1T", 132.7 Hz) - the pairing of the public GXBeam example. Each
// is then followed with the sweep, 0 to 45 deg in steps of 2.5 deg, by the mass-weighted MAC
// of its shape; at 45 deg the followed mode must also be the flap-torsion mode nearest the
// measured frequency, and it must carry torsion (kinetic-energy share above 1 %; the sweep
// couples the tip's flap with the straight part's torsion). 12 %: the published models' level
// for these higher modes (ROTA is within 4 %).
TEST(EppsChandraSweptTip, CoupledModesAt750RpmWithinTwelvePercent) {
  const auto data = test::load_json("beams/epps_chandra_swept_tip.json")["frequencies_Hz"];
  const Coupled& c = coupled();
  EXPECT_GT(c.worst_mac, 0.8) << "mode tracking across the sweep";
  for (int k = 0; k < 3; ++k) {
    const double m0 = data["sweep_0"]["coupled_at_750rpm"][kCoupled[k]], m45 = data["sweep_45"]["coupled_at_750rpm"][kCoupled[k]];
    std::printf("  %-6s sweep 0: measured %5.1f, ROTA %6.2f Hz (%+5.1f %%, torsion %.3f); sweep 45: measured %5.1f, ROTA %6.2f Hz "
                "(%+5.1f %%, torsion %.3f)\n",
                kCoupled[k], m0, c.f0[k], 100 * (c.f0[k] / m0 - 1), c.torsion0[k], m45, c.f45[k], 100 * (c.f45[k] / m45 - 1),
                c.torsion45[k]);
    EXPECT_LT(test::rel_err(c.f0[k], m0), 0.12) << kCoupled[k] << " sweep 0";
    EXPECT_LT(test::rel_err(c.f45[k], m45), 0.12) << kCoupled[k] << " sweep 45";
    EXPECT_TRUE(c.nearest45[k]) << kCoupled[k] << ": the followed mode is not the nearest at 45 deg";
    EXPECT_GT(c.torsion45[k], 0.01) << kCoupled[k];
  }
  EXPECT_GT(c.torsion0[1], 0.99);                       // "5B/1T" is the torsion mode
  EXPECT_LT(std::max(c.torsion0[0], c.torsion0[2]), 1e-6);  // the others pure flap
}

// One tip element instead of four: every compared frequency within 0.5 % (observed 0.2 %), so
// the 6 in tip is resolved.
TEST(EppsChandraSweptTip, OneTipElementGivesTheSameFrequencies) {
  const BendingTable &a = bending(4), &b = bending(1);
  double worst = 0.0;
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(test::rel_err(b.f[s][j][k], a.f[s][j][k]), 5e-3) << kBending[k] << " sweep " << 45 * s << " rpm " << kRpm[j];
        worst = std::max(worst, test::rel_err(b.f[s][j][k], a.f[s][j][k]));
      }
  const Coupled &ca = coupled(4), &cb = coupled(1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(test::rel_err(cb.f0[k], ca.f0[k]), 5e-3) << kCoupled[k];
    EXPECT_LT(test::rel_err(cb.f45[k], ca.f45[k]), 5e-3) << kCoupled[k];
    worst = std::max({worst, test::rel_err(cb.f0[k], ca.f0[k]), test::rel_err(cb.f45[k], ca.f45[k])});
    std::printf("  %-6s 1 tip element: sweep 0 %.3f Hz, sweep 45 %.3f Hz\n", kCoupled[k], cb.f0[k], cb.f45[k]);
  }
  std::printf("  largest difference, 1 against 4 tip elements: %.3f %%\n", 100 * worst);
}

// The equivalent beam of the public models run through the same blade model. The section-solver
// beam has, in addition, the restrained-warping constants (warping held at the root); without
// them the two beams give the same flap and torsion frequencies within 0.1 % (the section solver
// reproduces the public shear and torsion constants to 4e-5, and the mass terms). The warping
// restraint raises the straight blade's torsion mode by 1.3 % (24 elements) and, through the
// sweep coupling, the 45 deg flap modes by up to 0.5 %.
TEST(EppsChandraSweptTip, PublicEquivalentBeamGivesTheSameFrequencies) {
  const beam::BeamSection pub = public_equivalent_beam();
  beam::BeamSection free_warping = strip_section();
  free_warping.warping_stiffness = free_warping.warping_shear = free_warping.warping_mass = 0.0;
  const BendingTable& t = bending();
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 3; ++j) {
      const Solved a = solve(epps_case(pub, 45.0 * s, kRpm[j])), b = solve(epps_case(free_warping, 45.0 * s, kRpm[j]));
      for (int k = 0; k < 3; ++k) {
        const std::string label = std::to_string(k + 1) + "F";
        const double f = by_label(a.modes, label).frequency_hz, g = by_label(b.modes, label).frequency_hz;
        std::printf("  sweep %2d %3.0f rpm %s: public beam %8.4f Hz, section beam without warping %8.4f Hz, with %8.4f Hz\n",
                    45 * s, kRpm[j], label.c_str(), f, g, t.f[s][j][k]);
        EXPECT_LT(test::rel_err(f, g), 1e-3) << label << " sweep " << 45 * s << " rpm " << kRpm[j];
        EXPECT_LT(test::rel_err(t.f[s][j][k], g), 6e-3) << label << " sweep " << 45 * s << " rpm " << kRpm[j];
      }
      if (s == 0) {
        const double f = by_label(a.modes, "1T").frequency_hz, g = by_label(b.modes, "1T").frequency_hz;
        std::printf("  straight blade 1T at %3.0f rpm: public beam %.4f Hz, section beam without warping %.4f Hz\n", kRpm[j], f, g);
        EXPECT_LT(test::rel_err(f, g), 1e-3) << "1T rpm " << kRpm[j];
      }
    }
}
