// Validation of the blade structural model in statics against the Chandra-Stemple-Chopra
// graphite/epoxy box-beam experiments (J. Aircraft 27(7), 1990), as digitized (about +-5 %) from
// Smith & Chopra (AIAA 90-962): 30 in cantilevers of the L/d = 56 box, unit tip loads, rpm 0.
// Data: tests/data/beams/chandra_box_static.json (measurements), tests/data/sections/
// chandra_box_beams.json (specimens, material). Sections: the section solver's 6x6 of the boxes
// built from examples/chandra_cus15.yaml and chandra_cas15.yaml (the VABS material, as there)
// with the ply angles changed per specimen and the specimens' outer depth 0.537 in (the VABS
// and NABSA reference runs of the section tests used 0.530).
//
// Loads. Torque: 1 in-lb about the beam axis. Axial: 1 lb along it. Bending: 1 lb in the
// flapwise direction (x3, the box's 0.537 in depth: Chandra's bending tests load the box in its
// thin direction, bending about the width axis; this is the bending that the CAS (theta)6
// top/bottom walls couple with twist, the "flap-torsion" term of the NABSA reference).
// Measurements are magnitudes: the model's values are compared in absolute value with them, and
// with their signs against the linear beam answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "../beam_support.hpp"
#include "../test_support.hpp"
#include "rota/beam/section_link.hpp"
#include "rota/input/case_file.hpp"
#include "rota/structure/static_equilibrium.hpp"

using namespace rota;
using namespace rota::section;

namespace {

constexpr double kLength = 30.0;        // clamped at x = 0, loaded at x = 30 in
constexpr double kSpecimenDepth = 0.537;  // L/d = 56 specimens (chandra_box_beams.json)
constexpr int kElements = 12;           // 2.5 in elements: x = 15 and x = 25 are nodes

struct Specimen {
  std::string name;
  bool cas = false;
  std::vector<double> cus_angles;  // CUS: ply angles from the outer surface inward, every wall
  double theta = 0.0;              // CAS: top (theta)6, bottom (-theta)6, sides (theta/-theta)3
};

const std::vector<Specimen>& specimens() {
  static const std::vector<Specimen> s = {
      {"CUS (15)6", false, {15, 15, 15, 15, 15, 15}, 0},
      {"CUS (0/30)3", false, {0, 30, 0, 30, 0, 30}, 0},
      {"CUS (0/45)3", false, {0, 45, 0, 45, 0, 45}, 0},
      {"cross-ply (0/90)3", false, {0, 90, 0, 90, 0, 90}, 0},
      {"CAS 15", true, {}, 15},
      {"CAS 30", true, {}, 30},
      {"CAS 45", true, {}, 45},
  };
  return s;
}

SectionResult box_section(const Specimen& sp) {
  const input::Case c = input::load_case(std::string(ROTA_EXAMPLES) + (sp.cas ? "/chandra_cas15.yaml" : "/chandra_cus15.yaml"));
  SectionSpec spec = c.sections.at(0);
  auto& box = std::get<BoxSpec>(spec.geometry);
  box.height = kSpecimenDepth;
  for (Layup* wall : {&box.top, &box.bottom, &box.left, &box.right}) {
    if (sp.cas) {
      for (Ply& p : *wall) p.angle_deg *= sp.theta / 15.0;  // the example's +-15 pattern, scaled
    } else {
      if (wall->size() != sp.cus_angles.size()) throw std::runtime_error("unexpected CUS layup");
      for (size_t i = 0; i < wall->size(); ++i) (*wall)[i].angle_deg = sp.cus_angles[i];
    }
  }
  return analyze_section(build_section_mesh(spec, c.materials));
}

// Twist and flapwise slope (w') at x = 15, 25 and the tip, and the chordwise slope at the tip.
struct Response {
  double twist15 = 0, twist25 = 0, twistL = 0, slope15 = 0, slope25 = 0, slopeL = 0, lagL = 0;
};

Response model_response(const beam::BeamSection& s, const Eigen::Vector3d& F, const Eigen::Vector3d& Q,
                        bool restrained_root_warping = true) {
  beam::StructuralCase c = test::uniform_blade(s, 0.0, kLength, kElements, 0.0);
  c.blade.options.restrained_root_warping = restrained_root_warping;
  c.loads.tip_force = F;
  c.loads.tip_moment = Q;
  const auto st = structure::solve_static(beam::BladeModel(c));
  const auto &a = test::node_at(st.stations, 15.0), &b = test::node_at(st.stations, 25.0);
  return {a.twist, b.twist, st.tip.twist, a.slope_flap, b.slope_flap, st.tip.slope_flap, st.tip.slope_lag};
}

Response linear_response(const beam::BeamSection& s, const Eigen::Vector3d& F, const Eigen::Vector3d& Q) {
  const test::LinearCantilever b(s.stiffness, kLength, F, Q);
  return {b.twist(15), b.twist(25), b.twist(kLength), b.slope_flap(15), b.slope_flap(25), b.slope_flap(kLength),
          b.slope_lag(kLength)};
}

struct Loads {
  Response torque, axial, flap;
};
struct SpecimenResult {
  beam::BeamSection section;
  Loads model, linear;
};

const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();
const Eigen::Vector3d kUnitTorque(1, 0, 0), kUnitAxial(1, 0, 0), kUnitFlap(0, 0, 1);

// Every specimen under the three unit loads, computed once for all the tests of the file.
const std::map<std::string, SpecimenResult>& results() {
  static const std::map<std::string, SpecimenResult> r = [] {
    std::map<std::string, SpecimenResult> out;
    for (const Specimen& sp : specimens()) {
      SpecimenResult x;
      x.section = beam::from_section_result(box_section(sp));
      x.model.torque = model_response(x.section, kZero, kUnitTorque);
      x.model.flap = model_response(x.section, kUnitFlap, kZero);
      x.linear.torque = linear_response(x.section, kZero, kUnitTorque);
      x.linear.flap = linear_response(x.section, kUnitFlap, kZero);
      if (!sp.cas) {
        x.model.axial = model_response(x.section, kUnitAxial, kZero);
        x.linear.axial = linear_response(x.section, kUnitAxial, kZero);
      }
      out.emplace(sp.name, x);
    }
    return out;
  }();
  return r;
}

// One measured value against the model.
struct Row {
  std::string specimen, quantity;
  double measured, rota;
  double lo = -0.15, hi = 0.15;  // allowed (|ROTA| - measured) / measured
  const char* exception = nullptr;
};

void except(std::vector<Row>& rows, const std::string& specimen, const std::string& quantity, double lo, double hi,
            const char* why) {
  for (Row& r : rows)
    if (r.specimen == specimen && r.quantity == quantity) {
      r.lo = lo, r.hi = hi, r.exception = why;
      return;
    }
  throw std::runtime_error("no row " + specimen + " " + quantity);
}

}  // namespace

// The model's static answer against the linear Timoshenko cantilever of the same 6x6
// (test::LinearCantilever, derived in tests/beam_support.hpp). Tolerance 2 %: the two differ by
// the warping restrained at the clamp (the beam model's Benscoter term, absent from the 6x6
// answer), which stiffens the twist by 0.6 to 1.3 % here; geometric nonlinearity at these loads
// (slopes near 0.01) is below 1e-4. The next test removes the restraint and finds 0.1 %.
TEST(ChandraBoxStatic, ModelWithinTwoPercentOfTheLinearBeamAnswerFromTheSame6x6) {
  double worst = 0.0;
  std::string worst_what;
  auto check = [&](const std::string& what, double model, double linear) {
    EXPECT_LT(test::rel_err(model, linear), 0.02) << what << ": model " << model << ", linear " << linear;
    EXPECT_GT(model * linear, 0.0) << what << ": sign";  // same sign
    if (test::rel_err(model, linear) > worst) worst = test::rel_err(model, linear), worst_what = what;
  };
  for (const Specimen& sp : specimens()) {
    const SpecimenResult& r = results().at(sp.name);
    const Loads &m = r.model, &l = r.linear;
    check(sp.name + " twist(15) per torque", m.torque.twist15, l.torque.twist15);
    check(sp.name + " twist(25) per torque", m.torque.twist25, l.torque.twist25);
    check(sp.name + " tip twist per torque", m.torque.twistL, l.torque.twistL);
    check(sp.name + " slope(15) per flap load", m.flap.slope15, l.flap.slope15);
    check(sp.name + " slope(25) per flap load", m.flap.slope25, l.flap.slope25);
    check(sp.name + " tip slope per flap load", m.flap.slopeL, l.flap.slopeL);
    if (sp.cas) {  // flap bending-twist coupling
      check(sp.name + " slope(15) per torque", m.torque.slope15, l.torque.slope15);
      check(sp.name + " tip slope per torque", m.torque.slopeL, l.torque.slopeL);
      check(sp.name + " twist(25) per flap load", m.flap.twist25, l.flap.twist25);
      check(sp.name + " tip twist per flap load", m.flap.twistL, l.flap.twistL);
    } else {
      if (sp.name != "cross-ply (0/90)3") {  // extension-twist of the CUS angle plies
        check(sp.name + " twist(15) per axial force", m.axial.twist15, l.axial.twist15);
        check(sp.name + " tip twist per axial force", m.axial.twistL, l.axial.twistL);
        // shear-bending coupling (K25, K36): the flap load bends the CUS box chordwise
        check(sp.name + " tip chordwise slope per flap load", m.flap.lagL, l.flap.lagL);
      }
      // Without the flap-torsion term the flap load twists the box only at second order in
      // the load (slope x chordwise slope, about 6e-6 rad per lb^2 here), far below the twist
      // of a unit torque.
      EXPECT_LT(std::abs(m.flap.twistL), 0.01 * std::abs(m.torque.twistL)) << sp.name;
      EXPECT_LT(std::abs(m.torque.slopeL), 1e-9) << sp.name;
    }
    // Not compared for the CAS boxes: their chordwise slope under the flap load is a second-order
    // effect (the twist of 0.01 rad turns the fixed-direction load toward the chord: -1.4e-4 per
    // lb^2 for CAS 30, quadrupling with twice the load), 100 times the linear 1.6e-6; the model's
    // tangent at zero load gives the linear value.
  }
  std::printf("  largest difference from the linear beam: %.2f %% (%s)\n", 100 * worst, worst_what.c_str());
}

// With the root warping free the model is the Saint-Venant beam of its 6x6: 0.2 % (observed
// below 0.1 %; the remainder is the mesh of 12 elements and second-order terms).
TEST(ChandraBoxStatic, WithFreeRootWarpingTheModelIsTheLinearBeamWithinPointTwoPercent) {
  for (const char* name : {"CUS (15)6", "CAS 15"}) {
    const SpecimenResult& r = results().at(name);
    const Response t = model_response(r.section, kZero, kUnitTorque, false);
    const Response f = model_response(r.section, kUnitFlap, kZero, false);
    EXPECT_LT(test::rel_err(t.twist15, r.linear.torque.twist15), 2e-3) << name << " " << t.twist15;
    EXPECT_LT(test::rel_err(t.twistL, r.linear.torque.twistL), 2e-3) << name << " " << t.twistL;
    EXPECT_LT(test::rel_err(f.slopeL, r.linear.flap.slopeL), 2e-3) << name << " " << f.slopeL;
    if (std::string(name) == "CAS 15") {
      EXPECT_LT(test::rel_err(f.twistL, r.linear.flap.twistL), 2e-3) << name << " " << f.twistL;
    }
    // and the restraint stiffens the twist, never softens it
    EXPECT_LT(std::abs(r.model.torque.twist15), std::abs(t.twist15)) << name;
  }
}

// Against the measurements: within 15 %, the scatter of these experiments (specimen-to-specimen
// and reading of the published figures, about +-5 % of that alone), except three values listed
// below with the reason; those are held to the documented discrepancy instead so that a change
// of the model that moves them is seen.
TEST(ChandraBoxStatic, TwistAndSlopeWithinTheExperimentsScatter) {
  const auto data = test::load_json("beams/chandra_box_static.json");
  const auto& cus = data["CUS_L/d=56"];
  const auto& cas = data["CAS_L/d=56_top_bottom_(theta)6_sides_(theta/-theta)3"];
  std::vector<Row> rows;
  auto R = [](const char* n) -> const Loads& { return results().at(n).model; };
  for (const char* n : {"(15)6", "(0/30)3", "(0/45)3"}) {
    const Loads& m = R((std::string("CUS ") + n).c_str());
    const auto& d = cus[n];
    rows.push_back({std::string("CUS ") + n, "twist(15) per unit torque", d["twist_at_x15_per_unit_torque"], m.torque.twist15});
    rows.push_back({std::string("CUS ") + n, "twist(15) per unit axial force", d["twist_at_x15_per_unit_axial_force"], m.axial.twist15});
    rows.push_back({std::string("CUS ") + n, "tip slope per unit tip load", d["tip_bending_slope_per_unit_tip_bending_load"], m.flap.slopeL});
  }
  // Known outlier (data note): the measured torsional twist of the (0/30)3 box is about 25 %
  // above every published analysis; it is 38 % above ROTA's (ROTA's twist is about 10 % below the
  // measured one for the other two CUS boxes). Held to: measured 20 to 45 % above ROTA.
  except(rows, "CUS (0/30)3", "twist(15) per unit torque", 1.0 / 1.45 - 1.0, 1.0 / 1.20 - 1.0,
         "known (0/30)3 torsion outlier");
  rows.push_back({"cross-ply (0/90)3", "tip slope per unit tip load", data["cross_ply_(0/90)3"]["L/d=56_tip_bending_slope_per_unit_tip_load"],
                  R("cross-ply (0/90)3").flap.slopeL});
  for (const char* th : {"15", "30"}) {
    const Loads& m = R((std::string("CAS ") + th).c_str());
    const auto& d = cas[std::string("theta=") + th];
    const std::string n = std::string("CAS ") + th;
    rows.push_back({n, "tip slope per unit tip load", d["tip_bending_slope_per_unit_tip_bending_load"], m.flap.slopeL});
    rows.push_back({n, "tip twist per unit tip load", d["tip_twist_per_unit_tip_bending_load"], m.flap.twistL});
    rows.push_back({n, "twist(15) per unit torque", d["twist_at_x15_per_unit_torque"], m.torque.twist15});
    rows.push_back({n, "slope(15) per unit torque", d["bending_slope_at_x15_per_unit_torque"], m.torque.slope15});
  }
  // CAS 30, slope per unit torque: ROTA is 22 % above. The measured pair is inconsistent with
  // any linear beam: for a uniform beam slope(15)/15 per unit torque and tip twist/(L^2/2) per
  // unit tip load are both the flap-torsion compliance (C45 = C54, Maxwell-Betti; the shear-
  // torsion terms that could separate them vanish for these boxes), and the data give 2.93e-5
  // and 3.60e-5 (ratio 0.81); ROTA gives 3.56e-5 for both and matches the second within 1.1 %.
  // Held to: 15 to 30 % above.
  except(rows, "CAS 30", "slope(15) per unit torque", 0.15, 0.30, "CAS 30: measured pair violates reciprocity");
  {
    const Loads& m = R("CAS 45");
    const auto& d = cas["theta=45"];
    rows.push_back({"CAS 45", "slope(25) per unit tip load", d["bending_slope_at_x25_per_unit_tip_bending_load"], m.flap.slope25});
    // CAS 45 flapwise slope: ROTA is 16 % above (more flexible than the specimen). A thin-wall
    // hand estimate with zero shear flow in the walls (EI_eff = 2 E_x(45) t b (d/2)^2 + the
    // [+-45]3 side walls) gives EI - K45^2/GJ within 0.6 % of ROTA's, so the section is as
    // analysed; the clamp, which in the specimen also restrains the coupled wall shear near
    // the root, is the likely cause (not modelled). Held to: 10 to 25 % above; reported.
    except(rows, "CAS 45", "slope(25) per unit tip load", 0.10, 0.25, "CAS 45 flapwise slope, 16 % high");
    rows.push_back({"CAS 45", "twist(25) per unit tip load", d["twist_at_x25_per_unit_tip_bending_load"], m.flap.twist25});
    rows.push_back({"CAS 45", "twist(15) per unit torque", d["twist_at_x15_per_unit_torque"], m.torque.twist15});
    rows.push_back({"CAS 45", "slope(15) per unit torque", d["bending_slope_at_x15_per_unit_torque"], m.torque.slope15});
  }
  int checked = 0;
  for (const Row& r : rows) {
    const double e = (std::abs(r.rota) - r.measured) / r.measured;
    std::printf("  %-18s %-31s measured %.3e  ROTA %.4e  %+6.1f %%%s%s\n", r.specimen.c_str(), r.quantity.c_str(),
                r.measured, std::abs(r.rota), 100 * e, r.exception ? "  excepted: " : "", r.exception ? r.exception : "");
    EXPECT_GT(e, r.lo) << r.specimen << " " << r.quantity << ": measured " << r.measured << ", ROTA " << r.rota;
    EXPECT_LT(e, r.hi) << r.specimen << " " << r.quantity << ": measured " << r.measured << ", ROTA " << r.rota;
    if (!r.exception) ++checked;
  }
  EXPECT_EQ(checked, 19);  // every other measured value is held to the 15 %
}

// The reciprocity the CAS 30 exception rests on, in the model: the flap-torsion compliance from
// the torque case (slope(15)/15) and from the bending case (tip twist / (L^2/2)) agree within
// 0.5 % for every CAS box (observed 1e-4: the warping restraint and second-order terms).
TEST(ChandraBoxStatic, FlapTorsionCouplingIsReciprocalInTheModel) {
  for (const char* n : {"CAS 15", "CAS 30", "CAS 45"}) {
    const Loads& m = results().at(n).model;
    const double from_torque = m.torque.slope15 / 15.0, from_bending = m.flap.twistL / (0.5 * kLength * kLength);
    EXPECT_LT(test::rel_err(from_torque, from_bending), 5e-3) << n << ": " << from_torque << " vs " << from_bending;
  }
}
