#pragma once
// Isoparametric quadrilateral shape functions: 4-node bilinear and 8-node serendipity.
#include <Eigen/Dense>

namespace rota::section {

struct ShapeValues {
  Eigen::VectorXd N;       // shape function values
  Eigen::MatrixX2d dN;     // derivatives with respect to (xi, eta)
};

// Node order: corners (-1,-1), (1,-1), (1,1), (-1,1); then mid-sides (0,-1), (1,0), (0,1), (-1,0).
ShapeValues quad_shape(int nodes, double xi, double eta);

// Natural coordinates of node i of a `nodes`-node quadrilateral.
Eigen::Vector2d quad_node_coordinates(int nodes, int i);

}  // namespace rota::section
