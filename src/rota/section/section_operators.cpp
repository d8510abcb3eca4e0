#include "rota/section/section_operators.hpp"

#include <stdexcept>

#include "rota/core/quadrature.hpp"
#include "rota/section/shape_functions.hpp"

namespace rota::section {

Eigen::Matrix<double, 3, 6> rigid_modes(double x2, double x3) {
  Eigen::Matrix<double, 3, 6> Z = Eigen::Matrix<double, 3, 6>::Zero();
  Z(0, 0) = 1.0;
  Z(1, 1) = 1.0;
  Z(2, 2) = 1.0;
  Z(1, 3) = -x3;  // torsion about x1
  Z(2, 3) = x2;
  Z(0, 4) = x3;   // rotation about x2 (flapwise bending)
  Z(0, 5) = -x2;  // rotation about x3 (chordwise bending)
  return Z;
}

// The operator S: strains from x1-derivatives of the displacement.
static Eigen::Matrix<double, 6, 3> axial_derivative_operator() {
  Eigen::Matrix<double, 6, 3> S = Eigen::Matrix<double, 6, 3>::Zero();
  S(0, 0) = 1.0;  // e11 = u1'
  S(4, 2) = 1.0;  // 2 e13 = u3'
  S(5, 1) = 1.0;  // 2 e12 = u2'
  return S;
}

std::vector<Matrix6> element_stiffnesses(const SectionMesh& mesh) {
  std::vector<Matrix6> out;
  out.reserve(mesh.elements.size());
  for (const auto& el : mesh.elements) {
    const Material& mat = mesh.materials.at(el.material);
    out.push_back(rotate_stiffness(mat.stiffness, ply_axes(el.wall_angle_deg, el.ply_angle_deg)));
  }
  return out;
}

SectionOperators assemble_section_operators(const SectionMesh& mesh) {
  const int nn = int(mesh.nodes.size());
  SectionOperators op;
  op.dofs = 3 * nn;
  op.R = Eigen::MatrixXd::Zero(op.dofs, 6);
  op.L = Eigen::MatrixXd::Zero(op.dofs, 6);
  op.D = Eigen::MatrixXd::Zero(op.dofs, 6);

  const Eigen::Matrix<double, 6, 3> S = axial_derivative_operator();
  const std::vector<Matrix6> Cel = element_stiffnesses(mesh);

  std::vector<Eigen::Triplet<double>> tE, tC, tM;
  for (size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto& el = mesh.elements[e];
    const int k = int(el.nodes.size());
    if (k != 4 && k != 8) throw std::invalid_argument("section element must have 4 or 8 nodes");
    const int nd = 3 * k;
    const GaussRule& g = gauss_legendre(k == 4 ? 2 : 3);
    const Matrix6& Q = Cel[e];

    Eigen::MatrixXd Ee = Eigen::MatrixXd::Zero(nd, nd), Ce = Ee, Me = Ee;
    Eigen::MatrixXd Re = Eigen::MatrixXd::Zero(nd, 6), Le = Re, De = Re;
    Eigen::MatrixXd BN(6, nd), SN(6, nd), Nm(3, nd);
    for (size_t a = 0; a < g.points.size(); ++a)
      for (size_t b = 0; b < g.points.size(); ++b) {
        const ShapeValues sv = quad_shape(k, g.points[a], g.points[b]);
        Eigen::Matrix2d J = Eigen::Matrix2d::Zero();  // J(i, j) = d x_j / d xi_i
        Eigen::Vector2d x = Eigen::Vector2d::Zero();
        for (int i = 0; i < k; ++i) {
          const Eigen::Vector2d& p = mesh.nodes[el.nodes[i]];
          x += sv.N(i) * p;
          J.row(0) += sv.dN(i, 0) * p.transpose();
          J.row(1) += sv.dN(i, 1) * p.transpose();
        }
        const double detJ = J.determinant();
        if (!(detJ > 0.0)) throw std::invalid_argument("section element with non-positive Jacobian");
        const Eigen::MatrixX2d dNdx = sv.dN * J.inverse().transpose();  // columns: d/dx2, d/dx3
        BN.setZero();
        SN.setZero();
        Nm.setZero();
        for (int i = 0; i < k; ++i) {
          const double n = sv.N(i), d2 = dNdx(i, 0), d3 = dNdx(i, 1);
          const int c = 3 * i;
          Nm(0, c) = Nm(1, c + 1) = Nm(2, c + 2) = n;
          BN(1, c + 1) = d2;  // e22 = u2,2
          BN(2, c + 2) = d3;  // e33 = u3,3
          BN(3, c + 1) = d3;  // 2e23 = u2,3 + u3,2
          BN(3, c + 2) = d2;
          BN(4, c) = d3;      // 2e13 = u1,3
          BN(5, c) = d2;      // 2e12 = u1,2
        }
        SN = S * Nm;
        const Eigen::Matrix<double, 3, 6> Z = rigid_modes(x(0), x(1));
        const Eigen::Matrix<double, 6, 6> SZ = S * Z;
        const double w = g.weights[a] * g.weights[b] * detJ;
        const Eigen::MatrixXd QBN = Q * BN, QSN = Q * SN;
        const Eigen::Matrix<double, 6, 6> QSZ = Q * SZ;
        Ee.noalias() += w * BN.transpose() * QBN;
        Ce.noalias() += w * SN.transpose() * QBN;
        Me.noalias() += w * SN.transpose() * QSN;
        Re.noalias() += w * BN.transpose() * QSZ;
        Le.noalias() += w * SN.transpose() * QSZ;
        De.noalias() += w * Nm.transpose() * Z;
        op.A.noalias() += w * SZ.transpose() * QSZ;
      }

    for (int i = 0; i < nd; ++i) {
      const int gi = 3 * el.nodes[i / 3] + i % 3;
      op.R.row(gi) += Re.row(i);
      op.L.row(gi) += Le.row(i);
      op.D.row(gi) += De.row(i);
      for (int j = 0; j < nd; ++j) {
        const int gj = 3 * el.nodes[j / 3] + j % 3;
        if (Ee(i, j) != 0.0) tE.emplace_back(gi, gj, Ee(i, j));
        if (Ce(i, j) != 0.0) tC.emplace_back(gi, gj, Ce(i, j));
        if (Me(i, j) != 0.0) tM.emplace_back(gi, gj, Me(i, j));
      }
    }
  }
  op.E.resize(op.dofs, op.dofs);
  op.C.resize(op.dofs, op.dofs);
  op.M.resize(op.dofs, op.dofs);
  op.E.setFromTriplets(tE.begin(), tE.end());
  op.C.setFromTriplets(tC.begin(), tC.end());
  op.M.setFromTriplets(tM.begin(), tM.end());
  return op;
}

}  // namespace rota::section
