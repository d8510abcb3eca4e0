#include "rota/beam/aero_point.hpp"

namespace rota::beam {

AeroTangents aero_point_tangents(const Locals<double>& k, const PointData& p, const AirAtPoint& air,
                                 const aero::AeroInput& a, bool all) {
  constexpr int n = int(kAeroIdx.size());
  using D = Dual<double, n>;
  AeroTangents t;
  t.K.setZero();
  t.C.setZero();
  t.M.setZero();
  // one pass per derivative: seed the loads' variables in the displacements, rates or accelerations
  auto pass = [&](int which, LocalMatrix& out) {
    Locals<D> x, xd, xdd;
    for (int i = 0; i < kLocals; ++i) {
      x[i] = D(k[i]);
      xd[i] = xdd[i] = D(0.0);
    }
    Locals<D>& seeded = which == 0 ? x : which == 1 ? xd : xdd;
    for (int j = 0; j < n; ++j) seeded[kAeroIdx[j]].d[j] = 1.0;
    const Locals<D> f = aero_point_forces(x, xd, xdd, p, air, a);
    for (int i = 0; i < kLocals; ++i) {
      if (which == 0) t.f(i) = f[i].v;
      for (int j = 0; j < n; ++j) out(i, kAeroIdx[j]) = f[i].d[j];
    }
  };
  pass(0, t.K);
  if (all) {
    pass(1, t.C);
    pass(2, t.M);
  }
  return t;
}

}  // namespace rota::beam
