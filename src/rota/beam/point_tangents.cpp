#include "rota/beam/point_tangents.hpp"

#include <cmath>

namespace rota::beam {
namespace {

// Second-order forward AD in one pass: the value, the gradient over NG variables and the Hessian
// over the first NH of them (packed upper triangle by columns: (i, j), i <= j, at j (j + 1) / 2 + i).
// Nesting Dual<Dual<double, N>, N> gives the same numbers but carries every mixed derivative
// twice and the gradient three times; this type does the symmetric work once, and adds the first
// derivatives of the variables that enter linearly (the rest of the gradient) in the same pass.
//
// A number depends only on its first n variables (n: `active`): its gradient slots from n on and
// its Hessian entries from P(n) on are zero and never read or written. The kinematics build most
// intermediates from 3 or 6 of the 8 variables (the tangent from u', v', w'; its rate adds u'',
// v'', w''; the twist comes last), so the variables are seeded in that order and most operations
// touch a small leading block.
template <int NG, int NH, bool kPrefix = true>
struct Hyper {
  static constexpr int NP = NH * (NH + 1) / 2;
  static constexpr int P(int n) { return n < NH ? n * (n + 1) / 2 : NP; }  // Hessian entries of n variables
  double v;
  int n;  // active variables (always NG without kPrefix: fixed-size loops for a few variables)
  std::array<double, NG> g;
  std::array<double, NP> h;

  Hyper() : Hyper(0.0) {}
  Hyper(double c) : v(c), n(kPrefix ? 0 : NG) {  // NOLINT: constants convert implicitly
    if constexpr (!kPrefix) {
      g.fill(0.0);
      h.fill(0.0);
    }
  }
  int active() const {
    if constexpr (kPrefix)
      return n;
    else
      return NG;
  }

  // variable number `slot` with the value x
  static Hyper variable(double x, int slot) {
    Hyper r(x);
    if constexpr (kPrefix) {
      r.n = slot + 1;
      for (int i = 0; i < slot; ++i) r.g[i] = 0.0;
      for (int k = 0; k < P(r.n); ++k) r.h[k] = 0.0;
    }
    r.g[slot] = 1.0;
    return r;
  }
  // a result about to be overwritten entirely: no zeroing
  struct Raw {};
  explicit Hyper(Raw) : v(0.0), n(kPrefix ? 0 : NG) {}

  double grad(int i) const { return i < active() ? g[i] : 0.0; }
  double hess(int k) const { return k < P(active()) ? h[k] : 0.0; }

  // the first m gradient slots of a, zero beyond a.n
  static void padded(const Hyper& a, int m, double* out) {
    const int na = a.active() < m ? a.active() : m;
    for (int i = 0; i < na; ++i) out[i] = a.g[i];
    for (int i = na; i < m; ++i) out[i] = 0.0;
  }
  // h[0 .. P(m)) += c (x_i y_j + x_j y_i), the product-rule cross terms (x, y padded to m >= n)
  static void add_cross(double* h, int m, double c, const double* x, const double* y) {
    const int nh = m < NH ? m : NH;
    int k = 0;
    for (int j = 0; j < nh; ++j) {
      const double xj = c * x[j], yj = c * y[j];
      for (int i = 0; i <= j; ++i, ++k) h[k] += x[i] * yj + y[i] * xj;
    }
  }
  // r = alpha a + beta b, shift on the value
  static Hyper lin2(double alpha, const Hyper& a, double beta, const Hyper& b, double shift = 0.0) {
    Hyper r{Raw{}};
    r.v = alpha * a.v + beta * b.v + shift;
    const bool abig = a.active() >= b.active();
    const int m = abig ? b.active() : a.active();
    r.n = abig ? a.active() : b.active();
    const Hyper& big = abig ? a : b;
    const double cb = abig ? alpha : beta;
    for (int i = 0; i < m; ++i) r.g[i] = alpha * a.g[i] + beta * b.g[i];
    for (int i = m; i < r.active(); ++i) r.g[i] = cb * big.g[i];
    const int pm = P(m), pn = P(r.active());
    for (int k = 0; k < pm; ++k) r.h[k] = alpha * a.h[k] + beta * b.h[k];
    for (int k = pm; k < pn; ++k) r.h[k] = cb * big.h[k];
    return r;
  }
  static Hyper lin1(double alpha, const Hyper& a, double shift) {
    Hyper r{Raw{}};
    r.v = alpha * a.v + shift;
    r.n = a.n;
    for (int i = 0; i < a.active(); ++i) r.g[i] = alpha * a.g[i];
    for (int k = 0; k < P(a.active()); ++k) r.h[k] = alpha * a.h[k];
    return r;
  }
  // f(a) with f' = d1, f'' = d2
  static Hyper chain(double f, double d1, double d2, const Hyper& a) {
    Hyper r{Raw{}};
    r.v = f;
    r.n = a.n;
    for (int i = 0; i < a.active(); ++i) r.g[i] = d1 * a.g[i];
    const int nh = a.active() < NH ? a.active() : NH;
    int k = 0;
    for (int j = 0; j < nh; ++j) {
      const double gj = d2 * a.g[j];
      for (int i = 0; i <= j; ++i, ++k) r.h[k] = d1 * a.h[k] + a.g[i] * gj;
    }
    return r;
  }

  Hyper& operator+=(const Hyper& o) { return *this = lin2(1.0, *this, 1.0, o); }
  Hyper& operator-=(const Hyper& o) { return *this = lin2(1.0, *this, -1.0, o); }
  Hyper& operator*=(double s) { return *this = lin1(s, *this, 0.0); }
  Hyper& operator*=(const Hyper& o) { return *this = *this * o; }
  Hyper& operator/=(const Hyper& o) { return *this = *this / o; }

  friend Hyper operator+(const Hyper& a, const Hyper& b) { return lin2(1.0, a, 1.0, b); }
  friend Hyper operator-(const Hyper& a, const Hyper& b) { return lin2(1.0, a, -1.0, b); }
  friend Hyper operator+(const Hyper& a, double s) { return lin1(1.0, a, s); }
  friend Hyper operator+(double s, const Hyper& a) { return lin1(1.0, a, s); }
  friend Hyper operator-(const Hyper& a, double s) { return lin1(1.0, a, -s); }
  friend Hyper operator-(double s, const Hyper& a) { return lin1(-1.0, a, s); }
  friend Hyper operator-(const Hyper& a) { return lin1(-1.0, a, 0.0); }
  friend Hyper operator*(const Hyper& a, double s) { return lin1(s, a, 0.0); }
  friend Hyper operator*(double s, const Hyper& a) { return lin1(s, a, 0.0); }
  friend Hyper operator/(const Hyper& a, double s) { return lin1(1.0 / s, a, 0.0); }
  friend Hyper operator*(const Hyper& a, const Hyper& b) {
    Hyper r = lin2(b.v, a, a.v, b);
    r.v = a.v * b.v;
    if (NH > 0 && a.active() > 0 && b.active() > 0) {
      const int m = r.active() < NH ? r.active() : NH;
      double ag[NH > 0 ? NH : 1], bg[NH > 0 ? NH : 1];
      padded(a, m, ag);
      padded(b, m, bg);
      add_cross(r.h.data(), m, 1.0, ag, bg);
    }
    return r;
  }
  // r = a / b from r b = a: r' = (a' - r b') / b, r'' = (a'' - r b'' - r'b'^T - b'r'^T) / b
  friend Hyper operator/(const Hyper& a, const Hyper& b) {
    const double ib = 1.0 / b.v, q = a.v * ib;
    Hyper r = lin2(ib, a, -q * ib, b);
    r.v = q;
    if (NH > 0 && b.active() > 0) {
      const int m = r.active() < NH ? r.active() : NH;
      double rg[NH > 0 ? NH : 1], bg[NH > 0 ? NH : 1];
      padded(r, m, rg);
      padded(b, m, bg);
      add_cross(r.h.data(), m, -ib, rg, bg);
    }
    return r;
  }
  friend Hyper operator/(double s, const Hyper& b) {
    const double ib = 1.0 / b.v;
    return chain(s * ib, -s * ib * ib, 2.0 * s * ib * ib * ib, b);
  }

  friend Hyper sqrt(const Hyper& a) {
    const double r = std::sqrt(a.v);
    return chain(r, 0.5 / r, -0.25 / (r * a.v), a);
  }
  friend Hyper sin(const Hyper& a) {
    const double s = std::sin(a.v), c = std::cos(a.v);
    return chain(s, c, -s, a);
  }
  friend Hyper cos(const Hyper& a) {
    const double s = std::sin(a.v), c = std::cos(a.v);
    return chain(c, -s, -c, a);
  }
  friend Hyper asin(const Hyper& a) {
    const double w = 1.0 - a.v * a.v, d1 = 1.0 / std::sqrt(w);
    return chain(std::asin(a.v), d1, a.v * d1 / w, a);
  }
  friend Hyper atan2(const Hyper& y, const Hyper& x) {
    // F(y, x): F_y = x/d, F_x = -y/d, F_yy = -2xy/d^2 = -F_xx, F_xy = (y^2 - x^2)/d^2
    const double d = x.v * x.v + y.v * y.v, id = 1.0 / d, id2 = id * id;
    const double fy = x.v * id, fx = -y.v * id, fyy = -2.0 * x.v * y.v * id2, fxy = (y.v * y.v - x.v * x.v) * id2;
    Hyper r = lin2(fy, y, fx, x);
    r.v = std::atan2(y.v, x.v);
    if (NH > 0 && r.active() > 0) {
      const int m = r.active() < NH ? r.active() : NH;
      double xg[NH > 0 ? NH : 1], yg[NH > 0 ? NH : 1];
      padded(x, m, xg);
      padded(y, m, yg);
      int k = 0;
      for (int j = 0; j < m; ++j)
        for (int i = 0; i <= j; ++i, ++k)
          r.h[k] += fyy * (yg[i] * yg[j] - xg[i] * xg[j]) + fxy * (xg[i] * yg[j] + yg[i] * xg[j]);
    }
    return r;
  }
};

// Strains depend nonlinearly only on these locals (linearly on the shears and warping), in the
// order the kinematics take them up (the tangent, its rate, the twist).
constexpr int kStrainVars = 8;
constexpr std::array<int, kStrainVars> kStrainIdx{kLux, kLvx, kLwx, kLuxx, kLvxx, kLwxx, kLp, kLpx};
// The deformed triad depends on these.
constexpr int kTriadVars = 4;
constexpr std::array<int, kTriadVars> kTriadIdx{kLux, kLvx, kLwx, kLp};

// Gradient slots of the strain pass: the nonlinear variables first (the Hessian is over them),
// then the other locals.
constexpr std::array<int, kLocals> strain_slots() {
  std::array<int, kLocals> order{};
  std::array<bool, kLocals> used{};
  int n = 0;
  for (int i : kStrainIdx) order[n++] = i, used[i] = true;
  for (int i = 0; i < kLocals; ++i)
    if (!used[i]) order[n++] = i;
  return order;
}
constexpr std::array<int, kLocals> kStrainSlot = strain_slots();

// The section position basis b0..b3 is linear in u, v, w, the shears and alpha (the variables
// multiplying e'_x), and depends on u', v', w', phi through the deformed triad: its Jacobian is
// carried over these 10 locals only.
constexpr int kBasisVars = 10;
constexpr std::array<int, kBasisVars> kBasisIdx{kLu, kLv, kLw, kLge, kLgz, kLa, kLux, kLvx, kLwx, kLp};
constexpr int kBasisTriad0 = 6;  // the triad variables are kBasisIdx[6..9] (= kTriadIdx)

Eigen::Matrix3d skew(const Vec3<double>& w) {
  Eigen::Matrix3d S;
  S << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
  return S;
}

// The point forces at rest and, when kTangents, their exact tangents (K, and C and M when `all`).
// Without the tangents the same code runs on first-order numbers (no Hessian slots).
template <bool kTangents>
PointTangents point_terms(const Locals<double>& k, const PointData& p, bool all) {
  PointTangents t;  // without the tangents only f is set
  t.f.setZero();
  if constexpr (kTangents) {
    t.K.setZero();
    t.C.setZero();
    t.M.setZero();
  }
  all = all && kTangents;

  // ---- elastic: f = J^T D s, K = J^T D J + sum_a (D s)_a H_a
  {
    using H = Hyper<kLocals, kTangents ? kStrainVars : 0>;
    Locals<H> kh;
    for (int a = 0; a < kLocals; ++a) kh[kStrainSlot[a]] = H::variable(k[kStrainSlot[a]], a);
    const std::array<H, 8> sh = section_strains(kh, p);
    Eigen::Matrix<double, 8, kLocals> J;
    Eigen::Matrix<double, 8, 1> s;
    for (int a = 0; a < 8; ++a) {
      s(a) = sh[a].v;
      for (int i = 0; i < kLocals; ++i) J(a, kStrainSlot[i]) = sh[a].grad(i);
    }
    Eigen::Matrix<double, 8, 8> D = Eigen::Matrix<double, 8, 8>::Zero();
    D.topLeftCorner<6, 6>() = p.section.stiffness;
    D(6, 6) = p.section.warping_stiffness;
    D(7, 7) = p.section.warping_shear;
    const Eigen::Matrix<double, 8, 1> stress = D.lazyProduct(s);
    t.f.noalias() += J.transpose().lazyProduct(stress);
    if constexpr (kTangents) {
      const Eigen::Matrix<double, 8, kLocals> DJ = D.lazyProduct(J);
      t.K.noalias() += J.transpose().lazyProduct(DJ);
      std::array<double, H::NP> hs{};
      for (int a = 0; a < 8; ++a) {
        if (stress(a) == 0.0) continue;
        for (int n = 0; n < H::NP; ++n) hs[n] += stress(a) * sh[a].hess(n);
      }
      int n = 0;
      for (int j = 0; j < kStrainVars; ++j)
        for (int i = 0; i <= j; ++i, ++n) {
          t.K(kStrainIdx[i], kStrainIdx[j]) += hs[n];
          if (j != i) t.K(kStrainIdx[j], kStrainIdx[i]) += hs[n];
        }
    }
  }

  // ---- inertial at rest: centrifugal potential and the linear Coriolis and mass terms
  {
    // The basis b0 = origin + (x + u, v, w), b1 = g_eta e'_x + e'_eta, b2 = g_zeta e'_x + e'_zeta,
    // b3 = alpha e'_x is linear in u, v, w, the shears and alpha; all its curvature is in the
    // deformed triad, a function of u', v', w', phi only: its Hessian is taken over those 4.
    using H = Hyper<kTriadVars, kTangents ? kTriadVars : 0, false>;
    std::array<H, kTriadVars> kt;
    for (int a = 0; a < kTriadVars; ++a) kt[a] = H::variable(k[kTriadIdx[a]], a);
    const Mat3<H> e2 = deformed_triad(kt[0], kt[1], kt[2], kt[3], p.beta);
    const double ge = k[kLge], gz = k[kLgz], al = k[kLa];
    // b_l = coef_l e'_x + e'_row(l) (row -1: none); the linear variable multiplying e'_x (its
    // place in kBasisIdx)
    const double coef[4] = {0.0, ge, gz, al};
    const int row[4] = {-1, 1, 2, -1};
    const int lin[4] = {-1, 3, 4, 5};
    const BeamSection& s = p.section;
    Eigen::Matrix4d Ms;
    Ms << s.mass, s.mass * s.mass_offset[0], s.mass * s.mass_offset[1], 0.0,  //
        s.mass * s.mass_offset[0], s.I_zetazeta, s.I_etazeta, 0.0,            //
        s.mass * s.mass_offset[1], s.I_etazeta, s.I_etaeta, 0.0,              //
        0.0, 0.0, 0.0, s.warping_mass;
    const Eigen::Matrix3d W = skew(p.omega);
    // Omega x (Omega x .) + Omega_dot x . (the angular acceleration of a pitching blade)
    const Eigen::Matrix3d A = W * W + skew(p.omega_dot);
    // all four basis vectors stacked (12) and their Jacobian over the basis variables
    Eigen::Matrix<double, 12, 1> b;
    Eigen::Matrix<double, 12, kBasisVars> B = Eigen::Matrix<double, 12, kBasisVars>::Zero();
    b.head<3>() << p.origin[0] + p.x + k[kLu], p.origin[1] + k[kLv], p.origin[2] + k[kLw];
    B(0, 0) = B(1, 1) = B(2, 2) = 1.0;
    for (int l = 1; l < 4; ++l)
      for (int c = 0; c < 3; ++c) {
        const H& ex = e2[0][c];
        b(3 * l + c) = coef[l] * ex.v + (row[l] >= 0 ? e2[row[l]][c].v : 0.0);
        B(3 * l + c, lin[l]) = ex.v;
        for (int a = 0; a < kTriadVars; ++a)
          B(3 * l + c, kBasisTriad0 + a) = coef[l] * ex.grad(a) + (row[l] >= 0 ? e2[row[l]][c].grad(a) : 0.0);
      }
    // generalized inertial forces f = B^T (Ms x A) b; first-order part of K = B^T (Ms x A) B
    Eigen::Matrix<double, 12, 12> G;
    for (int j = 0; j < 4; ++j)
      for (int l = 0; l < 4; ++l) G.block<3, 3>(3 * j, 3 * l) = Ms(j, l) * A;
    Eigen::Matrix<double, 12, 1> w = G.lazyProduct(b);  // w_l = sum_j M_lj A b_j
    // the root's acceleration not given by A (pitching about the root): uniform over the section
    for (int l = 0; l < 4; ++l)
      if (Ms(l, 0) != 0.0)
        for (int c = 0; c < 3; ++c) w(3 * l + c) += Ms(l, 0) * p.accel_offset[c];
    const Eigen::Matrix<double, kBasisVars, 1> fb = B.transpose().lazyProduct(w);
    for (int i = 0; i < kBasisVars; ++i) t.f(kBasisIdx[i]) += fb(i);
    if constexpr (kTangents) {
      const Eigen::Matrix<double, 12, kBasisVars> GB = G.lazyProduct(B);
      Eigen::Matrix<double, kBasisVars, kBasisVars> Kb = B.transpose().lazyProduct(GB);
      // second-order part: w_l . d2 b_l / dk2, from the triad's Hessian and the linear variables
      // times the triad's gradient
      for (int l = 1; l < 4; ++l)
        for (int c = 0; c < 3; ++c) {
          const double wc = w(3 * l + c);
          if (wc == 0.0) continue;
          const H& ex = e2[0][c];
          int n = 0;
          for (int bb = 0; bb < kTriadVars; ++bb)
            for (int a = 0; a <= bb; ++a, ++n) {
              const double v = wc * (coef[l] * ex.hess(n) + (row[l] >= 0 ? e2[row[l]][c].hess(n) : 0.0));
              Kb(kBasisTriad0 + a, kBasisTriad0 + bb) += v;
              if (bb != a) Kb(kBasisTriad0 + bb, kBasisTriad0 + a) += v;
            }
          for (int a = 0; a < kTriadVars; ++a) {
            Kb(lin[l], kBasisTriad0 + a) += wc * ex.grad(a);
            Kb(kBasisTriad0 + a, lin[l]) += wc * ex.grad(a);
          }
        }
      for (int i = 0; i < kBasisVars; ++i)
        for (int j = 0; j < kBasisVars; ++j) t.K(kBasisIdx[i], kBasisIdx[j]) += Kb(i, j);
    }
    if (all) {
      const Eigen::Matrix3d W2 = 2.0 * W;
      for (int j = 0; j < 4; ++j)
        for (int l = 0; l < 4; ++l) G.block<3, 3>(3 * j, 3 * l) = Ms(j, l) * W2;
      const Eigen::Matrix<double, 12, kBasisVars> GCB = G.lazyProduct(B);
      const Eigen::Matrix<double, kBasisVars, kBasisVars> Cb = B.transpose().lazyProduct(GCB);
      Eigen::Matrix<double, 12, kBasisVars> MB;
      for (int j = 0; j < 4; ++j) {
        MB.middleRows<3>(3 * j).setZero();
        for (int l = 0; l < 4; ++l)
          if (Ms(j, l) != 0.0) MB.middleRows<3>(3 * j) += Ms(j, l) * B.middleRows<3>(3 * l);
      }
      const Eigen::Matrix<double, kBasisVars, kBasisVars> Mb = B.transpose().lazyProduct(MB);
      for (int i = 0; i < kBasisVars; ++i)
        for (int j = 0; j < kBasisVars; ++j) {
          t.C(kBasisIdx[i], kBasisIdx[j]) += Cb(i, j);
          t.M(kBasisIdx[i], kBasisIdx[j]) += Mb(i, j);
        }
    }
    // applied distributed force (dead, on the elastic axis): linear in u, v, w
    const Vec3<double>& F = p.force;
    t.f(kLu) -= F[0];
    t.f(kLv) -= F[1];
    t.f(kLw) -= F[2];
  }
  return t;
}

}  // namespace

PointTangents point_tangents(const Locals<double>& k, const PointData& p, bool all) {
  return point_terms<true>(k, p, all);
}

LocalVector point_forces_at_rest(const Locals<double>& k, const PointData& p) {
  return point_terms<false>(k, p, false).f;
}

}  // namespace rota::beam
