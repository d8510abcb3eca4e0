#pragma once
// The blade equations in a basis of its rotating modes (docs/theory-forward-flight.md §3, §6): q = q_ref + Phi y with
// the modes in vacuo about a reference equilibrium, the full nonlinear residual (structure,
// inertia, airloads) evaluated at the physical state and projected, and its exact derivatives
// from the same automatic differentiation. Time is the azimuth psi = Omega t, so the modal
// equations are nondimensional: f = Phi^T R / Omega^2 with mass-normalized modes (Phi^T M Phi = I).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "rota/beam/blade_model.hpp"
#include "rota/flight/flight.hpp"

namespace rota::flight {

struct ModalBasisOptions {
  int modes = 8;                    // lowest rotating modes in vacuo
  int axial_modes = 0;              // further axial modes (foreshortening, centrifugal stiffening)
  double structural_damping = 0.0;  // viscous, fraction of critical, every mode
  // The axial dofs as coordinates of their own besides the modes. A modal basis alone is linear
  // in the modal coordinates: a flap rotation of the blade then stretches it (the foreshortening
  // u = -1/2 int w'^2 is quadratic), and EA turns that into a spurious tension. With the axial
  // dofs free the axial equations are satisfied exactly (docs/theory-forward-flight.md §3, the axial dof kept).
  bool axial_dofs = true;
};

struct ModalBasis {
  Eigen::VectorXd q_ref;              // the reference state (free dofs)
  Eigen::MatrixXd shapes;             // free dofs x coordinates: the modes (Phi^T M Phi = I), then unit axial dofs
  int mode_count = 0;                 // the first columns are modes; the rest axial dofs
  Eigen::VectorXd frequency_per_rev;  // in vacuo at q_ref
  std::vector<std::string> labels;    // "1L", "1F", ...
  Eigen::VectorXd damping;            // structural, fraction of critical
  int size() const { return int(shapes.cols()); }
};

// Throws ConvergenceError when the modes cannot be computed.
ModalBasis build_modal_basis(const beam::BladeModel& model, const Eigen::VectorXd& q_ref, const ModalBasisOptions& o);

// Coefficients of a response on basis `from` (columns: the mean, then the harmonics' cosines and
// sines, each a vector of from's coordinates) re-expressed on basis `to`: each column's physical
// shape (the mean's about to's reference state) fitted by least squares on to's shapes. For a
// start on another basis: a neighbouring design's, the next step of a continuation.
Eigen::MatrixXd coefficients_on_basis(const ModalBasis& from, const ModalBasis& to, const Eigen::MatrixXd& c);

// The modal blade at one azimuth.
struct ModalEvaluation {
  Eigen::VectorXd f;                 // modal equations (nondimensional)
  Eigen::Matrix<double, 6, 1> root;  // root loads of the blade, rotating hub frame: force, moment (N, N m)
  // with derivatives: df/dy, df/dy', df/dy'' (' = d/dpsi), and the root loads' (6 x modes each)
  Eigen::MatrixXd K, C, M;
  Eigen::MatrixXd root_y, root_yp, root_ypp;
};

class ModalBlade {
 public:
  ModalBlade(beam::BladeModel model, ModalBasis basis);
  int modes() const { return basis_.size(); }
  const ModalBasis& basis() const { return basis_; }
  const beam::BladeModel& model() const { return model_; }
  double omega() const { return model_.omega(); }

  // The largest |angle of attack| (rad) along the span at azimuth psi, modal state y and y'.
  double max_angle_of_attack(const Controls& u, double mu, double psi, const Eigen::VectorXd& y,
                             const Eigen::VectorXd& yp);

  // The blade at azimuth psi in the air of advance ratio mu under the controls u.
  ModalEvaluation evaluate(const Controls& u, double mu, double psi, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& yp, const Eigen::VectorXd& ypp, bool derivatives);
  // The physical state (free dofs) of modal coordinates y.
  Eigen::VectorXd physical(const Eigen::VectorXd& y) const { return basis_.q_ref + basis_.shapes * y; }

 private:
  void place(const Controls& u, double mu, double psi);
  beam::BladeModel model_;
  ModalBasis basis_;
};

}  // namespace rota::flight
