#pragma once
// The algorithms work on z = (x - initial) / scale: variables of order one that start at zero, so
// that a tolerance, a penalty or an initial step means the same for a twist in degrees and a mass
// in kg/m. The map back to x is clamped to the bounds, which rounding could cross by an ulp.
#include <Eigen/Dense>

#include "rota/optimize/problem.hpp"

namespace rota::optimize {

struct Scaling {
  Eigen::VectorXd origin, scale;            // the initial design and the scale (1 where not given)
  Eigen::VectorXd x_lower, x_upper;         // bounds in the user's units
  Eigen::VectorXd lower, upper;             // bounds on z

  explicit Scaling(const Problem& p)
      : origin(p.initial),
        scale(p.scale.size() ? p.scale : Eigen::VectorXd::Ones(p.initial.size())),
        x_lower(p.lower),
        x_upper(p.upper),
        lower((p.lower - p.initial).cwiseQuotient(scale)),
        upper((p.upper - p.initial).cwiseQuotient(scale)) {}

  Eigen::VectorXd to_user(const Eigen::VectorXd& z) const {
    return (origin + scale.cwiseProduct(z)).cwiseMax(x_lower).cwiseMin(x_upper);
  }
  Eigen::VectorXd to_scaled(const Eigen::VectorXd& x) const { return (x - origin).cwiseQuotient(scale); }
  // d/dz = d/dx * scale
  Eigen::VectorXd gradient(const Eigen::VectorXd& g) const { return g.cwiseProduct(scale); }
  Eigen::MatrixXd jacobian(const Eigen::MatrixXd& J) const { return J * scale.asDiagonal(); }
};

}  // namespace rota::optimize
