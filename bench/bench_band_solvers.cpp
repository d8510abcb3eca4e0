// The band factorizations of the blade's tangent matrices: the hand-written loops against
// LAPACK's (OpenBLAS) on random matrices of the blade's sizes and bandwidths (the hover and
// static Newton solves: ~360 dofs, kl = ku = 22 in the element order; the free-vibration
// Cholesky of K + sigma M: half-width 22).
//
//  - band_lu/<kernel>/n: factor + one solve of a general band matrix (partial pivoting active:
//    the diagonal is not dominant);
//  - band_cholesky/<kernel>/n: L L^T of an SPD band matrix (a copy of it) + the two triangular
//    solves of one Lanczos step (L^-T, then L^-1);
//  - band_triangular_solves/<kernel>/n: those two solves alone.
// Run with --benchmark_repetitions=5 and compare the medians (the choice is recorded at the top
// of src/rota/numerics/banded_solver.cpp).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

#include "rota/numerics/banded_solver.hpp"

namespace {

using rota::numerics::BandedLU;
using rota::numerics::BandKernel;
using rota::numerics::SymmetricBand;

constexpr int kBand = 22;

Eigen::MatrixXd random_band(int n, int kl, int ku, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i) A(i, j) = u(gen);
  return A;
}

void band_lu(benchmark::State& state, BandKernel kernel) {
  const int n = int(state.range(0));
  const Eigen::MatrixXd A = random_band(n, kBand, kBand, 1);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  BandedLU lu({}, kernel);
  for (auto _ : state) {
    lu.compute(A);
    Eigen::VectorXd x = lu.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  if (!lu.banded()) state.SkipWithError("not factored as a band");
}

// R R^T + I, R a random band of half-width kBand / 2: SPD with half-width kBand
SymmetricBand spd_band(int n, BandKernel kernel) {
  const Eigen::MatrixXd R = random_band(n, kBand / 2, kBand / 2, 2);
  const Eigen::MatrixXd A = R * R.transpose() + Eigen::MatrixXd::Identity(n, n);
  std::vector<int> pos(n);
  for (int i = 0; i < n; ++i) pos[i] = i;
  SymmetricBand L(n, kBand, kernel);
  L.add_symmetric_part(A.sparseView(), 1.0, pos);
  return L;
}

void band_cholesky(benchmark::State& state, BandKernel kernel) {
  const int n = int(state.range(0));
  const SymmetricBand A = spd_band(n, kernel);
  Eigen::VectorXd x(n);
  for (auto _ : state) {
    SymmetricBand L = A;  // factored in place
    benchmark::DoNotOptimize(L.factor());
    x.setOnes();
    L.solve_upper(x.data());
    L.solve_lower(x.data());
    benchmark::DoNotOptimize(x.data());
  }
}

// One application of the Lanczos operator's triangular solves on a factored band (the
// free-vibration solve does ~50 of them per factorization).
void band_triangular_solves(benchmark::State& state, BandKernel kernel) {
  const int n = int(state.range(0));
  SymmetricBand L = spd_band(n, kernel);
  L.factor();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  Eigen::VectorXd x(n);
  for (auto _ : state) {
    x = b;
    L.solve_upper(x.data());
    L.solve_lower(x.data());
    benchmark::DoNotOptimize(x.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(band_lu, native, BandKernel::native)->Arg(180)->Arg(360)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(band_lu, lapack, BandKernel::lapack)->Arg(180)->Arg(360)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(band_cholesky, native, BandKernel::native)->Arg(180)->Arg(360)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(band_cholesky, lapack, BandKernel::lapack)->Arg(180)->Arg(360)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(band_triangular_solves, native, BandKernel::native)->Arg(180)->Arg(360)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(band_triangular_solves, lapack, BandKernel::lapack)->Arg(180)->Arg(360)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
