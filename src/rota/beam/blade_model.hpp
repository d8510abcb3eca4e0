#pragma once
// The finite-element model of one rotating blade: the mesh of beam elements along the elastic
// axis (straight part + swept tip), the global degrees of freedom with the root constraints, and
// the one residual R(q, q_dot, q_ddot) = 0 of its equations of motion in the rotating frame, with
// its exact tangents from automatic differentiation (docs/theory-beam.md §5).
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "rota/aero/airfoil.hpp"
#include "rota/beam/blade_input.hpp"
#include "rota/beam/dof_map.hpp"

namespace rota::beam {

struct Tangents {
  Eigen::MatrixXd K, C, M;  // dR/dq, dR/dq_dot, dR/dq_ddot
};

struct AirContext;
constexpr double kStallCheckRadius = 0.25;  // r / R from which the angle of attack is watched
constexpr double kStallCheckSpeed = 0.2;    // and in forward flight, the in-plane flow / (Omega R) from which

// The airloads of one blade summed to the hub centre, rotating hub frame components (x outboard
// at psi, y toward the leading edge, z up along the shaft), per blade.
struct AirloadResultant {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about the hub centre
  Eigen::MatrixXd force_gradient;                    // d force / d q (3 x dofs), when asked
  double max_angle_of_attack = 0.0;                  // largest |alpha_A| outboard of kStallCheckRadius R (rad)
};

// Deflection of one node of the mesh (blade frame translations; slopes and twist in the frame of
// the element the node belongs to: the tip frame for tip nodes).
struct NodeDeflection {
  double r = 0.0;      // radial station of the undeformed node (blade-frame x + root offset)
  double s = 0.0;      // arc length from the root along the undeformed elastic axis
  bool tip_part = false;
  double u1 = 0.0, u2 = 0.0, u3 = 0.0;  // along i_b (outboard), j_b (lead), k_b (up)
  double twist = 0.0, slope_flap = 0.0, slope_lag = 0.0;  // rad
};

// The control pitch of the blade at one instant, about i_b through the root (forward flight:
// theta_p(psi) = theta_0 + theta_1c cos psi + theta_1s sin psi): rad, rad/s, rad/s^2.
struct PitchMotion {
  double angle = 0.0, rate = 0.0, acceleration = 0.0;
};

// The loads the blade applies to the hub, by force summation of its distributed inertial
// (d'Alembert), aerodynamic and applied loads along the deformed blade (docs/theory-forward-flight.md §2):
// force and moment about the hub centre, rotating hub frame components.
struct RootLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

// The residual and root loads at a moving state, with their directional derivatives: column j
// of d_residual is dR/dq dq_j + dR/dq_dot dqd_j + dR/dq_ddot dqdd_j (exact, forward AD).
struct MotionEvaluation {
  Eigen::VectorXd residual;  // free dofs
  RootLoads root;
  Eigen::MatrixXd d_residual;  // free dofs x directions
  Eigen::MatrixXd d_root;      // 6 x directions: force, then moment
};

class BladeModel {
 public:
  explicit BladeModel(const StructuralCase& c);

  int dofs() const { return n_free_; }
  double omega() const { return omega_; }
  const StructuralCase& input() const { return case_; }
  // Scales the applied loads and the rotational speed squared together (load stepping): 0..1.
  void set_load_factor(double f) { load_factor_ = f; }
  double load_factor() const { return load_factor_; }
  // The air the blade moves through (used only when the case has aerodynamics).
  void set_inflow(const aero::Inflow& in) { inflow_ = in; }
  const aero::Inflow& inflow() const { return inflow_; }
  // The control pitch (replaces the case's collective in the blade geometry; the rates enter the
  // inertia through the frame's angular velocity and acceleration, and the airloads).
  void set_pitch(const PitchMotion& m);
  const PitchMotion& pitch() const { return pitch_; }
  bool has_airloads() const { return case_.aero.enabled; }

  // R(q, q_dot, q_ddot): generalized forces of inertia + elasticity - applied loads, global dofs.
  Eigen::VectorXd residual(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                           const Eigen::VectorXd& qdd) const;
  Eigen::VectorXd residual(const Eigen::VectorXd& q) const;  // static: q_dot = q_ddot = 0
  // About q, at rest in the rotating frame; with_airloads false: the structure alone.
  Tangents tangents(const Eigen::VectorXd& q, bool with_airloads = true) const;
  Eigen::MatrixXd stiffness(const Eigen::VectorXd& q) const; // dR/dq only (Newton)
  // At a moving state (forward flight): the residual, the root loads and, for the directions
  // given (matrices of free-dof columns, equal column counts; an empty matrix means zero), their
  // directional derivatives.
  MotionEvaluation evaluate_motion(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                   const Eigen::MatrixXd& dq = {}, const Eigen::MatrixXd& dqd = {},
                                   const Eigen::MatrixXd& dqdd = {}) const;
  RootLoads root_loads(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const;
  // The airloads at rest at q summed to the hub (with their force gradient when asked).
  AirloadResultant airload_resultant(const Eigen::VectorXd& q, bool gradient = false) const;
  // The largest |angle of attack| (rad) outboard of kStallCheckRadius R at a moving state (the
  // blade's velocities in the flow), where the in-plane flow exceeds kStallCheckSpeed Omega R;
  // 0 without aerodynamics.
  double max_angle_of_attack(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;

  // Node deflections and which field each dof belongs to (for labels and participation).
  std::vector<NodeDeflection> deflections(const Eigen::VectorXd& q) const;
  using Field = DofField;
  const std::vector<Field>& dof_fields() const { return dof_field_; }
  const DofMap& dof_map() const { return dofs_; }
  int node_count() const;

  // Element data (public for tests): each element's local dofs as a function of the global ones.
  struct Element;
  const std::vector<Element>& elements() const { return elements_; }
  ~BladeModel();
  BladeModel(const BladeModel&);
  BladeModel& operator=(const BladeModel&);

 private:
  void build_mesh();
  Tangents assemble(const Eigen::VectorXd& q, bool all, bool with_airloads) const;
  template <typename T>
  void evaluate_full(const std::vector<T>& Q, const std::vector<T>& Qd, const std::vector<T>& Qdd,
                     std::vector<T>& R, std::array<T, 6>& root) const;
  AirContext air_context(bool with_airloads) const;
  Vec3<double> scaled_omega(const Vec3<double>& om) const;
  StructuralCase case_;
  double omega_ = 0.0;
  double load_factor_ = 1.0;
  aero::Inflow inflow_;
  PitchMotion pitch_;
  int n_free_ = 0;
  std::vector<Element> elements_;
  std::vector<Field> dof_field_;
  DofMap dofs_;

 public:
  // residual(q) (q_dot = q_ddot = 0) to round-off, about twice as fast (the point forces at rest
  // by the chain rule, point_tangents.hpp): for the static and hover Newton iterations.
  Eigen::VectorXd static_residual(const Eigen::VectorXd& q) const;
  // airload_resultant(q).force to round-off, in plain arithmetic (no gradient carried along).
  Eigen::Vector3d airload_force(const Eigen::VectorXd& q) const;
};

}  // namespace rota::beam
