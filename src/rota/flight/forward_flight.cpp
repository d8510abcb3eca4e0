#include "rota/flight/forward_flight.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rota/beam/blade_element.hpp"
#include "rota/beam/blade_mesh.hpp"
#include "rota/core/error.hpp"
#include "rota/flight/rigid_trim.hpp"
#include "rota/flight/trim_equations.hpp"
#include "rota/hover/hover_equilibrium.hpp"
#include "rota/numerics/convergence.hpp"

namespace rota::flight {
namespace {

constexpr double kDeg = M_PI / 180.0;

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }

// The tip flap deflection (blade frame u3) is linear in the dofs: its change per coordinate,
// divided by R - e (the flapping angle).
Eigen::VectorXd tip_flap_per_coordinate(const ModalBlade& b) {
  const beam::BladeModel& m = b.model();
  Eigen::VectorXd per(b.modes());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.dofs());
  const double z0 = m.deflections(zero).back().u3;
  const double length = m.input().rotor.radius - m.input().rotor.root_offset;
  for (int j = 0; j < b.modes(); ++j) per(j) = (m.deflections(b.basis().shapes.col(j)).back().u3 - z0) / length;
  return per;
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

CoupledEquations::CoupledEquations(ModalBlade& blade, const FlightCondition& fc,
                                   const HarmonicBalance& hb)
    : blade_(blade), fc_(fc), hb_(hb), unknowns_(trim_unknowns(fc.trim)) {
  const Scales sc = coefficient_scales(blade.model());
  force_scale_ = sc.force, moment_scale_ = sc.moment;
  tip_flap_ = tip_flap_per_coordinate(blade);
  solidity_ = hover::rotor_parameters(blade.model()).solidity;
}

CoupledEquations::State CoupledEquations::evaluate(const Eigen::VectorXd& y, const Controls& u,
                                                   bool derivatives) const {
  const int m = hb_.modes();
  State s;
  s.hb = hb_.evaluate(blade_, u, fc_.advance_ratio, y, derivatives);
  s.in.hub_coefficients << s.hb.mean_hub.head<3>() / force_scale_, s.hb.mean_hub.tail<3>() / moment_scale_;
  s.in.flap_1c = tip_flap_.dot(y.segment(1 * m, m));
  s.in.flap_1s = tip_flap_.dot(y.segment(2 * m, m));
  s.in.solidity = solidity_;
  s.trim = trim_residual(fc_, u, s.in);
  return s;
}

Eigen::MatrixXd CoupledEquations::jacobian(const Eigen::VectorXd& Y, const Controls& u, State& s,
                                           bool central) const {
  const int N = hb_.size(), nt = trim_size(), m = hb_.modes();
  if (s.hb.d_residual.size() == 0) s = evaluate(Y, u, true);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N + nt, N + nt);
  J.topLeftCorner(N, N) = s.hb.d_residual;
  if (nt == 0) return J;
  const Eigen::MatrixXd G = trim_residual_load_gradient(fc_, u, s.in);
  Eigen::MatrixXd dL(8, N);
  dL.topRows<3>() = s.hb.d_mean_hub.topRows<3>() / force_scale_;
  dL.middleRows<3>(3) = s.hb.d_mean_hub.bottomRows<3>() / moment_scale_;
  dL.row(6).setZero(), dL.row(7).setZero();
  dL.row(6).segment(1 * m, m) = tip_flap_.transpose();
  dL.row(7).segment(2 * m, m) = tip_flap_.transpose();
  J.bottomLeftCorner(nt, N) = G * dL;
  const TrimVector t0 = to_vector(u);
  for (int k = 0; k < nt; ++k) {
    const int v = unknowns_[k];
    const double h = 1e-6;
    TrimVector tp = t0, tm = t0;
    tp(v) += h, tm(v) -= h;
    if (v == kShaftAngle) {  // the blade does not see the shaft angle (mu is given)
      J.bottomRows(nt).col(N + k) =
          (trim_residual(fc_, from_vector(tp), s.in) - trim_residual(fc_, from_vector(tm), s.in)) / (2 * h);
      continue;
    }
    const State sp = evaluate(Y, from_vector(tp), false);
    if (central) {
      const State sm = evaluate(Y, from_vector(tm), false);
      J.topRows(N).col(N + k) = (sp.hb.residual - sm.hb.residual) / (2 * h);
      J.bottomRows(nt).col(N + k) = (sp.trim - sm.trim) / (2 * h);
      continue;
    }
    J.topRows(N).col(N + k) = (sp.hb.residual - s.hb.residual) / h;
    J.bottomRows(nt).col(N + k) = (sp.trim - s.trim) / h;
  }
  return J;
}

Eigen::VectorXd CoupledEquations::residual(const State& s) const {
  Eigen::VectorXd F(size());
  F << s.hb.residual, s.trim;
  return F;
}

Eigen::VectorXd CoupledEquations::trim_vector(const Controls& u) const {
  const TrimVector t = to_vector(u);
  Eigen::VectorXd v(trim_size());
  for (int k = 0; k < trim_size(); ++k) v(k) = t(unknowns_[k]);
  return v;
}

Controls CoupledEquations::with_trim(const Controls& u, const Eigen::VectorXd& t) const {
  TrimVector v = to_vector(u);
  for (int k = 0; k < trim_size(); ++k) v(unknowns_[k]) = t(k);
  return from_vector(v);
}

CoupledSolution solve_coupled(ModalBlade& blade, const FlightCondition& fc, const HarmonicBalance& hb,
                              Eigen::VectorXd& Y, Controls& u, const ForwardFlightOptions& o) {
  const CoupledEquations eq(blade, fc, hb);
  using State = CoupledEquations::State;
  const int N = hb.size(), nt = eq.trim_size(), m = hb.modes();
  const double mu = fc.advance_ratio;
  auto evaluate = [&](const Eigen::VectorXd& y, const Controls& uu, bool derivatives) {
    return eq.evaluate(y, uu, derivatives);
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
  // The round-off floor of f (relative to the forcing): the terms that cancel in it are the
  // reference state's (the centrifugal, applied and aerodynamic loads at rest against the elastic
  // forces' terms, modal_reference_terms), the response's (the terms of df/dY Y at the last
  // Jacobian) and the forcing itself. The trim equations' floor: the size of the hub
  // coefficients, the flapping and the controls entering them.
  const double reference_terms = modal_reference_terms(blade);
  double response_terms = 0.0;
  numerics::ConvergenceTest test;
  bool stalled = false;  // the last step, with a fresh Jacobian, did not lower the merit
  auto parts = [&](const State& st, double rb, double rt) {
    std::vector<numerics::ResidualPart> p{{rb, numerics::roundoff_floor(reference_terms + response_terms + forcing) / forcing, o.tolerance}};
    if (nt) {
      const double terms = st.in.hub_coefficients.cwiseAbs().maxCoeff() + std::abs(st.in.flap_1c) +
                           std::abs(st.in.flap_1s) + eq.trim_vector(u).cwiseAbs().maxCoeff();
      p.push_back({rt, numerics::roundoff_floor(terms), o.tolerance});
    }
    return p;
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
  auto trim_vector = [&](const Controls& uu) { return eq.trim_vector(uu); };
  double contraction = 1.0;  // sqrt(merit after / before) of the last step
  bool kept_last = false, polished = false;  // the last step with a kept Jacobian; the polish step done
  std::vector<double> merits;  // at every iteration (for the stall window)
  double trust = o.trim_trust;  // the trust radius of the trim variables (from rest; 0: none)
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
    // At the round-off floor (above the tolerance) and stalled, it is converged as it is.
    const bool accepted = test.check(parts(s, rb, rt), it, stalled || it >= o.max_iterations);
    const bool met = accepted && test.result().accepted_by == numerics::Convergence::AcceptedBy::tolerance;
    const bool deep = rb <= 1e-2 * o.tolerance && rt <= 1e-2 * o.tolerance;
    if ((met && (!kept_last || polished || deep || it >= o.max_iterations)) || (accepted && !met)) {
      out.iterations = it;
      break;
    }
    polished = met;  // this step is the polish step
    merits.push_back(merit(s));
    const int w = o.stall_iterations;
    if (w > 0 && it >= w && !(merits[std::size_t(it)] < 0.25 * merits[std::size_t(it - w)]))
      throw ConvergenceError(fmt::format("forward flight at mu = {:.3f}: the coupled trim stalled (the merit did not "
                                         "halve in {} Newton iterations; {})",
                                         mu, w, test.summary()));
    if (it >= o.max_iterations)
      throw ConvergenceError(fmt::format(
          "forward flight at mu = {:.3f}: no coupled trim after {} Newton iterations (|f| {:.2e}, |trim| {:.2e}; {}); "
          "try more harmonics or modes, a lower advance ratio, more iterations, or check that the trim targets "
          "can be reached",
          mu, it, rb, rt, test.summary()));
    stalled = false;
    const double m0 = merit(s);
    bool stop = false;
    for (bool fresh = !have_jacobian || contraction > kReuse;; fresh = true) {
      if (fresh && polished) {  // the polish step did not lower the merit: converged as it was
        stop = true;
        break;
      }
      if (fresh) {
        const Eigen::MatrixXd J = eq.jacobian(Y, u, s);
        lu.compute(J);
        response_terms = numerics::product_terms(s.hb.d_residual, Y).maxCoeff();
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
      auto axial_correction = [&](Eigen::VectorXd& Yt, const Controls& ut, State& st) {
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
      // The trust region on the trim variables (ForwardFlightOptions::trim_trust): from rest only;
      // a solve from a neighbouring solution takes its Newton steps whole. The radius doubles
      // after a step taken whole and shrinks to the step taken after a backtrack.
      const double trim_step = nt && from_rest && trust > 0.0 ? dx.tail(nt).cwiseAbs().maxCoeff() : 0.0;
      const double first_step = trim_step > trust ? trust / trim_step : 1.0;
      double step = first_step;
      for (int ls = 0;; ++ls) {
        Eigen::VectorXd Yt = Y + step * dx.head(N);
        const Controls ut = eq.with_trim(u, trim_vector(u) + step * dx.tail(nt));
        State st = evaluate(Yt, ut, false);
        if (finite(st.hb.residual) && !axial.empty()) {
          // the correction holds the other coordinates; where it makes the trial worse (strong
          // axial coupling), the plain trial is kept
          const Eigen::VectorXd Y_plain = Yt;
          const State s_plain = st;
          axial_correction(Yt, ut, st);
          if (!(finite(st.hb.residual) && finite(st.trim) && merit(st) <= merit(s_plain))) Yt = Y_plain, st = s_plain;
        }
        const bool ok = finite(st.hb.residual) && finite(st.trim);
        if (!fresh && !(ok && merit(st) < m0)) break;  // a kept Jacobian: recompute it instead
        if ((ok && merit(st) < m0) || (ok && ls >= 6)) {
          contraction = std::sqrt(merit(st) / m0);
          stalled = fresh && !(merit(st) < m0);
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
          if (trim_step > 0.0) trust = step == first_step ? 2.0 * trust : std::max(step * trim_step, 0.2 * o.trim_trust);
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
  out.convergence = test.result();
  out.last = s.hb;
  out.flap_1c = s.in.flap_1c;
  out.flap_1s = s.in.flap_1s;
  return out;
}

FlightReference flight_reference(const beam::StructuralCase& c, const FlightCondition& fc) {
  FlightReference ref;
  ref.rotor = hover::rotor_parameters(beam::BladeModel(c));
  // the rigid-blade start: linear twist and the pitch offset of its line at the rotor axis
  const double R = c.rotor.radius, e = c.rotor.root_offset;
  const double be = beam::pretwist_at(c.blade.pretwist, e).first, bR = beam::pretwist_at(c.blade.pretwist, R).first;
  RigidTrimInputs& ri = ref.rigid;
  ri.lift_slope = c.aero.airfoil.lift_slope;
  ri.solidity = ref.rotor.solidity;
  ri.lock_number = ref.rotor.lock_number;
  ri.twist = (bR - be) * R / (R - e);
  ri.pitch_offset = be - ri.twist * e / R;
  ref.rigid_start = rigid_trim(fc, ri);
  return ref;
}

beam::BladeModel reference_model(const beam::StructuralCase& c, const Controls& at) {
  // as solve_hover builds it at a prescribed collective and inflow
  beam::StructuralCase cc = c;
  cc.rotor.collective_deg = at.collective / kDeg;
  beam::BladeModel m(cc);
  aero::Inflow in;
  in.inflow_ratio = at.inflow;
  m.set_inflow(in);
  return m;
}

std::shared_ptr<ModalBlade> reference_blade(const beam::StructuralCase& c, const FlightReference& ref,
                                                   const ModalBasisOptions& o) {
  hover::HoverOptions ho;
  ho.collective_deg = ref.rigid_start.collective / kDeg;
  ho.inflow = hover::InflowModel::prescribed;
  ho.prescribed_inflow = ref.rigid_start.inflow;
  hover::HoverResult hover = hover::solve_hover(c, ho);
  ModalBasis basis = build_modal_basis(*hover.model, hover.equilibrium.q, o);
  return std::make_shared<ModalBlade>(*hover.model, std::move(basis));
}

void fill_flight_result(ForwardFlightResult& out, const HarmonicBalance& hb, const Eigen::VectorXd& Y,
                        const Controls& u, const HarmonicBalanceEvaluation& at, double flap_1c,
                        double flap_1s) {
  const ModalBlade& blade = *out.blade;
  const beam::StructuralCase& c = blade.model().input();
  const int nb = c.rotor.blades;
  const double R = c.rotor.radius;
  out.controls = u;
  out.flap_1c = flap_1c, out.flap_1s = flap_1s;
  out.response = hb.series(Y);
  const Scales sc = coefficient_scales(blade.model());
  out.thrust_coefficient = at.mean_hub(2) / sc.force;
  out.ct_over_sigma = out.thrust_coefficient / out.rotor.solidity;
  out.hub = hub_loads(at.root, nb, std::min(out.azimuths / 2, 3 * nb));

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
  out.tip.clear();
  for (int i = 0; i < ntip; ++i) {
    TipSample t;
    t.psi = 2.0 * M_PI * i / ntip;
    const beam::NodeDeflection d = blade.model().deflections(blade.physical(out.response.value(t.psi))).back();
    t.lag = d.u2, t.flap = d.u3, t.twist = d.twist;
    out.tip.push_back(t);
  }
  // the linear lift knows no stall: the largest angle of attack over the disk, for a warning
  ModalBlade probe = blade;
  out.max_angle_of_attack_deg = 0.0;
  for (int i = 0; i < 24; ++i) {
    const double psi = 2.0 * M_PI * i / 24;
    out.max_angle_of_attack_deg =
        std::max(out.max_angle_of_attack_deg, probe.max_angle_of_attack(u, out.condition.advance_ratio, psi,
                                                                         out.response.value(psi), out.response.rate(psi)) /
                                                  kDeg);
  }
}

namespace {

void record_solution(ForwardFlightResult& out, const CoupledSolution& sol) {
  out.iterations = sol.iterations;
  out.convergence = sol.convergence;
  out.residual_history = sol.residual_history;
  out.trim_residual_history = sol.trim_residual_history;
}

}  // namespace

ForwardFlightResult solve_forward_flight_from(std::shared_ptr<ModalBlade> blade,
                                              const FlightCondition& fc, const ForwardFlightOptions& o,
                                              Eigen::VectorXd Y, Controls u, const Controls& rigid_start) {
  ForwardFlightResult out;
  out.condition = fc;
  out.rotor = hover::rotor_parameters(blade->model());
  out.rigid_start = rigid_start;
  out.blade = std::move(blade);
  const int nb = out.blade->model().input().rotor.blades;
  out.harmonics = o.harmonics;
  out.azimuths = o.azimuths > 0 ? o.azimuths : default_azimuths(o.harmonics, nb);
  const HarmonicBalance hb(out.blade->modes(), o.harmonics, out.azimuths, nb, o.threads);
  const CoupledSolution sol = solve_coupled(*out.blade, fc, hb, Y, u, o);
  record_solution(out, sol);
  fill_flight_result(out, hb, Y, u, sol.last, sol.flap_1c, sol.flap_1s);
  return out;
}

ForwardFlightResult solve_forward_flight(const beam::StructuralCase& c, const FlightCondition& fc,
                                         const ForwardFlightOptions& o) {
  if (!c.aero.enabled) throw ConvergenceError("forward flight needs the blade's aerodynamics (an `aero` block)");
  ForwardFlightResult out;
  out.condition = fc;
  const FlightReference ref = flight_reference(c, fc);
  out.rotor = ref.rotor;
  out.rigid_start = ref.rigid_start;

  out.blade = reference_blade(c, ref, o.basis);
  ModalBlade& blade = *out.blade;

  const int nb = c.rotor.blades;
  out.harmonics = o.harmonics;
  out.azimuths = o.azimuths > 0 ? o.azimuths : default_azimuths(o.harmonics, nb);
  const HarmonicBalance hb(blade.modes(), o.harmonics, out.azimuths, nb, o.threads);
  Eigen::VectorXd Y = Eigen::VectorXd::Zero(hb.size());
  Controls u = out.rigid_start;
  CoupledSolution sol;
  // From the rigid-blade trim: Newton with whole steps; when it fails or stalls, Newton with the
  // trim variables in a trust region; when that fails too, the continuation in mu. Each of the two
  // orders trims designs the other does not (a strongly coupled blade: the whole steps stall
  // after a first step of -6 deg of collective and one of +22 deg; another: the trust region leads
  // to a stationary point of the merit that is no solution, at 0.9 deg instead of 3.9 deg).
  const bool fallback = o.continuation && fc.advance_ratio > 0.1;
  std::vector<ForwardFlightOptions> attempts(1, o);
  if (fallback) {
    attempts[0].stall_iterations = attempts[0].stall_iterations > 0 ? attempts[0].stall_iterations : kDirectStallIterations;
    attempts.push_back(attempts[0]);
    attempts[0].trim_trust = 0.0;
    attempts[1].trim_trust = o.trim_trust > 0.0 ? o.trim_trust : kTrimTrust;
  }
  std::string failures;
  for (std::size_t a = 0; a < attempts.size(); ++a) {
    try {
      Y.setZero();
      u = out.rigid_start;
      sol = solve_coupled(blade, fc, hb, Y, u, attempts[a]);
      failures.clear();
      break;
    } catch (const ConvergenceError& err) {
      if (!fallback) throw;
      failures += std::string(failures.empty() ? "" : "; ") + err.what();
      if (o.progress)
        o.progress(std::string("  direct solution ") + (a == 0 ? "" : "in a trust region ") + "failed (" + err.what() +
                   ")");
    }
  }
  if (!failures.empty()) {
    if (o.progress) o.progress("  stepping mu up from hover");
    // Continuation: from a low advance ratio up, each step from the last solution, on a basis of
    // its own: built about that step's rigid-blade reference (as a direct solve at that advance
    // ratio would be), the last solution projected onto it; the last step is on the requested
    // advance ratio's basis, so the result is the one a direct solve would have found. (On the
    // requested one's basis throughout, a step at mu = 0.05 of a chain to mu = 1 starts from a
    // reference at mu = 1's collective, -13 deg off, and stalls where a direct mu = 0.05 solve
    // converges in 6 iterations.)
    const int steps = int(std::ceil(fc.advance_ratio / 0.05));
    Y.setZero();
    FlightCondition f = fc;
    ForwardFlightOptions step = o;
    step.stall_iterations = 0;  // nothing to fall back on
    std::shared_ptr<ModalBlade> previous;
    double reached = 0.0, reached_collective = 0.0;
    for (int k = 1; k <= steps; ++k) {
      f.advance_ratio = fc.advance_ratio * k / steps;
      const FlightReference rk = k < steps ? flight_reference(c, f) : ref;
      std::shared_ptr<ModalBlade> bk = k < steps ? reference_blade(c, rk, o.basis) : out.blade;
      if (k == 1) u = rk.rigid_start;
      // the first step is from rest (the trim in a trust region); the intermediate ones only start
      // the next, so they stop at kContinuationTolerance; the last is solved to the tolerance asked
      step.trim_trust = k == 1 ? attempts.back().trim_trust : 0.0;
      step.tolerance = k < steps ? std::max(o.tolerance, kContinuationTolerance) : o.tolerance;
      if (previous) {
        FourierSeries s = hb.series(Y);
        s.coefficients = coefficients_on_basis(previous->basis(), bk->basis(), s.coefficients);
        Y = hb.stacked(s);
      }
      try {
        sol = solve_coupled(*bk, f, hb, Y, u, step);
      } catch (const ConvergenceError& err) {
        throw ConvergenceError(fmt::format(
            "forward flight at mu = {:.3f}: no trim. The direct solution failed twice (whole Newton steps, then "
            "the trim in a trust region), and the continuation in mu from hover {}, then failed at mu = {:.3f} "
            "(step {} of {}): {}",
            fc.advance_ratio,
            k == 1 ? std::string("could not start")
                   : fmt::format("reached mu = {:.3f} at {:.1f} deg of collective", reached, reached_collective / kDeg),
            f.advance_ratio, k, steps, err.what()));
      }
      reached = f.advance_ratio, reached_collective = u.collective;
      out.continuation_steps = k;
      previous = std::move(bk);
    }
  }
  record_solution(out, sol);
  fill_flight_result(out, hb, Y, u, sol.last, sol.flap_1c, sol.flap_1s);
  return out;
}

double vibration_objective(const ForwardFlightResult& r) {
  const Load6 a = r.hub.harmonic(r.hub.blades).amplitude();
  double f = 0.0, m = 0.0;
  for (int k = 0; k < 3; ++k) f += std::pow(a(k) / r.force_scale, 2), m += std::pow(a(3 + k) / r.moment_scale, 2);
  return std::sqrt(f) + std::sqrt(m);
}

}  // namespace rota::flight
