#include "rota/analysis/forward_flight.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rota/analysis/hover_equilibrium.hpp"
#include "rota/analysis/rigid_trim.hpp"
#include "rota/analysis/trim_equations.hpp"
#include "rota/beam/blade_element.hpp"
#include "rota/beam/blade_mesh.hpp"
#include "rota/core/error.hpp"

namespace rota::analysis {
namespace {

constexpr double kDeg = M_PI / 180.0;

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }

// The tip flap deflection (blade frame u3) is linear in the dofs: its value at q_ref and per mode.
struct TipFlap {
  double ref = 0.0;
  Eigen::VectorXd per_mode;
  double length = 1.0;  // R - e, for the flapping angle
};

TipFlap tip_flap(const rotor::ModalBlade& b) {
  const beam::BladeModel& m = b.model();
  TipFlap t;
  t.ref = m.deflections(b.basis().q_ref).back().u3;
  t.per_mode.resize(b.modes());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.dofs());
  const double z0 = m.deflections(zero).back().u3;
  for (int j = 0; j < b.modes(); ++j) t.per_mode(j) = m.deflections(b.basis().shapes.col(j)).back().u3 - z0;
  t.length = m.input().rotor.radius - m.input().rotor.root_offset;
  return t;
}

struct Scales {
  double force = 1.0, moment = 1.0;  // rho pi R^2 (Omega R)^2 and that times R
};

Scales coefficient_scales(const beam::BladeModel& m) {
  const beam::StructuralCase& c = m.input();
  const double R = c.rotor.radius, OR = m.omega() * R;
  Scales s;
  s.force = c.aero.air_density * M_PI * R * R * OR * OR;
  s.moment = s.force * R;
  return s;
}

}  // namespace

CoupledSolution solve_coupled(rotor::ModalBlade& blade, const rotor::FlightCondition& fc, const HarmonicBalance& hb,
                              Eigen::VectorXd& Y, rotor::Controls& u, const ForwardFlightOptions& o) {
  const std::vector<int> unknowns = trim_unknowns(fc.trim);
  const int N = hb.size(), nt = int(unknowns.size()), m = hb.modes();
  const double mu = fc.advance_ratio;
  const Scales sc = coefficient_scales(blade.model());
  const TipFlap tf = tip_flap(blade);
  const double sigma = rotor_parameters(blade.model()).solidity;

  struct State {
    HarmonicBalanceEvaluation hb;
    TrimInputs in;
    Eigen::VectorXd trim;
  };
  auto evaluate = [&](const Eigen::VectorXd& y, const rotor::Controls& uu, bool derivatives) {
    State s;
    s.hb = hb.evaluate(blade, uu, mu, y, derivatives);
    s.in.hub_coefficients << s.hb.mean_hub.head<3>() / sc.force, s.hb.mean_hub.tail<3>() / sc.moment;
    s.in.flap_1c = tf.per_mode.dot(y.segment(1 * m, m)) / tf.length;
    s.in.flap_1s = tf.per_mode.dot(y.segment(2 * m, m)) / tf.length;
    s.in.solidity = sigma;
    s.trim = trim_residual(fc, uu, s.in);
    return s;
  };

  // the harmonics of the axial coordinates (after the modes in each harmonic's block)
  std::vector<int> axial;
  const int mc = blade.basis().mode_count;
  for (int h = 0; h < 2 * hb.harmonics() + 1; ++h)
    for (int j = mc; j < m; ++j) axial.push_back(h * m + j);

  CoupledSolution out;
  // the size of the blade equations' forcing: their residual with no response at the start, but
  // at least that of a modal deflection of 1 % R (near hover the reference state is already
  // nearly the solution and the forcing vanishes): f ~ nu^2 y with y ~ sqrt(blade mass) x deflection
  double blade_mass = 0.0;
  for (const auto& el : blade.model().elements())
    for (std::size_t g = 0; g < el.points.size(); ++g) blade_mass += el.weights[g] * el.points[g].section.mass;
  const double floor = 0.01 * std::sqrt(blade_mass) * blade.model().input().rotor.radius;
  const bool from_rest = Y.isZero(0.0);
  State s = evaluate(Y, u, false);  // the derivatives only when a Newton step needs them
  const double forcing =
      std::max(floor, (from_rest ? s : evaluate(Eigen::VectorXd::Zero(N), u, false)).hb.residual.cwiseAbs().maxCoeff());
  auto merit = [&](const State& st) {
    return std::pow(st.hb.residual.norm() / forcing, 2) + std::pow(st.trim.norm() / 1e-3, 2);
  };
  // The Jacobian and its factors are kept from one iteration to the next while the iteration
  // converges (a modified Newton step, its inverse updated by Broyden's rule): as long as the last
  // step reduced the merit's square root by kReuse or more. A step with a kept Jacobian that does
  // not reduce the merit is not taken: the Jacobian is recomputed there and the step repeated.
  // (A fresh Jacobian costs 3 x coordinates derivative directions at every azimuth, a kept one
  // only the plain evaluations of the step.)
  constexpr double kReuse = 0.3;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu, lu_axial;
  bool have_jacobian = false;
  // Between Jacobians the kept one's inverse is updated by Broyden's (good) rank-one updates,
  // H = J^-1 + sum a_j b_j^T, from the steps taken and the residual changes they made (faster
  // than the plain chord steps: on the composite blade at mu = 0.3, one Jacobian and ~11 steps
  // instead of three Jacobians and 4 steps).
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> updates;
  auto apply_inverse = [&](const Eigen::VectorXd& r) {
    Eigen::VectorXd x = lu.solve(r);
    for (const auto& [a, b] : updates) x += a * b.dot(r);
    return x;
  };
  auto trim_vector = [&](const rotor::Controls& uu) {
    const TrimVector t = to_vector(uu);
    Eigen::VectorXd v(nt);
    for (int k = 0; k < nt; ++k) v(k) = t(unknowns[k]);
    return v;
  };
  double contraction = 1.0;  // sqrt(merit after / before) of the last step
  bool kept_last = false, polished = false;  // the last step with a kept Jacobian; the polish step done
  for (int it = 0;; ++it) {
    const double rb = s.hb.residual.cwiseAbs().maxCoeff() / forcing;
    const double rt = nt ? s.trim.cwiseAbs().maxCoeff() : 0.0;
    if (!finite(s.hb.residual) || !finite(s.trim))
      throw ConvergenceError(fmt::format("forward flight at mu = {:.3f}: the response became non-finite", mu));
    out.residual_history.push_back(rb);
    out.trim_residual_history.push_back(rt);
    if (o.progress)
      o.progress(fmt::format("  mu {:.3f}  iteration {:2d}  |f| {:.2e}  |trim| {:.2e}  theta0 {:.3f} deg", mu, it, rb,
                             rt, u.collective / kDeg));
    // Converged. After a step with a kept Jacobian (linear convergence: the residual lands just
    // under the tolerance, where a fresh Newton step lands far below it) one more such step
    // polishes the solution to the accuracy of Newton's method, when it lowers the merit.
    const bool met = rb <= o.tolerance && rt <= o.tolerance;
    const bool deep = rb <= 1e-2 * o.tolerance && rt <= 1e-2 * o.tolerance;
    if (met && (!kept_last || polished || deep || it >= o.max_iterations)) {
      out.iterations = it;
      break;
    }
    polished = met;  // this step is the polish step
    if (it >= o.max_iterations)
      throw ConvergenceError(fmt::format(
          "forward flight at mu = {:.3f}: no coupled trim after {} Newton iterations (|f| {:.2e}, |trim| {:.2e}); "
          "try more harmonics or modes, a lower advance ratio, or check that the trim targets can be reached",
          mu, it, rb, rt));
    const double m0 = merit(s);
    bool stop = false;
    for (bool fresh = !have_jacobian || contraction > kReuse;; fresh = true) {
      if (fresh && polished) {  // the polish step did not lower the merit: converged as it was
        stop = true;
        break;
      }
      if (fresh) {
        // Jacobian: blade-blade exact (AD); blade-trim and trim-trim by forward differences in
        // the controls from the current state (they enter through the blade frame's geometry);
        // trim-blade exact (linear in the loads)
        if (s.hb.d_residual.size() == 0) s = evaluate(Y, u, true);
        Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N + nt, N + nt);
        J.topLeftCorner(N, N) = s.hb.d_residual;
        if (nt) {
          const Eigen::MatrixXd G = trim_residual_load_gradient(fc, u, s.in);
          Eigen::MatrixXd dL(8, N);
          dL.topRows<3>() = s.hb.d_mean_hub.topRows<3>() / sc.force;
          dL.middleRows<3>(3) = s.hb.d_mean_hub.bottomRows<3>() / sc.moment;
          dL.row(6).setZero(), dL.row(7).setZero();
          dL.row(6).segment(1 * m, m) = tf.per_mode.transpose() / tf.length;
          dL.row(7).segment(2 * m, m) = tf.per_mode.transpose() / tf.length;
          J.bottomLeftCorner(nt, N) = G * dL;
          const TrimVector t0 = to_vector(u);
          for (int k = 0; k < nt; ++k) {
            const int v = unknowns[k];
            const double h = 1e-6;
            TrimVector tp = t0, tm = t0;
            tp(v) += h, tm(v) -= h;
            if (v == kShaftAngle) {  // the blade does not see the shaft angle (mu is given)
              J.bottomRows(nt).col(N + k) =
                  (trim_residual(fc, from_vector(tp), s.in) - trim_residual(fc, from_vector(tm), s.in)) / (2 * h);
              continue;
            }
            const State sp = evaluate(Y, from_vector(tp), false);
            J.topRows(N).col(N + k) = (sp.hb.residual - s.hb.residual) / h;
            J.bottomRows(nt).col(N + k) = (sp.trim - s.trim) / h;
          }
        }
        lu.compute(J);
        updates.clear();
        // The axial coordinates' correction: the Newton step is linear, but the foreshortening
        // of a flap change is quadratic and stiff (EA), so after each step the axial equations
        // are re-solved with the rest held (chord iterations on the axial block of the Jacobian).
        if (!axial.empty()) {
          Eigen::MatrixXd Jaa(axial.size(), axial.size());
          for (std::size_t a = 0; a < axial.size(); ++a)
            for (std::size_t b = 0; b < axial.size(); ++b) Jaa(a, b) = J(axial[a], axial[b]);
          lu_axial.compute(Jaa);
        }
        have_jacobian = true;
      }
      Eigen::VectorXd rhs(N + nt);
      rhs << s.hb.residual, s.trim;
      const Eigen::VectorXd dx = -apply_inverse(rhs);
      if (!finite(dx))
        throw ConvergenceError(fmt::format("forward flight at mu = {:.3f}: singular coupled Jacobian", mu));
      auto axial_correction = [&](Eigen::VectorXd& Yt, const rotor::Controls& ut, State& st) {
        // up to 3 corrections after a step with a fresh Jacobian, 1 after a (small) modified step
        for (int k = 0; k < (fresh ? 3 : 1) && !axial.empty(); ++k) {
          Eigen::VectorXd ra(axial.size());
          for (std::size_t a = 0; a < axial.size(); ++a) ra(a) = st.hb.residual(axial[a]);
          // done when the axial equations no longer dominate the residual
          if (ra.cwiseAbs().maxCoeff() <= st.hb.residual.cwiseAbs().maxCoeff() * 0.999 ||
              ra.cwiseAbs().maxCoeff() <= 1e-3 * o.tolerance * forcing)
            break;
          const Eigen::VectorXd d = lu_axial.solve(ra);
          for (std::size_t a = 0; a < axial.size(); ++a) Yt(axial[a]) -= d(a);
          st = evaluate(Yt, ut, false);
        }
      };
      // backtracking on the scaled residual
      bool taken = false;
      double step = 1.0;
      for (int ls = 0;; ++ls) {
        Eigen::VectorXd Yt = Y + step * dx.head(N);
        TrimVector tv = to_vector(u);
        for (int k = 0; k < nt; ++k) tv(unknowns[k]) += step * dx(N + k);
        const rotor::Controls ut = from_vector(tv);
        State st = evaluate(Yt, ut, false);
        if (finite(st.hb.residual)) axial_correction(Yt, ut, st);
        const bool ok = finite(st.hb.residual) && finite(st.trim);
        if (!fresh && !(ok && merit(st) < m0)) break;  // a kept Jacobian: recompute it instead
        if ((ok && merit(st) < m0) || (ok && ls >= 6)) {
          contraction = std::sqrt(merit(st) / m0);
          {  // the secant of this step: x = (Y, trim variables), F = (f, trim equations)
            Eigen::VectorXd sx(N + nt), dF(N + nt);
            sx << Yt - Y, trim_vector(ut) - trim_vector(u);
            dF << st.hb.residual - s.hb.residual, st.trim - s.trim;
            const Eigen::VectorXd Hy = apply_inverse(dF);
            const double d = sx.dot(Hy);
            if (std::abs(d) > 1e-12 * sx.norm() * Hy.norm()) {
              Eigen::VectorXd b = lu.transpose().solve(sx);
              for (const auto& [a0, b0] : updates) b += b0 * a0.dot(sx);
              updates.emplace_back((sx - Hy) / d, std::move(b));
            }
          }
          Y = Yt;
          u = ut;
          s = std::move(st);  // without derivatives: computed when the next step needs them
          kept_last = !fresh;
          taken = true;
          break;
        }
        if (ls >= 6)
          throw ConvergenceError(fmt::format("forward flight at mu = {:.3f}: the line search found no finite response", mu));
        step *= 0.5;
      }
      if (taken) break;
    }
    if (stop) {
      out.iterations = it;
      break;
    }
  }
  out.last = s.hb;
  out.flap_1c = s.in.flap_1c;
  out.flap_1s = s.in.flap_1s;
  return out;
}

ForwardFlightResult solve_forward_flight(const beam::StructuralCase& c, const rotor::FlightCondition& fc,
                                         const ForwardFlightOptions& o) {
  if (!c.aero.enabled) throw ConvergenceError("forward flight needs the blade's aerodynamics (an `aero` block)");
  ForwardFlightResult out;
  out.condition = fc;
  const beam::BladeModel model0(c);
  out.rotor = rotor_parameters(model0);
  // the rigid-blade start: linear twist and the pitch offset of its line at the rotor axis
  const double R = c.rotor.radius, e = c.rotor.root_offset;
  const double be = beam::pretwist_at(c.blade.pretwist, e).first, bR = beam::pretwist_at(c.blade.pretwist, R).first;
  RigidTrimInputs ri;
  ri.lift_slope = c.aero.airfoil.lift_slope;
  ri.solidity = out.rotor.solidity;
  ri.lock_number = out.rotor.lock_number;
  ri.twist = (bR - be) * R / (R - e);
  ri.pitch_offset = be - ri.twist * e / R;
  out.rigid_start = rigid_trim(fc, ri);

  // the reference state: the hover equilibrium at the rigid trim's collective and inflow, and the
  // rotating modes in vacuo about it
  HoverOptions ho;
  ho.collective_deg = out.rigid_start.collective / kDeg;
  ho.inflow = InflowModel::prescribed;
  ho.prescribed_inflow = out.rigid_start.inflow;
  HoverResult hover = solve_hover(c, ho);
  rotor::ModalBasis basis = rotor::build_modal_basis(*hover.model, hover.equilibrium.q, o.basis);
  out.blade = std::make_shared<rotor::ModalBlade>(*hover.model, std::move(basis));
  rotor::ModalBlade& blade = *out.blade;

  const int nb = c.rotor.blades;
  out.harmonics = o.harmonics;
  out.azimuths = o.azimuths > 0 ? o.azimuths : default_azimuths(o.harmonics, nb);
  const HarmonicBalance hb(blade.modes(), o.harmonics, out.azimuths, nb);
  Eigen::VectorXd Y = Eigen::VectorXd::Zero(hb.size());
  rotor::Controls u = out.rigid_start;
  CoupledSolution sol;
  try {
    sol = solve_coupled(blade, fc, hb, Y, u, o);
  } catch (const ConvergenceError& err) {
    if (!o.continuation || fc.advance_ratio <= 0.1) throw;
    if (o.progress) o.progress(std::string("  direct solution failed (") + err.what() + "); stepping mu up from hover");
    // continuation: from a low advance ratio up, each step starting from the last solution
    const int steps = int(std::ceil(fc.advance_ratio / 0.05));
    Y.setZero();
    rotor::FlightCondition f = fc;
    f.advance_ratio = fc.advance_ratio / steps;
    u = rigid_trim(f, ri);
    for (int k = 1; k <= steps; ++k) {
      f.advance_ratio = fc.advance_ratio * k / steps;
      sol = solve_coupled(blade, f, hb, Y, u, o);
      out.continuation_steps = k;
    }
  }
  out.controls = u;
  out.iterations = sol.iterations;
  out.residual_history = sol.residual_history;
  out.trim_residual_history = sol.trim_residual_history;
  out.flap_1c = sol.flap_1c, out.flap_1s = sol.flap_1s;
  out.response = hb.series(Y);
  const Scales sc = coefficient_scales(blade.model());
  out.thrust_coefficient = sol.last.mean_hub(2) / sc.force;
  out.ct_over_sigma = out.thrust_coefficient / out.rotor.solidity;
  out.hub = rotor::hub_loads(sol.last.root, nb, std::min(out.azimuths / 2, 3 * nb));

  // m0: the blade's mean mass per length, for the nondimensional hub loads
  double mass = 0.0, length = 0.0;
  for (const auto& el : blade.model().elements())
    for (std::size_t g = 0; g < el.points.size(); ++g) {
      mass += el.weights[g] * el.points[g].section.mass;
      length += el.weights[g];
    }
  out.reference_mass_per_length = mass / length;
  const double W = blade.omega();
  out.force_scale = out.reference_mass_per_length * W * W * R * R;
  out.moment_scale = out.force_scale * R;

  const int ntip = 72;
  for (int i = 0; i < ntip; ++i) {
    TipSample t;
    t.psi = 2.0 * M_PI * i / ntip;
    const beam::NodeDeflection d = blade.model().deflections(blade.physical(out.response.value(t.psi))).back();
    t.lag = d.u2, t.flap = d.u3, t.twist = d.twist;
    out.tip.push_back(t);
  }
  return out;
}

}  // namespace rota::analysis
