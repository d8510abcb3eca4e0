// The hand-written band kernels are the default: on this code's matrices they beat LAPACK's
// (Debian's OpenBLAS 0.3.21, AMD EPYC, one thread; bench/bench_band_solvers.cpp, CPU-time
// medians of 5 repetitions) at n = 360, half-widths 22:
//   band LU, measuring the band + factor + solve:  231 us against 242 us (dgbtrf/dgbtrs);
//                                          n = 180:  92 us against 107 us;
//   band Cholesky + the two triangular solves:      53 us against  82 us (dpbtrf + dtbsv), 1.6x;
//   the two triangular solves of a Lanczos step:    11.5 us against 14.4 us (dtbsv), 1.25x.
// Below a width of 64 (ku for dgbtrf, kd for dpbtrf: LAPACK's ilaenv) both run their unblocked
// forms, a few BLAS calls per column on 22 x 44 blocks, whose overhead is not repaid. LAPACK's
// kernel stays selectable (BandKernel::lapack): the tests check both against Eigen's dense
// factorizations.
#include "rota/numerics/banded_solver.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <tuple>

#include "rota/numerics/blas_threads.hpp"
#include "rota/numerics/lapack.hpp"

namespace rota::numerics {

namespace {

// some of x[0..3] is not zero (any bits but the sign's set)
bool any_nonzero4(const double* x) {
  std::uint64_t b[4];
  std::memcpy(b, x, sizeof b);
  return (((b[0] | b[1]) | (b[2] | b[3])) << 1) != 0;
}

}  // namespace

Eigen::SparseMatrix<double> sparse_nonzeros(const Eigen::MatrixXd& A) {
  const int rows = int(A.rows()), cols = int(A.cols());
  std::vector<int> outer(cols + 1, 0), inner;
  std::vector<double> values;
  inner.reserve(std::size_t(rows) * 8);
  values.reserve(std::size_t(rows) * 8);
  for (int j = 0; j < cols; ++j) {
    const double* col = A.col(j).data();
    int i = 0;
    for (; i + 4 <= rows; i += 4)
      if (any_nonzero4(col + i))
        for (int k = i; k < i + 4; ++k)
          if (col[k] != 0.0 || std::isnan(col[k])) inner.push_back(k), values.push_back(col[k]);
    for (; i < rows; ++i)
      if (col[i] != 0.0 || std::isnan(col[i])) inner.push_back(i), values.push_back(col[i]);
    outer[j + 1] = int(inner.size());
  }
  Eigen::SparseMatrix<double> S(rows, cols);
  S.resizeNonZeros(Eigen::Index(inner.size()));
  std::copy(outer.begin(), outer.end(), S.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), S.innerIndexPtr());
  std::copy(values.begin(), values.end(), S.valuePtr());
  return S;
}

bool BandedLU::compute(const Eigen::MatrixXd& A) {
  n_ = int(A.rows());
  if (int(order_.size()) != n_) {
    order_.resize(n_);
    std::iota(order_.begin(), order_.end(), 0);
  }
  std::vector<int> pos(n_);
  for (int p = 0; p < n_; ++p) pos[order_[p]] = p;

  // the band of A in the given order, from its nonzeros (most entries are zero: tested four at
  // a time on their bits, x != 0 exactly when the bits but the sign's are not all zero)
  int kl = 0, ku = 0;
  for (int j = 0; j < n_; ++j) {
    const double* col = A.col(j).data();
    const int pj = pos[j];
    int i = 0;
    for (; i + 4 <= n_; i += 4) {
      if (!any_nonzero4(col + i)) continue;
      for (int k = i; k < i + 4; ++k)
        if (col[k] != 0.0) {
          const int d = pos[k] - pj;
          kl = std::max(kl, d);
          ku = std::max(ku, -d);
        }
    }
    for (; i < n_; ++i)
      if (col[i] != 0.0) {
        const int d = pos[i] - pj;
        kl = std::max(kl, d);
        ku = std::max(ku, -d);
      }
  }
  kl_ = kl;
  ku_ = ku;
  // banded when it costs at most a third of the dense factorization (n kl (kl + ku) vs n^3 / 3)
  banded_ = 9.0 * double(kl) * double(kl + ku) <= double(n_) * double(n_);
  if (!banded_) {
    dense_.compute(A);
    return true;
  }

  singular_ = true;
  const int kv = kl + ku, ldab = 2 * kl + ku + 1;
  ab_.setZero(ldab, n_);
  for (int c = 0; c < n_; ++c) {
    const int j = order_[c];
    const int r0 = std::max(0, c - ku), r1 = std::min(n_ - 1, c + kl);
    for (int r = r0; r <= r1; ++r) ab_(kv + r - c, c) = A(order_[r], j);
  }
  pivot_.assign(n_, 0);
  if (kernel_ == BandKernel::lapack) {
    int info = 0;
    single_threaded_blas();
    dgbtrf_(&n_, &n_, &kl, &ku, ab_.data(), &ldab, pivot_.data(), &info);
    if (info != 0) return false;  // info > 0: U(info, info) is exactly zero
    singular_ = false;
    return true;
  }
  int ju = 0;  // last column touched by the row interchanges so far
  for (int j = 0; j < n_; ++j) {
    const int km = std::min(kl, n_ - 1 - j);
    double* cj = &ab_(kv, j);  // rows j .. j + km of column j
    int p = 0;
    double big = std::abs(cj[0]);
    for (int i = 1; i <= km; ++i)
      if (std::abs(cj[i]) > big) big = std::abs(cj[i]), p = i;
    pivot_[j] = j + p;
    if (big == 0.0) return false;  // singular
    ju = std::max(ju, std::min(j + ku + p, n_ - 1));
    if (p != 0)
      for (int c = j; c <= ju; ++c) std::swap(ab_(kv + j - c, c), ab_(kv + j + p - c, c));
    if (km == 0) continue;
    const double inv = 1.0 / cj[0];
    for (int i = 1; i <= km; ++i) cj[i] *= inv;
    for (int c = j + 1; c <= ju; ++c) {
      double* cc = &ab_(kv + j - c, c);  // row j of column c, then rows j + 1 .. j + km
      const double t = cc[0];
      if (t == 0.0) continue;
      for (int i = 1; i <= km; ++i) cc[i] -= cj[i] * t;
    }
  }
  singular_ = false;
  return true;
}

Eigen::VectorXd BandedLU::solve(const Eigen::VectorXd& b) const {
  if (!banded_) return dense_.solve(b);
  const int kl = kl_, kv = kl_ + ku_;
  Eigen::VectorXd x(n_);
  for (int p = 0; p < n_; ++p) x(p) = b(order_[p]);
  if (singular_) {
    x.setConstant(std::numeric_limits<double>::quiet_NaN());
    return x;
  }
  if (kernel_ == BandKernel::lapack) {
    const int ldab = 2 * kl_ + ku_ + 1, nrhs = 1;
    int info = 0;
    dgbtrs_("N", &n_, &kl_, &ku_, &nrhs, ab_.data(), &ldab, pivot_.data(), x.data(), &n_, &info, 1);
    Eigen::VectorXd out(n_);
    for (int p = 0; p < n_; ++p) out(order_[p]) = x(p);
    return out;
  }
  // L: the row interchanges and unit lower factors, column by column
  for (int j = 0; j < n_; ++j) {
    const int km = std::min(kl, n_ - 1 - j);
    if (pivot_[j] != j) std::swap(x(j), x(pivot_[j]));
    const double xj = x(j);
    if (xj == 0.0) continue;
    const double* cj = &ab_(kv, j);
    for (int i = 1; i <= km; ++i) x(j + i) -= cj[i] * xj;
  }
  // U: upper triangle of bandwidth kl + ku
  for (int j = n_ - 1; j >= 0; --j) {
    const double* cj = &ab_(0, j);  // row j - kv of column j at cj[0], the diagonal at cj[kv]
    x(j) /= cj[kv];
    const double xj = x(j);
    if (xj == 0.0) continue;
    const int i0 = std::max(0, j - kv);
    for (int i = i0; i < j; ++i) x(i) -= cj[kv + i - j] * xj;
  }
  Eigen::VectorXd out(n_);
  for (int p = 0; p < n_; ++p) out(order_[p]) = x(p);
  return out;
}

int SymmetricBand::half_width(const Eigen::SparseMatrix<double>& A, const std::vector<int>& pos) {
  int kd = 0;
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      if (it.value() != 0.0) kd = std::max(kd, std::abs(pos[it.row()] - pos[j]));
  return kd;
}

void SymmetricBand::add_symmetric_part(const Eigen::SparseMatrix<double>& A, double scale,
                                       const std::vector<int>& pos) {
  const double h = 0.5 * scale;
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      const int a = pos[it.row()], b = pos[j];
      if (a == b)
        ab_(0, b) += scale * it.value();  // met once: A(j, j) = (A + A^T)(j, j) / 2
      else if (a > b)
        ab_(a - b, b) += h * it.value();
      else
        ab_(b - a, a) += h * it.value();
    }
}

namespace {

// sum_{i=1..m} c[i] x[i] with four partial sums (a single running sum is bound by the latency
// of the additions)
double band_dot(const double* c, const double* x, int m) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 1;
  for (; i + 3 <= m; i += 4) {
    s0 += c[i] * x[i];
    s1 += c[i + 1] * x[i + 1];
    s2 += c[i + 2] * x[i + 2];
    s3 += c[i + 3] * x[i + 3];
  }
  for (; i <= m; ++i) s0 += c[i] * x[i];
  return (s0 + s1) + (s2 + s3);
}

}  // namespace

void SymmetricBand::multiply(const double* x, double* y) const {
  for (int i = 0; i < n_; ++i) y[i] = 0.0;
  for (int j = 0; j < n_; ++j) {
    const double* c = &ab_(0, j);
    const int m = std::min(kd_, n_ - 1 - j);
    const double xj = x[j];
    for (int i = 1; i <= m; ++i) y[j + i] += c[i] * xj;  // lower part
    y[j] += c[0] * xj + band_dot(c, x + j, m);          // its transpose
  }
}

bool SymmetricBand::factor() {
  if (kernel_ == BandKernel::lapack) {
    const int ldab = kd_ + 1;
    int info = 0;
    single_threaded_blas();
    dpbtrf_("L", &n_, &kd_, ab_.data(), &ldab, &info, 1);
    return info == 0;
  }
  for (int j = 0; j < n_; ++j) {
    double* c = &ab_(0, j);
    if (!(c[0] > 0.0)) return false;
    const double d = std::sqrt(c[0]);
    c[0] = d;
    const int m = std::min(kd_, n_ - 1 - j);
    const double inv = 1.0 / d;
    for (int i = 1; i <= m; ++i) c[i] *= inv;
    // trailing update: A(j + r, j + k) -= L(j + r, j) L(j + k, j), r >= k >= 1
    for (int k = 1; k <= m; ++k) {
      double* ck = &ab_(0, j + k);
      const double lk = c[k];
      for (int r = k; r <= m; ++r) ck[r - k] -= c[r] * lk;
    }
  }
  return true;
}

void SymmetricBand::solve_lower(double* x) const {
  if (kernel_ == BandKernel::lapack) {
    const int ldab = kd_ + 1, inc = 1;
    dtbsv_("L", "N", "N", &n_, &kd_, ab_.data(), &ldab, x, &inc, 1, 1, 1);
    return;
  }
  for (int j = 0; j < n_; ++j) {
    const double* c = &ab_(0, j);
    const double xj = x[j] / c[0];
    x[j] = xj;
    const int m = std::min(kd_, n_ - 1 - j);
    for (int i = 1; i <= m; ++i) x[j + i] -= c[i] * xj;
  }
}

void SymmetricBand::solve_upper(double* x) const {
  if (kernel_ == BandKernel::lapack) {
    const int ldab = kd_ + 1, inc = 1;
    dtbsv_("L", "T", "N", &n_, &kd_, ab_.data(), &ldab, x, &inc, 1, 1, 1);
    return;
  }
  for (int j = n_ - 1; j >= 0; --j) {
    const double* c = &ab_(0, j);
    const int m = std::min(kd_, n_ - 1 - j);
    x[j] = (x[j] - band_dot(c, x + j, m)) / c[0];
  }
}

}  // namespace rota::numerics
