#include "rota/section/section_constants.hpp"

#include <cmath>

#include "rota/core/quadrature.hpp"
#include "rota/section/section_operators.hpp"
#include "rota/section/shape_functions.hpp"

namespace rota::section {

Eigen::Matrix3d reduced_stiffness(const Matrix6& C) {
  const Matrix6 S = C.inverse();
  const int idx[3] = {0, 4, 5};
  Eigen::Matrix3d Sb;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Sb(i, j) = S(idx[i], idx[j]);
  return Sb.inverse();
}

std::map<std::string, double> section_constants(const SectionMesh& mesh, const Eigen::VectorXd& psi) {
  std::map<std::string, double> c;
  auto add = [&](const char* key, double v) { c[key] += v; };
  const std::vector<Matrix6> Cel = element_stiffnesses(mesh);
  for (size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto& el = mesh.elements[e];
    const int k = int(el.nodes.size());
    const GaussRule& g = gauss_legendre(k == 4 ? 2 : 3);
    const Eigen::Matrix3d Q = reduced_stiffness(Cel[e]);
    const double Q11 = Q(0, 0), Q15 = Q(0, 1), Q16 = Q(0, 2), Q55 = Q(1, 1), Q56 = Q(1, 2), Q66 = Q(2, 2);
    const double rho = mesh.materials.at(el.material).density;
    for (size_t a = 0; a < g.points.size(); ++a)
      for (size_t b = 0; b < g.points.size(); ++b) {
        const ShapeValues sv = quad_shape(k, g.points[a], g.points[b]);
        Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
        Eigen::Vector2d x = Eigen::Vector2d::Zero();
        for (int i = 0; i < k; ++i) {
          const Eigen::Vector2d& p = mesh.nodes[el.nodes[i]];
          x += sv.N(i) * p;
          J.row(0) += sv.dN(i, 0) * p.transpose();
          J.row(1) += sv.dN(i, 1) * p.transpose();
        }
        const double w = g.weights[a] * g.weights[b] * J.determinant();
        const Eigen::MatrixX2d dNdx = sv.dN * J.inverse().transpose();
        double P = 0, Pe = 0, Pz = 0;  // Psi, Psi_eta, Psi_zeta
        for (int i = 0; i < k; ++i) {
          const double pv = psi(el.nodes[i]);
          P += sv.N(i) * pv;
          Pe += dNdx(i, 0) * pv;
          Pz += dNdx(i, 1) * pv;
        }
        const double h = x(0), z = x(1), r2 = h * h + z * z;
        // shear strains per unit twist rate without and with warping
        const double t16 = -z, t15 = h;                 // rigid-section torsion (2e12, 2e13)
        const double s16 = Pe - z, s15 = Pz + h;        // with warping
        const double twist_c = -z * Q16 + h * Q15;      // axial stress per unit rigid twist
        const double warp_c = Q16 * Pe + Q15 * Pz;      // axial stress per unit warping gradient
        add("EA", w * Q11);
        add("EAeta", w * Q11 * h);
        add("EAzeta", w * Q11 * z);
        add("EIetaeta", w * Q11 * z * z);
        add("EIetazeta", w * Q11 * h * z);
        add("EIzetazeta", w * Q11 * h * h);
        add("EAC0", w * Q11 * r2);
        add("EAC1", w * Q11 * r2 * h);
        add("EAC2", w * Q11 * r2 * z);
        add("EAC3", w * Q11 * r2 * r2);
        add("GAeta", w * Q66);
        add("GAzeta", w * Q55);
        add("GAetazeta", w * Q56);
        add("GAeta_torsion", w * (t16 * Q66 + t15 * Q56));
        add("GAzeta_torsion", w * (t16 * Q56 + t15 * Q55));
        add("GJ0", w * (Q66 * t16 * t16 + 2 * Q56 * t16 * t15 + Q55 * t15 * t15));
        add("GJ", w * (Q66 * s16 * s16 + 2 * Q56 * s16 * s15 + Q55 * s15 * s15));
        add("EAD0", w * Q11 * P);
        add("EAD1", w * Q11 * P * h);
        add("EAD2", w * Q11 * P * z);
        add("EAD3", w * Q11 * P * P);
        add("EAD4", w * Q11 * P * r2);
        add("EAD5", w * (Q66 * Pe + Q56 * Pz));
        add("EAD6", w * (Q56 * Pe + Q55 * Pz));
        add("EAD7", w * (Q66 * Pe * Pe + 2 * Q56 * Pe * Pz + Q55 * Pz * Pz));
        add("EAB0", w * Q16);
        add("EAB1", w * Q15);
        add("EAB2", w * Q16 * h);
        add("EAB3", w * Q16 * z);
        add("EAB4", w * Q15 * h);
        add("EAB5", w * Q15 * z);
        add("EAB6", w * twist_c);
        add("EAB7", w * twist_c * h);
        add("EAB8", w * twist_c * z);
        add("EAB9", w * warp_c);
        add("EAB10", w * warp_c * h);
        add("EAB11", w * warp_c * z);
        add("EAB12", w * Q16 * P);
        add("EAB13", w * Q15 * P);
        add("EAB14", w * twist_c * P);
        add("EAB15", w * warp_c * P);
        add("m", w * rho);
        add("m_eta", w * rho * h);
        add("m_zeta", w * rho * z);
        add("Im_etaeta", w * rho * z * z);
        add("Im_etazeta", w * rho * h * z);
        add("Im_zetazeta", w * rho * h * h);
        add("mD0", w * rho * P);
        add("mD1", w * rho * P * h);
        add("mD2", w * rho * P * z);
        add("mD3", w * rho * P * P);
      }
  }
  // Radii of gyration: polar (modulus weighted) and principal mass radii about the mass centre.
  if (c["EA"] > 0) c["k_A"] = std::sqrt((c["EIetaeta"] + c["EIzetazeta"]) / c["EA"]);
  const double m = c["m"];
  if (m > 0) {
    const double he = c["m_eta"] / m, ze = c["m_zeta"] / m;
    Eigen::Matrix2d I;
    I << c["Im_zetazeta"] - m * he * he, c["Im_etazeta"] - m * he * ze, c["Im_etazeta"] - m * he * ze,
        c["Im_etaeta"] - m * ze * ze;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(I);
    c["k_m1"] = std::sqrt(std::max(0.0, eig.eigenvalues()(0)) / m);
    c["k_m2"] = std::sqrt(std::max(0.0, eig.eigenvalues()(1)) / m);
    c["k_m"] = std::hypot(c["k_m1"], c["k_m2"]);
  }
  return c;
}

}  // namespace rota::section
