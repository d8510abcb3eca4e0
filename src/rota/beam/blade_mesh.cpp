#include "rota/beam/blade_mesh.hpp"

#include <cmath>
#include <stdexcept>

#include "rota/numerics/quadrature.hpp"

namespace rota::beam {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kGaussPoints = 4;  // cubic x cubic mass terms exact; nonlinear terms converged

DofField node_field(int d) {
  switch (d) {
    case kU: case kUx: return DofField::axial;
    case kV: case kVx: return DofField::lag;
    case kW: case kWx: return DofField::flap;
    case kPhi: return DofField::torsion;
    case kGe: case kGz: return DofField::shear;
    default: return DofField::warping;
  }
}
DofField mid_field(int d) {
  switch (d) {
    case kMidPhi: return DofField::torsion;
    case kMidGe: case kMidGz: return DofField::shear;
    default: return DofField::warping;
  }
}

}  // namespace

std::pair<double, double> pretwist_at(const std::vector<Eigen::Vector2d>& t, double r) {
  if (t.empty()) return {0.0, 0.0};
  if (t.size() == 1 || r <= t.front().x()) return {t.front().y() * kDeg, 0.0};
  if (r >= t.back().x()) return {t.back().y() * kDeg, 0.0};
  size_t i = 1;
  while (t[i].x() < r) ++i;
  const double dr = t[i].x() - t[i - 1].x();
  const double rate = (t[i].y() - t[i - 1].y()) / dr;
  return {(t[i - 1].y() + rate * (r - t[i - 1].x())) * kDeg, rate * kDeg};
}

BeamSection section_at(const std::vector<Station>& s, double r) {
  if (s.empty()) throw std::invalid_argument("blade without stations");
  if (s.size() == 1 || r <= s.front().r) return s.front().section;
  if (r >= s.back().r) return s.back().section;
  size_t i = 1;
  while (s[i].r < r) ++i;
  return interpolate(s[i - 1].section, s[i].section, (r - s[i - 1].r) / (s[i].r - s[i - 1].r));
}

BladeMesh build_blade_mesh(const StructuralCase& c) {
  const RotorInput& rotor = c.rotor;
  const BladeInput& blade = c.blade;
  const double e1 = rotor.root_offset;
  const double Lt = blade.tip.length > 0 ? blade.tip.length : 0.0;
  const int Ns = blade.elements, Nt = Lt > 0 ? blade.tip.elements : 0;
  const double Ls = rotor.radius - e1 - Lt;
  if (Ns < 1 || Ls <= 0 || (Lt > 0 && Nt < 1)) throw std::invalid_argument("invalid blade geometry");
  const int n_el = Ns + Nt, n_nodes = n_el + 1;
  bool warping = false;
  for (const Station& st : blade.stations) warping |= st.section.warping_stiffness > 0;
  const bool split_tip_warping = Nt > 0 && !blade.options.continuous_tip_warping && warping;

  BladeMesh mesh;
  DofMap& d = mesh.dofs;
  const int mid0 = kNodeDofs * n_nodes;
  d.full_count = mid0 + kMidDofs * n_el + (split_tip_warping ? 1 : 0);
  d.full_field.resize(d.full_count, DofField::warping);
  for (int n = 0; n < n_nodes; ++n)
    for (int k = 0; k < kNodeDofs; ++k) d.full_field[kNodeDofs * n + k] = node_field(k);
  for (int e = 0; e < n_el; ++e)
    for (int k = 0; k < kMidDofs; ++k) d.full_field[mid0 + kMidDofs * e + k] = mid_field(k);

  const Mat3<double> Tbr = blade_from_rotating(rotor.precone_deg * kDeg, rotor.collective_deg * kDeg);
  d.omega_blade = mul(Tbr, Vec3<double>{0.0, 0.0, rotor.omega()});
  const Vec3<double> root = mul(Tbr, Vec3<double>{e1, 0.0, 0.0});
  const Mat3<double> I3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const Mat3<double> Ttip = tip_from_blade(blade.tip.sweep_deg * kDeg, blade.tip.anhedral_deg * kDeg);
  const numerics::GaussRule& gr = numerics::gauss_legendre(kGaussPoints);

  for (int e = 0; e < n_el; ++e) {
    BladeModel::Element el;
    el.index = e;
    el.tip = e >= Ns;
    el.length = el.tip ? Lt / Nt : Ls / Ns;
    el.s0 = el.tip ? Ls + (e - Ns) * el.length : e * el.length;
    el.frame = el.tip ? Ttip : I3;
    el.from_rotating = mul(el.frame, Tbr);
    if (!el.tip) {
      el.origin_blade = {el.s0, 0.0, 0.0};
    } else {
      const Vec3<double> along = mul(transpose(Ttip), Vec3<double>{el.s0 - Ls, 0.0, 0.0});
      el.origin_blade = {Ls + along[0], along[1], along[2]};
    }
    for (int k = 0; k < kNodeDofs; ++k) {
      el.full[k] = kNodeDofs * e + k;
      el.full[int(kNodeDofs) + int(kMidDofs) + k] = kNodeDofs * (e + 1) + k;
    }
    for (int k = 0; k < kMidDofs; ++k) el.full[kNodeDofs + k] = mid0 + kMidDofs * e + k;
    if (el.tip && e == Ns) {
      el.junction = true;
      const double bj = pretwist_at(blade.pretwist, e1 + Ls).first;
      el.junction_geometry = {Ttip, bj, bj};
      if (split_tip_warping) el.full[kAlpha] = d.full_count - 1;
    }
    const Vec3<double> rb{root[0] + el.origin_blade[0], root[1] + el.origin_blade[1], root[2] + el.origin_blade[2]};
    const Vec3<double> origin = mul(el.frame, rb);
    const Vec3<double> force = mul(el.frame, Vec3<double>{c.loads.distributed_force.x(), c.loads.distributed_force.y(),
                                                          c.loads.distributed_force.z()});
    auto point = [&](double xi) {
      PointData p;
      p.x = xi * el.length;
      const double r = e1 + el.s0 + p.x;  // unrolled radial coordinate of the tables
      std::tie(p.beta, p.tau0) = pretwist_at(blade.pretwist, r);
      p.section = section_at(blade.stations, r);
      if (!warping) p.section.warping_stiffness = p.section.warping_shear = p.section.warping_mass = 0.0;
      // a section without warping constants on a blade that has them elsewhere: free warping
      // there (alpha tied to the twist rate, no warping rigidity), so no warping dof is left free
      if (warping && p.section.warping_shear <= 0.0) p.section.warping_shear = p.section.stiffness(3, 3);
      p.origin = origin;
      p.force = force;
      // undeformed position along the rotating x axis (radial station of the inflow)
      const Vec3<double> pos_rot = mul(transpose(el.from_rotating), Vec3<double>{origin[0] + p.x, origin[1], origin[2]});
      p.radius = pos_rot[0];
      return p;
    };
    for (size_t g = 0; g < gr.points.size(); ++g) {
      const double xi = 0.5 * (gr.points[g] + 1.0);
      el.points.push_back(point(xi));
      el.shapes.push_back(shape_matrix(xi, el.length));
      el.weights.push_back(0.5 * gr.weights[g] * el.length);
    }
    if (e == n_el - 1) {
      el.tip_loaded = true;
      el.tip_point = point(1.0);
      el.tip_shape = shape_matrix(1.0, el.length);
      const Eigen::Vector3d& F = c.loads.tip_force;
      const Eigen::Vector3d& M = c.loads.tip_moment;
      el.tip_force = mul(el.frame, Vec3<double>{F.x(), F.y(), F.z()});
      el.tip_moment = mul(el.frame, Vec3<double>{M.x(), M.y(), M.z()});
    }
    mesh.elements.push_back(std::move(el));
  }

  // Root constraints: which full dofs are free, fixed, or tied to others.
  std::vector<int> state(d.full_count, 1);  // 1 free, 0 fixed, -1 tied (set below)
  for (int k : {kU, kV, kW, kPhi}) state[k] = 0;
  if (blade.options.restrained_root_warping || !warping) state[kAlpha] = 0;
  if (!warping)
    for (int i = 0; i < d.full_count; ++i)
      if (d.full_field[i] == DofField::warping) state[i] = 0;
  const RootInput& rt = blade.root;
  const bool exact = rt.hingeless() && blade.options.exact_root_shear;
  if (exact) {
    state[kVx] = state[kWx] = -1;
  } else {
    state[kGe] = state[kGz] = 0;
    state[kVx] = rt.lag_hinge ? 1 : 0;
    state[kWx] = rt.flap_hinge ? 1 : 0;
  }
  d.to_free.assign(d.full_count, {});
  std::vector<int> free_of(d.full_count, -1);
  // dofs of a turned (swept or drooped) tip: the nodes after the junction node, the tip
  // elements' mid nodes, the extra dofs
  const bool turned_tip = Nt > 0 && (blade.tip.sweep_deg != 0.0 || blade.tip.anhedral_deg != 0.0);
  auto is_tip = [&](int i) {
    if (!turned_tip) return false;
    if (i < mid0) return i / kNodeDofs > Ns;
    if (i < mid0 + kMidDofs * n_el) return (i - mid0) / kMidDofs >= Ns;
    return true;
  };
  for (int i = 0; i < d.full_count; ++i)
    if (state[i] == 1) {
      free_of[i] = d.free_count++;
      d.to_free[i].push_back({free_of[i], 1.0});
      d.field.push_back(d.full_field[i]);
      d.in_tip.push_back(is_tip(i));
    }
  if (exact) {
    // section stays in its plane at the clamp: twisted-frame slopes equal the shears
    const double b = pretwist_at(blade.pretwist, e1).first, cb = std::cos(b), sb = std::sin(b);
    d.to_free[kVx] = {{free_of[kGe], cb}, {free_of[kGz], -sb}};
    d.to_free[kWx] = {{free_of[kGe], sb}, {free_of[kGz], cb}};
  }
  if (rt.flap_hinge) d.springs.push_back({free_of[kWx], rt.flap_hinge->spring, rt.flap_hinge->damper});
  if (rt.lag_hinge) d.springs.push_back({free_of[kVx], rt.lag_hinge->spring, rt.lag_hinge->damper});
  return mesh;
}

}  // namespace rota::beam
