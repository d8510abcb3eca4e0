#pragma once
// One process-wide lock around every call into BLAS/LAPACK. Debian's serial OpenBLAS shares work
// buffers between calls and is not safe to call from two threads at once: two section analyses
// running concurrently gave "not positive definite" failures and, worse, silently wrong
// stiffnesses (tests/unit/test_section_threads.cpp). CHOLMOD's factorizations and solves take it;
// everything else stays parallel.
// The dense LAPACK calls (dgeev, dgesv) no longer take it: the project now installs the
// threaded OpenBLAS, which is safe from several threads (numerics/blas_threads.hpp). With the serial
// build, lock-free dgeev calls gave wrong results on a fresh Debian 12 machine
// (tests/unit/test_dense_eigen_threads.cpp), and the lock cost the 2-thread speed-up of
// full-system hover sweeps (1.3 to 1.6 instead of 1.9). CHOLMOD keeps it: it runs once a section.
#include <mutex>

namespace rota::numerics {

std::mutex& blas_lock();

}  // namespace rota::numerics
