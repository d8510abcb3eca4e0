#pragma once
// One process-wide lock around every call into BLAS/LAPACK. Debian's serial OpenBLAS shares work
// buffers between calls and is not safe to call from two threads at once: two section analyses
// running concurrently gave "not positive definite" failures and, worse, silently wrong
// stiffnesses (tests/unit/test_section_threads.cpp). CHOLMOD's factorizations and solves and the
// LAPACK eigensolver take it; everything else stays parallel.
#include <mutex>

namespace rota {

std::mutex& blas_lock();

}  // namespace rota
