#include "rota/structure/static_equilibrium.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <string>

#include "rota/beam/band_ordering.hpp"
#include "rota/core/error.hpp"
#include "rota/numerics/banded_solver.hpp"
#include "rota/numerics/convergence.hpp"
#include "rota/structure/axial_correction.hpp"

namespace rota::structure {
namespace {

struct StepOutcome {
  bool converged = false;
  bool too_far = false;  // the exact Newton step had to be cut below kCutBelow: split the load instead
  int iterations = 0;
  numerics::Convergence convergence;
};

// A load increment whose exact Newton step must be shortened below this fraction to lower |R| is
// too large for the linearization (a large rotation taken as a change of the slopes v', w', which
// cannot exceed 1): halving the increment costs a few iterations, damping costs dozens.
constexpr double kCutBelow = 0.25;
// Axial corrections of a trial state: at most this many, stopped once the axial equations no
// longer dominate the residual (each costs one residual, far less than a tangent).
constexpr int kAxialSweeps = 6;

// Newton from q at the model's current load factor, with a backtracking line search on |R|.
// `start_R`, `start_K`: the residual and the tangent at the starting q when already known (the
// first load step starts where the force scale was measured); R: the residual at the final q.
// load_norm: |R| of the full load on the undeformed blade, the size of the applied and
// centrifugal terms that the elastic forces cancel (with |K||q| for the elastic ones: the floor).
StepOutcome newton(const beam::BladeModel& model, Eigen::VectorXd& q, double force_scale, double load_norm,
                   const StaticOptions& o, std::vector<double>& history, numerics::BandedLU& lu,
                   const Eigen::VectorXd* start_R, const Eigen::MatrixXd* start_K, Eigen::VectorXd& R,
                   bool may_split) {
  StepOutcome out;
  R = start_R ? *start_R : model.static_residual(q);
  double norm = R.norm();

  AxialCorrection axial(model);
  // A hingeless rotating blade's first steps are dominated by its centrifugal stretch, which the
  // damped line search with one axial correction a trial takes fastest; the large rotations of a
  // non-rotating beam under large loads, and of a blade swinging on its hinge, need the repeated
  // corrections and the split load steps (measured: the hover benchmark's equilibrium 2-5 times
  // slower with them, the 128-element elastica 3 times slower without them, a near-rigid hinged
  // blade not converging without them).
  const bool rotating = model.omega() != 0.0 && model.input().blade.root.hingeless();
  const int sweeps = rotating ? 1 : kAxialSweeps;
  // A blade on a hinge has no bending stiffness at the hinge but that of its centrifugal tension,
  // and from rest (u = 0) it has no tension yet: a first Newton step would swing it by the whole
  // load over the centrifugal softening alone. So the tension is set up first, on the axial dofs
  // with the tangent at rest, before the first full step.
  if (q.isZero(0.0) && !model.input().blade.root.hingeless() && !axial.empty()) {
    axial.factor(start_K ? *start_K : model.stiffness(q));
    axial.correct(model, q, R, Eigen::VectorXd::Zero(axial.axial_part(R).size()), 1, kAxialSweeps);
    norm = R.norm();
    start_K = nullptr;  // the tangent at the tensioned state is assembled for the first step
  }
  bool rebuild = true;      // factor the tangent at the current q before the next step
  double previous = norm;   // |R| before the last step
  // round-off floor of |R|: the applied and centrifugal forces, and the elastic forces' terms
  // K_ij q_j with the last tangent (they cancel to |R|); relative to the force scale, as the tolerance
  Eigen::MatrixXd K_last;
  numerics::ConvergenceTest test;
  auto converged = [&](bool stalled) {
    const double elastic_terms = K_last.size() ? numerics::product_terms(K_last, q).norm() : 0.0;
    const numerics::ResidualPart part{norm / force_scale, numerics::roundoff_floor(load_norm + elastic_terms) / force_scale, o.tolerance};
    out.converged = test.check(part, out.iterations, stalled);
    out.convergence = test.result();
    return out.converged;
  };
  for (int it = 0; it < o.max_iterations; ++it) {
    if (converged(false)) return out;
    // The tangent is reused while each step still cuts |R| ten-fold (its assembly costs far
    // more than a residual); it is rebuilt at the current state otherwise.
    if (norm > 0.1 * previous) rebuild = true;
    const bool exact = rebuild;
    if (rebuild) {
      Eigen::MatrixXd assembled;
      if (!start_K) assembled = model.stiffness(q);
      const Eigen::MatrixXd& K = start_K ? *start_K : assembled;
      start_K = nullptr;
      lu.compute(K);
      axial.factor(K);
      K_last = K;
    }
    rebuild = false;
    previous = norm;
    const Eigen::VectorXd dq = lu.solve(-R);
    if (!dq.allFinite()) return out;
    // a Newton correction at the round-off level of q: |R| can fall no further
    if (exact && dq.norm() <= 1e-13 * std::max(q.norm(), 1e-300) && converged(true)) return out;
    double step = 1.0;
    bool accepted = false;
    for (int ls = 0; ls < 8; ++ls, step *= 0.5) {
      Eigen::VectorXd trial = q + step * dq;
      Eigen::VectorXd Rt = model.static_residual(trial);
      const Eigen::VectorXd plain = trial, R_plain = Rt;
      axial.correct(model, trial, Rt, (1.0 - step) * axial.axial_part(R), 1, sweeps);
      // the correction holds the other dofs: where the axial dofs are strongly coupled to them
      // (extension-twist plies on a turned tip) it can make the trial worse; then the plain one
      if (!(Rt.norm() <= R_plain.norm())) trial = plain, Rt = R_plain;
      const double nt = Rt.norm();
      if (std::isfinite(nt) && nt < (1.0 - 1e-4 * step) * norm) {
        q = trial;
        R = Rt;
        norm = nt;
        accepted = true;
        break;
      }
    }
    ++out.iterations;
    history.push_back(norm);
    if (o.progress)
      o.progress(fmt::format("  static equilibrium: iteration {}, |R| / load scale {:.2e}", out.iterations, norm / force_scale));
    if (exact && accepted && step < kCutBelow && may_split && !rotating) {
      out.too_far = true;
      return out;
    }
    if (!accepted) {
      if (exact) {  // even the exact tangent gives no descent: at the floor, or stuck
        converged(true);
        return out;
      }
      rebuild = true;
    }
  }
  converged(true);  // the last iterate: at the floor is as far as it goes
  return out;
}

// Why a stalled equilibrium stalls, when the blade says so: a real eigenvalue of the tangent
// stiffness over the mass, K x = omega^2 M x, at or below zero where Newton stopped: no stiffness
// left against that shape (an aeroelastic divergence, a buckling), so no nearby equilibrium for
// Newton to find. Empty when every real one is positive.
std::string divergence_note(const beam::BladeModel& model, const Eigen::VectorXd& q) {
  const beam::Tangents t = model.tangents(q, model.has_airloads());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(t.M);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(lu.solve(t.K), false);
  if (es.info() != Eigen::Success) return {};
  const double Om2 = std::max(model.omega() * model.omega(), 1e-300);
  double lowest = INFINITY;
  for (int i = 0; i < es.eigenvalues().size(); ++i) {
    const std::complex<double> l = es.eigenvalues()(i);
    if (std::abs(l.imag()) <= 1e-6 * std::abs(l)) lowest = std::min(lowest, l.real());
  }
  if (!(lowest <= 0.0)) return {};
  return fmt::format(" The tangent stiffness has a real eigenvalue omega^2 = {:.3g} Omega^2 <= 0 where it stopped "
                     "(K x = omega^2 M x{}): the blade has no stiffness left against that shape, a static divergence{}, "
                     "at or near which Newton finds no equilibrium.",
                     lowest / Om2, model.has_airloads() ? ", the airloads' stiffness included" : "",
                     model.has_airloads() ? " (aeroelastic)" : "");
}

// From q = start (zero: the undeformed blade, where the first tangent is the force scale's).
StaticResult solve_static_from(const beam::BladeModel& model_in, const StaticOptions& o, const Eigen::VectorXd& start) {
  beam::BladeModel model = model_in;
  StaticResult res;
  const int n = model.dofs();
  Eigen::VectorXd q = start;
  const bool from_zero = start.isZero(0.0);
  model.set_load_factor(1.0);
  // force scale: the full load on the undeformed blade, and the elastic forces of a unit-size
  // deflection so that an unloaded blade still has a meaningful tolerance
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd R0 = model.static_residual(zero);
  const double load_norm = R0.norm();
  const Eigen::MatrixXd K0 = model.stiffness(zero);
  const double force_scale = std::max(load_norm, 1e-12 * K0.diagonal().cwiseAbs().maxCoeff());
  numerics::BandedLU lu(beam::element_band_ordering(model));
  Eigen::VectorXd R;  // at the last Newton iterate

  double done = 0.0, step = 1.0;
  while (done < 1.0) {
    const double target = std::min(1.0, done + step);
    model.set_load_factor(target);
    Eigen::VectorXd trial = q;
    const bool first = from_zero && done == 0.0 && target == 1.0;  // from q = 0 at the full load: R0, K0 hold
    const bool may_split = (from_zero || done > 0.0) && 0.5 * step >= 1.0 / o.max_load_steps;
    const StepOutcome s = newton(model, trial, force_scale, load_norm, o, res.residual_history, lu,
                                 first ? &R0 : nullptr, first ? &K0 : nullptr, R, may_split);
    res.iterations += s.iterations;
    res.convergence = s.convergence;
    if (s.converged) {
      q = trial;
      done = target;
      if (done < 1.0) ++res.load_steps;
      step = std::min(2.0 * step, 1.0 - done > 0 ? 1.0 - done : 1.0);
    } else {
      step *= 0.5;
      if (!from_zero) throw ConvergenceError("static equilibrium: no convergence from the given start");
      if (step < 1.0 / o.max_load_steps) {
        std::vector<double> relative = res.residual_history;
        for (double& h : relative) h /= force_scale;
        throw ConvergenceError(fmt::format(
            "static equilibrium did not converge: stalled at load factor {:.4f}; |R| / force scale: {}. "
            "Check the loads and stiffnesses, refine the mesh, or allow more Newton iterations or load steps.{}",
            done, numerics::residual_summary(relative, res.iterations, o.tolerance, s.convergence.floor),
            divergence_note(model, trial)));
      }
    }
  }
  model.set_load_factor(1.0);
  res.q = q;
  res.residual_norm = R.norm();  // the last Newton step ended at the full load, at q
  res.convergence.iterations = res.iterations;
  res.stations = model.deflections(q);
  res.tip = res.stations.back();
  return res;
}

}  // namespace

StaticResult solve_static(const beam::BladeModel& model_in, const StaticOptions& o) {
  const bool warm = o.start.size() == model_in.dofs() && o.start.allFinite();
  if (warm) {
    try {
      return solve_static_from(model_in, o, o.start);
    } catch (const ConvergenceError&) {
      // too far from the start: from the undeformed blade
    }
  }
  return solve_static_from(model_in, o, Eigen::VectorXd::Zero(model_in.dofs()));
}

}  // namespace rota::structure
