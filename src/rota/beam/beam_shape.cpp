#include "rota/beam/beam_shape.hpp"

namespace rota::beam {
namespace {

// value and x-derivative of the quadratic field with dofs (node 0, mid, node 1)
void quadratic(ShapeMatrix& N, int row, int dof0, int dofm, int dof1, double xi, double l) {
  const double L0 = (1 - xi) * (1 - 2 * xi), Lm = 4 * xi * (1 - xi), L1 = xi * (2 * xi - 1);
  const double d0 = 4 * xi - 3, dm = 4 - 8 * xi, d1 = 4 * xi - 1;
  N(row, dof0) = L0, N(row, dofm) = Lm, N(row, dof1) = L1;
  N(row + 1, dof0) = d0 / l, N(row + 1, dofm) = dm / l, N(row + 1, dof1) = d1 / l;
}

// value, slope and curvature of the Hermite field with dofs (f0, f0', f1, f1')
void hermite(ShapeMatrix& N, int row, int f0, int s0, int f1, int s1, double xi, double l) {
  const double x2 = xi * xi, x3 = x2 * xi;
  N(row, f0) = 1 - 3 * x2 + 2 * x3;
  N(row, s0) = l * (xi - 2 * x2 + x3);
  N(row, f1) = 3 * x2 - 2 * x3;
  N(row, s1) = l * (x3 - x2);
  N(row + 1, f0) = (-6 * xi + 6 * x2) / l;
  N(row + 1, s0) = 1 - 4 * xi + 3 * x2;
  N(row + 1, f1) = (6 * xi - 6 * x2) / l;
  N(row + 1, s1) = 3 * x2 - 2 * xi;
  N(row + 2, f0) = (-6 + 12 * xi) / (l * l);
  N(row + 2, s0) = (-4 + 6 * xi) / l;
  N(row + 2, f1) = (6 - 12 * xi) / (l * l);
  N(row + 2, s1) = (6 * xi - 2) / l;
}

}  // namespace

ShapeMatrix shape_matrix(double xi, double l) {
  ShapeMatrix N = ShapeMatrix::Zero();
  hermite(N, kLu, end_dof(0, kU), end_dof(0, kUx), end_dof(1, kU), end_dof(1, kUx), xi, l);
  hermite(N, kLv, end_dof(0, kV), end_dof(0, kVx), end_dof(1, kV), end_dof(1, kVx), xi, l);
  hermite(N, kLw, end_dof(0, kW), end_dof(0, kWx), end_dof(1, kW), end_dof(1, kWx), xi, l);
  quadratic(N, kLp, end_dof(0, kPhi), mid_dof(kMidPhi), end_dof(1, kPhi), xi, l);
  quadratic(N, kLge, end_dof(0, kGe), mid_dof(kMidGe), end_dof(1, kGe), xi, l);
  quadratic(N, kLgz, end_dof(0, kGz), mid_dof(kMidGz), end_dof(1, kGz), xi, l);
  quadratic(N, kLa, end_dof(0, kAlpha), mid_dof(kMidAlpha), end_dof(1, kAlpha), xi, l);
  return N;
}

}  // namespace rota::beam
