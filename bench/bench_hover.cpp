// Timing of one hover point and of a collective sweep: the shipped single-cell composite
// blade (examples/composite_blade_single_cell.yaml, a graphite/epoxy box spar whose section is
// analysed once) cut to 10 straight elements + 1 swept-tip element (20 deg sweep), with a
// BO-105-like aero (chord 0.27 m, Lock number 5.5) at 8 deg collective. The argument `modal`
// picks the stability: 0 every eigenvalue of the full system (156 dofs, the dense solve), 1 on 6
// rotating modes (the default modal basis), 2 on 6 modes + the first axial mode; the *_arnoldi
// benchmarks: the full system's lowest eigenvalues by shift-invert Arnoldi (the default solver at
// this size: every eigenvalue up to 1.25 |s| of the 6th).
//  - hover_point/modal, hover_point_arnoldi: coupled equilibrium (momentum inflow) + stability,
//    from the undeformed blade;
//  - collective_sweep_40/threads/modal, collective_sweep_40_arnoldi/threads: 40 collectives 0 to
//    12 deg on 1 and 2 threads, each point from the undeformed blade;
//  - collective_sweep_40_continuation/threads/modal, collective_sweep_40_continuation_arnoldi/
//    threads: the same sweep by continuation (hover::hover_continuation: each equilibrium
//    started from its neighbour's; on 2 threads the sweep is worked from both ends);
//  - hover_equilibrium / stability/modal: the two steps of a point apart (the stability at the
//    8 deg equilibrium; modal:3 the full system by Arnoldi);
//  - tangents_ad / tangents_fd: K, C, M at the equilibrium by automatic differentiation against
//    central differences of the residual (counter max_rel_diff: their largest difference
//    relative to the largest entry).
// Targets: a point under 20 ms, the sweep under 0.5 s on one core, near-linear speed-up.
#include <benchmark/benchmark.h>

#include "../tests/example_blades.hpp"
#include "rota/hover/hover_analysis.hpp"
#include "rota/study/sweep.hpp"

namespace {

using namespace rota;

const beam::StructuralCase& composite_case() {
  static const beam::StructuralCase c = test::example_composite_blade("composite_blade_single_cell.yaml", 10, 20.0);
  return c;
}

hover::HoverOptions collective(double deg) {
  hover::HoverOptions o;
  o.collective_deg = deg;
  return o;
}

// The stability of a point: full (argument 0), on 6 rotating modes (1, the default modal basis),
// or on 6 modes + the first axial mode (2, the report's "axial mode used"; finding that mode
// takes every structural mode, a dense solve: it is the 42nd mode of this blade); 3: full, Arnoldi.
hover::StabilityOptions stability(int variant) {
  hover::StabilityOptions so;
  so.solver = variant == 3 ? hover::EigenSolver::arnoldi : hover::EigenSolver::dense;
  if (variant == 1 || variant == 2) {
    so.method = hover::StabilityMethod::modal;
    so.modes = 6;
    so.axial_modes = variant == 2 ? 1 : 0;
  }
  return so;
}

void hover_point(benchmark::State& state, int variant) {
  const hover::StabilityOptions so = stability(variant);
  for (auto _ : state) {
    const hover::HoverAnalysis h = hover::hover_analysis(composite_case(), collective(8.0), so);
    benchmark::DoNotOptimize(h.stability.eigenvalues.front().s);
    state.counters["basis"] = h.stability.basis;
    state.counters["eigenvalues"] = double(h.stability.eigenvalues.size());
  }
}
void BM_hover_point(benchmark::State& state) { hover_point(state, int(state.range(0))); }
void BM_hover_point_arnoldi(benchmark::State& state) { hover_point(state, 3); }

// The sweeps' stability: second argument as stability()'s.
hover::StabilityOptions sweep_stability(const benchmark::State& state) { return stability(int(state.range(1))); }

void collective_sweep_40(benchmark::State& state, const hover::StabilityOptions& so) {
  std::vector<double> values;
  for (int i = 0; i < 40; ++i) values.push_back(12.0 * i / 39.0);
  const beam::StructuralCase& c = composite_case();
  for (auto _ : state) {
    const auto points = study::run_sweep(
        values,
        [&](double deg) {
          const hover::HoverAnalysis h = hover::hover_analysis(c, collective(deg), so);
          study::SweepPoint p;
          p.scalars = {{"ct_over_sigma", h.equilibrium.ct_over_sigma}};
          return p;
        },
        int(state.range(0)));
    benchmark::DoNotOptimize(points.back().scalars);
  }
}
void BM_collective_sweep_40(benchmark::State& state) { collective_sweep_40(state, sweep_stability(state)); }
void BM_collective_sweep_40_arnoldi(benchmark::State& state) { collective_sweep_40(state, stability(3)); }

// The same sweep by continuation (hover::hover_continuation): each equilibrium from the last.
void collective_sweep_40_continuation(benchmark::State& state, const hover::StabilityOptions& so) {
  std::vector<hover::HoverOptions> points;
  for (int i = 0; i < 40; ++i) points.push_back(collective(12.0 * i / 39.0));
  for (auto _ : state) {
    const auto r = hover::hover_continuation(composite_case(), points, so, int(state.range(0)));
    benchmark::DoNotOptimize(r.back().analysis.equilibrium.ct_over_sigma);
  }
}
void BM_collective_sweep_40_continuation(benchmark::State& state) {
  collective_sweep_40_continuation(state, sweep_stability(state));
}
void BM_collective_sweep_40_continuation_arnoldi(benchmark::State& state) {
  collective_sweep_40_continuation(state, stability(3));
}

struct Equilibrium {
  std::optional<beam::BladeModel> model;
  Eigen::VectorXd q;
};
const Equilibrium& equilibrium() {
  static const Equilibrium e = [] {
    hover::HoverResult h = hover::solve_hover(composite_case(), collective(8.0));
    return Equilibrium{std::move(h.model), h.equilibrium.q};
  }();
  return e;
}

void BM_hover_equilibrium(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(hover::solve_hover(composite_case(), collective(8.0)).inflow);
}

void BM_stability(benchmark::State& state) {
  const Equilibrium& e = equilibrium();
  const hover::StabilityOptions so = stability(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(hover::aeroelastic_stability(*e.model, e.q, so).basis);
}

beam::Tangents differences(const beam::BladeModel& m, const Eigen::VectorXd& q) {
  const int n = m.dofs();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  beam::Tangents t;
  t.K.resize(n, n), t.C.resize(n, n), t.M.resize(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(j) = 1.0;
    const double h = 1e-7 * std::max(1.0, std::abs(q(j)));
    t.K.col(j) = (m.residual(q + h * e, z, z) - m.residual(q - h * e, z, z)) / (2 * h);
    t.C.col(j) = (m.residual(q, 1e-4 * e, z) - m.residual(q, -1e-4 * e, z)) / 2e-4;
    t.M.col(j) = (m.residual(q, z, e) - m.residual(q, z, -e)) / 2.0;
  }
  return t;
}

double max_rel_diff(const beam::Tangents& a, const beam::Tangents& b) {
  double d = 0;
  for (auto [x, y] : {std::pair{&a.K, &b.K}, std::pair{&a.C, &b.C}, std::pair{&a.M, &b.M}})
    d = std::max(d, (*x - *y).cwiseAbs().maxCoeff() / y->cwiseAbs().maxCoeff());
  return d;
}

void BM_tangents_ad(benchmark::State& state) {
  const Equilibrium& e = equilibrium();
  for (auto _ : state) benchmark::DoNotOptimize(e.model->tangents(e.q).K(0, 0));
  state.counters["max_rel_diff"] = max_rel_diff(e.model->tangents(e.q), differences(*e.model, e.q));
}

void BM_tangents_fd(benchmark::State& state) {
  const Equilibrium& e = equilibrium();
  for (auto _ : state) benchmark::DoNotOptimize(differences(*e.model, e.q).K(0, 0));
}

}  // namespace

BENCHMARK(BM_hover_point)->DenseRange(0, 2)->ArgName("modal")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_hover_point_arnoldi)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_collective_sweep_40)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"threads", "modal"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_collective_sweep_40_arnoldi)
    ->DenseRange(1, 2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_collective_sweep_40_continuation)
    ->ArgsProduct({{1, 2}, {0, 1, 2}})
    ->ArgNames({"threads", "modal"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_collective_sweep_40_continuation_arnoldi)
    ->DenseRange(1, 2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_hover_equilibrium)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_stability)->DenseRange(0, 3)->ArgName("modal")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tangents_ad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tangents_fd)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
