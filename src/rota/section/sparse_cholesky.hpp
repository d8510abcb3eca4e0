#pragma once
// Supernodal sparse Cholesky factorization (CHOLMOD) of a symmetric positive definite matrix in a
// given fill-reducing order. CHOLMOD applies the order itself while it reads the matrix, so the
// permuted copy that a generic wrapper would build is never made.
#include <cholmod.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <vector>

namespace rota::section {

class SparseCholesky {
 public:
  // Factors the matrix whose lower triangle is that of A (the upper part is not read). `order`
  // follows CHOLMOD: order[k] is the row placed k-th; empty lets CHOLMOD choose (AMD or METIS).
  // ok() is false when the matrix is not positive definite.
  SparseCholesky(const Eigen::SparseMatrix<double>& A, const std::vector<int>& order);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  bool ok() const { return ok_; }
  // The factorization (or its analysis) failed for want of memory, not for the matrix.
  bool out_of_memory() const { return out_of_memory_; }
  // A^-1 b for all columns of b at once (one block forward and back substitution).
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  mutable cholmod_common common_;  // CHOLMOD keeps its workspace here, solves included
  cholmod_factor* factor_ = nullptr;
  bool ok_ = false;
  bool out_of_memory_ = false;
};

}  // namespace rota::section
