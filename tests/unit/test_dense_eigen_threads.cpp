// The nonsymmetric eigensolver called from several threads at once (hover sweeps solve their
// points' eigenproblems in parallel) must give the serial results bit for bit. With Debian's serial
// OpenBLAS it did not without a lock (this test caught it on a fresh Debian 12 machine); with the
// threaded OpenBLAS at one thread a call (numerics/blas_threads.hpp) it does, lock-free.
#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "rota/numerics/dense_eigen.hpp"

namespace {

bool same(const rota::numerics::NonsymmetricEigen& a, const rota::numerics::NonsymmetricEigen& b) {
  return a.values.size() == b.values.size() && a.vectors.size() == b.vectors.size() &&
         (a.values.array() == b.values.array()).all() && (a.vectors.array() == b.vectors.array()).all();
}

}  // namespace

TEST(DenseEigenThreads, ConcurrentSolvesGiveTheSerialResult) {
  std::mt19937 gen(7);
  std::normal_distribution<double> d;
  std::vector<Eigen::MatrixXd> A;
  for (int n : {90, 160, 230}) {  // large enough for the blocked (dgemm) paths of dgehrd and dhseqr
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n * n; ++i) a.data()[i] = d(gen);
    A.push_back(a);
  }
  std::vector<rota::numerics::NonsymmetricEigen> ref;
  for (const auto& a : A) ref.push_back(rota::numerics::nonsymmetric_eigen(a));
  constexpr int kThreads = 3, kRuns = 6;
  std::vector<int> wrong(kThreads, 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&, t] {
      for (int r = 0; r < kRuns; ++r) {
        const int k = (t + r) % int(A.size());
        if (!same(rota::numerics::nonsymmetric_eigen(A[k]), ref[k])) ++wrong[t];
      }
    });
  for (auto& p : pool) p.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
}
