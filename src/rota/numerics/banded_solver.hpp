#pragma once
// Banded LU with partial pivoting (the LAPACK dgbtrf scheme, unblocked) for the blade's tangent
// matrices. The finite-element couplings are local: ordered element by element (inboard node,
// mid node, outboard node, ...) every dof couples only with dofs a few places away, so the
// factorization costs n kl (kl + ku) instead of n^3 / 3. The band is measured on the matrix
// itself at each factorization, so a coupling outside the element structure (an inflow model,
// a constraint) is never dropped: a too-wide band falls back to the dense LU.
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <utility>
#include <vector>


namespace rota::numerics {

// Who factors a band: the loops below, or LAPACK's (dgbtrf/dgbtrs, dpbtrf with dtbsv) through
// OpenBLAS. Same storage and pivoting rule (the first largest |entry|); the results differ in
// the last bits only.
enum class BandKernel { native, lapack };
inline constexpr BandKernel kDefaultBandKernel = BandKernel::native;

// Every nonzero of a dense matrix (as A.sparseView(0, 0)), skipping zero runs four at a time.
Eigen::SparseMatrix<double> sparse_nonzeros(const Eigen::MatrixXd& A);

class BandedLU {
 public:
  BandedLU() = default;
  // `order`: position -> dof (a permutation of 0..n-1; empty: the identity).
  explicit BandedLU(std::vector<int> order, BandKernel kernel = kDefaultBandKernel)
      : order_(std::move(order)), kernel_(kernel) {}

  // Factors A (any square matrix; the dense LU when the banded factorization would cost more than
  // a third of it). False when the banded factorization meets a zero pivot (A singular; solve
  // then returns NaN, as the dense LU's division by zero would).
  bool compute(const Eigen::MatrixXd& A);
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  bool banded() const { return banded_; }
  int lower() const { return kl_; }
  int upper() const { return ku_; }

 private:
  std::vector<int> order_;  // position -> dof
  BandKernel kernel_ = kDefaultBandKernel;
  int n_ = 0, kl_ = 0, ku_ = 0;
  bool banded_ = false;
  bool singular_ = true;     // the banded factorization met a zero pivot (solve gives NaN)
  Eigen::MatrixXd ab_;        // band storage: A(i, j) at ab_(kl + ku + i - j, j), permuted order
  std::vector<int> pivot_;    // row interchanges of the banded factorization (LAPACK's: 1-based)
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_;
};

// A symmetric banded matrix in a given dof order (lower band: A(i, j), i >= j, at ab(i - j, j) of
// the positions i, j), with its Cholesky factor L L^T in place.
class SymmetricBand {
 public:
  // pos: dof -> position. The band half-width of the nonzeros of A (any pattern).
  static int half_width(const Eigen::SparseMatrix<double>& A, const std::vector<int>& pos);

  SymmetricBand(int n, int kd, BandKernel kernel = kDefaultBandKernel)
      : n_(n), kd_(kd), kernel_(kernel), ab_(Eigen::MatrixXd::Zero(kd + 1, n)) {}
  // += scale (A + A^T) / 2, A within the band in the order `pos`
  void add_symmetric_part(const Eigen::SparseMatrix<double>& A, double scale, const std::vector<int>& pos);
  int size() const { return n_; }
  int half_width() const { return kd_; }

  // y = A x (positions; before factor()).
  void multiply(const double* x, double* y) const;
  // L L^T in place; false when not positive definite.
  bool factor();
  void solve_lower(double* x) const;  // x <- L^-1 x
  void solve_upper(double* x) const;  // x <- L^-T x

 private:
  int n_, kd_;
  BandKernel kernel_;
  Eigen::MatrixXd ab_;  // LAPACK's lower band storage (ldab = kd + 1)
};

}  // namespace rota::numerics
