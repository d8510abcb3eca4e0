// The rotor and blade of a case file: reading them through the schema (schema.cpp), the rules
// that involve several fields, and the conversion into the structural model's input.
#include "rota/input/blade_case.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <map>

#include "rota/beam/section_link.hpp"
#include "rota/core/keyed_cache.hpp"
#include "rota/core/sha256.hpp"
#include "rota/input/schema.hpp"
#include "rota/input/section_cache.hpp"
#include "rota/section/section_mesh.hpp"
#include "rota/section/section_solver.hpp"

namespace rota::input {
namespace {

using beam::Matrix6;

// Positions along the blade are compared within this fraction of the radius.
constexpr double kLengthTolerance = 1e-6;

// A mass per length this small against the axial stiffness leaves the blade without inertia (its
// frequencies cannot be computed): an axial wave speed sqrt(EA / m) above 1e8 length units per
// second, beyond every material in SI (m/s) and US (in/s) units alike.
constexpr double kMaxWaveSpeedSquared = 1e16;

// Empty when the mass per length `m` is usable with axial stiffness `EA`, else why not.
std::string mass_problem(double EA, double m) {
  if (!(m > 0)) return fmt::format("the mass per length is {:g}; it must be positive", m);
  if (EA / m > kMaxWaveSpeedSquared)
    return fmt::format("the mass per length {:g} is zero for practical purposes against the axial stiffness "
                       "EA = {:g} (the axial wave speed sqrt(EA/m) would be {:.3g} length units per second, above "
                       "the {:g} of any material); the blade would have no inertia",
                       m, EA, std::sqrt(EA / m), std::sqrt(kMaxWaveSpeedSquared));
  return "";
}

// ---- 6x6 matrices ----

Matrix6 read_matrix(const Fields& st, const char* key) {
  const YAML::Node m = st.node(key);
  const std::string path = st.path(key);
  auto bad = [&](const YAML::Node& n, const std::string& p) {
    throw InputError(location(n, st.file()),
                     p + ": must be 6 lists of 6 finite numbers (a 6x6 matrix, row by row), got " +
                         describe_node(n));
  };
  if (m.size() != 6) bad(m, path);
  Matrix6 out;
  for (int i = 0; i < 6; ++i) {
    const YAML::Node row = m[std::size_t(i)];
    const std::string rp = fmt::format("{}[{}]", path, i + 1);
    if (!row.IsSequence() || row.size() != 6) bad(row, rp);
    for (int j = 0; j < 6; ++j) {
      out(i, j) = checked_number(row[std::size_t(j)], fmt::format("{}[{}]", rp, j + 1), st.file());
    }
  }
  return out;
}

// Entry (i, j) of the matrix at `key`, for error locations.
[[noreturn]] void fail_entry(const Fields& st, const char* key, int i, int j, const std::string& message) {
  const YAML::Node n = st.node(key)[std::size_t(i)][std::size_t(j)];
  throw InputError(location(n, st.file()), fmt::format("{}[{}][{}]: {}", st.path(key), i + 1, j + 1, message));
}

// Symmetric within the rounding of printed values (6 significant digits and more).
void check_symmetric(const Matrix6& K, const Fields& st, const char* key) {
  const double scale = K.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) {
      const double tol = 1e-5 * std::sqrt(std::abs(K(i, i) * K(j, j))) + 1e-12 * scale;
      if (std::abs(K(i, j) - K(j, i)) > tol) {
        fail_entry(st, key, j, i,
                   fmt::format("is {:g} but the symmetric entry [{}][{}] is {:g}; the matrix must be "
                               "symmetric", K(j, i), i + 1, j + 1, K(i, j)));
      }
    }
  }
}

// Smallest eigenvalue of D K D with D = diag(K)^-1/2 (scale-free; 1 for a diagonal matrix).
double scaled_min_eigenvalue(const Matrix6& K) {
  Eigen::Matrix<double, 6, 1> d;
  for (int i = 0; i < 6; ++i) d(i) = K(i, i) > 0 ? 1.0 / std::sqrt(K(i, i)) : 1.0;
  const Matrix6 S = d.asDiagonal() * K * d.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Matrix6>(S, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

Matrix6 read_stiffness(const Fields& st) {
  Matrix6 K = read_matrix(st, "stiffness");
  for (int i = 0; i < 6; ++i) {
    if (!(K(i, i) > 0)) {
      fail_entry(st, "stiffness", i, i,
                 fmt::format("is {:g}: the stiffness is not positive definite (every diagonal entry "
                             "must be positive)", K(i, i)));
    }
  }
  check_symmetric(K, st, "stiffness");
  K = (0.5 * (K + K.transpose())).eval();  // eval: K is on both sides
  const double lambda = scaled_min_eigenvalue(K);
  if (!(lambda > 1e-12)) {
    st.fail("stiffness", fmt::format("is not positive definite (smallest eigenvalue of "
                                     "diag(K)^-1/2 K diag(K)^-1/2: {:.3g}); a stiffness must store "
                                     "positive energy for every strain", lambda));
  }
  return K;
}

Matrix6 read_mass_matrix(const Fields& st) {
  Matrix6 M = read_matrix(st, "mass_matrix");
  if (!(M(0, 0) > 0)) fail_entry(st, "mass_matrix", 0, 0, fmt::format("is {:g}: the mass per length must be positive", M(0, 0)));
  for (int i = 0; i < 6; ++i) {
    if (M(i, i) < 0) fail_entry(st, "mass_matrix", i, i, fmt::format("is {:g}: diagonal entries must be >= 0", M(i, i)));
  }
  check_symmetric(M, st, "mass_matrix");
  M = (0.5 * (M + M.transpose())).eval();
  const double lambda = scaled_min_eigenvalue(M);
  if (lambda < -1e-8) {
    st.fail("mass_matrix", fmt::format("is not positive semi-definite (smallest eigenvalue of "
                                       "diag(M)^-1/2 M diag(M)^-1/2: {:.3g}): it would give a "
                                       "negative kinetic energy", lambda));
  }
  return M;
}

// ---- parts of the blade ----

beam::RotorInput read_rotor(const Fields& f) {
  beam::RotorInput r;
  r.blades = f.integer("blades");
  // the balance samples a multiple of the blade count, the hub loads sum the blades
  if (r.blades > kMaxBlades) f.fail("blades", fmt::format("is {}; at most {} allowed", r.blades, kMaxBlades));
  r.radius = f.number("radius");
  r.rpm = f.number("rpm");
  r.precone_deg = f.number("precone_deg");
  r.root_offset = f.number("root_offset");
  r.collective_deg = f.number("collective_deg");
  if (!(r.radius > r.root_offset)) {
    f.fail("radius", fmt::format("is {:g}, not greater than root_offset = {:g}; the blade runs from "
                                 "root_offset to radius", r.radius, r.root_offset));
  }
  for (const char* k : {"precone_deg", "collective_deg"}) {
    if (!(std::abs(f.number(k)) < 90)) f.fail(k, fmt::format("is {:g}; expected less than 90 in size", f.number(k)));
  }
  return r;
}

beam::TipInput read_tip(const Fields& f, const beam::RotorInput& rotor) {
  beam::TipInput t;
  t.length = f.number("length");
  t.sweep_deg = f.number("sweep_deg");
  t.anhedral_deg = f.number("anhedral_deg");
  t.elements = f.integer("elements");
  const double straight = rotor.radius - rotor.root_offset;
  if (!(t.length < straight)) {
    f.fail("length", fmt::format("is {:g}, not less than radius - root_offset = {:g}: no straight part "
                                 "would be left (the tip is the outer part of the blade, up to radius)",
                                 t.length, straight));
  }
  for (const char* k : {"sweep_deg", "anhedral_deg"}) {
    if (!(std::abs(f.number(k)) < 90)) f.fail(k, fmt::format("is {:g}; expected less than 90 in size", f.number(k)));
  }
  if (t.elements > kMaxTipElements) {
    f.fail("elements", fmt::format("is {}; at most {} allowed", t.elements, kMaxTipElements));
  }
  return t;
}

std::vector<Eigen::Vector2d> read_pretwist(const Fields& blade, const beam::RotorInput& rotor) {
  const double e = rotor.root_offset, R = rotor.radius;
  if (!blade.has("pretwist_deg")) return {{e, 0.0}, {R, 0.0}};
  const YAML::Node v = blade.node("pretwist_deg");
  if (v.IsMap()) {
    const Fields p(v, "pretwist ends", blade.path("pretwist_deg"), blade.file());
    return {{e, p.number("root")}, {R, p.number("tip")}};
  }
  const std::string path = blade.path("pretwist_deg");
  if (v.size() == 0) blade.fail("pretwist_deg", "must not be empty; give rows [r, deg] or {root, tip}");
  const double tol = kLengthTolerance * R, end = R;  // r is unrolled along the tip too
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const YAML::Node row = v[i];
    const std::string rp = fmt::format("{}[{}]", path, i + 1);
    if (!row.IsSequence() || row.size() != 2) {
      throw InputError(location(row, blade.file()),
                       rp + ": must be a row [r, deg] of two numbers, got " + describe_node(row));
    }
    double r = checked_number(row[0], rp + "[1]", blade.file());
    const double deg = checked_number(row[1], rp + "[2]", blade.file());
    if (r < e - tol || r > end + tol) {
      throw InputError(location(row[0], blade.file()),
                       fmt::format("{}[1]: r = {:g} is outside the blade (from rotor.root_offset = {:g} "
                                   "to rotor.radius = {:g})", rp, r, e, end));
    }
    r = std::clamp(r, e, end);
    if (!out.empty() && !(r > out.back().x())) {
      throw InputError(location(row[0], blade.file()),
                       fmt::format("{}[1]: r = {:g} is not greater than the previous row's {:g}; rows "
                                   "must be sorted by r, strictly ascending", rp, r, out.back().x()));
    }
    out.emplace_back(r, deg);
  }
  return out;
}

std::string section_names(const Case& c) {
  std::string s;
  for (const auto& x : c.sections) s += (s.empty() ? "" : ", ") + x.name;
  return s;
}

beam::EngineeringProperties read_properties(const Fields& p) {
  beam::EngineeringProperties e;
  e.EA = p.number("EA");
  e.GJ = p.number("GJ");
  e.EI_flap = p.number("EI_flap");
  e.EI_lag = p.number("EI_lag");
  e.mass = p.number("mass");
  e.k_m1 = p.number("k_m1");
  e.k_m2 = p.number("k_m2");
  e.GA_lag = p.number("GA_lag");
  e.GA_flap = p.number("GA_flap");
  e.mass_centre = p.vec2("mass_centre");
  e.tension_centre = p.vec2("tension_centre");
  e.warping_stiffness = p.number("warping_stiffness");
  e.k_A = p.number("k_A");
  if (const std::string why = mass_problem(e.EA, e.mass); !why.empty()) p.fail("mass", why);
  return e;
}

StationSpec read_station(const Fields& st, const Case& c) {
  StationSpec s;
  s.r = st.number("r");
  s.where = st.where();
  const bool matrices = st.has("stiffness") || st.has("mass_matrix");
  if (matrices && !(st.has("stiffness") && st.has("mass_matrix"))) {
    st.fail(st.has("stiffness") ? "stiffness" : "mass_matrix",
            "needs both `stiffness` and `mass_matrix`: a station given by matrices has both");
  }
  const int forms = int(st.has("section")) + int(st.has("properties")) + int(matrices);
  if (forms == 0) {
    st.fail("missing the station's properties: give exactly one of `section` (a section of this "
            "file), `properties` (engineering properties), or `stiffness` with `mass_matrix`");
  }
  if (forms > 1) {
    const char* second = st.has("section") && st.has("properties") ? "properties"
                         : st.has("stiffness")                     ? "stiffness"
                                                                   : "mass_matrix";
    st.fail(second, "is one form of a station's properties among several given; give exactly one "
                    "of `section`, `properties`, or `stiffness` with `mass_matrix`");
  }
  if (st.has("section")) {
    s.form = StationSpec::Form::section;
    s.section = st.string("section");
    if (!c.find_section(s.section)) {
      st.fail("section", c.sections.empty()
                             ? fmt::format("undefined section `{}`; this case file has no `sections`", s.section)
                             : fmt::format("undefined section `{}`; sections of this case: {}", s.section,
                                           section_names(c)));
    }
  } else if (st.has("properties")) {
    s.form = StationSpec::Form::properties;
    s.properties = read_properties(Fields(st.node("properties"), "section properties",
                                          st.path("properties"), st.file()));
  } else {
    s.form = StationSpec::Form::matrices;
    s.stiffness = read_stiffness(st);
    s.mass_matrix = read_mass_matrix(st);
    if (const std::string why = mass_problem(s.stiffness(0, 0), s.mass_matrix(0, 0)); !why.empty())
      fail_entry(st, "mass_matrix", 0, 0, why);
  }
  return s;
}

std::vector<StationSpec> read_stations(const Fields& blade, const Case& c, const beam::RotorInput& rotor) {
  std::vector<StationSpec> out;
  const YAML::Node list = blade.node("stations");
  const double tol = kLengthTolerance * rotor.radius;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Fields st(list[i], "station", fmt::format("{}[{}]", blade.path("stations"), i + 1), blade.file());
    StationSpec s = read_station(st, c);
    if (s.r < rotor.root_offset - tol || s.r > rotor.radius + tol) {
      st.fail("r", fmt::format("is {:g}, outside the blade: stations run from rotor.root_offset = {:g} "
                               "to rotor.radius = {:g}", s.r, rotor.root_offset, rotor.radius));
    }
    s.r = std::clamp(s.r, rotor.root_offset, rotor.radius);
    if (!out.empty() && !(s.r > out.back().r)) {
      st.fail("r", fmt::format("is {:g}, not greater than the previous station's r = {:g}; stations "
                               "must be sorted by r, strictly ascending", s.r, out.back().r));
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<beam::HingeInput> read_hinge(const Fields& root, const char* key, const beam::RotorInput& rotor) {
  if (!root.has(key)) return std::nullopt;
  const Fields h(root.node(key), "hinge", root.path(key), root.file());
  if (h.has("offset")) {
    const double offset = h.number("offset");
    if (std::abs(offset - rotor.root_offset) > kLengthTolerance * rotor.radius) {
      h.fail("offset", fmt::format("is {:g} but rotor.root_offset is {:g}; the beam starts at the "
                                   "hinge, so the hinge offset must equal rotor.root_offset (set "
                                   "rotor.root_offset: {:g}, or leave `offset` out)",
                                   offset, rotor.root_offset, offset));
    }
  }
  return beam::HingeInput{h.number("spring"), h.number("damper")};
}

beam::RootInput read_root(const Fields& blade, const beam::RotorInput& rotor) {
  beam::RootInput root;
  if (blade.word("root")) return root;  // hingeless
  const Fields f(blade.node("root"), "root hinges", blade.path("root"), blade.file());
  root.flap_hinge = read_hinge(f, "flap_hinge", rotor);
  root.lag_hinge = read_hinge(f, "lag_hinge", rotor);
  return root;
}

beam::ModelOptions read_options(const Fields& f) {
  beam::ModelOptions o;
  o.exact_root_shear = f.string("root_shear") == "exact";
  o.restrained_root_warping = f.string("root_warping") == "restrained";
  o.continuous_tip_warping = f.string("tip_warping") == "continuous";
  return o;
}

structure::UniformTarget read_uniform(const Fields& u, const Fields& rotor_fields, const beam::RotorInput& rotor) {
  if (!(rotor.rpm > 0)) {
    rotor_fields.fail("rpm", "is 0, but a `uniform` blade is tuned to frequencies per rev: it needs rpm > 0");
  }
  structure::UniformTarget t;
  t.flap_per_rev = u.number("flap_per_rev");
  t.lag_per_rev = u.number("lag_per_rev");
  t.torsion_per_rev = u.number("torsion_per_rev");
  t.mass_per_length = u.number("mass_per_length");
  t.radius_of_gyration = u.has("radius_of_gyration") ? u.number("radius_of_gyration")
                                                     : kDefaultRadiusOfGyration * rotor.radius;
  t.axial_to_flap = u.number("axial_to_flap");
  t.k_A = u.number("k_A");
  return t;
}

Eigen::Vector3d vec3(const Fields& f, const char* key) {
  const std::vector<double> v = f.number_list(key);
  return {v[0], v[1], v[2]};
}

beam::LoadInput read_loads(const Fields& f) {
  beam::LoadInput l;
  const Fields tip(f.node("tip"), "tip loads", f.path("tip"), f.file());
  l.tip_force = vec3(tip, "force");
  l.tip_moment = vec3(tip, "moment");
  const Fields dist(f.node("distributed"), "distributed loads", f.path("distributed"), f.file());
  l.distributed_force = vec3(dist, "force");
  return l;
}

}  // namespace

std::optional<BladeSpec> read_blade(const Case& c) {
  if (!c.root.IsMap()) return std::nullopt;
  const Fields root(c.root, "case", "", c.file);
  if (!root.has("blade")) {
    for (const char* k : {"rotor", "loads", "modes", "aero", "hover", "stability", "flight", "solution", "optimization"}) {
      if (root.has(k)) root.fail(k, "is given without a `blade`; it only applies to a blade");
    }
    return std::nullopt;
  }
  if (!root.has("rotor")) {
    root.fail("missing `rotor` (radius, rpm, root_offset, ...): a case with a `blade` needs its rotor");
  }
  BladeSpec s;
  const Fields rotor(root.node("rotor"), "rotor", "rotor", c.file);
  s.rotor = read_rotor(rotor);
  const Fields blade(root.node("blade"), "blade", "blade", c.file);
  s.blade.elements = blade.integer("elements");
  if (s.blade.elements > kMaxBladeElements) {
    blade.fail("elements", fmt::format("is {}; at most {} allowed", s.blade.elements, kMaxBladeElements));
  }
  s.blade.tip = read_tip(Fields(blade.node("tip"), "tip", blade.path("tip"), c.file), s.rotor);
  s.blade.pretwist = read_pretwist(blade, s.rotor);
  if (blade.has("stations") && blade.has("uniform")) {
    blade.fail("uniform", "cannot be combined with `stations`; give the blade's properties by "
                          "`stations` or by `uniform` target frequencies, not both");
  }
  if (blade.has("stations")) {
    s.stations = read_stations(blade, c, s.rotor);
  } else if (blade.has("uniform")) {
    s.uniform = read_uniform(Fields(blade.node("uniform"), "uniform blade", blade.path("uniform"), c.file),
                             rotor, s.rotor);
  } else {
    blade.fail("missing `stations` or `uniform`: give the blade's properties by spanwise `stations` "
               "or by `uniform` target frequencies");
  }
  s.blade.root = read_root(blade, s.rotor);
  s.blade.options = read_options(Fields(blade.node("options"), "model options", blade.path("options"), c.file));
  s.loads = read_loads(Fields(root.node("loads"), "loads", "loads", c.file));
  const Fields modes(root.node("modes"), "modes", "modes", c.file);
  s.modes.count = modes.integer("count");
  if (s.modes.count > kMaxModes) modes.fail("count", fmt::format("is {}; at most {} allowed", s.modes.count, kMaxModes));
  s.modes.gyroscopic = modes.boolean("gyroscopic");
  s.aero = read_aero_specs(root, c.file, s.rotor.collective_deg);
  s.flight = read_flight_specs(root, c.file, s.aero.aero.has_value(), s.rotor.blades);
  return s;
}

namespace {

template <typename T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
void put_vector(std::string& s, const Eigen::Vector3d& v) { put(s, v(0)), put(s, v(1)), put(s, v(2)); }
void put_hinge(std::string& s, const std::optional<beam::HingeInput>& h) {
  put(s, bool(h));
  if (h) put(s, h->spring), put(s, h->damper);
}

// Every number the tuning of a uniform blade reads (the blade without stations, the targets).
std::string tuning_key(const beam::StructuralCase& c, const structure::UniformTarget& t) {
  std::string s;
  const beam::RotorInput& r = c.rotor;
  put(s, r.blades), put(s, r.radius), put(s, r.rpm), put(s, r.precone_deg), put(s, r.root_offset),
      put(s, r.collective_deg);
  const beam::BladeInput& b = c.blade;
  put(s, b.elements), put(s, b.pretwist.size());
  for (const Eigen::Vector2d& p : b.pretwist) put(s, p(0)), put(s, p(1));
  put(s, b.tip.length), put(s, b.tip.sweep_deg), put(s, b.tip.anhedral_deg), put(s, b.tip.elements);
  put_hinge(s, b.root.flap_hinge), put_hinge(s, b.root.lag_hinge);
  put(s, b.options.exact_root_shear), put(s, b.options.restrained_root_warping),
      put(s, b.options.continuous_tip_warping);
  put_vector(s, c.loads.tip_force), put_vector(s, c.loads.tip_moment), put_vector(s, c.loads.distributed_force);
  put(s, t.flap_per_rev), put(s, t.lag_per_rev), put(s, t.torsion_per_rev), put(s, t.mass_per_length),
      put(s, t.radius_of_gyration), put(s, t.axial_to_flap), put(s, t.k_A);
  return sha256_hex(s);
}

KeyedCache<beam::StructuralCase>& tuned_blades() {
  static KeyedCache<beam::StructuralCase> c(kTunedBladeCacheSize);
  return c;
}

}  // namespace

CacheStats tuned_blade_cache_stats() { return tuned_blades().stats(); }
void clear_tuned_blade_cache() { tuned_blades().clear(); }

beam::StructuralCase structural_case(const Case& c, const BladeSpec& spec) {
  beam::StructuralCase out;
  out.rotor = spec.rotor;
  out.blade = spec.blade;
  out.blade.stations.clear();
  out.loads = spec.loads;
  if (spec.uniform) {
    // a sweep of a number the tuning does not read (a collective, an advance ratio) finds it here
    bool cached = false;
    beam::StructuralCase tuned = tuned_blades().get(
        tuning_key(out, *spec.uniform),
        [&] {
          // a few rotating eigenproblems of the whole blade: seconds on a fine mesh
          if (out.blade.elements >= 100)
            spdlog::info("blade: tuning the uniform blade's stiffnesses to its target frequencies ({} elements)",
                         out.blade.elements);
          return structure::tune_uniform_blade(out, *spec.uniform);
        },
        &cached);
    if (cached) spdlog::debug("blade: uniform blade tuned before, unchanged");
    return tuned;
  }

  std::map<std::string, beam::BeamSection> analysed;  // each named section once
  for (std::size_t i = 0; i < spec.stations.size(); ++i) {
    const StationSpec& s = spec.stations[i];
    beam::Station st;
    st.r = s.r;
    switch (s.form) {
      case StationSpec::Form::section: {
        auto it = analysed.find(s.section);
        if (it == analysed.end()) {
          const section::SectionSpec* sec = c.find_section(s.section);
          if (!sec) throw InputError(s.where, "undefined section `" + s.section + "`");
          const section::SectionMesh mesh = section::build_section_mesh(*sec, c.materials);
          bool cached = false;
          it = analysed.emplace(s.section, analysed_section(mesh, &cached)).first;
          spdlog::info("blade: section {} {}", s.section, cached ? "(analysed before, unchanged)" : "analysed");
          const beam::BeamSection& b = it->second;
          if (const std::string why = mass_problem(b.stiffness(0, 0), b.mass); !why.empty())
            throw InputError(s.where, fmt::format("station at r = {:g}: section `{}`: {} (are its materials' `rho` "
                                                  "given, in the case's units?)",
                                                  s.r, s.section, why));
        }
        st.section = it->second;
        st.label = s.section;
        break;
      }
      case StationSpec::Form::properties:
        st.section = beam::from_engineering(s.properties);
        st.label = fmt::format("station {} (properties)", i + 1);
        break;
      case StationSpec::Form::matrices:
        st.section = beam::from_matrices(s.stiffness, s.mass_matrix);
        st.label = fmt::format("station {} (matrices)", i + 1);
        break;
    }
    out.blade.stations.push_back(std::move(st));
  }
  return out;
}

BladeSpec required_blade(const Case& c) {
  std::optional<BladeSpec> spec = read_blade(c);
  if (!spec) {
    throw InputError(location(c.root, c.file),
                     "the case has no `blade`: the blade analyses (static, modes, fan) need `rotor` "
                     "and `blade` (see docs/user-guide.md)");
  }
  return std::move(*spec);
}

beam::StructuralCase structural_case(const Case& c) { return structural_case(c, required_blade(c)); }

beam::StructuralCase aeroelastic_case(const Case& c, const BladeSpec& spec) {
  if (!spec.aero.aero)
    throw InputError(location(c.root, c.file),
                     "the case has no `aero`: the aeroelastic analyses (hover) need the blade's chord, "
                     "air density and airfoil (see docs/user-guide.md)");
  // rpm 0 is a blade at rest, valid for the structural commands; the airloads need a turning rotor
  if (!(spec.rotor.rpm > 0)) {
    const YAML::Node& root = c.root;  // const: reading never inserts keys
    throw InputError(location(root["rotor"]["rpm"], c.file),
                     fmt::format("rotor.rpm: is {:g}, but hover and forward flight need a turning rotor (the airloads, "
                                 "the inflow and the advance ratio are made with the rotor speed): rpm > 0",
                                 spec.rotor.rpm));
  }
  beam::StructuralCase out = structural_case(c, spec);
  enable_aero(out, *spec.aero.aero);
  return out;
}

}  // namespace rota::input
