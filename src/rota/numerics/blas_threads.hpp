#pragma once
// ROTA runs its parallel work (sweep points, harmonic-balance residuals) on its own threads, one
// per core; BLAS must then run each call on the calling thread. Debian's threaded OpenBLAS
// (libopenblas0-pthread, what scripts/install-deps.sh installs) is safe to call from several
// threads at once, unlike its serial build, but starts a pool of its own by default: this turns
// it to one thread per call. A no-op for any other BLAS (the setter is looked up at run time).
namespace rota::numerics {

void single_threaded_blas();  // idempotent, thread-safe; called before the first LAPACK call

}  // namespace rota::numerics
