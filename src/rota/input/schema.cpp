// The declaration of the case-file schema and its Markdown reference page.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "rota/input/schema.hpp"

#include "rota/input/json_text.hpp"

namespace rota::input {
namespace {

using T = FieldType;
using C = Constraint;

Field req(std::string key, T type, C constraint, std::string description) {
  Field f;
  f.key = std::move(key);
  f.type = type;
  f.required = true;
  f.constraint = constraint;
  f.description = std::move(description);
  return f;
}
Field opt(std::string key, T type, Json value, C constraint, std::string description) {
  Field f = req(std::move(key), type, constraint, std::move(description));
  f.required = false;
  f.default_value = std::move(value);
  return f;
}
// An optional field whose default follows from other fields.
Field derived(std::string key, T type, std::string note, C constraint, std::string description) {
  Field f = req(std::move(key), type, constraint, std::move(description));
  f.required = false;
  f.default_note = std::move(note);
  return f;
}
Field one_of(Field f, std::vector<std::string> choices) {
  f.constraint = C::one_of;
  f.choices = std::move(choices);
  return f;
}
// A field that also accepts one of `w` in place of a value of its type.
Field words(Field f, std::vector<std::string> w) {
  f.words = std::move(w);
  return f;
}
Field items(Field f, T item, std::string kind, C item_constraint = C::none) {
  f.item = item;
  f.item_kind = std::move(kind);
  f.item_constraint = item_constraint;
  return f;
}
// A field that also accepts a value of type `other` (described as `kind`), read by its reader.
Field or_type(Field f, T other, std::string kind) {
  f.or_type = other;
  f.or_kind = std::move(kind);
  return f;
}
// A list of exactly three numbers, e.g. a force [F1, F2, F3].
Field vec3(std::string key, std::string description) {
  Field f = one_of(opt(std::move(key), T::list, Json::array({0.0, 0.0, 0.0}), C::none,
                       std::move(description)),
                   {"3"});
  f.item = T::number;
  return f;
}

const char* kPlyList = "ply";

std::vector<ObjectSchema> build() {
  std::vector<ObjectSchema> s;
  s.push_back({"case", "The whole case file (the root map).",
               {one_of(req("rota", T::integer, C::none, "schema version of the case file"), {"1"}),
                one_of(req("units", T::string, C::none,
                           "SI: N, m, s, kg. US: lb, in, s, mass in lb s^2/in. Numbers are used as "
                           "given (no conversion); outputs are labelled with these units"),
                       {"SI", "US"}),
                opt("title", T::string, "", C::none, "free text describing the case"),
                items(opt("materials", T::map, Json::object(), C::non_empty, "named materials"), T::map,
                      "isotropic material or orthotropic material"),
                items(opt("sections", T::map, Json::object(), C::non_empty,
                          "named cross sections; names are used in output file names "
                          "(letters, digits, `_`, `-`, `.`)"),
                      T::map, "section (box, rectangle, tube, contour or mesh)"),
                items(derived("rotor", T::map, "none", C::none,
                              "the rotor the blade turns with (required with `blade`)"),
                      T::map, "rotor"),
                items(derived("blade", T::map, "none", C::none,
                              "the blade as a rotating beam (`rota static`, `rota modes`, `rota fan`)"),
                      T::map, "blade"),
                items(opt("loads", T::map, Json::object(), C::none,
                          "applied loads on the blade; every key has a default (none)"),
                      T::map, "loads"),
                items(opt("modes", T::map, Json::object(), C::none,
                          "settings of the free-vibration analysis; every key has a default"),
                      T::map, "modes"),
                items(derived("aero", T::map, "none", C::none,
                              "the blade's aerodynamics (required by `rota hover`)"),
                      T::map, "aero"),
                items(opt("hover", T::map, Json::object(), C::none,
                          "the hover condition of `rota hover`: collective or thrust, inflow"),
                      T::map, "hover"),
                items(opt("stability", T::map, Json::object(), C::none,
                          "settings of the aeroelastic stability analysis; every key has a default"),
                      T::map, "stability"),
                items(derived("flight", T::map, "none", C::none,
                              "the forward-flight condition of `rota trim` and `rota floquet`"),
                      T::map, "flight"),
                items(opt("solution", T::map, Json::object(), C::none,
                          "settings of the forward-flight solution; every key has a default"),
                      T::map, "solution"),
                items(derived("optimization", T::map, "none", C::none,
                              "the structural optimization of `rota optimize`: design variables, objective, "
                              "constraints"),
                      T::map, "optimization")},
               "A case needs `sections`, a `blade`, or both; `materials` is needed by the sections. "
               "`rotor` is required with `blade`; `rotor`, `loads`, `modes`, `aero`, `hover` and "
               "`stability` need a `blade`; `hover`, `stability` and `flight` need `aero`; `optimization` needs `flight`."});
  s.push_back({"isotropic material", "A material with key `E` is isotropic.",
               {req("E", T::number, C::positive, "Young's modulus [F/L^2]"),
                derived("nu", T::number, "from E and G: E/(2G) - 1", C::poisson,
                        "Poisson ratio (-1 < nu < 0.5)"),
                derived("G", T::number, "from E and nu: E/(2(1+nu))", C::positive,
                        "shear modulus [F/L^2]"),
                opt("rho", T::number, 0.0, C::non_negative, "density [M/L^3]")},
               "Give `nu` or `G`, not both."});
  s.push_back(
      {"orthotropic material",
       "A material with key `E1` is orthotropic; 1 is the fibre direction, 2 transverse in the ply "
       "plane, 3 the ply normal. nu_ij = -eps_j/eps_i under a stress sigma_i.",
       {req("E1", T::number, C::positive, "modulus along the fibre [F/L^2]"),
        req("E2", T::number, C::positive, "transverse modulus in the ply plane [F/L^2]"),
        derived("E3", T::number, "= E2", C::positive, "modulus through the thickness [F/L^2]"),
        req("G12", T::number, C::positive, "in-plane shear modulus [F/L^2]"),
        derived("G13", T::number, "= G12", C::positive, "transverse shear modulus 13 [F/L^2]"),
        derived("G23", T::number, "= E2/(2(1+nu23))", C::positive,
                "transverse shear modulus 23 [F/L^2]"),
        req("nu12", T::number, C::none, "major in-plane Poisson ratio"),
        derived("nu13", T::number, "= nu12", C::none, "Poisson ratio 13"),
        derived("nu23", T::number, "= E2/(2 G23) - 1", C::none, "Poisson ratio 23"),
        opt("rho", T::number, 0.0, C::non_negative, "density [M/L^3]")},
       "Give at least one of `G23` and `nu23`; the missing one follows from transverse isotropy "
       "G23 = E2/(2(1+nu23)). The stiffness must be positive definite (for example |nu12| < "
       "sqrt(E1/E2))."});
  s.push_back({"ply", "One ply of a laminated wall.",
               {req("material", T::string, C::non_empty, "name of a material"),
                req("thickness", T::number, C::positive, "ply thickness [L]"),
                opt("angle", T::number, 0.0, C::none,
                    "fibre angle [deg] in the wall plane, from the beam axis x1 toward the contour "
                    "direction s (s counter-clockwise seen from the blade tip)"),
                opt("repeat", T::integer, 1, C::at_least_one,
                    "number of identical consecutive plies this entry stands for")},
               "Lists of plies run from the outer surface inward (box, tube), from the left face to "
               "the right face (web), from the right-hand side of the direction of travel (contour)."});
  s.push_back({"mesh density", "Optional key `mesh` of every section.",
               {one_of(opt("order", T::integer, 2, C::none,
                           "element order: 1 for 4-node, 2 for 8-node quadrilaterals"),
                       {"1", "2"}),
                opt("elements_per_ply", T::integer, 1, C::at_least_one,
                    "elements through the thickness of each ply (at most 20)"),
                opt("element_size", T::number, 0.0, C::non_negative,
                    "target element length along the walls, or of the rectangle's elements [L]; "
                    "0: automatic (twice the wall thickness; rectangle: shorter side / 10)"),
                opt("divisions", T::integer, 0, C::non_negative,
                    "rectangle: elements per side, overriding element_size (at most 1000); 0: automatic")},
               "For `type: mesh` the elements are used as given: only `order` may be given and it "
               "must match the elements' node count. To keep meshes solvable, `element_size` must "
               "be at least 1/2000 of the section's largest dimension, and a generated mesh has at most "
               "200000 elements, estimated from the lengths before meshing (along a wall its length over the "
               "element size, at least 4; through the thickness the plies times `elements_per_ply`): a length "
               "typed in the wrong unit (`width: 100` in an SI case) or a wall 1e-9 thick is refused at the key "
               "that drives the count, with the length that would fit."});

  s.push_back({"reference", "Optional key `reference` of every section: the point and axes about which the "
               "stiffness, compliance, classical stiffness and mass matrix are reported.",
               {words(opt("point", T::vec2, "origin", C::none,
                          "reference point: the section origin, one of the section's centres, or "
                          "coordinates in the section axes [L]"),
                      {"origin", "shear_center", "tension_center", "mass_center"}),
                words(opt("axes", T::number, "section", C::none,
                          "reference axes: the section axes, the principal bending axes "
                          "(`principal_axis_deg` of the result), or an angle [deg] from x2 toward x3"),
                      {"section", "principal"})},
               "The centres (`shear_center`, `tension_center`, `mass_center`) are always reported in "
               "section coordinates. A point given by its coordinates must lie within 1e6 times the "
               "section's size of its centre (farther, the matrices would lose every digit). On the command line `rota section --about POINT --axes AXES` "
               "overrides both keys for every section."});

  auto common = [](std::string type) {
    return std::vector<Field>{
        one_of(req("type", T::string, C::none, "section type"), {std::move(type)}),
        items(opt("mesh", T::map, Json::object(), C::none, "mesh density; every key has a default"), T::map,
              "mesh density"),
        items(opt("reference", T::map, Json::object(), C::none,
                  "reference point and axes of the reported matrices; every key has a default"),
              T::map, "reference")};
  };
  auto with = [](std::vector<Field> a, std::vector<Field> b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  s.push_back({"box section",
               "Thin-walled rectangular box centred at the origin, outer dimensions, optional "
               "vertical webs (multi-cell box).",
               with(common("box"),
                    {req("width", T::number, C::positive, "outer width along x2 (chordwise) [L]"),
                     req("height", T::number, C::positive, "outer height along x3 (flapwise) [L]"),
                     items(req("walls", T::map, C::none, "the wall layups"), T::map, "box walls"),
                     items(opt("webs", T::list, Json::array(), C::none, "vertical webs"), T::map,
                           "web")}),
               "Top + bottom walls must be thinner than the height, left + right thinner than the "
               "width; webs must lie inside the inner box and must not overlap."});
  s.push_back({"box walls", "Layups of the four walls of a box, each a list of plies.",
               {items(derived("all", T::list, "none", C::non_empty, "layup of all four walls"),
                      T::map, kPlyList),
                items(derived("top", T::list, "= all", C::non_empty, "layup of the top wall"),
                      T::map, kPlyList),
                items(derived("bottom", T::list, "= all", C::non_empty, "layup of the bottom wall"),
                      T::map, kPlyList),
                items(derived("left", T::list, "= all", C::non_empty, "layup of the left wall"),
                      T::map, kPlyList),
                items(derived("right", T::list, "= all", C::non_empty, "layup of the right wall"),
                      T::map, kPlyList)},
               "Either `all` alone, or all four of `top`, `bottom`, `left`, `right`."});
  s.push_back({"web", "A vertical web of a box, from the inner top to the inner bottom wall.",
               {req("x2", T::number, C::none, "position of the web mid-plane [L]"),
                items(req("plies", T::list, C::non_empty, "web layup"), T::map, kPlyList)},
               ""});
  s.push_back({"rectangle section", "Solid rectangle of one material centred at the origin.",
               with(common("rectangle"),
                    {req("width", T::number, C::positive, "width along x2 [L]"),
                     req("height", T::number, C::positive, "height along x3 [L]"),
                     req("material", T::string, C::non_empty, "name of a material"),
                     opt("angle", T::number, 0.0, C::none,
                         "fibre angle [deg], rotating the fibre from x1 toward x2")}),
               ""});
  s.push_back({"tube section", "Circular tube centred at the origin.",
               with(common("tube"),
                    {req("outer_radius", T::number, C::positive, "outer radius [L]"),
                     items(req("plies", T::list, C::non_empty, "layup, outer surface inward"),
                           T::map, kPlyList)}),
               "The plies must be thinner in total than the outer radius."});
  s.push_back({"contour section",
               "A wall given by its mid-line: line and arc segments joined end to end, each with "
               "its ply stack centred on the mid-line.",
               with(common("contour"),
                    {opt("closed", T::boolean, false, C::none,
                         "true when the last segment ends where the first starts"),
                     items(req("segments", T::list, C::non_empty, "the segments, in order"), T::map,
                           "contour segment")}),
               "Each segment must start where the previous one ends; a closed contour must end "
               "where it starts."});
  s.push_back({"contour segment", "One segment of a contour: exactly one of `line` or `arc`.",
               {items(derived("line", T::map, "none", C::none, "a straight segment"), T::map, "line"),
                items(derived("arc", T::map, "none", C::none, "a circular arc"), T::map, "arc"),
                items(req("plies", T::list, C::non_empty, "layup, from the right-hand side of the "
                                                          "direction of travel"),
                      T::map, kPlyList)},
               ""});
  s.push_back({"line", "A straight contour segment.",
               {req("from", T::vec2, C::none, "start point [x2, x3] [L]"),
                req("to", T::vec2, C::none, "end point [x2, x3] [L]")},
               "The two points must differ."});
  s.push_back({"arc", "A circular-arc contour segment, run from `from_deg` to `to_deg`.",
               {req("center", T::vec2, C::none, "centre [x2, x3] [L]"),
                req("radius", T::number, C::positive, "radius of the mid-line [L]"),
                req("from_deg", T::number, C::none, "start angle [deg] from x2 toward x3"),
                req("to_deg", T::number, C::none, "end angle [deg] from x2 toward x3")},
               "The sweep to_deg - from_deg must be non-zero and at most 360 degrees in size; half "
               "the ply stack must be thinner than the radius."});
  s.push_back({"mesh section", "A user-given finite-element mesh.",
               with(common("mesh"),
                    {items(req("nodes", T::list, C::non_empty,
                               "node coordinates [[x2, x3], ...] [L]; node ids count from 1"),
                           T::vec2, ""),
                     items(req("elements", T::list, C::non_empty, "the elements"), T::map,
                           "mesh element")}),
               ""});
  s.push_back({"mesh element", "One quadrilateral of a user mesh.",
               {items(one_of(req("nodes", T::list, C::none,
                                 "node ids (from 1): corners counter-clockwise, then for 8 nodes "
                                 "the mid-sides of edges 1-2, 2-3, 3-4, 4-1"),
                             {"4", "8"}),
                      T::integer, "", C::at_least_one),
                req("material", T::string, C::non_empty, "name of a material"),
                opt("angle", T::number, 0.0, C::none,
                    "fibre angle [deg], rotating the fibre from x1 toward x2")},
               "All elements of a mesh have the same number of nodes."});

  // ---- the rotor and the blade (beam model) ----
  s.push_back(
      {"rotor", "Key `rotor` of the case: the rotor the blade turns with.",
       {opt("blades", T::integer, 4, C::at_least_one,
            "number of blades, at most 64 (the analyses are of one blade; forward flight sums the blades' root loads)"),
        req("radius", T::number, C::positive,
            "R: hub centre to the blade tip, along the blade axis (the straight part and the tip, unrolled) [L]"),
        req("rpm", T::number, C::non_negative, "rotor speed [rev/min]"),
        opt("precone_deg", T::number, 0.0, C::none, "precone angle [deg], positive up"),
        opt("root_offset", T::number, 0.0, C::non_negative,
            "e: hub centre to the blade root, where the beam starts (at the hinges of an "
            "articulated blade) [L]"),
        opt("collective_deg", T::number, 0.0, C::none, "collective pitch [deg], positive nose up")},
       "radius > root_offset; |precone_deg| and |collective_deg| less than 90."});
  s.push_back(
      {"blade",
       "Key `blade` of the case: the blade as a beam along its elastic axis, the straight part from "
       "rotor.root_offset to rotor.radius - tip.length, then an optional swept tip of tip.length. "
       "Spanwise positions r are measured along the unrolled axis: r = root_offset + arc length, so "
       "r runs from root_offset to radius over the straight part and the tip. The properties are "
       "given either by spanwise `stations` or by `uniform` target frequencies.",
       {opt("elements", T::integer, 10, C::at_least_one,
            "beam elements of the straight part (at most 500)"),
        or_type(items(derived("pretwist_deg", T::map, "0 everywhere", C::none,
                              "built-in twist [deg]: linear from root (at root_offset) to tip (at "
                              "radius), or a table [[r, deg], ...] with r ascending, linear between "
                              "rows, constant beyond; the twist of the tip is that at the junction"),
                      T::map, "pretwist ends"),
                T::list, "list of [r, deg]"),
        items(derived("stations", T::list, "none", C::non_empty,
                      "spanwise section properties at radial stations r; linear between "
                      "stations, constant beyond the first and the last"),
              T::map, "station"),
        items(opt("tip", T::map, Json::object(), C::none,
                  "swept tip, the outer tip.length of the blade; every key has a default (no tip)"),
              T::map, "tip"),
        words(items(opt("root", T::map, "hingeless", C::none,
                        "root condition: clamped in flap and lag (`hingeless`), or a hinge for "
                        "flap and/or lag"),
                    T::map, "root hinges"),
              {"hingeless"}),
        items(derived("uniform", T::map, "none", C::none,
                      "a uniform blade tuned to rotating frequencies, instead of `stations`"),
              T::map, "uniform blade"),
        items(opt("options", T::map, Json::object(), C::none,
                  "model choices; every key has a default"),
              T::map, "model options")},
       "Give exactly one of `stations` and `uniform`. The stations cover the tip too (r from "
       "radius - tip.length to radius)."});
  s.push_back({"pretwist ends", "The linear form of `pretwist_deg`.",
               {opt("root", T::number, 0.0, C::none, "pretwist at r = root_offset [deg]"),
                opt("tip", T::number, 0.0, C::none, "pretwist at r = radius [deg]")},
               "The table form [[r, deg], ...] needs r ascending strictly, between root_offset and "
               "radius."});
  s.push_back(
      {"station",
       "One spanwise station: its properties about the elastic axis, in one of three forms.",
       {req("r", T::number, C::none,
            "spanwise position (root_offset + arc length along the axis), from root_offset to radius [L]"),
        derived("section", T::string, "none", C::non_empty,
                "name of a section of this case file, analysed once (properties moved to its shear "
                "centre)"),
        items(derived("properties", T::map, "none", C::none, "engineering properties"), T::map,
              "section properties"),
        items(derived("stiffness", T::list, "none", C::none,
                      "6x6 Timoshenko stiffness about the elastic axis, in the order of the section "
                      "output (extension, shear_x2, shear_x3, torsion, bending_x2, bending_x3)"),
              T::list, "6 rows of 6 numbers"),
        items(derived("mass_matrix", T::list, "none", C::none,
                      "6x6 mass matrix per unit length about the elastic axis, conjugate to [u1, u2, "
                      "u3, theta1, theta2, theta3] (the section output's layout)"),
              T::list, "6 rows of 6 numbers")},
       "Exactly one of `section`, `properties`, or `stiffness` with `mass_matrix`. The stiffness "
       "must be symmetric and positive definite, the mass matrix symmetric with a positive mass. "
       "The mass per length m must not be negligible against the axial stiffness EA: sqrt(EA/m), "
       "the axial wave speed, below 1e8 [L/s] (a section's materials need their `rho`). "
       "Stations are sorted by r, strictly ascending, with at least one."});
  s.push_back(
      {"section properties",
       "Engineering properties of a station, about the elastic axis (eta chordwise toward the "
       "leading edge = x2, zeta flapwise up = x3).",
       {req("EA", T::number, C::positive, "axial stiffness [F]"),
        req("GJ", T::number, C::positive, "torsional stiffness [F L^2]"),
        req("EI_flap", T::number, C::positive, "flapwise bending stiffness (about eta) [F L^2]"),
        req("EI_lag", T::number, C::positive, "lagwise bending stiffness (about zeta) [F L^2]"),
        req("mass", T::number, C::positive, "mass per unit length [M/L]"),
        req("k_m1", T::number, C::non_negative,
            "flapwise mass radius of gyration: int rho zeta^2 = mass k_m1^2 [L]"),
        req("k_m2", T::number, C::non_negative,
            "chordwise mass radius of gyration: int rho eta^2 = mass k_m2^2 [L]"),
        opt("GA_lag", T::number, 0.0, C::non_negative,
            "shear stiffness along eta [F]; 0: shear rigid"),
        opt("GA_flap", T::number, 0.0, C::non_negative,
            "shear stiffness along zeta [F]; 0: shear rigid"),
        opt("mass_centre", T::vec2, Json::array({0.0, 0.0}), C::none,
            "mass centre [eta, zeta] from the elastic axis [L]"),
        opt("tension_centre", T::vec2, Json::array({0.0, 0.0}), C::none,
            "tension centre [eta, zeta] from the elastic axis [L]"),
        opt("warping_stiffness", T::number, 0.0, C::non_negative,
            "restrained-warping stiffness E Gamma [F L^4]; 0: none"),
        opt("k_A", T::number, 0.0, C::non_negative,
            "tension-torsion radius: the modulus-weighted polar radius of gyration about the tension centre, "
            "int E r^2 dA = EA k_A^2 (torsion stiffened by T k_A^2) [L]; 0: (EI_flap + EI_lag) / EA")},
       ""});
  s.push_back({"tip", "Key `tip` of the blade: the outer part of the blade, straight, swept and drooped "
               "relative to the rest.",
               {opt("length", T::number, 0.0, C::non_negative, "tip length along its axis [L]; 0: no tip"),
                opt("sweep_deg", T::number, 0.0, C::none,
                    "sweep angle [deg], positive aft (toward the trailing edge)"),
                opt("anhedral_deg", T::number, 0.0, C::none, "anhedral angle [deg], positive up"),
                opt("elements", T::integer, 1, C::at_least_one, "beam elements of the tip (at most 100)")},
               "length < radius - root_offset (a straight part remains); |sweep_deg| and |anhedral_deg| "
               "less than 90."});
  s.push_back({"root hinges", "The map form of `root`: hinges at the blade root.",
               {items(derived("flap_hinge", T::map, "none (clamped in flap)", C::none, "flap hinge"),
                      T::map, "hinge"),
                items(derived("lag_hinge", T::map, "none (clamped in lag)", C::none, "lag hinge"),
                      T::map, "hinge")},
               ""});
  s.push_back({"hinge", "A flap or lag hinge at the blade root, with a spring and a damper.",
               {derived("offset", T::number, "= rotor.root_offset", C::non_negative,
                        "hub centre to the hinge [L]; must equal rotor.root_offset"),
                opt("spring", T::number, 0.0, C::non_negative, "hinge spring [F L/rad]"),
                opt("damper", T::number, 0.0, C::non_negative, "hinge damper [F L s/rad]")},
               "The beam starts at the hinge: a hinge offset other than rotor.root_offset is an error "
               "(set root_offset to the hinge offset)."});
  s.push_back(
      {"uniform blade",
       "Key `uniform` of the blade: one uniform section whose flap, lag and torsion stiffnesses are "
       "solved so that the first rotating frequencies of the model are the targets.",
       {req("flap_per_rev", T::number, C::positive, "first flap frequency [per rev]"),
        req("lag_per_rev", T::number, C::positive, "first lag frequency [per rev]"),
        req("torsion_per_rev", T::number, C::positive, "first torsion frequency [per rev]"),
        req("mass_per_length", T::number, C::positive, "mass per unit length [M/L]"),
        derived("radius_of_gyration", T::number, "= 0.025 rotor.radius", C::positive,
                "polar mass radius of gyration k_m (torsional inertia mass k_m^2) [L]"),
        opt("axial_to_flap", T::number, 0.0, C::non_negative,
            "EA / EI_flap [1/L^2]; 0: chosen by ROTA so that the axial mode is far above"),
        opt("k_A", T::number, 0.0, C::non_negative,
            "tension-torsion radius k_A (as in the section properties) [L]; GJ is tuned with the T k_A^2 "
            "it adds; 0: (EI_flap + EI_lag) / EA, small with the default EA (the decks of Hodges and "
            "Ormiston give k_A / k_m)")},
       "Needs rotor.rpm > 0. The default radius of gyration, k_m = 0.025 R, is the value of the "
       "uniform-blade studies of Hodges and Ormiston (NASA TN D-8192, 1976)."});
  s.push_back({"model options", "Key `options` of the blade: choices of the beam model.",
               {one_of(opt("root_shear", T::string, "exact", C::none,
                           "clamped root: `exact` keeps the root section in its plane (slope = shear "
                           "strain), `simple` sets slope and shear strain to 0"),
                       {"exact", "simple"}),
                one_of(opt("root_warping", T::string, "restrained", C::none,
                           "warping at the root: `restrained` (0) or `free`"),
                       {"restrained", "free"}),
                one_of(opt("tip_warping", T::string, "continuous", C::none,
                           "warping at the sweep junction: `continuous` or `free` (independent)"),
                       {"continuous", "free"})},
               ""});
  s.push_back({"loads", "Key `loads` of the case: loads applied to the blade, in the blade frame "
               "(1 outboard, 2 toward the leading edge, 3 up); they are scaled with the load steps.",
               {items(opt("tip", T::map, Json::object(), C::none, "loads at the blade tip"), T::map,
                      "tip loads"),
                items(opt("distributed", T::map, Json::object(), C::none,
                          "loads per unit length, uniform along the blade"),
                      T::map, "distributed loads")},
               ""});
  s.push_back({"tip loads", "A force and a moment at the tip end of the blade.",
               {vec3("force", "force [F1, F2, F3] [F]"), vec3("moment", "moment [M1, M2, M3] [F L]")},
               ""});
  s.push_back({"distributed loads", "A force per unit length, uniform along the blade.",
               {vec3("force", "force per length [f1, f2, f3] [F/L]")}, ""});
  s.push_back({"aero", "Key `aero` of the case: quasi-steady strip theory (Greenberg) along the whole blade.",
               {derived("chord", T::number, "from `solidity`", C::positive, "blade chord c [L]"),
                derived("solidity", T::number, "from `chord`", C::positive,
                        "rotor solidity sigma = N_b c / (pi R), instead of `chord`"),
                derived("chord_over_radius", T::number, "from `chord`", C::positive, "c / R, instead of `chord`"),
                derived("air_density", T::number, "from `lock_number`", C::positive, "air density rho [M/L^3]"),
                derived("lock_number", T::number, "from `air_density`", C::positive,
                        "Lock number gamma = rho a c R^4 / I_b (I_b = int m r^2 dr), instead of `air_density`"),
                opt("lift_slope", T::number, 2.0 * M_PI, C::positive, "lift-curve slope a, per radian"),
                opt("drag_coefficient", T::number, 0.01, C::non_negative, "profile drag coefficient C_d0"),
                opt("moment_coefficient", T::number, 0.0, C::none,
                    "moment coefficient C_m0 about the aerodynamic centre, nose up"),
                opt("ac_offset", T::number, 0.0, C::none,
                    "aerodynamic centre ahead of the elastic axis x_A [L]"),
                one_of(opt("reverse_flow", T::string, "pointwise", C::one_of,
                           "reverse-flow region: where U_eta < 0 (`pointwise`) or the circle "
                           "r/R + mu sin(psi) < 0 (`circle`); `none`: the attached-flow formulas "
                           "everywhere, as closed-form rigid-blade theory does (comparisons only)"),
                       {"pointwise", "circle", "none"}),
                opt("apparent_mass", T::boolean, true, C::none, "include the non-circulatory lift and moment")},
               "Give exactly one of `chord`, `solidity` and `chord_over_radius`, and exactly one of "
               "`air_density` and `lock_number`."});
  s.push_back({"hover", "Key `hover` of the case: the condition `rota hover` analyses.",
               {derived("collective_deg", T::number, "rotor.collective_deg", C::none,
                        "collective pitch at the blade root [deg]"),
                derived("ct_over_sigma", T::number, "none", C::none,
                        "thrust target C_T / sigma: the collective is trimmed to it"),
                derived("thrust_coefficient", T::number, "none", C::none,
                        "thrust target C_T = T / (rho pi R^2 (Omega R)^2), instead of `ct_over_sigma`"),
                one_of(opt("inflow", T::string, "momentum", C::one_of,
                           "uniform inflow from momentum theory (`momentum`, solved with the "
                           "equilibrium), `prescribed` (`inflow_ratio`), or `linear` (Drees; "
                           "uniform in hover)"),
                       {"momentum", "prescribed", "linear"}),
                derived("inflow_ratio", T::number, "none", C::none,
                        "prescribed inflow ratio lambda = v / (Omega R), positive down"),
                opt("max_iterations", T::integer, 40, C::at_least_one, "coupled Newton iterations")},
               "Give at most one of `collective_deg`, `ct_over_sigma` and `thrust_coefficient`; "
               "`inflow_ratio` is given exactly when `inflow: prescribed`."});
  s.push_back({"stability", "Key `stability` of the case: the linearized aeroelastic eigenproblem.",
               {one_of(opt("method", T::string, "full", C::one_of,
                           "`full` finite-element system or `modal` basis of rotating modes"),
                       {"full", "modal"}),
                opt("modes", T::integer, 6, C::at_least_one, "modal: rotating modes in the basis"),
                one_of(opt("axial", T::string, "kept", C::one_of,
                           "axial dofs `kept` as dynamic dofs, or by `substitution` (quasi-static)"),
                       {"kept", "substitution"}),
                opt("axial_modes", T::integer, 0, C::non_negative,
                    "modal: axial modes added to the basis (\"axial mode used\")"),
                opt("structural_damping", T::number, 0.0, C::non_negative,
                    "modal: viscous structural damping of every mode, fraction of critical, at most 1"),
                one_of(opt("solver", T::string, "automatic", C::one_of,
                           "full: `dense` (every eigenvalue), `arnoldi` (the lowest, by shift-invert "
                           "Arnoldi) or `automatic` (Arnoldi above 60 dynamic dofs)"),
                       {"automatic", "dense", "arnoldi"}),
                opt("eigenvalues", T::integer, 0, C::non_negative,
                    "full, Arnoldi: at least the lowest this many eigenvalues (by |s|)"),
                opt("max_frequency", T::number, 0.0, C::non_negative,
                    "full, Arnoldi: every eigenvalue with |s| up to this [per rev]")},
               "With Arnoldi and neither `eigenvalues` nor `max_frequency`: every eigenvalue up to 1.25 "
               "times the |s| of the 6th lowest mode (a complex pair, or two real eigenvalues); the dense "
               "solve when Arnoldi fails (docs/theory-hover.md)."});
  s.push_back({"flight", "Key `flight` of the case: steady level forward flight (NASA CR-4665).",
               {opt("advance_ratio", T::number, 0.3, C::non_negative, "mu = V cos(alpha_R) / (Omega R)"),
                opt("weight_coefficient", T::number, 0.005, C::positive,
                    "C_W = W / (rho pi R^2 (Omega R)^2), propulsive trim"),
                opt("flat_plate_area_ratio", T::number, 0.01, C::non_negative,
                    "fuselage equivalent flat-plate area over the disk area, f / (pi R^2)"),
                items(opt("cg", T::map, Json::object(), C::none,
                          "centre of gravity from the hub centre, in R (x aft, z up along the shaft)"),
                      T::map, "flight offset"),
                items(opt("drag_centre", T::map, Json::object(), C::none,
                          "fuselage centre of drag from the hub centre, in R"),
                      T::map, "flight offset"),
                words(opt("trim", T::map, "propulsive", C::none,
                          "`propulsive` (free flight: forces, pitch and roll moments, inflow), "
                          "`{wind_tunnel: {...}}` (wind tunnel trim) or `{controls: {...}}` (given controls)"),
                      {"propulsive"})},
               "Sign conventions: docs/theory-forward-flight.md."});
  s.push_back({"flight offset", "A point of the helicopter from the hub centre, in rotor radii.",
               {opt("x", T::number, 0.0, C::none, "aft along the shaft-normal direction [R]"),
                opt("z", T::number, 0.0, C::none, "up along the shaft [R] (the c.g. below the hub: z < 0)")},
               ""});
  s.push_back({"wind tunnel trim", "`flight.trim: {wind_tunnel: ...}`: given shaft angle; the collective "
               "and cyclics set a thrust and zero first-harmonic tip flapping.",
               {req("shaft_deg", T::number, C::none, "shaft angle alpha_R, positive tilted forward [deg]"),
                req("ct_over_sigma", T::number, C::none, "thrust target C_T / sigma")},
               ""});
  s.push_back({"given controls", "`flight.trim: {controls: ...}`: the controls are given; the inflow "
               "comes from momentum theory.",
               {req("collective_deg", T::number, C::none, "theta_0 at the blade root [deg]"),
                opt("cyclic_cos_deg", T::number, 0.0, C::none, "theta_1c [deg]"),
                opt("cyclic_sin_deg", T::number, 0.0, C::none, "theta_1s [deg]"),
                opt("shaft_deg", T::number, 0.0, C::none, "shaft angle alpha_R, positive forward [deg]")},
               ""});
  s.push_back({"solution", "Key `solution` of the case: the forward-flight solution (harmonic balance, Floquet).",
               {opt("modes", T::integer, 8, C::at_least_one, "rotating modes in vacuo in the basis"),
                opt("harmonics", T::integer, 6, C::at_least_one, "harmonics N_h of the periodic response"),
                opt("azimuths", T::integer, 0, C::non_negative,
                    "sampling azimuths of the balance, a multiple of the blade count, at most 10000; 0: a multiple of the "
                    "blade count >= max(24, 4 N_h + 4)"),
                one_of(opt("axial", T::string, "dofs", C::one_of,
                           "axial dofs as coordinates of their own (`dofs`) or only through the `modes`"),
                       {"dofs", "modes"}),
                opt("axial_modes", T::integer, 0, C::non_negative, "axial modes added to the basis"),
                opt("structural_damping", T::number, 0.0, C::non_negative,
                    "viscous structural damping of every mode, fraction of critical, at most 1"),
                opt("max_iterations", T::integer, 30, C::at_least_one, "Newton iterations of the coupled trim"),
                opt("continuation", T::boolean, true, C::none,
                    "when the direct solution fails, step the advance ratio up from hover"),
                one_of(opt("floquet_integrator", T::string, "automatic", C::one_of,
                           "integrator of the Floquet monodromy: `rk4`, `magnus` (fourth-order exponential, "
                           "for bases with modes far above the rotor's) or `automatic` (RK4 unless its rule "
                           "asks more than 20000 steps per rev)"),
                       {"automatic", "rk4", "magnus"}),
                opt("floquet_steps", T::integer, 0, C::non_negative,
                    "steps per rev of the Floquet monodromy, at most 100000; 0: automatic"),
                opt("floquet_samples", T::integer, 24, C::non_negative,
                    "azimuths where the blade is linearized for Floquet, A(psi) interpolated between "
                    "them (trigonometric), at most 10000; 0: at every RK4 node (slow, the reference)")},
               ""});
  s.push_back({"optimization", "Key `optimization` of the case: the blade design of lowest vibratory hub loads "
               "in forward flight under frequency and stability constraints (`rota optimize`, docs/optimization.md).",
               {items(req("design_variables", T::list, C::non_empty, "the numbers of the case the optimizer varies"),
                      T::map, "design variable"),
                items(req("objective", T::map, C::none, "the vibratory hub loads to minimize"), T::map, "objective"),
                items(opt("constraints", T::list, Json::array(), C::none, "constraints on the design, each g <= 0"),
                      T::map, "constraint"),
                items(opt("optimizer", T::map, Json::object(), C::none, "the algorithm and its settings"), T::map,
                      "optimizer")},
               ""});
  s.push_back({"design variable", "An item of `optimization.design_variables`.",
               {req("name", T::string, C::non_empty, "the variable's name in the outputs (letters, digits, `_`, `-`)"),
                req("path", T::string, C::non_empty,
                    "the case number(s) it sets, as `rota sweep --param` (comma-separated, `-` for the opposite "
                    "sign, `*` for every item)"),
                req("lower", T::number, C::none, "lower bound [the number's unit]"),
                req("upper", T::number, C::none, "upper bound"),
                derived("initial", T::number, "the case's value", C::none, "the baseline value"),
                derived("scale", T::number, "(upper - lower) / 10", C::positive,
                        "the optimizer's unit of the variable (its steps and tolerance are relative to it)")},
               "lower < upper, and lower <= initial <= upper."});
  s.push_back({"objective", "Key `optimization.objective`: the N_b/rev (or another harmonic's) hub loads, "
               "nondimensional, relative to the baseline design.",
               {words(opt("hub_loads", T::map, "J1", C::none,
                          "`J1`: |hub shears| / baseline; `J2`: (|shears| + |moments|) / baseline; or "
                          "`{weights: {Fx: 1, ...}}`: sum w A^2 / baseline"),
                      {"J1", "J2"}),
                derived("harmonic", T::integer, "the blade count", C::at_least_one,
                        "the harmonic of the rotor speed whose hub loads are minimized"),
                items(opt("conditions", T::list, Json::array(), C::none,
                          "flight conditions of a multi-point objective (default: the case's `flight` alone)"),
                      T::map, "optimization condition")},
               "With several conditions the objective is the weighted sum of each condition's measure over the "
               "baseline's."});
  s.push_back({"hub-load weights", "`hub_loads: {weights: ...}`: the weight of each nondimensional hub-load "
               "amplitude A (fixed frame).",
               {opt("Fx", T::number, 0.0, C::non_negative, "weight of the longitudinal shear"),
                opt("Fy", T::number, 0.0, C::non_negative, "weight of the lateral shear"),
                opt("Fz", T::number, 0.0, C::non_negative, "weight of the vertical shear"),
                opt("Mx", T::number, 0.0, C::non_negative, "weight of the rolling moment"),
                opt("My", T::number, 0.0, C::non_negative, "weight of the pitching moment"),
                opt("Mz", T::number, 0.0, C::non_negative, "weight of the yawing moment")},
               "At least one weight is positive."});
  s.push_back({"optimization condition", "An item of `optimization.objective.conditions`.",
               {req("flight", T::map, C::none,
                    "keys of `flight` that replace the case's (e.g. `{advance_ratio: 0.2}`)"),
                opt("weight", T::number, 1.0, C::positive, "the condition's weight in the objective")},
               ""});
  s.push_back({"constraint", "An item of `optimization.constraints`: one of the keys below.",
               {items(derived("frequency", T::map, "none", C::none,
                              "a rotating frequency in vacuo kept in a band"),
                      T::map, "frequency constraint"),
                items(derived("floquet", T::map, "none", C::none,
                              "forward-flight stability at every condition (Floquet)"),
                      T::map, "floquet constraint"),
                items(derived("hover_stability", T::map, "none", C::none, "hover stability at a thrust"), T::map,
                      "hover stability constraint")},
               "Exactly one key per item."});
  s.push_back({"frequency constraint", "`{frequency: ...}`: the mode is followed from design to design by its "
               "shape (MAC with the baseline's mode of that label), not by its label.",
               {req("mode", T::string, C::non_empty, "the mode's label at the baseline design: 1L, 1F, 2F, 1T, ..."),
                derived("lower_per_rev", T::number, "none", C::positive, "lowest frequency allowed [/rev]"),
                derived("upper_per_rev", T::number, "none", C::positive, "highest frequency allowed [/rev]")},
               "At least one of the bounds; lower_per_rev < upper_per_rev."});
  s.push_back({"floquet constraint", "`{floquet: ...}`: every retained mode damped, at every flight condition "
               "(the envelope of the Floquet real parts, docs/optimization.md).",
               {req("max_real_per_rev", T::number, C::none, "largest real part allowed [/rev]; e.g. -0.005")},
               ""});
  s.push_back({"hover stability constraint", "`{hover_stability: ...}`: the hover eigenvalues of the modes "
               "the forward-flight basis retains, at a thrust.",
               {req("ct_over_sigma", T::number, C::positive, "the thrust C_T / sigma (the collective trimmed to it)"),
                req("max_real_per_rev", T::number, C::none, "largest real part allowed [/rev]")},
               ""});
  s.push_back({"optimizer", "Key `optimization.optimizer`.",
               {one_of(opt("algorithm", T::string, "slsqp", C::one_of,
                           "`slsqp`, `mma` (gradient-based, NLopt), `cobyla` (derivative-free, NLopt) or "
                           "`move-limits` (sequential linear programming within move limits)"),
                       {"slsqp", "mma", "cobyla", "move-limits"}),
                opt("max_iterations", T::integer, 40, C::at_least_one,
                    "iterations (NLopt: evaluations of the functions and gradients)"),
                opt("tolerance", T::number, 1.0e-4, C::positive, "relative change of the objective that stops it"),
                opt("move_limit", T::number, 0.2, C::positive, "move-limits: the largest step, a fraction of |x|"),
                opt("move_floor", T::number, 2.0, C::positive,
                    "move-limits: the move limit's absolute floor [the variable's unit], for variables near 0"),
                opt("ks_rho", T::number, 200.0, C::positive,
                    "stability envelope parameter [rev]: the envelope exceeds the largest real part by at most "
                    "ln(modes) / ks_rho")},
               ""});
  s.push_back({"modes", "Key `modes` of the case: the free-vibration analysis.",
               {opt("count", T::integer, 10, C::at_least_one,
                    "number of modes (`rota modes --count` overrides it; at most 200)"),
                opt("gyroscopic", T::boolean, true, C::none,
                    "include the Coriolis coupling of the rotating blade")},
               ""});
  return s;
}

std::string type_name(const Field& f) {
  auto base = [](T t) -> std::string {
    switch (t) {
      case T::number: return "number";
      case T::integer: return "integer";
      case T::string: return "string";
      case T::boolean: return "bool";
      case T::list: return "list";
      case T::map: return "map";
      case T::vec2: return "[x2, x3]";
    }
    return "?";
  };
  auto value = [&]() -> std::string {
    if (f.type == T::list) {
      if (!f.item_kind.empty()) return "list of " + f.item_kind;
      return "list of " + base(f.item);
    }
    if (f.type == T::map && !f.item_kind.empty()) {
      return f.key == "materials" || f.key == "sections" ? "map of name: " + f.item_kind
                                                         : f.item_kind;
    }
    return base(f.type);
  };
  std::string s;
  if (!f.words.empty()) {
    for (const std::string& w : f.words) s += "`" + w + "`, ";
    s.resize(s.size() - 2);
    s += " or " + (f.type == T::map || f.type == T::list ? value() : base(f.type));
  } else {
    s = value();
  }
  if (f.or_type) s += " or " + (f.or_kind.empty() ? base(*f.or_type) : f.or_kind);
  return s;
}

std::string constraint_text(const Field& f) {
  auto one = [&](C c) -> std::string {
    switch (c) {
      case C::none: return "";
      case C::positive: return "> 0";
      case C::non_negative: return ">= 0";
      case C::at_least_one: return ">= 1";
      case C::poisson: return "-1 < value < 0.5";
      case C::non_empty: return "not empty";
      case C::one_of: {
        std::string s = f.type == T::list ? "item count: " : "";
        for (std::size_t i = 0; i < f.choices.size(); ++i) {
          s += (i ? " or " : "") + (f.type == T::string ? "`" + f.choices[i] + "`" : f.choices[i]);
        }
        return s;
      }
    }
    return "";
  };
  std::string s = one(f.constraint);
  if (f.item_constraint != C::none) s += (s.empty() ? "" : "; ") + std::string("each ") + one(f.item_constraint);
  return s;
}

std::string default_text(const Field& f) {
  if (f.required) return "**required**";
  if (!f.default_note.empty()) return f.default_note;
  if (!f.words.empty() && f.default_value.is_string()) return "`" + f.default_value.get<std::string>() + "`";
  if (f.default_value.is_string()) return "`\"" + f.default_value.get<std::string>() + "\"`";
  return "`" + json_text(f.default_value, -1) + "`";
}

}  // namespace

const Field* ObjectSchema::find(std::string_view key) const {
  for (const Field& f : fields) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

const std::vector<ObjectSchema>& schemas() {
  static const std::vector<ObjectSchema> all = build();
  return all;
}

const ObjectSchema& schema(std::string_view kind) {
  for (const ObjectSchema& s : schemas()) {
    if (s.kind == kind) return s;
  }
  throw std::logic_error(fmt::format("schema: no object kind '{}'", kind));
}

std::string schema_markdown() {
  std::string md =
      "# Case-file reference\n\n"
      "Generated by `rota schema` from the schema declared in `src/rota/input/schema.cpp`; do not "
      "edit by hand (`make docs-ref` regenerates it). See docs/user-guide.md for an overview and "
      "a full example.\n\n"
      "Units: the numbers are used as given, in the system named by `units`. [F] force (N or lb), "
      "[L] length (m or in), [M] mass (kg or lb s^2/in), angles in degrees. Every number must be "
      "finite and written as a number: a quoted one (`rpm: \"383\"`) or one tagged `!!str` is a string, "
      "refused where a number is expected. A key not listed for an object is an error. List items are numbered from 1 in "
      "error messages.\n\n";
  for (const ObjectSchema& s : schemas()) {
    md += fmt::format("## {}\n\n{}\n\n", s.kind, s.description);
    md += "| key | type | default | constraint | description |\n|---|---|---|---|---|\n";
    for (const Field& f : s.fields) {
      md += fmt::format("| `{}` | {} | {} | {} | {} |\n", f.key, type_name(f), default_text(f),
                        constraint_text(f), f.description);
    }
    md += "\n";
    if (!s.rules.empty()) md += s.rules + "\n\n";
  }
  return md;
}

}  // namespace rota::input

// ---- Reading a YAML map through its schema -------------------------------------------------

namespace rota::input {
namespace {

// A value of the file as echoed in a message: at most 40 characters (a 10 MB number is not
// repeated whole), control and non-ASCII bytes as `?`.
std::string excerpt(std::string s) {
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return s;
}

bool yaml_special_float(const std::string& s) {
  static const char* forms[] = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF", "-.inf",
                                "-.Inf", "-.INF", ".nan", ".NaN", ".NAN"};
  for (const char* f : forms) {
    if (s == f) return true;
  }
  return false;
}

// A decimal number in YAML's plain form: [-+] digits [. digits] [e [-+] digits].
bool decimal_syntax(const std::string& s, bool integer_only) {
  std::size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (integer_only) return digits > 0 && i == n;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                         diag + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

[[noreturn]] void fail_at(const YAML::Node& node, const std::string& file, const std::string& path,
                          const std::string& message) {
  throw InputError(location(node, file), path.empty() ? message : path + ": " + message);
}

std::string choices_text(const std::vector<std::string>& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) s += (i ? (i + 1 == c.size() ? " or " : ", ") : "") + c[i];
  return s;
}

// Parses and checks one scalar of a number, integer, string or bool field (or list item).
void check_scalar(T type, C constraint, const std::vector<std::string>& choices,
                  const YAML::Node& v, const std::string& path, const std::string& file) {
  auto fail = [&](const std::string& m) { fail_at(v, file, path, m); };
  const std::string what = type == T::number ? "a number" : type == T::integer ? "an integer"
                         : type == T::string ? "a string" : "true or false";
  if (!v.IsScalar()) fail("must be " + what + ", got " + describe_node(v));
  const std::string& s = v.Scalar();
  const std::string shown = excerpt(s);
  if (type == T::string) {
    if (constraint == C::non_empty && s.empty()) fail("must be a non-empty string");
  } else if (type == T::boolean) {
    if (is_string_scalar(v) || (s != "true" && s != "false")) fail("must be true or false, got " + describe_node(v));
  } else {
    if (is_string_scalar(v)) fail("must be " + what + ", got " + describe_node(v));
    if (type == T::number && yaml_special_float(s)) fail("must be a finite number, got " + shown);
    if (!decimal_syntax(s, type == T::integer)) {
      fail("must be " + what + ", got " + describe_node(v));
    }
    errno = 0;
    const double x = std::strtod(s.c_str(), nullptr);
    if (!std::isfinite(x) || (errno == ERANGE && std::abs(x) > 1.0)) {
      fail("number " + shown + " is out of range (must be a finite number)");
    }
    if (type == T::integer && std::abs(x) > 2147483647.0) fail("integer " + shown + " is out of range");
    switch (constraint) {
      case C::positive:
        if (!(x > 0)) fail("must be a positive number, got " + shown);
        break;
      case C::non_negative:
        if (!(x >= 0)) fail("must be a non-negative number (>= 0), got " + shown);
        break;
      case C::at_least_one:
        if (!(x >= 1)) fail("must be an integer >= 1, got " + shown);
        break;
      case C::poisson:
        if (!(x > -1.0 && x < 0.5)) fail("must be a Poisson ratio in (-1, 0.5), got " + shown);
        break;
      default:
        break;
    }
  }
  if (constraint == C::one_of) {
    std::string canonical = s;
    if (type == T::integer) canonical = std::to_string(std::stoll(s));
    if (std::find(choices.begin(), choices.end(), canonical) == choices.end()) {
      fail("must be " + choices_text(choices) + ", got " + describe_node(v));
    }
  }
}

void check_vec2(const YAML::Node& v, const std::string& path, const std::string& file) {
  if (!v.IsSequence() || v.size() != 2) {
    fail_at(v, file, path, "must be a point [x2, x3] of two numbers, got " + describe_node(v));
  }
  check_scalar(T::number, C::none, {}, v[0], path + "[1]", file);
  check_scalar(T::number, C::none, {}, v[1], path + "[2]", file);
}

double to_number(const YAML::Node& v) { return std::strtod(v.Scalar().c_str(), nullptr); }

}  // namespace

double checked_number(const YAML::Node& node, const std::string& path, const std::string& file,
                      Constraint constraint) {
  check_scalar(T::number, constraint, {}, node, path, file);
  return to_number(node);
}

bool is_string_scalar(const YAML::Node& n) {
  // plain scalars have the non-specific tag "?", quoted ones "!"
  return n.IsScalar() && (n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str");
}

SourceLocation location(const YAML::Node& node, const std::string& file) {
  SourceLocation where{file, 0, 0};
  if (node.IsDefined()) {
    const YAML::Mark m = node.Mark();
    if (m.line >= 0) where.line = m.line + 1;
    if (m.column >= 0) where.column = m.column + 1;
  }
  return where;
}

std::string describe_node(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing (an empty value)";
  if (n.IsSequence()) return fmt::format("a list of {} items", n.size());
  if (n.IsMap()) return "a map";
  const std::string s = excerpt(n.Scalar());
  return is_string_scalar(n) ? "the string \"" + s + "\"" : "`" + s + "`";
}

Fields::Fields(const YAML::Node& node, std::string_view kind, std::string path, std::string file)
    : node_(node), schema_(&schema(kind)), path_(std::move(path)), file_(std::move(file)) {
  if (!node_.IsMap()) {
    fail_at(node_, file_, path_, "must be a map (" + schema_->kind + "), got " + describe_node(node_));
  }
  std::vector<std::pair<std::string, int>> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) fail_at(key, file_, path_, "keys must be plain names, got " + describe_node(key));
    const std::string& k = key.Scalar();
    for (const auto& [name, line] : seen) {
      if (name == k) {
        fail_at(key, file_, path_, fmt::format("duplicate key `{}` (first given at line {})", k, line));
      }
    }
    seen.emplace_back(k, location(key, file_).line);
    const Field* f = schema_->find(k);
    if (!f) {
      std::string hint, accepted;
      for (const Field& g : schema_->fields) {
        accepted += (accepted.empty() ? "" : ", ") + g.key;
        if (hint.empty() && edit_distance(k, g.key) <= (g.key.size() >= 4 ? 2u : 1u)) {
          hint = " (did you mean `" + g.key + "`?)";
        }
      }
      std::string shown = describe_node(key);
      fail_at(key, file_, path_,
              "unknown key " + shown + hint + " in " + schema_->kind + "; accepted keys: " + accepted);
    }
    // An empty value has no position of its own (yaml-cpp marks the next token): point at the key.
    if (it->second.IsNull()) {
      const std::string t = type_name(*f);
      const std::string expected = !f->words.empty()       ? t
                                 : f->type == T::boolean ? "true or false"
                                 : f->type == T::vec2    ? "a point " + t
                                 : f->type == T::integer ? "an " + t
                                                         : "a " + t;
      fail_at(key, file_, Fields::path(k), "must be " + expected + ", got nothing (an empty value)");
    }
    check_value(*f, it->second);
  }
  for (const Field& f : schema_->fields) {
    if (f.required && !node_[f.key].IsDefined()) {
      std::string c = constraint_text(f);
      fail_at(node_, file_, path_,
              fmt::format("missing required key `{}` ({}{}: {})", f.key, type_name(f),
                          c.empty() ? "" : ", " + c, f.description));
    }
  }
}

void Fields::check_value(const Field& f, const YAML::Node& v) const {
  const std::string p = path(f.key);
  if (f.or_type) {
    const bool other = *f.or_type == T::list ? v.IsSequence() : *f.or_type == T::map ? v.IsMap() : false;
    if (other) return;  // read and checked by the reader
    const bool main = f.type == T::list ? v.IsSequence() : f.type == T::map ? v.IsMap() : v.IsScalar();
    if (!main) fail_at(v, file_, p, "must be " + type_name(f) + ", got " + describe_node(v));
  }
  if (!f.words.empty()) {
    if (v.IsScalar() && std::find(f.words.begin(), f.words.end(), v.Scalar()) != f.words.end()) return;
    // Anything that is neither a keyword nor plainly meant as a value gets the whole choice.
    const bool meant_as_value =
        f.type == T::vec2  ? v.IsSequence() && v.size() == 2
        : f.type == T::map ? v.IsMap()
        : f.type == T::list
            ? v.IsSequence()
            : v.IsScalar() && !is_string_scalar(v) &&
                  (decimal_syntax(v.Scalar(), false) || yaml_special_float(v.Scalar()));
    if (!meant_as_value) {
      const std::string value = f.type == T::vec2 ? "a point [x2, x3] of two numbers"
                                : f.type == T::map ? "a map (" + (f.item_kind.empty() ? "map" : f.item_kind) + ")"
                                : f.type == T::list ? "a list"
                                                    : "a number";
      fail_at(v, file_, p,
              "must be " + choices_text(f.words) + ", or " + value + ", got " + describe_node(v));
    }
  }
  switch (f.type) {
    case T::number:
    case T::integer:
    case T::string:
    case T::boolean:
      check_scalar(f.type, f.constraint, f.choices, v, p, file_);
      return;
    case T::vec2:
      check_vec2(v, p, file_);
      return;
    case T::map:
      if (!v.IsMap()) fail_at(v, file_, p, "must be a map (" + type_name(f) + "), got " + describe_node(v));
      if (f.constraint == C::non_empty && v.size() == 0) fail_at(v, file_, p, "must not be empty");
      return;
    case T::list:
      if (!v.IsSequence()) fail_at(v, file_, p, "must be a list (" + type_name(f) + "), got " + describe_node(v));
      if (f.constraint == C::non_empty && v.size() == 0) fail_at(v, file_, p, "must not be empty");
      if (f.constraint == C::one_of &&
          std::find(f.choices.begin(), f.choices.end(), std::to_string(v.size())) == f.choices.end()) {
        fail_at(v, file_, p, fmt::format("must have {} items, got {}", choices_text(f.choices), v.size()));
      }
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string ip = fmt::format("{}[{}]", p, i + 1);
        if (f.item == T::vec2) check_vec2(v[i], ip, file_);
        else if (f.item != T::map && f.item != T::list) check_scalar(f.item, f.item_constraint, {}, v[i], ip, file_);
      }
      return;
  }
}

const Field& Fields::field(std::string_view key) const {
  const Field* f = schema_->find(key);
  if (!f) throw std::logic_error(fmt::format("schema {} has no field '{}'", schema_->kind, key));
  return *f;
}

bool Fields::has(std::string_view key) const {
  field(key);
  return node_[std::string(key)].IsDefined();
}

double Fields::number(std::string_view key) const {
  const Field& f = field(key);
  if (has(key)) return to_number(node_[f.key]);
  if (!f.default_value.is_number()) throw std::logic_error("no default for " + f.key);
  return f.default_value.get<double>();
}

int Fields::integer(std::string_view key) const {
  const Field& f = field(key);
  if (has(key)) return static_cast<int>(std::stoll(node_[f.key].Scalar()));
  if (!f.default_value.is_number_integer()) throw std::logic_error("no default for " + f.key);
  return f.default_value.get<int>();
}

std::string Fields::string(std::string_view key) const {
  const Field& f = field(key);
  if (has(key)) return node_[f.key].Scalar();
  if (!f.default_value.is_string()) throw std::logic_error("no default for " + f.key);
  return f.default_value.get<std::string>();
}

bool Fields::boolean(std::string_view key) const {
  const Field& f = field(key);
  if (has(key)) return node_[f.key].Scalar() == "true";
  if (!f.default_value.is_boolean()) throw std::logic_error("no default for " + f.key);
  return f.default_value.get<bool>();
}

Eigen::Vector2d Fields::vec2(std::string_view key) const {
  const Field& f = field(key);
  if (!has(key)) {
    if (!f.default_value.is_array() || f.default_value.size() != 2) throw std::logic_error("no default for " + f.key);
    return {f.default_value[0].get<double>(), f.default_value[1].get<double>()};
  }
  const YAML::Node v = node_[f.key];
  return {to_number(v[0]), to_number(v[1])};
}

std::vector<double> Fields::number_list(std::string_view key) const {
  const Field& f = field(key);
  std::vector<double> out;
  if (!has(key)) {
    if (!f.default_value.is_array()) throw std::logic_error("no default for " + f.key);
    for (const auto& x : f.default_value) out.push_back(x.get<double>());
    return out;
  }
  for (const YAML::Node& v : node_[f.key]) out.push_back(to_number(v));
  return out;
}

std::vector<Eigen::Vector2d> Fields::vec2_list(std::string_view key) const {
  std::vector<Eigen::Vector2d> out;
  for (const YAML::Node& v : node(key)) out.emplace_back(to_number(v[0]), to_number(v[1]));
  return out;
}

std::optional<std::string> Fields::word(std::string_view key) const {
  const Field& f = field(key);
  if (!has(key)) {
    if (f.default_value.is_string()) return f.default_value.get<std::string>();
    return std::nullopt;
  }
  const YAML::Node v = node_[f.key];
  if (v.IsScalar() && std::find(f.words.begin(), f.words.end(), v.Scalar()) != f.words.end()) return v.Scalar();
  return std::nullopt;
}

std::vector<int> Fields::integer_list(std::string_view key) const {
  std::vector<int> out;
  for (const YAML::Node& v : node(key)) out.push_back(static_cast<int>(std::stoll(v.Scalar())));
  return out;
}

YAML::Node Fields::node(std::string_view key) const {
  const Field& f = field(key);
  if (has(key)) return node_[f.key];
  return f.type == T::map ? YAML::Node(YAML::NodeType::Map) : YAML::Node(YAML::NodeType::Sequence);
}

std::string Fields::path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

SourceLocation Fields::where() const { return location(node_, file_); }

SourceLocation Fields::where(std::string_view key) const {
  return has(key) ? location(node_[std::string(key)], file_) : where();
}

void Fields::fail(std::string_view key, const std::string& message) const {
  throw InputError(where(key), path(key) + ": " + message);
}

void Fields::fail(const std::string& message) const {
  throw InputError(where(), path_.empty() ? message : path_ + ": " + message);
}

}  // namespace rota::input
