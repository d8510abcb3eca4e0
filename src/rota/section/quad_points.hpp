#pragma once
// Gauss points of the section's quadrilaterals with their physical geometry, written once for
// every integral over the section (stiffness operators, mass, section constants).
// Elements of K = 4 nodes use 2x2 points, K = 8 nodes 3x3, exact for the integrands of
// undistorted elements.
#include <Eigen/Dense>
#include <array>
#include <stdexcept>

#include "rota/section/section_mesh.hpp"

namespace rota::section {

template <int K>
struct QuadPoint {
  Eigen::Matrix<double, K, 1> N;     // shape functions
  Eigen::Matrix<double, K, 2> dNdx;  // their derivatives along (x2, x3)
  Eigen::Vector2d x;                 // position (x2, x3)
  double weight = 0.0;               // Gauss weight times the Jacobian determinant
};

// Shape functions and their natural derivatives at the Gauss points, computed once per K.
template <int K>
struct ReferenceQuad {
  static constexpr int kPoints = K == 4 ? 4 : 9;
  std::array<Eigen::Matrix<double, K, 1>, kPoints> N;
  std::array<Eigen::Matrix<double, K, 2>, kPoints> dN;
  std::array<double, kPoints> w;
  static const ReferenceQuad& get();
};

// Calls f(point) at every Gauss point of element `el` with K nodes. Throws std::invalid_argument
// for a non-positive Jacobian (the builders never produce one).
template <int K, class F>
void for_each_quad_point(const SectionMesh& mesh, const SectionElement& el, F&& f) {
  const ReferenceQuad<K>& ref = ReferenceQuad<K>::get();
  Eigen::Matrix<double, K, 2> X;
  for (int i = 0; i < K; ++i) X.row(i) = mesh.nodes[el.nodes[i]].transpose();
  QuadPoint<K> p;
  for (int g = 0; g < ReferenceQuad<K>::kPoints; ++g) {
    const Eigen::Matrix2d J = ref.dN[g].transpose() * X;  // J(i, j) = d x_j / d xi_i
    const double det = J.determinant();
    if (!(det > 0.0)) throw std::invalid_argument("section element with a non-positive Jacobian");
    p.N = ref.N[g];
    p.dNdx = ref.dN[g] * J.inverse().transpose();
    p.x = X.transpose() * ref.N[g];
    p.weight = ref.w[g] * det;
    f(p);
  }
}

// Dispatches on the element's node count: f is called as f(point) with a QuadPoint<4> or <8>.
template <class F>
void for_each_quad_point(const SectionMesh& mesh, const SectionElement& el, F&& f) {
  if (el.nodes.size() == 4)
    for_each_quad_point<4>(mesh, el, f);
  else if (el.nodes.size() == 8)
    for_each_quad_point<8>(mesh, el, f);
  else
    throw std::invalid_argument("section element must have 4 or 8 nodes");
}

}  // namespace rota::section
