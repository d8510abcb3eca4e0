#pragma once
// The LAPACK and BLAS routines ROTA calls (Debian's OpenBLAS), with the gfortran calling
// convention spelled out: every argument by address, and after the last one a hidden length
// (size_t) per CHARACTER argument, in order. Callers pass 1 for each single-character
// option. Leaving the lengths out is undefined behaviour: a gfortran-compiled routine that passes
// a string on in a tail call stores its length in stack space the C caller never reserved.
#include <cstddef>

extern "C" {

// A X = B by LU with partial pivoting (A overwritten by its factors, B by X).
void dgesv_(const int* n, const int* nrhs, double* a, const int* lda, int* ipiv, double* b, const int* ldb, int* info);

// The symmetric-definite generalized eigenproblem by divide and conquer (itype 1: A x = lambda B x).
void dsygvd_(const int* itype, const char* jobz, const char* uplo, const int* n, double* a, const int* lda, double* b,
             const int* ldb, double* w, double* work, const int* lwork, int* iwork, const int* liwork, int* info,
             std::size_t jobz_len, std::size_t uplo_len);

// Eigenvalues and left/right eigenvectors of a real nonsymmetric matrix.
void dgeev_(const char* jobvl, const char* jobvr, const int* n, double* a, const int* lda, double* wr, double* wi,
            double* vl, const int* ldvl, double* vr, const int* ldvr, double* work, const int* lwork, int* info,
            std::size_t jobvl_len, std::size_t jobvr_len);

// Band LU with partial pivoting of an m x n matrix in band storage (ldab >= 2 kl + ku + 1), and
// the solve with its factors.
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv, int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs, const double* ab,
             const int* ldab, const int* ipiv, double* b, const int* ldb, int* info, std::size_t trans_len);

// Cholesky factor of a symmetric positive-definite band matrix (uplo "L": A(i, j) at ab(i - j, j)).
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info,
             std::size_t uplo_len);

// BLAS: x <- op(A)^-1 x, A triangular band with k off-diagonals (the two halves of dpbtrs).
void dtbsv_(const char* uplo, const char* trans, const char* diag, const int* n, const int* k, const double* a,
            const int* lda, double* x, const int* incx, std::size_t uplo_len, std::size_t trans_len,
            std::size_t diag_len);

}  // extern "C"
