#pragma once
// One process-wide lock around every call into BLAS/LAPACK. Debian's serial OpenBLAS shares work
// buffers between calls and is not safe to call from two threads at once: two section analyses
// running concurrently gave "not positive definite" failures and, worse, silently wrong
// stiffnesses (tests/unit/test_section_threads.cpp). CHOLMOD's factorizations and solves take it;
// everything else stays parallel.
// The nonsymmetric eigensolver (core/dense_eigen.hpp, LAPACK dgeev) takes it too: without it,
// concurrent calls matched the serial results on one machine but not on a fresh Debian 12
// install (tests/unit/test_dense_eigen_threads.cpp), whatever OpenBLAS variant apt chose there.
// It costs the 2-thread speed-up of full-system hover sweeps (about 1.65 instead of 1.9).
#include <mutex>

namespace rota {

std::mutex& blas_lock();

}  // namespace rota
