// Parameter sweeps (study/sweep.hpp): branches followed through a crossing and a veering by
// eigenvector correlation, the fallback to frequency order when the vectors change length,
// failed points skipped; run_sweep giving the same numbers on one and two threads on a real
// blade, recording failures without stopping.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>

#include "rota/beam/blade_model.hpp"
#include "rota/core/error.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/numerics/continuation_schedule.hpp"
#include "rota/numerics/mode_tracking.hpp"
#include "rota/study/sweep.hpp"

namespace {

using namespace rota;
using study::SweepEigen;
using study::SweepPoint;
using cd = std::complex<double>;

SweepEigen eigen(const std::string& label, double imag, Eigen::VectorXcd v) {
  return {label, -0.01 * imag, imag, 0.01 / std::hypot(0.01, 1.0), std::move(v)};
}

// Two modes whose frequencies cross at x = 2 while their shapes stay apart (slowly turning, and
// with an arbitrary complex scale, as an eigensolver returns them). The solver lists them by
// ascending frequency, so their order and labels swap after the crossing.
std::vector<SweepPoint> crossing() {
  std::vector<SweepPoint> points;
  for (int k = 0; k <= 8; ++k) {
    const double x = 0.5 * k, t = 0.05 * x;
    const cd phase = std::polar(1.0, 0.7 * k);
    Eigen::VectorXcd a(3), b(3);
    a << std::cos(t), std::sin(t), 0;
    b << -std::sin(t), std::cos(t), cd(0, 0.1);
    SweepEigen ea = eigen("1F", 1 + 0.5 * x, phase * a), eb = eigen("1L", 3 - 0.5 * x, -phase * b);
    SweepPoint p;
    p.value = x;
    p.ok = true;
    if (ea.imag_per_rev <= eb.imag_per_rev) {
      p.eigen = {ea, eb};
    } else {
      p.eigen = {eb, ea};
    }
    points.push_back(p);
  }
  return points;
}

TEST(SweepTracking, ComplexMacIgnoresScaleAndPhase) {
  Eigen::VectorXcd a(2), b(2);
  a << cd(1, 2), cd(0, -1);
  b = cd(-3, 0.5) * a;
  // 2-vectors, a few flops: 1e-13 is far above their round-off on any kernel, far below a wrong MAC
  EXPECT_NEAR(numerics::complex_mac(a, b), 1.0, 1e-13);
  Eigen::VectorXcd c(2), d(2);
  c << 1, cd(2, 1);  // a^H c = (1 - 2i) + i (2 + i) = 0
  d << 1, 0;         // |a^H d|^2 = |1 - 2i|^2 = 5, |a|^2 = 6
  EXPECT_NEAR(numerics::complex_mac(a, c), 0.0, 1e-13);
  EXPECT_NEAR(numerics::complex_mac(a, d), 5.0 / 6.0, 1e-13);
  EXPECT_EQ(numerics::complex_mac(a, Eigen::VectorXcd::Zero(2)), 0.0);
}

TEST(SweepTracking, AssignmentIsGreedyByBestCorrelation) {
  Eigen::MatrixXd c(2, 3);
  c << 0.9, 0.95, 0.1,  //
      0.2, 0.97, 0.3;
  // 0.97 pairs row 1 with column 1 first; row 0 then takes its best among the rest, column 0
  EXPECT_EQ(numerics::assign_by_correlation(c), (std::vector<int>{0, 1}));
  c(1, 1) = std::nan("");
  EXPECT_EQ(numerics::assign_by_correlation(c), (std::vector<int>{1, 2}));
}

TEST(SweepTracking, CrossingBranchesKeepTheirIdentity) {
  const std::vector<SweepPoint> points = crossing();
  const auto branches = study::track_modes(points);
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].label, "1F");
  EXPECT_EQ(branches[1].label, "1L");
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = points[k].value;
    EXPECT_DOUBLE_EQ(branches[0].imag_per_rev[k], 1 + 0.5 * x) << "x = " << x;
    EXPECT_DOUBLE_EQ(branches[1].imag_per_rev[k], 3 - 0.5 * x) << "x = " << x;
    EXPECT_DOUBLE_EQ(branches[0].real_per_rev[k], -0.01 * (1 + 0.5 * x));
    EXPECT_NEAR(branches[0].damping_ratio[k], 0.01 / std::hypot(0.01, 1.0), 1e-13);
    // consecutive shapes turn by 0.025 rad: MAC = cos^2 for the real vector, a bit less for b
    EXPECT_GT(branches[0].mac[k], 0.999);
    EXPECT_GT(branches[1].mac[k], 0.999);
  }
  EXPECT_EQ(branches[0].mac[0], 1.0);
  EXPECT_NEAR(branches[0].mac[1], std::pow(std::cos(0.025), 2), 1e-12);
}

// Two coupled modes, s = 2 -+ sqrt(x^2 + c^2): the frequencies veer apart instead of crossing
// and the shapes exchange across the veering, (0, 1) becoming (1, 0) for the lower one.
TEST(SweepTracking, VeeringBranchesFollowTheShapes) {
  const double c = 0.1;
  std::vector<SweepPoint> points;
  for (int k = 0; k <= 40; ++k) {
    const double x = -1 + 0.05 * k;
    Eigen::Matrix2d K;
    K << 2 + x, c, c, 2 - x;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(K);  // ascending
    SweepPoint p;
    p.value = x;
    p.ok = true;
    for (int m = 0; m < 2; ++m) p.eigen.push_back(eigen(m == 0 ? "low" : "high", es.eigenvalues()(m), es.eigenvectors().col(m).cast<cd>()));
    points.push_back(p);
  }
  const auto branches = study::track_modes(points);
  ASSERT_EQ(branches.size(), 2u);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = points[k].value, r = std::hypot(x, c);
    EXPECT_NEAR(branches[0].imag_per_rev[k], 2 - r, 1e-12) << "x = " << x;
    EXPECT_NEAR(branches[1].imag_per_rev[k], 2 + r, 1e-12) << "x = " << x;
    EXPECT_GT(branches[0].mac[k], 0.9) << "x = " << x;  // the shape turns by at most 0.25 rad a step
  }
  // the lower branch's shape did turn over: its ends are nearly orthogonal
  EXPECT_LT(numerics::complex_mac(points.front().eigen[0].vector, points.back().eigen[0].vector), 0.01);
}

TEST(SweepTracking, FailedPointsAreSkipped) {
  std::vector<SweepPoint> points = crossing();
  points[0] = SweepPoint{0.0, false, "did not converge", {}, {}};
  points[4] = SweepPoint{2.0, false, "did not converge", {}, {}};  // at the crossing itself
  const auto branches = study::track_modes(points);
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].label, "1F");  // named at the first converged point, x = 0.5
  EXPECT_TRUE(std::isnan(branches[0].imag_per_rev[0]));
  EXPECT_TRUE(std::isnan(branches[0].imag_per_rev[4]));
  EXPECT_TRUE(std::isnan(branches[1].mac[4]));
  EXPECT_EQ(branches[0].mac[1], 1.0);
  for (std::size_t k : {1u, 2u, 3u, 5u, 6u, 7u, 8u}) {
    EXPECT_DOUBLE_EQ(branches[0].imag_per_rev[k], 1 + 0.5 * points[k].value);
    EXPECT_DOUBLE_EQ(branches[1].imag_per_rev[k], 3 - 0.5 * points[k].value);
  }
}

// A sweep over the element count changes the number of dofs: the vectors cannot be compared,
// and the branches keep their frequency order.
TEST(SweepTracking, VectorsOfChangingLengthFallBackToOrder) {
  std::vector<SweepPoint> points;
  for (int n = 3; n <= 5; ++n) {
    SweepPoint p;
    p.value = n;
    p.ok = true;
    p.eigen = {eigen("2F", 3.0 + 0.1 * n, Eigen::VectorXcd::Ones(n)), eigen("1F", 1.0 + 0.1 * n, Eigen::VectorXcd::Ones(n))};
    points.push_back(p);
  }
  const auto branches = study::track_modes(points);
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].label, "2F");
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(branches[0].imag_per_rev[k], 3.0 + 0.1 * (3 + double(k)));
    EXPECT_DOUBLE_EQ(branches[1].imag_per_rev[k], 1.0 + 0.1 * (3 + double(k)));
  }
  EXPECT_TRUE(std::isnan(branches[0].mac[1]));  // no correlation was computed
}

TEST(SweepTracking, RepeatedLabelsAreMadeUnique) {
  SweepPoint p{0.0, true, "", {}, {eigen("1F", 1, Eigen::VectorXcd::Ones(2)), eigen("1F", 2, Eigen::VectorXcd::Ones(2)),
                                   eigen("", 3, Eigen::VectorXcd::Ones(2))}};
  const auto branches = study::track_modes({p});
  ASSERT_EQ(branches.size(), 3u);
  EXPECT_EQ(branches[0].label, "1F");
  EXPECT_EQ(branches[1].label, "1F_2");
  EXPECT_EQ(branches[2].label, "mode3");
}

TEST(RunSweep, RecordsFailedPointsAndGoesOn) {
  const std::vector<double> values = {1, 2, 3, 4, 5, 6};
  auto point = [](double v) {
    if (v == 2) throw ConvergenceError("Newton did not converge at 2");
    if (v == 5) throw InputError({"case.yaml", 3, 4}, "rotor.rpm: must be >= 0");
    SweepPoint p;
    p.scalars = {{"square", v * v}};
    return p;
  };
  std::vector<int> done;
  const auto points = study::run_sweep(values, point, 2, [&](int d, int total) {
    EXPECT_EQ(total, 6);
    done.push_back(d);
  });
  EXPECT_EQ(done, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  ASSERT_EQ(points.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(points[k].value, values[k]);
    const bool fails = values[k] == 2 || values[k] == 5;
    EXPECT_EQ(points[k].ok, !fails);
    if (!fails) {
      EXPECT_EQ(study::scalar(points[k], "square"), values[k] * values[k]);
    }
  }
  EXPECT_EQ(points[1].error, "Newton did not converge at 2");
  EXPECT_EQ(points[4].error, "case.yaml:3:4: rotor.rpm: must be >= 0");
  EXPECT_EQ(study::scalar_names(points), std::vector<std::string>{"square"});
}

TEST(RunSweep, OtherExceptionsStopTheSweep) {
  auto point = [](double v) -> SweepPoint {
    if (v == 3) throw std::logic_error("a bug");
    return {};
  };
  EXPECT_THROW(study::run_sweep({1, 2, 3, 4, 5}, point, 2), std::logic_error);
  EXPECT_THROW(study::run_sweep({1, 2, 3, 4, 5}, point, 1), std::logic_error);
}

// A small blade with engineering properties (no section analysis), swept over the rotor speed.
const std::string kBlade = R"(rota: 1
units: SI
rotor: {blades: 4, radius: 5.0, rpm: 400, root_offset: 0.5}
blade:
  elements: 6
  pretwist_deg: {root: 0, tip: -8}
  stations:
    - r: 0.5
      properties: {EA: 1.0e8, GJ: 2.0e4, EI_flap: 3.0e4, EI_lag: 4.0e5, mass: 10, k_m1: 0.01, k_m2: 0.05}
modes: {count: 4}
)";

SweepPoint blade_modes(double rpm) {
  const input::Case c = input::parse_case(input::with_parameter(kBlade, "blade.yaml", "rotor.rpm", rpm), "blade.yaml");
  const beam::BladeModel model(input::structural_case(c));
  const structure::ModesResult r = structure::solve_modes(model, input::required_blade(c).modes);
  SweepPoint p;
  p.scalars = {{"tip_u1", r.equilibrium.tip.u1}, {"tip_u3", r.equilibrium.tip.u3}};
  for (const structure::Mode& m : r.modes) p.eigen.push_back({m.label, 0, m.frequency_hz, 0, m.shape.cast<cd>()});
  return p;
}

TEST(RunSweep, SameNumbersOnOneAndTwoThreads) {
  const std::vector<double> rpm = {0, 150, -10, 300, 450};  // -10: an invalid case, recorded
  const auto one = study::run_sweep(rpm, blade_modes, 1);
  const auto two = study::run_sweep(rpm, blade_modes, 2);
  ASSERT_EQ(one.size(), 5u);
  ASSERT_EQ(two.size(), 5u);
  EXPECT_FALSE(one[2].ok);
  EXPECT_FALSE(two[2].ok);
  EXPECT_NE(one[2].error.find(">= 0"), std::string::npos) << one[2].error;
  for (std::size_t k : {0u, 1u, 3u, 4u}) {
    ASSERT_TRUE(one[k].ok && two[k].ok) << one[k].error << two[k].error;
    ASSERT_EQ(one[k].eigen.size(), 4u);
    ASSERT_EQ(two[k].eigen.size(), 4u);
    EXPECT_EQ(one[k].scalars, two[k].scalars);
    for (std::size_t m = 0; m < 4; ++m) {
      EXPECT_EQ(one[k].eigen[m].imag_per_rev, two[k].eigen[m].imag_per_rev);
      EXPECT_EQ(one[k].eigen[m].label, two[k].eigen[m].label);
    }
  }
  EXPECT_GT(one[4].scalars[0].second, one[1].scalars[0].second);  // more stretch at a higher speed
  // the branches through the failed point: the first flap frequency stiffens with the speed
  const auto branches = study::track_modes(two);
  const auto flap = std::find_if(branches.begin(), branches.end(), [](const auto& b) { return b.label == "1F"; });
  ASSERT_NE(flap, branches.end());
  EXPECT_LT(flap->imag_per_rev[0], flap->imag_per_rev[1]);
  EXPECT_TRUE(std::isnan(flap->imag_per_rev[2]));
  EXPECT_LT(flap->imag_per_rev[1], flap->imag_per_rev[3]);
  EXPECT_LT(flap->imag_per_rev[3], flap->imag_per_rev[4]);
}

}  // namespace

namespace {

// Two points of an analysis that names each mode once (Floquet): between them the shapes of 1L
// and 1F exchange (as they do across a coupling that vanishes at zero ply angle), and a third
// mode's label repeats at the second point.
std::vector<SweepPoint> relabelled() {
  Eigen::VectorXcd x(3), y(3), z(3);
  x << 1, 0, 0;
  y << 0, 1, 0;
  z << 0, 0, 1;
  SweepPoint a, b;
  a.value = 0, b.value = 1;
  a.ok = b.ok = true;
  a.eigen = {eigen("1L", 0.7, x), eigen("1F", 1.1, y), eigen("2F", 2.9, z)};
  b.eigen = {eigen("1L", 0.6, y), eigen("1F", 1.1, x), eigen("1F", 2.8, z)};
  return {a, b};
}

}  // namespace

TEST(SweepTracking, FollowingLabelsKeepsNamedModesAndFallsBackToCorrelation) {
  const std::vector<SweepPoint> p = relabelled();
  const auto by_label = study::track_modes(p, true);
  ASSERT_EQ(by_label.size(), 3u);
  EXPECT_DOUBLE_EQ(by_label[0].imag_per_rev[1], 0.6);  // 1L: its label, though its shape is 1F's
  EXPECT_DOUBLE_EQ(by_label[0].mac[1], 0.0);
  // 1F appears twice at the second point: matched by correlation among the two left
  EXPECT_DOUBLE_EQ(by_label[1].imag_per_rev[1], 1.1);
  EXPECT_DOUBLE_EQ(by_label[2].imag_per_rev[1], 2.8);
  // by correlation alone, the shapes decide, and each branch records the label of the mode it
  // follows: the branch named 1L ends on the eigenvalue labelled 1F (the modes exchanged character)
  const auto by_shape = study::track_modes(p, false);
  EXPECT_DOUBLE_EQ(by_shape[0].imag_per_rev[1], 1.1);
  EXPECT_DOUBLE_EQ(by_shape[1].imag_per_rev[1], 0.6);
  EXPECT_EQ(by_shape[0].label, "1L");
  EXPECT_EQ(by_shape[0].mode_label, (std::vector<std::string>{"1L", "1F"}));
  EXPECT_EQ(by_shape[1].mode_label, (std::vector<std::string>{"1F", "1L"}));
  EXPECT_EQ(by_label[0].mode_label, (std::vector<std::string>{"1L", "1L"}));  // by label: kept
}

// The continuation schedule: every point once; each worker's points a chain of neighbours (from
// its segment's low end upwards, or its high end downwards); two workers share a segment.
TEST(SweepContinuation, ScheduleGivesEachWorkerAChainOfNeighbours) {
  for (int workers : {1, 2, 3, 4}) {
    numerics::ContinuationSchedule schedule(11, workers);
    std::vector<int> count(11, 0);
    std::vector<std::vector<int>> chain(static_cast<std::size_t>(workers));
    for (bool any = true; any;) {  // the workers in turn, as threads might interleave
      any = false;
      for (int w = 0; w < workers; ++w) {
        const int k = schedule.next(w);
        if (k < 0) continue;
        any = true;
        ++count[std::size_t(k)];
        chain[std::size_t(w)].push_back(k);
      }
    }
    for (int k = 0; k < 11; ++k) EXPECT_EQ(count[std::size_t(k)], 1) << workers << " workers, point " << k;
    for (int w = 0; w < workers; ++w) {
      const auto& c = chain[std::size_t(w)];
      ASSERT_FALSE(c.empty()) << workers << " workers, worker " << w;
      for (std::size_t i = 1; i < c.size(); ++i) EXPECT_EQ(c[i] - c[i - 1], w % 2 ? -1 : 1) << workers << " workers";
    }
    if (workers == 2) {  // one segment from both ends: 0, 1, ... and 10, 9, ...
      EXPECT_EQ(chain[0].front(), 0);
      EXPECT_EQ(chain[1].front(), 10);
      EXPECT_EQ(chain[0].size(), 6u);
    }
  }
}

// Continuation: each point handed its predecessor's state, the neighbour solved before it on the
// same thread (one thread: the value below); a failed point hands on nothing.
TEST(SweepContinuation, PointsReceiveTheirPredecessorsStateWithinEachRun) {
  std::vector<double> values;
  for (int k = 0; k < 10; ++k) values.push_back(k);
  for (int threads : {1, 2, 3}) {
    const auto points = study::run_sweep_continued(
        values,
        [](double v, study::SweepState& state) {
          const double* before = std::any_cast<double>(&state);
          SweepPoint p;
          p.scalars = {{"previous", before ? *before : -1.0}};
          if (v == 6) throw ConvergenceError("no convergence at 6");
          state = v;
          return p;
        },
        threads);
    ASSERT_EQ(points.size(), values.size());
    EXPECT_FALSE(points[6].ok);
    int fresh = 0;
    for (int k = 0; k < 10; ++k) {
      if (k == 6) continue;
      const double previous = study::scalar(points[std::size_t(k)], "previous");
      if (threads == 1) {
        EXPECT_EQ(previous, k == 0 || k == 7 ? -1.0 : k - 1.0) << "point " << k;  // 7 follows the failure
      } else if (previous < 0) {
        ++fresh;
      } else {
        EXPECT_EQ(std::abs(previous - k), 1.0) << threads << " threads, point " << k;
        EXPECT_NE(previous, 6.0) << "the failed point handed on a state";
      }
    }
    // a chain starts at each worker's first point, and after the failure (unless it came last)
    if (threads > 1) {
      EXPECT_GE(fresh, threads - 1) << threads << " threads";
      EXPECT_LE(fresh, threads + 1) << threads << " threads";
    }
  }
}
