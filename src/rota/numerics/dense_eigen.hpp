#pragma once
// Eigenvalues and right eigenvectors of a real nonsymmetric matrix by LAPACK's dgeev (OpenBLAS):
// about three times faster than Eigen's EigenSolver at the sizes of a blade's first-order system
// (300 x 300: 27 ms against 77 ms). Safe to call from several threads at once, without a lock:
// the threaded OpenBLAS is reentrant (numerics/blas_threads.hpp; tests/unit/test_dense_eigen_threads.cpp).
#include <Eigen/Dense>

namespace rota::numerics {

struct NonsymmetricEigen {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;  // column k belongs to values(k), unit 2-norm over all n components (empty when not asked), its first `rows` components
};

// Throws std::runtime_error when LAPACK reports a failure (the QR algorithm did not converge).
// rows >= 0: only the first `rows` components of each eigenvector are returned.
NonsymmetricEigen nonsymmetric_eigen(const Eigen::MatrixXd& A, bool vectors = true, int rows = -1);

}  // namespace rota::numerics
