// The fast at-rest evaluations used by the static and hover Newton iterations equal the general
// ones to round-off: BladeModel::static_residual(q) = residual(q, 0, 0) and airload_force(q) =
// airload_resultant(q).force, on a swept, drooped, pretwisted, preconed blade with tip loads,
// distributed loads, airloads and a load factor.
#include <gtest/gtest.h>

#include <random>

#include "rota/beam/blade_model.hpp"
#include "../beam_support.hpp"

using namespace rota;
using namespace rota::beam;

namespace {

StructuralCase loaded_case(bool tip_loads) {
  StructuralCase c = test::swept_test_blade(2.0);
  if (tip_loads) {
    c.loads.tip_force = {5.0, -3.0, 8.0};
    c.loads.tip_moment = {0.7, 0.2, -0.4};
  }
  c.loads.distributed_force = {0.0, 1.0, 2.0};
  c.aero.enabled = true;
  c.aero.air_density = 1.2;
  c.aero.airfoil.semichord = 0.06;
  c.aero.airfoil.lift_slope = 5.7;
  c.aero.airfoil.drag_coefficient = 0.012;
  c.aero.airfoil.moment_coefficient = -0.02;
  return c;
}


}  // namespace

TEST(StaticResidual, EqualsTheResidualAtRest) {
  for (bool tip_loads : {true, false})
    for (double load : {1.0, 0.37}) {
      BladeModel model(loaded_case(tip_loads));
      aero::Inflow in;
      in.inflow_ratio = 0.05;
      model.set_inflow(in);
      model.set_load_factor(load);
      for (unsigned seed : {1u, 2u, 3u}) {
        const Eigen::VectorXd q = test::random_state(model.dofs(), 0.02, seed);
        const Eigen::VectorXd R = model.residual(q), Rs = model.static_residual(q);
        EXPECT_LE((R - Rs).norm(), 1e-12 * R.norm()) << "tip loads " << tip_loads << ", load " << load;
      }
    }
}

TEST(StaticResidual, AirloadForceEqualsTheResultant) {
  BladeModel model(loaded_case(false));
  aero::Inflow in;
  in.inflow_ratio = 0.04;
  model.set_inflow(in);
  for (unsigned seed : {4u, 5u}) {
    const Eigen::VectorXd q = test::random_state(model.dofs(), 0.02, seed);
    const Eigen::Vector3d F = model.airload_resultant(q).force, Fa = model.airload_force(q);
    EXPECT_LE((F - Fa).norm(), 1e-12 * F.norm());
  }
}
