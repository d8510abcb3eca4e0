#pragma once
// One beam element of the blade mesh: geometry, Gauss-point data, its local dofs' places in the
// full dof vector, and its residual and tangents in local dofs (docs/theory-beam.md §5).
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "rota/beam/aero_point.hpp"
#include "rota/beam/beam_point.hpp"
#include "rota/beam/beam_shape.hpp"
#include "rota/beam/tip_junction.hpp"

namespace rota::beam {

using ElementVector = Eigen::Matrix<double, kElementDofs, 1>;
using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;

struct ElementTangents {
  ElementVector r = ElementVector::Zero();  // residual at rest
  ElementMatrix K = ElementMatrix::Zero(), C = ElementMatrix::Zero(), M = ElementMatrix::Zero();
};

// The air the element moves through (null aero: no airloads), at the current load factor.
struct AirContext {
  const aero::AeroInput* aero = nullptr;
  aero::Inflow inflow;
  double omega = 0.0;   // rotor speed (scaled by the load factor)
  double radius = 1.0;  // R
};

struct BladeModel::Element {
  int index = 0;
  bool tip = false;             // in the swept tip (tip frame)
  double length = 0.0;
  double s0 = 0.0;              // arc length of the inboard node from the blade root
  Mat3<double> frame{};         // T_eb: element <- blade frame
  Mat3<double> from_rotating{}; // element <- rotating hub frame (includes precone and collective)
  Mat3<double> from_rotating_rate{};  // its time derivative (a pitching blade)
  Vec3<double> origin_blade{};  // inboard node from the blade root, blade components
  std::array<int, kElementDofs> full{};  // index of each local dof in the full dof vector
  bool junction = false;        // inboard node given by the junction map
  JunctionGeometry junction_geometry;
  std::vector<PointData> points;     // Gauss points
  std::vector<ShapeMatrix> shapes;   // N at each Gauss point
  std::vector<double> weights;       // Gauss weight times length
  bool tip_loaded = false;           // the outboard node is the blade tip
  PointData tip_point;               // at the outboard node
  ShapeMatrix tip_shape;
  Vec3<double> tip_force{}, tip_moment{};  // element components (load factor applied by caller)

  // Residual for local dofs, their rates and accelerations; `load` scales the applied loads.
  ElementVector residual(const ElementVector& q, const ElementVector& qd, const ElementVector& qdd,
                         const Vec3<double>& omega, double load, const AirContext& air = {}) const;
  // Residual and dR/dq, dR/dq_dot, dR/dq_ddot at rest (q_dot = q_ddot = 0).
  ElementTangents tangents(const ElementVector& q, const Vec3<double>& omega, double load,
                           bool need_damping_and_mass, const AirContext& air = {}) const;
  // The air at Gauss point g (or at the tip point when g < 0).
  AirAtPoint air_at(const PointData& p, const AirContext& air) const;
  // residual(q, 0, 0, omega, load, air) to round-off, by the fast point forces at rest.
  ElementVector static_residual(const ElementVector& q, const Vec3<double>& omega, double load,
                                const AirContext& air = {}) const;
};

}  // namespace rota::beam
