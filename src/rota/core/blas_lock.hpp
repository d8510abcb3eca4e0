#pragma once
// One process-wide lock around every call into BLAS/LAPACK. Debian's serial OpenBLAS shares work
// buffers between calls and is not safe to call from two threads at once: two section analyses
// running concurrently gave "not positive definite" failures and, worse, silently wrong
// stiffnesses (tests/unit/test_section_threads.cpp). CHOLMOD's factorizations and solves take it;
// everything else stays parallel.
// The nonsymmetric eigensolver (core/dense_eigen.hpp, LAPACK dgeev) does not: Debian 12's
// libopenblas0-serial (0.3.21, "SINGLE_THREADED") allocates its work buffers under its own lock
// (blas_memory_alloc spins on a lock word: the USE_LOCKING build of the serial library) and its
// LAPACK is compiled -frecursive (no static locals), and concurrent dgeev + dgemm calls give the
// serial results bit for bit (tests/unit/test_dense_eigen_threads.cpp). Taking the lock there
// limited the 2-thread speed-up of full-system hover sweeps to about 1.65.
#include <mutex>

namespace rota {

std::mutex& blas_lock();

}  // namespace rota
