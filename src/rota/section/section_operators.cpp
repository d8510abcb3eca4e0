#include "rota/section/section_operators.hpp"

#include <algorithm>
#include <stdexcept>

#include "rota/section/quad_points.hpp"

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

std::vector<Matrix6> element_stiffnesses(const SectionMesh& mesh) {
  std::vector<Matrix6> out;
  out.reserve(mesh.elements.size());
  for (const auto& el : mesh.elements) {
    const Material& mat = mesh.materials.at(el.material);
    out.push_back(rotate_stiffness(mat.stiffness, ply_axes(el.wall_angle_deg, el.ply_angle_deg)));
  }
  return out;
}

namespace {

// The sparsity of E, C and M: 3x3 blocks between nodes that share an element. Built once as
// compressed columns so that element matrices are added in place (no triplet lists, which for
// large meshes cost more than the integration).
struct BlockPattern {
  std::vector<std::vector<int>> neighbours;  // sorted, per node
  std::vector<int> outer, inner;             // compressed-column arrays at the DOF level

  explicit BlockPattern(const SectionMesh& mesh) : neighbours(mesh.nodes.size()) {
    for (const auto& el : mesh.elements)
      for (int a : el.nodes)
        for (int b : el.nodes) neighbours[b].push_back(a);
    for (auto& list : neighbours) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    const int n = 3 * int(mesh.nodes.size());
    outer.assign(n + 1, 0);
    for (size_t b = 0; b < neighbours.size(); ++b)
      for (int c = 0; c < 3; ++c) outer[3 * b + c + 1] = outer[3 * b + c] + 3 * int(neighbours[b].size());
    inner.resize(outer.back());
    for (size_t b = 0; b < neighbours.size(); ++b)
      for (int c = 0; c < 3; ++c) {
        int k = outer[3 * b + c];
        for (int a : neighbours[b])
          for (int r = 0; r < 3; ++r) inner[k++] = 3 * a + r;
      }
  }
  // Offset of the (a, b) block column c inside the values: outer[3b+c] + 3 * slot(a in b).
  int slot(int a, int b) const {
    const auto& list = neighbours[b];
    return int(std::lower_bound(list.begin(), list.end(), a) - list.begin());
  }
  // A zero matrix with this pattern, to be filled in place through valuePtr().
  SparseMatrix zero_matrix() const {
    const int n = int(outer.size()) - 1;
    SparseMatrix m(n, n);
    m.resizeNonZeros(int(inner.size()));
    std::copy(outer.begin(), outer.end(), m.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), m.innerIndexPtr());
    std::fill(m.valuePtr(), m.valuePtr() + inner.size(), 0.0);
    return m;
  }
};

// Integrates one element of K nodes and adds it to the operators.
template <int K>
void add_element(const SectionMesh& mesh, const SectionElement& el, const Matrix6& Q, const BlockPattern& pattern,
                 double* vE, double* vC, double* vM, SectionOperators& op) {
  constexpr int nd = 3 * K;
  using ElementMatrix = Eigen::Matrix<double, nd, nd>;
  using ElementModes = Eigen::Matrix<double, nd, 6>;
  ElementMatrix Ee = ElementMatrix::Zero(), Ce = ElementMatrix::Zero(), Me = ElementMatrix::Zero();
  ElementModes Re = ElementModes::Zero(), Le = ElementModes::Zero(), De = ElementModes::Zero();
  Eigen::Matrix<double, 6, nd> BN, SN;
  Eigen::Matrix<double, 3, nd> Nm;
  for_each_quad_point<K>(mesh, el, [&](const QuadPoint<K>& p) {
    BN.setZero();
    SN.setZero();
    Nm.setZero();
    for (int i = 0; i < K; ++i) {
      const double n = p.N(i), d2 = p.dNdx(i, 0), d3 = p.dNdx(i, 1);
      const int c = 3 * i;
      Nm(0, c) = Nm(1, c + 1) = Nm(2, c + 2) = n;
      BN(1, c + 1) = d2;  // e22 = u2,2
      BN(2, c + 2) = d3;  // e33 = u3,3
      BN(3, c + 1) = d3;  // 2e23 = u2,3 + u3,2
      BN(3, c + 2) = d2;
      BN(4, c) = d3;      // 2e13 = u1,3
      BN(5, c) = d2;      // 2e12 = u1,2
      SN(0, c) = n;       // e11 = u1'
      SN(4, c + 2) = n;   // 2e13 = u3'
      SN(5, c + 1) = n;   // 2e12 = u2'
    }
    const Eigen::Matrix<double, 3, 6> Z = rigid_modes(p.x(0), p.x(1));
    Eigen::Matrix<double, 6, 6> SZ = Eigen::Matrix<double, 6, 6>::Zero();  // S Z: rows 11, 13, 12
    SZ.row(0) = Z.row(0);
    SZ.row(4) = Z.row(2);
    SZ.row(5) = Z.row(1);
    const double w = p.weight;
    const Eigen::Matrix<double, 6, nd> QBN = w * Q * BN, QSN = w * Q * SN;
    const Eigen::Matrix<double, 6, 6> QSZ = w * Q * SZ;
    // Small fixed-size products: coefficient-based (lazy) beats Eigen's blocked GEMM here.
    Ee.noalias() += BN.transpose().lazyProduct(QBN);
    Ce.noalias() += SN.transpose().lazyProduct(QBN);
    Me.noalias() += SN.transpose().lazyProduct(QSN);
    Re.noalias() += BN.transpose().lazyProduct(QSZ);
    Le.noalias() += SN.transpose().lazyProduct(QSZ);
    De.noalias() += (w * Nm.transpose()).lazyProduct(Z);
    op.A.noalias() += SZ.transpose().lazyProduct(QSZ);
  });

  for (int i = 0; i < K; ++i) {
    const int a = el.nodes[i];
    for (int r = 0; r < 3; ++r) {
      op.R.row(3 * a + r) += Re.row(3 * i + r);
      op.L.row(3 * a + r) += Le.row(3 * i + r);
      op.D.row(3 * a + r) += De.row(3 * i + r);
    }
  }
  for (int j = 0; j < K; ++j) {
    const int b = el.nodes[j];
    for (int i = 0; i < K; ++i) {
      const int a = el.nodes[i];
      const int s = 3 * pattern.slot(a, b);
      for (int c = 0; c < 3; ++c) {
        const int base = pattern.outer[3 * b + c] + s;
        for (int r = 0; r < 3; ++r) {
          vE[base + r] += Ee(3 * i + r, 3 * j + c);
          vC[base + r] += Ce(3 * i + r, 3 * j + c);
          vM[base + r] += Me(3 * i + r, 3 * j + c);
        }
      }
    }
  }
}

}  // namespace

SectionOperators assemble_section_operators(const SectionMesh& mesh) {
  SectionOperators op;
  op.dofs = 3 * int(mesh.nodes.size());
  op.R = Eigen::MatrixXd::Zero(op.dofs, 6);
  op.L = Eigen::MatrixXd::Zero(op.dofs, 6);
  op.D = Eigen::MatrixXd::Zero(op.dofs, 6);
  op.element_stiffness = element_stiffnesses(mesh);

  const BlockPattern pattern(mesh);
  op.E = pattern.zero_matrix();
  op.C = pattern.zero_matrix();
  op.M = pattern.zero_matrix();
  double *vE = op.E.valuePtr(), *vC = op.C.valuePtr(), *vM = op.M.valuePtr();
  for (size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto& el = mesh.elements[e];
    if (el.nodes.size() == 4)
      add_element<4>(mesh, el, op.element_stiffness[e], pattern, vE, vC, vM, op);
    else if (el.nodes.size() == 8)
      add_element<8>(mesh, el, op.element_stiffness[e], pattern, vE, vC, vM, op);
    else
      throw std::invalid_argument("section element must have 4 or 8 nodes");
  }
  // Exact zeros of the block pattern (isotropic plies decouple u1 from u2, u3) cost fill later.
  op.E.prune(0.0);
  op.C.prune(0.0);
  op.M.prune(0.0);
  return op;
}

}  // namespace rota::section
