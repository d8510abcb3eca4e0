#pragma once
// The swept-tip junction (docs/theory-beam.md §6): the dofs of the tip element's inboard node, in the tip
// frame, as an exact nonlinear function of the junction node's dofs in the straight blade's frame.
// The junction is a rigid joint: the tip's deformed triad is the straight part's end triad
// turned by the same finite rotation. Templated so that its Jacobian and Hessian come from AD.
#include <array>

#include "rota/beam/beam_kinematics.hpp"
#include "rota/beam/blade_model.hpp"
#include "rota/beam/frames.hpp"

namespace rota::beam {

struct JunctionGeometry {
  Mat3<double> tip_from_blade{};  // T_eb of the tip
  double beta_straight = 0.0;     // pretwist of the straight part at the junction
  double beta_tip = 0.0;          // pretwist of the tip at its root
};

// in: junction node dofs [u, u', v, v', w, w', phi, g_eta, g_zeta, alpha] (blade frame);
// out: the same quantities for the tip element's inboard node (tip frame). The tangent
// (1 + u', v', w') keeps its length (the axial strain is continuous through the joint) and
// turns with the section, so the tip's slopes are exact at any rotation.
template <typename T>
std::array<T, kNodeDofs> junction_map(const std::array<T, kNodeDofs>& in, const JunctionGeometry& g) {
  using std::atan2, std::sqrt;
  const Mat3<double>& Teb = g.tip_from_blade;
  std::array<T, kNodeDofs> out;
  const Vec3<T> ug{in[kU], in[kV], in[kW]};
  const Vec3<T> ul = mul(Teb, ug);
  out[kU] = ul[0], out[kV] = ul[1], out[kW] = ul[2];

  // finite rotation of the junction section, blade components: Q = T_de^T T_ce(beta_G)
  const Mat3<T> Tde = deformed_triad(in[kUx], in[kVx], in[kWx], in[kPhi], g.beta_straight);
  const Mat3<T> Q = mul(transpose(Tde), to_scalar<T>(pretwist_rotation(g.beta_straight)));
  // tip deformed triad in tip components: T_ce(beta_L) T_eb Q^T T_eb^T
  const Mat3<double> CL = mul(pretwist_rotation(g.beta_tip), Teb);
  const Mat3<T> TdeL = mul(mul(to_scalar<T>(CL), transpose(Q)), to_scalar<T>(transpose(Teb)));
  // the tip's tangent |a| e'_x: |a| - 1 and e'_x1 - 1 without cancellation (EA multiplies u')
  const Vec3<T> a = tangent_curvilinear(in[kUx], in[kVx], in[kWx], 0.0);
  const T L = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const T Lm1 = (in[kUx] * (2.0 + in[kUx]) + a[1] * a[1] + a[2] * a[2]) / (L + 1.0);
  const T e1m1 = -(TdeL[0][1] * TdeL[0][1] + TdeL[0][2] * TdeL[0][2]) / (1.0 + TdeL[0][0]);
  out[kUx] = Lm1 * TdeL[0][0] + e1m1;
  out[kVx] = L * TdeL[0][1];
  out[kWx] = L * TdeL[0][2];
  const Mat3<T> Tdc = mul(TdeL, to_scalar<T>(transpose(pretwist_rotation(g.beta_tip))));
  out[kPhi] = atan2(Tdc[1][2], Tdc[2][2]);

  // shears: the same components on the tip's undeformed section axes
  const Mat3<double> CG = pretwist_rotation(g.beta_straight);
  for (int i = 1; i <= 2; ++i) {
    T s(0.0);
    for (int j = 1; j <= 2; ++j) {
      double p = 0.0;
      for (int c = 0; c < 3; ++c) p += CL[i][c] * CG[j][c];
      s += p * in[j == 1 ? kGe : kGz];
    }
    out[i == 1 ? kGe : kGz] = s;
  }
  out[kAlpha] = in[kAlpha];
  return out;
}

}  // namespace rota::beam
