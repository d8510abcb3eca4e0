#include "rota/section/sparse_cholesky.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <mutex>
#include <stdexcept>

#include "rota/core/resource_error.hpp"
#include "rota/numerics/blas_lock.hpp"
#include "rota/section/dof_ordering.hpp"
#include "rota/numerics/blas_threads.hpp"

namespace rota::section {

namespace {

// CHOLMOD's supernodal factorization runs OpenMP only to scatter each update into its parent
// supernode, with a thread count fixed when the library was built (4 for Debian's). Those loops
// are short: on a machine with fewer cores than that, waking and parking the threads costs more
// than they save (at 150k DOFs on 2 cores: 0.9 s of CPU instead of 0.5 s, and no faster). The
// factorization is therefore kept on the calling thread by disabling active parallel regions
// while it runs. OpenMP is looked up at run time, so a CHOLMOD built without it needs nothing.
class SerialOpenMP {
 public:
  SerialOpenMP()
      : get_(reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"))),
        set_(reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"))) {
    if (get_ && set_) {
      saved_ = get_();
      set_(0);
    }
  }
  ~SerialOpenMP() {
    if (get_ && set_) set_(saved_);
  }
  SerialOpenMP(const SerialOpenMP&) = delete;
  SerialOpenMP& operator=(const SerialOpenMP&) = delete;

 private:
  int (*get_)();
  void (*set_)(int);
  int saved_ = 1;
};

// A view of A's lower triangle as CHOLMOD's symmetric matrix (no copy).
cholmod_sparse lower_view(const Eigen::SparseMatrix<double>& A) {
  if (!A.isCompressed()) throw std::logic_error("SparseCholesky: the matrix must be compressed");
  cholmod_sparse s{};
  s.nrow = size_t(A.rows());
  s.ncol = size_t(A.cols());
  s.nzmax = size_t(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.x = const_cast<double*>(A.valuePtr());
  s.stype = -1;
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

}  // namespace

SparseCholesky::SparseCholesky(const Eigen::SparseMatrix<double>& A, const std::vector<int>& order) {
  cholmod_sparse a = lower_view(A);
  if (!order.empty() && order.size() != size_t(A.rows()))
    throw std::logic_error("SparseCholesky: ordering of the wrong size");
  cholmod_start(&common_);
  common_.print = 0;  // failures are reported through ok() and out_of_memory(), not printed by CHOLMOD
  common_.supernodal = CHOLMOD_SUPERNODAL;
  common_.final_asis = 1;  // keep the supernodal LL^T that the solves use
  if (!order.empty()) {
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_GIVEN;
  }
  {
    // without a given ordering CHOLMOD may try METIS (section/dof_ordering.hpp: metis_lock)
    std::unique_lock<std::mutex> lock(metis_lock(), std::defer_lock);
    if (order.empty()) lock.lock();
    factor_ = cholmod_analyze_p(&a, order.empty() ? nullptr : const_cast<int*>(order.data()), nullptr, 0, &common_);
  }
  out_of_memory_ = common_.status == CHOLMOD_OUT_OF_MEMORY || common_.status == CHOLMOD_TOO_LARGE;
  if (!factor_) return;
  {
    numerics::single_threaded_blas();
    const std::lock_guard<std::mutex> lock(numerics::blas_lock());
    const SerialOpenMP serial;
    cholmod_factorize(&a, factor_, &common_);
  }
  // On failure CHOLMOD stops at the first column that is not positive definite: minor < n.
  out_of_memory_ = common_.status == CHOLMOD_OUT_OF_MEMORY || common_.status == CHOLMOD_TOO_LARGE;
  ok_ = common_.status >= CHOLMOD_OK && factor_->minor == factor_->n;
}

SparseCholesky::~SparseCholesky() {
  if (factor_) cholmod_free_factor(&factor_, &common_);
  cholmod_finish(&common_);
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& b) const {
  if (!ok_) throw std::logic_error("SparseCholesky::solve without a factorization");
  cholmod_dense bd{};
  bd.nrow = size_t(b.rows());
  bd.ncol = size_t(b.cols());
  bd.nzmax = bd.nrow * bd.ncol;
  bd.d = bd.nrow;
  bd.x = const_cast<double*>(b.data());
  bd.xtype = CHOLMOD_REAL;
  bd.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = nullptr;
  {
    const std::lock_guard<std::mutex> lock(numerics::blas_lock());
    x = cholmod_solve(CHOLMOD_A, factor_, &bd, &common_);
  }
  if (!x) {
    if (common_.status == CHOLMOD_OUT_OF_MEMORY || common_.status == CHOLMOD_TOO_LARGE)
      throw ResourceError(fmt::format("section solver: out of memory in the sparse solve of {} unknowns; the "
                                      "section mesh is too fine for this machine",
                                      b.rows()));
    throw std::runtime_error(fmt::format("section solver: the sparse triangular solve failed (status {})",
                                         common_.status));
  }
  Eigen::MatrixXd out = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x->x), b.rows(), b.cols());
  cholmod_free_dense(&x, &common_);
  return out;
}

}  // namespace rota::section
