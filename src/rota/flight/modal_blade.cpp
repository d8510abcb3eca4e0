#include "rota/flight/modal_blade.hpp"

#include <cmath>

#include "rota/core/error.hpp"
#include "rota/structure/free_vibration.hpp"

namespace rota::flight {

ModalBasis build_modal_basis(const beam::BladeModel& model, const Eigen::VectorXd& q_ref, const ModalBasisOptions& o) {
  if (model.omega() <= 0.0) throw ConvergenceError("forward flight: the rotor does not turn (rpm = 0)");
  const beam::Tangents t = model.tangents(q_ref, false);
  structure::ModesOptions mo;
  mo.gyroscopic = false;
  mo.count = std::min<int>(int(t.K.rows()), o.axial_modes > 0 ? o.modes + 4 * o.axial_modes + 20 : o.modes);
  const std::vector<structure::Mode> all = structure::modes_from_tangents(model, t, mo);
  if (int(all.size()) < o.modes) throw ConvergenceError("forward flight: fewer rotating modes than the basis asks for");
  std::vector<const structure::Mode*> chosen;
  for (int i = 0; i < o.modes; ++i) chosen.push_back(&all[i]);
  int added = 0;
  for (std::size_t i = o.modes; i < all.size() && added < o.axial_modes; ++i)
    if (all[i].label.back() == 'A') chosen.push_back(&all[i]), ++added;
  if (added < o.axial_modes) throw ConvergenceError("forward flight: fewer axial modes found than the basis asks for");
  ModalBasis b;
  b.q_ref = q_ref;
  const int n = int(chosen.size());
  b.shapes.resize(t.K.rows(), n);
  b.frequency_per_rev.resize(n);
  b.damping = Eigen::VectorXd::Constant(n, o.structural_damping);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd x = chosen[j]->shape;
    x /= std::sqrt(x.dot(t.M * x));
    b.shapes.col(j) = x;
    b.frequency_per_rev(j) = chosen[j]->frequency_per_rev;
    b.labels.push_back(chosen[j]->label);
  }
  b.mode_count = n;
  if (o.axial_dofs) {
    std::vector<int> axial;
    for (int i = 0; i < model.dofs(); ++i)
      if (model.dof_fields()[i] == beam::DofField::axial) axial.push_back(i);
    b.shapes.conservativeResize(Eigen::NoChange, n + int(axial.size()));
    b.frequency_per_rev.conservativeResize(n + int(axial.size()));
    b.damping.conservativeResize(n + int(axial.size()));
    for (std::size_t k = 0; k < axial.size(); ++k) {
      b.shapes.col(n + k).setZero();
      b.shapes(axial[k], n + k) = 1.0;
      b.frequency_per_rev(n + k) = 0.0;
      b.damping(n + k) = 0.0;
      b.labels.push_back("u" + std::to_string(axial[k]));
    }
  }
  return b;
}

ModalBlade::ModalBlade(beam::BladeModel model, ModalBasis basis) : model_(std::move(model)), basis_(std::move(basis)) {}

void ModalBlade::place(const Controls& u, double mu, double psi) {
  aero::Inflow in = model_.inflow();
  in.advance_ratio = mu;
  in.inflow_ratio = u.inflow;
  in.azimuth = psi;
  model_.set_inflow(in);
  model_.set_pitch(u.pitch(psi, model_.omega()));
}

double ModalBlade::max_angle_of_attack(const Controls& u, double mu, double psi, const Eigen::VectorXd& y,
                                       const Eigen::VectorXd& yp) {
  place(u, mu, psi);
  return model_.max_angle_of_attack(physical(y), model_.omega() * (basis_.shapes * yp));
}

ModalEvaluation ModalBlade::evaluate(const Controls& u, double mu, double psi, const Eigen::VectorXd& y,
                                     const Eigen::VectorXd& yp, const Eigen::VectorXd& ypp, bool derivatives) {
  place(u, mu, psi);
  const double W = model_.omega();
  const Eigen::MatrixXd& P = basis_.shapes;
  const int m = modes();
  const Eigen::VectorXd q = physical(y), qd = W * (P * yp), qdd = (W * W) * (P * ypp);
  ModalEvaluation out;
  beam::MotionEvaluation ev;
  if (derivatives) {
    // directions: y (q = P dy), y' (q_dot = Omega P dy'), y'' (q_ddot = Omega^2 P dy'')
    const int n = int(P.rows());
    Eigen::MatrixXd dq = Eigen::MatrixXd::Zero(n, 3 * m), dqd = dq, dqdd = dq;
    dq.leftCols(m) = P;
    dqd.middleCols(m, m) = W * P;
    dqdd.rightCols(m) = (W * W) * P;
    ev = model_.evaluate_motion(q, qd, qdd, dq, dqd, dqdd);
    const Eigen::MatrixXd D = P.transpose() * ev.d_residual / (W * W);
    out.K = D.leftCols(m);
    out.C = D.middleCols(m, m);
    out.M = D.rightCols(m);
    out.root_y = ev.d_root.leftCols(m);
    out.root_yp = ev.d_root.middleCols(m, m);
    out.root_ypp = ev.d_root.rightCols(m);
  } else {
    ev = model_.evaluate_motion(q, qd, qdd);
  }
  out.f = P.transpose() * ev.residual / (W * W);
  out.root << ev.root.force, ev.root.moment;
  // modal structural damping 2 zeta nu y' (nondimensional, mass-normalized modes)
  for (int j = 0; j < m; ++j) {
    const double c = 2.0 * basis_.damping(j) * basis_.frequency_per_rev(j);
    if (c == 0.0) continue;
    out.f(j) += c * yp(j);
    if (derivatives) out.C(j, j) += c;
  }
  return out;
}

Eigen::MatrixXd coefficients_on_basis(const ModalBasis& from, const ModalBasis& to, const Eigen::MatrixXd& c) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(to.shapes);
  Eigen::MatrixXd out(to.shapes.cols(), c.cols());
  for (Eigen::Index k = 0; k < c.cols(); ++k) {
    Eigen::VectorXd q = from.shapes * c.col(k);
    if (k == 0) q += from.q_ref - to.q_ref;
    out.col(k) = qr.solve(q);
  }
  return out;
}

}  // namespace rota::flight
