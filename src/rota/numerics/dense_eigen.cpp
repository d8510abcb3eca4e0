#include "rota/numerics/dense_eigen.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "rota/numerics/blas_threads.hpp"
#include "rota/numerics/lapack.hpp"

namespace rota::numerics {

NonsymmetricEigen nonsymmetric_eigen(const Eigen::MatrixXd& A, bool vectors, int rows) {
  const int n = int(A.rows());
  NonsymmetricEigen out;
  if (n == 0) return out;
  if (rows < 0 || rows > n) rows = n;
  // work arrays kept per thread: a fresh 300 x 300 system's pages cost about as much to map and
  // clear as a tenth of the solve
  thread_local std::vector<double> a, wr, wi, vr, work;
  a.assign(A.data(), A.data() + std::size_t(n) * n);  // overwritten by LAPACK
  wr.resize(n), wi.resize(n), vr.resize(vectors ? std::size_t(n) * n : 1);
  const char jobvr = vectors ? 'V' : 'N';
  const int ldvr = vectors ? n : 1, one = 1;
  int info = 0, lwork = -1;
  double query = 0;
  // no lock: the threaded OpenBLAS is safe from several threads (blas_threads.hpp); the serial
  // build was not, and gave results that differ from the serial ones on a fresh Debian 12 machine
  // (tests/unit/test_dense_eigen_threads.cpp)
  single_threaded_blas();
  dgeev_("N", &jobvr, &n, a.data(), &n, wr.data(), wi.data(), nullptr, &one, vr.data(), &ldvr, &query, &lwork, &info,
         1, 1);
  lwork = std::max(1, int(query));
  if (work.size() < std::size_t(lwork)) work.resize(lwork);
  dgeev_("N", &jobvr, &n, a.data(), &n, wr.data(), wi.data(), nullptr, &one, vr.data(), &ldvr, work.data(), &lwork,
         &info, 1, 1);
  if (info != 0) throw std::runtime_error("LAPACK dgeev failed (info = " + std::to_string(info) + ")");
  out.values.resize(n);
  for (int i = 0; i < n; ++i) out.values(i) = {wr[i], wi[i]};
  if (!vectors) return out;
  // a complex pair (wi > 0 at j, < 0 at j+1) stores Re and Im of the vector of j in columns j, j+1
  out.vectors.resize(rows, n);
  const Eigen::Map<const Eigen::MatrixXd> V(vr.data(), n, n);
  for (int j = 0; j < n; ++j) {
    if (wi[j] == 0.0) {
      out.vectors.col(j) = V.col(j).head(rows).cast<std::complex<double>>();
    } else if (wi[j] > 0.0 && j + 1 < n) {
      for (int i = 0; i < rows; ++i) {
        out.vectors(i, j) = {V(i, j), V(i, j + 1)};
        out.vectors(i, j + 1) = {V(i, j), -V(i, j + 1)};
      }
      ++j;
    }
  }
  return out;
}

}  // namespace rota::numerics
