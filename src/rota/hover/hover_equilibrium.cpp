#include "rota/hover/hover_equilibrium.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "rota/aero/inflow.hpp"
#include "rota/beam/band_ordering.hpp"
#include "rota/beam/blade_mesh.hpp"
#include "rota/core/error.hpp"
#include "rota/numerics/banded_solver.hpp"
#include "rota/numerics/convergence.hpp"
#include "rota/structure/axial_correction.hpp"

namespace rota::hover {
namespace {

constexpr double kDeg = M_PI / 180.0;

beam::BladeModel model_at(const beam::StructuralCase& c, double collective_deg, double inflow) {
  beam::StructuralCase cc = c;
  cc.rotor.collective_deg = collective_deg;
  beam::BladeModel m(cc);
  aero::Inflow in;
  in.inflow_ratio = inflow;
  m.set_inflow(in);
  return m;
}

beam::BladeModel& with_inflow(beam::BladeModel& m, double inflow) {
  aero::Inflow in = m.inflow();
  in.inflow_ratio = inflow;
  m.set_inflow(in);
  return m;
}

// The coupled state: blade dofs, then the inflow and the collective when they are unknowns.
struct Unknowns {
  bool inflow = false, collective = false;
  int extra() const { return int(inflow) + int(collective); }
};

struct Equations {
  Eigen::VectorXd R;  // structure + airloads
  double ct = 0.0;    // thrust coefficient
};

Equations evaluate(const beam::BladeModel& m, const Eigen::VectorXd& q) {
  // the thrust alone, without the gradient's arithmetic
  return {m.static_residual(q), thrust_coefficient_per_force(m) * m.airload_force(q).z()};
}

// The Jacobian [K B; G D] of the coupled equations (blade residual; then 2 lambda |lambda| - C_T
// = 0 when the inflow is unknown, C_T / sigma - target = 0 when the collective is): K and dC_T/dq
// (in G) exact (automatic differentiation); the inflow and collective columns (B, D) by central
// differences (each a residual pair; the collective moves the frames).
struct Jacobian {
  Eigen::MatrixXd K, B, G, D;
  bool factored = false;  // K's banded LU succeeded
};

Jacobian jacobian(const beam::StructuralCase& c, beam::BladeModel& model, const Eigen::VectorXd& q, double lam,
                  double theta, const Unknowns& u, double sigma) {
  const int n = model.dofs(), m = u.extra();
  Jacobian J;
  J.K = model.stiffness(q);
  J.B.resize(n, m), J.G.resize(m, n), J.D.resize(m, m);
  const double h_lam = 1e-6, h_theta = 1e-4;  // finite-difference steps of the two scalar unknowns
  Eigen::VectorXd dR_lam, dR_th;
  double dct_lam = 0.0, dct_th = 0.0;
  if (u.inflow) {  // the inflow is a setting of the model: no rebuild
    const Equations p = evaluate(with_inflow(model, lam + h_lam), q);
    const Equations mm = evaluate(with_inflow(model, lam - h_lam), q);
    with_inflow(model, lam);
    dR_lam = (p.R - mm.R) / (2 * h_lam);
    dct_lam = (p.ct - mm.ct) / (2 * h_lam);
  }
  if (u.collective) {
    const Equations p = evaluate(model_at(c, theta + h_theta, lam), q);
    const Equations mm = evaluate(model_at(c, theta - h_theta, lam), q);
    dR_th = (p.R - mm.R) / (2 * h_theta);
    dct_th = (p.ct - mm.ct) / (2 * h_theta);
  }
  if (m == 0) return J;  // a prescribed inflow at a given collective: K alone
  const Eigen::RowVectorXd dct = thrust_coefficient_per_force(model) * model.airload_resultant(q, true).force_gradient.row(2);
  int col = 0, row = 0;
  if (u.inflow) J.B.col(col++) = dR_lam;
  if (u.collective) J.B.col(col++) = dR_th;
  if (u.inflow) {
    J.G.row(row) = -dct;
    col = 0;
    J.D(row, col++) = 4.0 * std::abs(lam) - dct_lam;
    if (u.collective) J.D(row, col) = -dct_th;
    ++row;
  }
  if (u.collective) {
    J.G.row(row) = dct / sigma;
    col = 0;
    if (u.inflow) J.D(row, col++) = dct_lam / sigma;
    J.D(row, col) = dct_th / sigma;
  }
  return J;
}

// Solves [K B; G D] x = rhs (K: n x n, the blade's banded tangent, factored in `lu`; B, G, D: the
// m extra unknowns' columns and equations) by the m x m Schur complement D - G K^-1 B; the dense
// LU of the whole when K was singular (the whole may not be) or the result is not finite.
Eigen::VectorXd bordered_solve(const numerics::BandedLU& lu, bool factored, const Eigen::MatrixXd& K, const Eigen::MatrixXd& B,
                               const Eigen::MatrixXd& G, const Eigen::MatrixXd& D, const Eigen::VectorXd& rhs) {
  const int n = int(K.rows()), m = int(D.rows());
  if (factored) {
    const Eigen::VectorXd z = lu.solve(rhs.head(n));
    Eigen::VectorXd x(n + m);
    if (m == 0) {
      x = z;
    } else {
      Eigen::MatrixXd Y(n, m);
      for (int k = 0; k < m; ++k) Y.col(k) = lu.solve(B.col(k));
      const Eigen::MatrixXd S = D - G * Y;
      x.tail(m) = S.partialPivLu().solve(rhs.tail(m) - G * z);
      x.head(n) = z - Y * x.tail(m);
    }
    if (x.allFinite()) return x;
  }
  Eigen::MatrixXd J(n + m, n + m);
  J.topLeftCorner(n, n) = K;
  J.topRightCorner(n, m) = B;
  J.bottomLeftCorner(m, n) = G;
  J.bottomRightCorner(m, m) = D;
  return J.partialPivLu().solve(rhs);
}

}  // namespace

double rigid_blade_collective_deg(const beam::StructuralCase& c, double target, double sigma) {
  const double a = c.aero.airfoil.lift_slope;
  const double lam = std::sqrt(std::max(target * sigma, 0.0) / 2.0);
  const double theta75 = 3.0 * (2.0 * target / a + lam / 2.0);
  const double r75 = 0.75 * c.rotor.radius;
  return theta75 / kDeg - beam::pretwist_at(c.blade.pretwist, r75).first / kDeg;
}

namespace {

// Axial corrections of a trial state: at most this many, none when the axial equations do not
// dominate its residual (the common case: a step that changes the deflections little).
constexpr int kAxialSweeps = 6;

HoverResult solve_from(const beam::StructuralCase& c, const HoverOptions& options) {
  HoverResult out;
  const beam::BladeModel undeformed(c);
  const double sigma = rotor_parameters(undeformed).solidity;
  HoverOptions o = options;
  if (o.thrust_coefficient) o.ct_over_sigma = *o.thrust_coefficient / sigma;
  // With a thrust target the momentum inflow is known beforehand, sqrt(C_T / 2): it is then not an
  // unknown (and at C_T = 0 its equation would be singular together with the thrust equation).
  const bool trim = o.ct_over_sigma.has_value();
  const Unknowns u{o.inflow != InflowModel::prescribed && !trim, trim};
  const double a = c.aero.airfoil.lift_slope;
  double theta = o.collective_deg ? *o.collective_deg
                 : o.ct_over_sigma ? rigid_blade_collective_deg(c, *o.ct_over_sigma, sigma)
                                   : c.rotor.collective_deg;
  // starting inflow: momentum theory with the rigid-blade thrust of the pitch at 0.75 R
  double lam = o.prescribed_inflow;
  if (trim && o.inflow != InflowModel::prescribed) lam = aero::momentum_inflow(*o.ct_over_sigma * sigma);
  // 2 lambda^2 = sigma (a / 2)(theta_75 / 3 - lambda / 2), odd in the pitch
  auto rigid_inflow = [&](double collective_deg) {
    const double th75 = collective_deg * kDeg + beam::pretwist_at(c.blade.pretwist, 0.75 * c.rotor.radius).first;
    const double k = sigma * a / 4.0, th = std::abs(th75);
    return std::copysign((-k + std::sqrt(k * k + 16.0 * k * th / 3.0)) / 4.0, th75);
  };
  if (u.inflow) lam = rigid_inflow(theta);

  // A neighbour's solution (continuation) starts the static pre-solve. Its inflow is moved by
  // the rigid-blade change between the two collectives: the neighbour's own would leave the
  // momentum equation far from met, and the Newton step then trades the blade's residual for it.
  const bool warm = o.start && o.start->q.size() == undeformed.dofs() && o.start->q.allFinite();
  if (warm) {
    if (u.inflow) lam = o.start->inflow + rigid_inflow(theta) - rigid_inflow(o.start->collective_deg);
    if (u.collective) theta = o.start->collective_deg;
  }
  beam::BladeModel model = model_at(c, theta, lam);
  // the static pre-solve at the starting inflow: from the neighbour's deflections when there is one
  // (a few Newton steps instead of the climb from the undeformed blade)
  structure::StaticOptions so = o.static_options;
  if (warm) so.start = o.start->q;
  if (!so.progress) so.progress = o.progress;
  structure::StaticResult first = structure::solve_static(model, so);
  Eigen::VectorXd q = first.q;
  const int n = model.dofs(), m = u.extra();
  const double force_scale = std::max(model.static_residual(Eigen::VectorXd::Zero(n)).norm(), 1e-300);
  std::vector<double> history = first.residual_history;
  numerics::BandedLU lu(beam::element_band_ordering(model));
  // A chord (modified) Newton iteration: the Jacobian, whose blade tangent alone costs as much as
  // ten residuals, is kept while each step still cuts the merit a hundred-fold (|R| ten-fold),
  // and rebuilt at the current state otherwise, or when its step gives no descent. The residual,
  // thrust and momentum equations are exact at every step, so the iteration converges to the
  // same equilibrium; a step then costs one residual instead of a tangent and five residuals.
  Jacobian J;
  structure::AxialCorrection axial(model);  // trial states corrected on the axial dofs, as in the static solve
  bool have_jacobian = false, fresh = false;  // fresh: J is the Jacobian at the current state
  double merit_before = std::numeric_limits<double>::infinity();
  // backtracking on a merit that weighs the residual by the load scale and C_T by 1e-3
  auto merit = [&](double r, double gl, double gt) {
    return std::pow(r / force_scale, 2) + std::pow(gl / 1e-3, 2) + std::pow(gt / 1e-2, 2);
  };
  auto g_inflow = [&](double l, double ct) { return u.inflow ? 2.0 * l * std::abs(l) - ct : 0.0; };
  auto g_thrust = [&](double ct) { return u.collective ? ct / sigma - *o.ct_over_sigma : 0.0; };
  Equations e = evaluate(model, q);
  // Round-off floors: the blade's as in the static equilibrium (the loads, and the elastic forces'
  // terms K_ij q_j at the last Jacobian), the momentum equation's and the thrust equation's
  // from the sizes of their two terms.
  numerics::ConvergenceTest test;
  double elastic_terms = 0.0;
  bool stalled = false;  // the last step, with a fresh Jacobian, found no descent
  for (int it = 0;; ++it) {
    const double g_lam = g_inflow(lam, e.ct), g_th = g_thrust(e.ct);
    const double rnorm = e.R.norm();
    history.push_back(rnorm);
    std::vector<numerics::ResidualPart> parts{{rnorm / force_scale, numerics::roundoff_floor(force_scale + elastic_terms) / force_scale,
                                     o.tolerance}};
    if (u.inflow) parts.push_back({std::abs(g_lam), numerics::roundoff_floor(2.0 * lam * lam + std::abs(e.ct)), 1e-12});
    if (u.collective)
      parts.push_back({std::abs(g_th), numerics::roundoff_floor(std::abs(e.ct) / sigma + *o.ct_over_sigma), 1e-11});
    if (test.check(parts, it, stalled || it >= o.max_iterations)) {
      out.coupled_iterations = it;
      out.thrust_coefficient = e.ct;
      break;
    }
    if (it >= o.max_iterations || !std::isfinite(rnorm))
      throw ConvergenceError(fmt::format(
          "hover: no aeroelastic equilibrium after {} coupled Newton iterations (|R| / load scale {:.3e}, "
          "momentum-inflow error {:.3e}, thrust error {:.3e}; {}); try a smaller collective or thrust, "
          "or more iterations",
          it, rnorm / force_scale, g_lam, g_th, test.summary()));
    stalled = false;
    if (o.progress)
      o.progress(fmt::format("  coupled equilibrium: iteration {}, |R| / load scale {:.2e}, inflow {:.5f}, collective {:.3f} deg",
                             it, rnorm / force_scale, lam, theta));
    const double m0 = merit(rnorm, g_lam, g_th);
    if (!have_jacobian || m0 > 1e-2 * merit_before) {
      J = jacobian(c, model, q, lam, theta, u, sigma);
      J.factored = lu.compute(J.K);
      axial.factor(J.K);
      elastic_terms = numerics::product_terms(J.K, q).norm();
      have_jacobian = fresh = true;
    }
    merit_before = m0;
    Eigen::VectorXd rhs(n + m);
    rhs.head(n) = -e.R;
    int row = 0;
    if (u.inflow) rhs(n + row++) = -g_lam;
    if (u.collective) rhs(n + row++) = -g_th;
    const Eigen::VectorXd dx = bordered_solve(lu, J.factored, J.K, J.B, J.G, J.D, rhs);
    double step = 1.0;
    for (int ls = 0; ls < 12; ++ls, step *= 0.5) {
      Eigen::VectorXd qt = q + step * dx.head(n);
      const double lt = u.inflow ? lam + step * dx(n) : lam;
      const double tt = u.collective ? theta + step * dx(n + m - 1) : theta;
      // a new collective moves the frames (a new model); a new inflow only resets the air
      std::optional<beam::BladeModel> rebuilt;
      if (tt != theta) rebuilt.emplace(model_at(c, tt, lt));
      beam::BladeModel& mt = rebuilt ? *rebuilt : with_inflow(model, lt);
      Equations et = evaluate(mt, qt);
      if (!axial.empty() && et.R.allFinite()) {
        Eigen::VectorXd qc = qt;
        const Eigen::VectorXd R_plain = et.R;
        axial.correct(mt, qc, et.R, (1.0 - step) * axial.axial_part(e.R), 0, kAxialSweeps);
        if (!(et.R.norm() <= R_plain.norm()))
          et.R = R_plain;  // the correction made the trial worse (strong axial coupling): the plain one
        else if (qc != qt)
          qt = qc, et.ct = thrust_coefficient_per_force(mt) * mt.airload_force(qt).z();
      }
      const double mt_ = merit(et.R.norm(), g_inflow(lt, et.ct), g_thrust(et.ct));
      const bool descent = mt_ < m0;
      if (!descent && !fresh) {  // a stale Jacobian: rebuild it here and take the step again
        with_inflow(model, lam);
        merit_before = 0.0;
        break;
      }
      if (ls == 11 && !descent && !std::isfinite(mt_))
        throw ConvergenceError(fmt::format(
            "hover: the coupled Newton step gives no finite residual (|R| = {:.3e} of {:.3e} before it); "
            "try a smaller collective or thrust", rnorm, force_scale));
      if (descent || ls == 11) {
        stalled = !descent;
        q = qt, lam = lt, theta = tt;
        if (rebuilt) model = std::move(*rebuilt);
        e = std::move(et);  // the next step's residual
        fresh = false;
        break;
      }
      with_inflow(model, lam);
    }
  }

  out.equilibrium.q = q;
  out.equilibrium.stations = model.deflections(q);
  out.equilibrium.tip = out.equilibrium.stations.back();
  out.equilibrium.iterations = first.iterations + out.coupled_iterations;
  out.equilibrium.load_steps = first.load_steps;
  out.equilibrium.residual_norm = model.static_residual(q).norm();
  out.equilibrium.residual_history = history;
  out.equilibrium.convergence = test.result();
  out.equilibrium.convergence.iterations = out.equilibrium.iterations;
  out.convergence = test.result();
  out.collective_deg = theta;
  out.inflow = lam;
  out.rotor = rotor_parameters(model);
  out.ct_over_sigma = out.thrust_coefficient / sigma;
  const beam::AirloadResultant loads = model.airload_resultant(q);
  out.torque_coefficient = rotor_coefficients(model, loads).torque;
  out.max_angle_of_attack_deg = loads.max_angle_of_attack / kDeg;
  out.model = std::move(model);
  return out;
}

}  // namespace

HoverResult solve_hover(const beam::StructuralCase& c, const HoverOptions& options) {
  if (!options.start) return solve_from(c, options);
  try {
    return solve_from(c, options);
  } catch (const ConvergenceError&) {
    // the neighbour was too far (a fold, a jump in the parameter): from the undeformed blade
    HoverOptions cold = options;
    cold.start.reset();
    return solve_from(c, cold);
  }
}

}  // namespace rota::hover
