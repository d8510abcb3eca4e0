#include "rota/section/shape_functions.hpp"

#include <stdexcept>

namespace rota::section {

namespace {
const double kNat[8][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}};
}

Eigen::Vector2d quad_node_coordinates(int nodes, int i) {
  if (i < 0 || i >= nodes) throw std::out_of_range("quad_node_coordinates");
  return {kNat[i][0], kNat[i][1]};
}

ShapeValues quad_shape(int nodes, double xi, double eta) {
  ShapeValues v;
  v.N.resize(nodes);
  v.dN.resize(nodes, 2);
  if (nodes == 4) {
    for (int i = 0; i < 4; ++i) {
      const double a = kNat[i][0], b = kNat[i][1];
      v.N(i) = 0.25 * (1 + a * xi) * (1 + b * eta);
      v.dN(i, 0) = 0.25 * a * (1 + b * eta);
      v.dN(i, 1) = 0.25 * b * (1 + a * xi);
    }
  } else if (nodes == 8) {
    for (int i = 0; i < 4; ++i) {
      const double a = kNat[i][0], b = kNat[i][1];
      v.N(i) = 0.25 * (1 + a * xi) * (1 + b * eta) * (a * xi + b * eta - 1);
      v.dN(i, 0) = 0.25 * a * (1 + b * eta) * (2 * a * xi + b * eta);
      v.dN(i, 1) = 0.25 * b * (1 + a * xi) * (a * xi + 2 * b * eta);
    }
    for (int i = 4; i < 8; ++i) {
      const double a = kNat[i][0], b = kNat[i][1];
      if (a == 0) {  // edge along xi
        v.N(i) = 0.5 * (1 - xi * xi) * (1 + b * eta);
        v.dN(i, 0) = -xi * (1 + b * eta);
        v.dN(i, 1) = 0.5 * b * (1 - xi * xi);
      } else {  // edge along eta
        v.N(i) = 0.5 * (1 + a * xi) * (1 - eta * eta);
        v.dN(i, 0) = 0.5 * a * (1 - eta * eta);
        v.dN(i, 1) = -eta * (1 + a * xi);
      }
    }
  } else {
    throw std::invalid_argument("quad_shape: 4 or 8 nodes");
  }
  return v;
}

}  // namespace rota::section
