#include "rota/section/section_constants.hpp"

#include <array>
#include <cmath>

#include "rota/section/quad_points.hpp"

namespace rota::section {

Eigen::Matrix3d reduced_stiffness(const Matrix6& C) {
  const Matrix6 S = C.inverse();
  const int idx[3] = {0, 4, 5};
  Eigen::Matrix3d Sb;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Sb(i, j) = S(idx[i], idx[j]);
  return Sb.inverse();
}

namespace {
// The integrals, accumulated in a plain array (a string-keyed map per Gauss point is slow).
enum Constant {
  kEA,
  kEAeta,
  kEAzeta,
  kEIetaeta,
  kEIetazeta,
  kEIzetazeta,
  kEAC0,
  kEAC1,
  kEAC2,
  kEAC3,
  kGAeta,
  kGAzeta,
  kGAetazeta,
  kGAeta_torsion,
  kGAzeta_torsion,
  kGJ0,
  kGJ,
  kEAD0,
  kEAD1,
  kEAD2,
  kEAD3,
  kEAD4,
  kEAD5,
  kEAD6,
  kEAD7,
  kEAB0,
  kEAB1,
  kEAB2,
  kEAB3,
  kEAB4,
  kEAB5,
  kEAB6,
  kEAB7,
  kEAB8,
  kEAB9,
  kEAB10,
  kEAB11,
  kEAB12,
  kEAB13,
  kEAB14,
  kEAB15,
  km,
  km_eta,
  km_zeta,
  kIm_etaeta,
  kIm_etazeta,
  kIm_zetazeta,
  kmD0,
  kmD1,
  kmD2,
  kmD3,
  kCount
};
const char* const kNames[kCount] = {"EA", "EAeta", "EAzeta", "EIetaeta", "EIetazeta", "EIzetazeta", "EAC0", "EAC1", "EAC2", "EAC3", "GAeta", "GAzeta", "GAetazeta", "GAeta_torsion", "GAzeta_torsion", "GJ0", "GJ", "EAD0", "EAD1", "EAD2", "EAD3", "EAD4", "EAD5", "EAD6", "EAD7", "EAB0", "EAB1", "EAB2", "EAB3", "EAB4", "EAB5", "EAB6", "EAB7", "EAB8", "EAB9", "EAB10", "EAB11", "EAB12", "EAB13", "EAB14", "EAB15", "m", "m_eta", "m_zeta", "Im_etaeta", "Im_etazeta", "Im_zetazeta", "mD0", "mD1", "mD2", "mD3"};
}  // namespace

std::map<std::string, double> section_constants(const SectionMesh& mesh, const Eigen::VectorXd& psi,
                                                const std::vector<Matrix6>& element_stiffness) {
  std::array<double, kCount> sum{};
  for (size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto& el = mesh.elements[e];
    const Eigen::Matrix3d Q = reduced_stiffness(element_stiffness[e]);
    const double Q11 = Q(0, 0), Q15 = Q(0, 1), Q16 = Q(0, 2), Q55 = Q(1, 1), Q56 = Q(1, 2), Q66 = Q(2, 2);
    const double rho = mesh.materials.at(el.material).density;
    for_each_quad_point(mesh, el, [&](const auto& p) {
      const double w = p.weight;
      double P = 0, Pe = 0, Pz = 0;  // Psi, Psi_eta, Psi_zeta
      for (int i = 0; i < int(el.nodes.size()); ++i) {
        const double pv = psi(el.nodes[i]);
        P += p.N(i) * pv;
        Pe += p.dNdx(i, 0) * pv;
        Pz += p.dNdx(i, 1) * pv;
      }
      const Eigen::Vector2d& x = p.x;
      const double h = x(0), z = x(1), r2 = h * h + z * z;
      // shear strains per unit twist rate without and with warping
      const double t16 = -z, t15 = h;                 // rigid-section torsion (2e12, 2e13)
      const double s16 = Pe - z, s15 = Pz + h;        // with warping
      const double twist_c = -z * Q16 + h * Q15;      // axial stress per unit rigid twist
      const double warp_c = Q16 * Pe + Q15 * Pz;      // axial stress per unit warping gradient
      sum[kEA] += w * Q11;
      sum[kEAeta] += w * Q11 * h;
      sum[kEAzeta] += w * Q11 * z;
      sum[kEIetaeta] += w * Q11 * z * z;
      sum[kEIetazeta] += w * Q11 * h * z;
      sum[kEIzetazeta] += w * Q11 * h * h;
      sum[kEAC0] += w * Q11 * r2;
      sum[kEAC1] += w * Q11 * r2 * h;
      sum[kEAC2] += w * Q11 * r2 * z;
      sum[kEAC3] += w * Q11 * r2 * r2;
      sum[kGAeta] += w * Q66;
      sum[kGAzeta] += w * Q55;
      sum[kGAetazeta] += w * Q56;
      sum[kGAeta_torsion] += w * (t16 * Q66 + t15 * Q56);
      sum[kGAzeta_torsion] += w * (t16 * Q56 + t15 * Q55);
      sum[kGJ0] += w * (Q66 * t16 * t16 + 2 * Q56 * t16 * t15 + Q55 * t15 * t15);
      sum[kGJ] += w * (Q66 * s16 * s16 + 2 * Q56 * s16 * s15 + Q55 * s15 * s15);
      sum[kEAD0] += w * Q11 * P;
      sum[kEAD1] += w * Q11 * P * h;
      sum[kEAD2] += w * Q11 * P * z;
      sum[kEAD3] += w * Q11 * P * P;
      sum[kEAD4] += w * Q11 * P * r2;
      sum[kEAD5] += w * (Q66 * Pe + Q56 * Pz);
      sum[kEAD6] += w * (Q56 * Pe + Q55 * Pz);
      sum[kEAD7] += w * (Q66 * Pe * Pe + 2 * Q56 * Pe * Pz + Q55 * Pz * Pz);
      sum[kEAB0] += w * Q16;
      sum[kEAB1] += w * Q15;
      sum[kEAB2] += w * Q16 * h;
      sum[kEAB3] += w * Q16 * z;
      sum[kEAB4] += w * Q15 * h;
      sum[kEAB5] += w * Q15 * z;
      sum[kEAB6] += w * twist_c;
      sum[kEAB7] += w * twist_c * h;
      sum[kEAB8] += w * twist_c * z;
      sum[kEAB9] += w * warp_c;
      sum[kEAB10] += w * warp_c * h;
      sum[kEAB11] += w * warp_c * z;
      sum[kEAB12] += w * Q16 * P;
      sum[kEAB13] += w * Q15 * P;
      sum[kEAB14] += w * twist_c * P;
      sum[kEAB15] += w * warp_c * P;
      sum[km] += w * rho;
      sum[km_eta] += w * rho * h;
      sum[km_zeta] += w * rho * z;
      sum[kIm_etaeta] += w * rho * z * z;
      sum[kIm_etazeta] += w * rho * h * z;
      sum[kIm_zetazeta] += w * rho * h * h;
      sum[kmD0] += w * rho * P;
      sum[kmD1] += w * rho * P * h;
      sum[kmD2] += w * rho * P * z;
      sum[kmD3] += w * rho * P * P;
    });
  }
  std::map<std::string, double> c;
  for (int k = 0; k < kCount; ++k) c[kNames[k]] = sum[k];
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
