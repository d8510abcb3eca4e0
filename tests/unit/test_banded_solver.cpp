// The band factorizations (numerics/banded_solver.hpp), both kernels, against Eigen's dense
// PartialPivLU and LLT on random band matrices (fixed seeds), a matrix that cannot be factored
// without row interchanges, and singular / indefinite matrices.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <tuple>
#include <vector>

#include "rota/numerics/banded_solver.hpp"

using rota::numerics::BandedLU;
using rota::numerics::BandKernel;
using rota::numerics::SymmetricBand;

namespace {

Eigen::MatrixXd random_band(int n, int kl, int ku, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i) A(i, j) = u(gen);
  return A;
}

Eigen::VectorXd random_vector(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = u(gen);
  return b;
}

double relative_error(const Eigen::VectorXd& x, const Eigen::VectorXd& ref) { return (x - ref).norm() / ref.norm(); }

class BandKernels : public ::testing::TestWithParam<BandKernel> {};

}  // namespace

TEST_P(BandKernels, LuSolvesRandomBandSystemsLikeTheDenseLu) {
  for (const auto& [n, kl, ku, seed] : {std::tuple{120, 7, 5, 1u}, {300, 22, 22, 2u}, {64, 0, 3, 3u}, {50, 4, 0, 4u}}) {
    // no diagonal dominance: the pivoting is exercised
    const Eigen::MatrixXd A = random_band(n, kl, ku, seed);
    const Eigen::VectorXd b = random_vector(n, seed + 100);
    BandedLU lu({}, GetParam());
    ASSERT_TRUE(lu.compute(A));
    EXPECT_TRUE(lu.banded());
    EXPECT_EQ(lu.lower(), kl);
    EXPECT_EQ(lu.upper(), ku);
    EXPECT_LT(relative_error(lu.solve(b), Eigen::PartialPivLU<Eigen::MatrixXd>(A).solve(b)), 1e-10) << n;
  }
}

TEST_P(BandKernels, LuFindsTheBandInTheGivenOrder) {
  // a band matrix with its dofs shuffled: dense as it stands, banded in the order given
  const int n = 150, kl = 6, ku = 9;
  const Eigen::MatrixXd B = random_band(n, kl, ku, 5);
  std::vector<int> order(n);  // position -> dof
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(6));
  Eigen::MatrixXd A(n, n);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) A(order[r], order[c]) = B(r, c);
  const Eigen::VectorXd b = random_vector(n, 7);
  BandedLU lu(order, GetParam());
  ASSERT_TRUE(lu.compute(A));
  EXPECT_TRUE(lu.banded());
  EXPECT_EQ(lu.lower(), kl);
  EXPECT_EQ(lu.upper(), ku);
  EXPECT_LT(relative_error(lu.solve(b), Eigen::PartialPivLU<Eigen::MatrixXd>(A).solve(b)), 1e-10);
}

TEST_P(BandKernels, LuPivotsPastZeroDiagonals) {
  // tridiagonal with a zero diagonal (nonsingular for even n: det = +-(2^(n/2))): elimination
  // without row interchanges stops at the first pivot
  const int n = 40;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i + 1, i) = 1.0, A(i, i + 1) = 2.0;
  const Eigen::VectorXd b = random_vector(n, 8);
  BandedLU lu({}, GetParam());
  ASSERT_TRUE(lu.compute(A));
  ASSERT_TRUE(lu.banded());
  const Eigen::VectorXd x = lu.solve(b);
  EXPECT_LT(relative_error(x, Eigen::PartialPivLU<Eigen::MatrixXd>(A).solve(b)), 1e-12);
  EXPECT_LT((A * x - b).norm(), 1e-14 * A.norm() * x.norm());  // backward stable
}

TEST_P(BandKernels, LuReportsASingularMatrix) {
  // a zero column: the pivot column stays exactly zero whatever the interchanges
  const int n = 60;
  Eigen::MatrixXd A = random_band(n, 3, 3, 9);
  A.col(25).setZero();
  BandedLU lu({}, GetParam());
  EXPECT_FALSE(lu.compute(A));
  EXPECT_TRUE(lu.banded());
  const Eigen::VectorXd x = lu.solve(Eigen::VectorXd::Ones(n));
  EXPECT_TRUE(x.array().isNaN().all());
  // a regular matrix afterwards factors again
  EXPECT_TRUE(lu.compute(random_band(n, 3, 3, 10)));
  EXPECT_TRUE(lu.solve(Eigen::VectorXd::Ones(n)).allFinite());
}

TEST_P(BandKernels, LuFallsBackToTheDenseLuForAWideBand) {
  const int n = 30;
  const Eigen::MatrixXd A = random_band(n, n - 1, n - 1, 11);
  const Eigen::VectorXd b = random_vector(n, 12);
  BandedLU lu({}, GetParam());
  ASSERT_TRUE(lu.compute(A));
  EXPECT_FALSE(lu.banded());
  EXPECT_LT(relative_error(lu.solve(b), Eigen::PartialPivLU<Eigen::MatrixXd>(A).solve(b)), 1e-12);
}

namespace {

// R R^T + I, R a random band of half-width kd / 2: SPD with half-width kd
Eigen::MatrixXd random_spd_band(int n, int kd, unsigned seed) {
  const Eigen::MatrixXd R = random_band(n, kd / 2, kd - kd / 2, seed);
  return R * R.transpose() + Eigen::MatrixXd::Identity(n, n);
}

std::vector<int> identity(int n) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  return p;
}

}  // namespace

TEST_P(BandKernels, CholeskySolvesRandomSpdBandSystemsLikeTheDenseLlt) {
  for (const auto& [n, kd, seed] : {std::tuple{100, 6, 21u}, {360, 22, 22u}, {40, 1, 23u}}) {
    const Eigen::MatrixXd A = random_spd_band(n, kd, seed);
    const Eigen::VectorXd b = random_vector(n, seed + 100);
    const std::vector<int> pos = identity(n);
    const Eigen::SparseMatrix<double> S = A.sparseView();
    ASSERT_EQ(SymmetricBand::half_width(S, pos), kd);
    SymmetricBand L(n, kd, GetParam());
    L.add_symmetric_part(S, 1.0, pos);
    Eigen::VectorXd y(n);
    L.multiply(b.data(), y.data());
    EXPECT_LT(relative_error(y, A * b), 1e-14);
    ASSERT_TRUE(L.factor());
    Eigen::VectorXd x = b;
    L.solve_lower(x.data());  // L^-1 b
    const Eigen::LLT<Eigen::MatrixXd> llt(A);
    EXPECT_LT(relative_error(x, llt.matrixL().solve(b)), 1e-10) << n;
    L.solve_upper(x.data());  // L^-T L^-1 b = A^-1 b
    EXPECT_LT(relative_error(x, llt.solve(b)), 1e-10) << n;
  }
}

TEST_P(BandKernels, CholeskyOfTheSymmetricPartInAGivenOrder) {
  // (K + K^T) / 2 + sigma (M + M^T) / 2 of nonsymmetric K, M, assembled in a shuffled order
  const int n = 80, kd = 8;
  const double sigma = 0.7;
  const Eigen::MatrixXd K0 = random_spd_band(n, kd, 31), Kskew = random_band(n, kd, kd, 32);
  const Eigen::MatrixXd M0 = random_spd_band(n, kd, 33);
  std::vector<int> pos = identity(n);  // dof -> position
  std::shuffle(pos.begin(), pos.end(), std::mt19937(34));
  Eigen::MatrixXd K(n, n), M(n, n), Kband = K0 + Kskew - Kskew.transpose();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) K(i, j) = Kband(pos[i], pos[j]), M(i, j) = M0(pos[i], pos[j]);
  const Eigen::SparseMatrix<double> Ks = K.sparseView(), Ms = M.sparseView();
  ASSERT_EQ(SymmetricBand::half_width(Ks, pos), kd);
  SymmetricBand L(n, kd, GetParam());
  L.add_symmetric_part(Ks, 1.0, pos);
  L.add_symmetric_part(Ms, sigma, pos);
  ASSERT_TRUE(L.factor());
  const Eigen::VectorXd b = random_vector(n, 35);  // in positions
  Eigen::VectorXd x = b;
  L.solve_lower(x.data());
  L.solve_upper(x.data());
  const Eigen::MatrixXd A = K0 + sigma * M0;  // the symmetric part, in positions
  EXPECT_LT(relative_error(x, A.llt().solve(b)), 1e-10);
}

TEST_P(BandKernels, CholeskyRejectsAnIndefiniteMatrix) {
  const int n = 50, kd = 4;
  Eigen::MatrixXd A = random_spd_band(n, kd, 41);
  A(30, 30) = -1.0;
  SymmetricBand L(n, kd, GetParam());
  L.add_symmetric_part(A.sparseView(), 1.0, identity(n));
  EXPECT_FALSE(L.factor());
}

INSTANTIATE_TEST_SUITE_P(BandedSolver, BandKernels, ::testing::Values(BandKernel::native, BandKernel::lapack),
                         [](const auto& info) { return info.param == BandKernel::native ? "native" : "lapack"; });
