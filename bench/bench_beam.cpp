// Timing of the blade structural model: nonlinear static equilibrium under centrifugal loads
// followed by the first 10 rotating modes (with Coriolis coupling), what `rota modes` costs.
//
//  - composite_blade_10_plus_1: 10 straight elements + 1 swept-tip element (20 deg sweep, 5 deg
//    anhedral), a fully coupled anisotropic section (the CUS (15)6 Chandra box scaled to a
//    blade: every coupling term of the 6x6 present), pretwist and precone, 425 rpm;
//  - epps_chandra_24: the Epps & Chandra aluminium beam with a 45 deg swept tip, 20 + 4 elements,
//    750 rpm (a published open beam code needs 4.7 ms for its steady solution and 18.5 ms for its
//    eigenvalues on this case).
//  - elastica_16: a non-rotating isotropic cantilever (EA L^2 / EI = 1e6) under a dead tip force
//    P L^2 / EI = 1 (tip deflection 0.30 L, tip rotation 26 deg), 16 elements, static equilibrium
//    from the undeformed beam.
// Counters: dofs of the model. Targets: the rotating cases under 10 ms, the elastica under 20 ms,
// on one core.
#include <benchmark/benchmark.h>

#include "rota/beam/section_link.hpp"
#include "rota/section/section_mesh.hpp"
#include "rota/section/section_solver.hpp"
#include "rota/section/section_spec.hpp"
#include "rota/structure/free_vibration.hpp"
#include "rota/structure/static_equilibrium.hpp"

namespace {

using namespace rota;

beam::BeamSection cus_box_section() {
  using namespace rota::section;
  const Material as4 = Material::orthotropic("as4", 20.59e6, 1.42e6, 1.42e6, 0.87e6, 0.87e6, 0.696e6, 0.30, 0.30,
                                             0.34, 1.44e-4);
  Layup wall(6, Ply{"as4", 0.005, 15.0, {}});
  BoxSpec box;
  box.width = 0.953;
  box.height = 0.530;
  box.top = box.bottom = box.left = box.right = wall;
  SectionSpec spec;
  spec.name = "cus";
  spec.geometry = box;
  return beam::from_section_result(analyze_section(build_section_mesh(spec, {{"as4", as4}})));
}

beam::BeamSection strip_section() {
  using namespace rota::section;
  const Material al = Material::isotropic("al", 1.06e7, 0.325, 2.51e-4);
  RectangleSpec r;
  r.width = 1.0;
  r.height = 0.063;
  r.material = "al";
  SectionSpec spec;
  spec.name = "strip";
  spec.geometry = r;
  return beam::from_section_result(analyze_section(build_section_mesh(spec, {{"al", al}})));
}

void run(benchmark::State& state, const beam::StructuralCase& c) {
  const beam::BladeModel model(c);
  for (auto _ : state) {
    structure::ModesOptions o;
    o.count = 10;
    const structure::ModesResult r = structure::solve_modes(model, o);
    benchmark::DoNotOptimize(r.modes.front().frequency_hz);
  }
  state.counters["dofs"] = model.dofs();
}

void BM_composite_blade_10_plus_1(benchmark::State& state) {
  beam::StructuralCase c;
  c.rotor = {4, 60.0, 425.0, 2.5, 2.0, 8.0};  // a model-scale blade, inches
  c.blade.elements = 10;
  c.blade.pretwist = {{2.0, 0.0}, {60.0, -8.0}};
  const beam::BeamSection s = cus_box_section();
  c.blade.stations = {{2.0, s, "cus"}};
  c.blade.tip = {5.0, 20.0, 5.0, 1};
  run(state, c);
}

void BM_epps_chandra_24(benchmark::State& state) {
  beam::StructuralCase c;
  c.rotor = {1, 40.0, 750.0, 0.0, 2.5, 0.0};
  c.blade.elements = 20;
  c.blade.stations = {{2.5, strip_section(), "strip"}};
  c.blade.tip = {6.0, 45.0, 0.0, 4};
  run(state, c);
}

}  // namespace

void BM_elastica_16(benchmark::State& state) {
  beam::EngineeringProperties p;
  p.EA = 1e6, p.EI_flap = 100.0, p.EI_lag = 200.0, p.GJ = 200.0, p.mass = 1.0, p.k_m1 = p.k_m2 = 0.01;
  beam::StructuralCase c;
  c.rotor.radius = 10.0;
  c.blade.elements = 16;
  c.blade.stations = {{0.0, beam::from_engineering(p), "s"}};
  c.loads.tip_force = Eigen::Vector3d(0.0, 0.0, 1.0);  // P L^2 / EI = 1
  const beam::BladeModel model(c);
  for (auto _ : state) {
    const structure::StaticResult r = structure::solve_static(model);
    benchmark::DoNotOptimize(r.tip.u3);
  }
  state.counters["dofs"] = model.dofs();
}

BENCHMARK(BM_composite_blade_10_plus_1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_epps_chandra_24)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_elastica_16)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
