#include "rota/structure/free_vibration.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Spectra/SymEigsSolver.h>
#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <stdexcept>
#include <vector>

#include "rota/beam/band_ordering.hpp"
#include "rota/core/error.hpp"
#include "rota/numerics/banded_solver.hpp"
#include "rota/numerics/blas_threads.hpp"
#include "rota/numerics/dense_eigen.hpp"
#include "rota/numerics/lapack.hpp"
#include "rota/structure/mode_labels.hpp"

namespace rota::structure {
namespace {

using beam::DofField;

struct RealMode {
  double omega;
  Eigen::VectorXd x;
};

[[noreturn]] void not_positive_definite() {
  throw ConvergenceError(
      "free vibration: the linearized stiffness is not positive definite at the equilibrium "
      "(the blade is statically unstable, e.g. divergence, or a hinge has no restoring moment)");
}

// Every eigenpair of M x = lambda Ks x (Ks positive definite) by LAPACK's dsygvd: the Cholesky
// factor Ks = L L^T, the standard problem L^-1 M L^-T z = lambda z by divide and conquer, and
// x = L^-T z (so x^T Ks x = 1); ascending. About twice as fast as the same steps in Eigen at the
// blade's sizes. Returns LAPACK's info: 0, or > n when Ks is not positive definite.
int generalized_eigenpairs(const Eigen::MatrixXd& Ms, const Eigen::MatrixXd& Ks, Eigen::VectorXd& values,
                           Eigen::MatrixXd& vectors) {
  const int n = int(Ms.rows()), itype = 1;
  vectors = Ms;  // overwritten by the eigenvectors
  Eigen::MatrixXd b = Ks;  // overwritten by the Cholesky factor
  values.resize(n);
  int info = 0, lwork = -1, liwork = -1, iwork_query = 0;
  double work_query = 0.0;
  numerics::single_threaded_blas();  // before the first BLAS call: results must not depend on the thread
  dsygvd_(&itype, "V", "L", &n, vectors.data(), &n, b.data(), &n, values.data(), &work_query, &lwork, &iwork_query,
          &liwork, &info, 1, 1);
  if (info != 0) return info;
  lwork = std::max(1, int(work_query));
  liwork = std::max(1, iwork_query);
  std::vector<double> work(lwork);
  std::vector<int> iwork(liwork);
  dsygvd_(&itype, "V", "L", &n, vectors.data(), &n, b.data(), &n, values.data(), work.data(), &lwork, iwork.data(),
          &liwork, &info, 1, 1);
  return info;
}

// Dense path: every mode of L^-1 M L^-T (small models, or when Lanczos does not converge).
std::vector<RealMode> dense_modes(const Eigen::MatrixXd& Ks, const Eigen::MatrixXd& Ms, double sigma, int keep) {
  const int n = int(Ks.rows());
  Eigen::VectorXd lam;
  Eigen::MatrixXd X;  // x^T Ks x = 1
  const int info = generalized_eigenpairs(Ms, Ks, lam, X);
  if (info > n) not_positive_definite();
  if (info != 0) {  // LAPACK did not converge: Eigen's QL
    Eigen::LLT<Eigen::MatrixXd> llt(Ks);
    if (llt.info() != Eigen::Success) not_positive_definite();
    Eigen::MatrixXd B = llt.matrixL().solve(Ms);
    B = llt.matrixL().solve(B.transpose()).eval();  // L^-1 M L^-T
    B = 0.5 * (B + B.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(B);
    lam = es.eigenvalues();
    X = llt.matrixU().solve(es.eigenvectors());
  }
  const double lmax = lam.maxCoeff();  // ascending: the largest are the lowest modes
  std::vector<RealMode> out;
  for (int i = int(lam.size()) - 1; i >= 0 && int(out.size()) < keep; --i) {
    if (lam(i) <= 1e-13 * lmax) break;  // massless dofs: infinite frequency
    RealMode m;
    m.omega = std::sqrt(std::max(1.0 / lam(i) - sigma, 0.0));
    m.x = X.col(i);
    out.push_back(std::move(m));
  }
  return out;
}

// y = L^-1 P M P^T L^-T x with K + sigma M = P^T L L^T P (sparse): its largest eigenvalues are
// 1 / (omega^2 + sigma) of the lowest modes, found by Lanczos (Spectra).
class ShiftedMassOperator {
 public:
  using Scalar = double;
  ShiftedMassOperator(const Eigen::SimplicialLLT<Eigen::SparseMatrix<double>>& llt, const Eigen::SparseMatrix<double>& M)
      : llt_(llt), M_(M) {}
  Eigen::Index rows() const { return M_.rows(); }
  Eigen::Index cols() const { return M_.cols(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    Eigen::VectorXd t = llt_.matrixU().solve(x);  // L^-T x
    t = llt_.permutationPinv() * t;
    t = M_ * t;
    t = llt_.permutationP() * t;
    y = llt_.matrixL().solve(t);
  }
  Eigen::VectorXd shape(const Eigen::VectorXd& z) const {
    return llt_.permutationPinv() * Eigen::VectorXd(llt_.matrixU().solve(z));
  }

 private:
  const Eigen::SimplicialLLT<Eigen::SparseMatrix<double>>& llt_;
  const Eigen::SparseMatrix<double>& M_;
};

// The same operator with K + sigma M = P^T L L^T P factored as a band in the element order P
// (the blade's finite-element couplings are local): each application is two banded triangular
// solves and a banded product, without temporaries.
class BandedShiftedMassOperator {
 public:
  using Scalar = double;
  BandedShiftedMassOperator(const numerics::SymmetricBand& L, const numerics::SymmetricBand& M, const std::vector<int>& order)
      : L_(L), M_(M), order_(order), t_(L.size()) {}
  Eigen::Index rows() const { return L_.size(); }
  Eigen::Index cols() const { return L_.size(); }
  void perform_op(const double* x_in, double* y_out) const {
    std::copy(x_in, x_in + rows(), t_.data());
    L_.solve_upper(t_.data());  // L^-T x
    M_.multiply(t_.data(), y_out);
    L_.solve_lower(y_out);
  }
  Eigen::VectorXd shape(const Eigen::VectorXd& z) const {
    Eigen::VectorXd t = z;
    L_.solve_upper(t.data());
    Eigen::VectorXd x(t.size());
    for (int p = 0; p < int(t.size()); ++p) x(order_[p]) = t(p);
    return x;
  }

 private:
  const numerics::SymmetricBand& L_;
  const numerics::SymmetricBand& M_;
  const std::vector<int>& order_;
  mutable Eigen::VectorXd t_;
};

template <typename Op>
std::vector<RealMode> lanczos_modes(Op& op, double sigma, int keep) {
  const int n = int(op.rows());
  std::vector<RealMode> out;
  Spectra::SymEigsSolver<Op> eigs(op, keep, std::min(n, 2 * keep + 10));
  eigs.init();
  try {
    eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-12);
  } catch (const std::runtime_error&) {
    return out;  // Spectra's inner eigensolver failed (e.g. on a badly scaled operator): the dense path takes over
  }
  if (eigs.info() == Spectra::CompInfo::Successful) {
    const Eigen::VectorXd lam = eigs.eigenvalues();  // descending
    const Eigen::MatrixXd Z = eigs.eigenvectors();
    for (int i = 0; i < int(lam.size()); ++i) {
      if (lam(i) <= 0) break;
      RealMode m;
      m.omega = std::sqrt(std::max(1.0 / lam(i) - sigma, 0.0));
      m.x = op.shape(Z.col(i));
      out.push_back(std::move(m));
    }
  }
  return out;
}

// The tangent matrices as sparse matrices (exact: every nonzero kept), for the products.
struct SparseTangents {
  Eigen::SparseMatrix<double> K, C, M;
  explicit SparseTangents(const beam::Tangents& t) : K(numerics::sparse_nonzeros(t.K)), M(numerics::sparse_nonzeros(t.M)) {
    if (t.C.size() != 0) C = numerics::sparse_nonzeros(t.C);
  }
};

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Phi^T A Phi for a sparse A: A Phi with the rows of Phi contiguous, so that each nonzero of A
// adds a scaled row (vectorized over the basis), then one dense product.
Eigen::MatrixXd project(const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& Phi, const RowMatrix& PhiRows) {
  RowMatrix Y = RowMatrix::Zero(Phi.rows(), Phi.cols());
  for (int j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) Y.row(it.row()) += it.value() * PhiRows.row(j);
  return Phi.transpose() * Y;
}

// Lowest modes of the symmetric part (K + sigma M) x = (omega^2 + sigma) M x, through the
// Cholesky factor of the shifted stiffness so that a singular M (massless dofs) is harmless.
std::vector<RealMode> symmetric_modes(const beam::BladeModel& model, const beam::Tangents& t,
                                      const SparseTangents& sp, double sigma, int keep) {
  const int n = int(t.K.rows());
  std::vector<RealMode> out;
  if (n > 3 * keep + 20) {
    // banded in the element order when the band is narrow (it is for the blade's own tangents)
    const std::vector<int> order = n == model.dofs() ? beam::element_band_ordering(model) : std::vector<int>{};
    std::vector<int> pos(n);
    for (int p = 0; p < n; ++p) pos[order.empty() ? p : order[p]] = p;
    const int kd =
        order.empty() ? n : std::max(numerics::SymmetricBand::half_width(sp.K, pos), numerics::SymmetricBand::half_width(sp.M, pos));
    if (3 * kd < n) {
      numerics::SymmetricBand L(n, kd), Mb(n, kd);
      L.add_symmetric_part(sp.K, 1.0, pos);
      L.add_symmetric_part(sp.M, sigma, pos);
      Mb.add_symmetric_part(sp.M, 1.0, pos);
      if (!L.factor()) not_positive_definite();
      BandedShiftedMassOperator op(L, Mb, order);
      out = lanczos_modes(op, sigma, keep);
    } else {
      const Eigen::SparseMatrix<double> Mss = 0.5 * (sp.M + Eigen::SparseMatrix<double>(sp.M.transpose()));
      const Eigen::SparseMatrix<double> Kss =
          0.5 * (sp.K + Eigen::SparseMatrix<double>(sp.K.transpose())) + sigma * Mss;
      Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(Kss);
      if (llt.info() != Eigen::Success) not_positive_definite();
      ShiftedMassOperator op(llt, Mss);
      out = lanczos_modes(op, sigma, keep);
    }
  }
  if (out.empty()) {
    const Eigen::MatrixXd Ms = 0.5 * (t.M + t.M.transpose());
    const Eigen::MatrixXd Ks = 0.5 * (t.K + t.K.transpose()) + sigma * Ms;
    out = dense_modes(Ks, Ms, sigma, keep);
  }
  for (RealMode& m : out) m.x /= std::sqrt(m.x.dot(sp.M * m.x));
  return out;
}

// Kinetic-energy share x_f^T M x_f of each field f (x_f: x on the dofs of f), in one pass over M.
Participation participation(const beam::BladeModel& model, const Eigen::SparseMatrix<double>& M,
                            const Eigen::VectorXd& x) {
  const auto& fields = model.dof_fields();
  auto slot = [](DofField f) {
    return f == DofField::flap      ? 0
           : f == DofField::lag     ? 1
           : f == DofField::torsion ? 2
           : f == DofField::axial   ? 3
                                    : -1;
  };
  double e[4] = {0, 0, 0, 0};  // flap, lag, torsion, axial
  for (int j = 0; j < M.outerSize(); ++j) {
    const int sj = slot(fields[j]);
    if (sj < 0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(M, j); it; ++it)
      if (fields[it.row()] == fields[j]) e[sj] += x(it.row()) * it.value() * x(j);
  }
  return normalized({std::abs(e[0]), std::abs(e[1]), std::abs(e[2]), std::abs(e[3])});
}

// Mode data from a real shape vector: node values, normalization, sign.
Mode make_mode(const beam::BladeModel& model, const Eigen::SparseMatrix<double>& M, Eigen::VectorXd x, double omega) {
  Mode m;
  m.participation = participation(model, M, x);
  const char f = dominant_field(m.participation);
  auto nodes = model.deflections(x);
  double big = 0.0;
  for (const auto& d : nodes) {
    const double v = f == 'F' ? d.u3 : f == 'L' ? d.u2 : f == 'T' ? d.twist : d.u1;
    if (std::abs(v) > std::abs(big)) big = v;
  }
  if (big == 0.0) big = 1.0;
  x /= big;
  m.shape = x;
  for (const auto& d : model.deflections(x))
    m.nodes.push_back({d.r, d.s, d.u3, d.u2, d.twist, d.u1});
  m.frequency_hz = omega / (2.0 * M_PI);
  m.frequency_per_rev = model.omega() > 0 ? omega / model.omega() : 0.0;
  m.label = std::string(1, f);
  return m;
}

}  // namespace

std::vector<Mode> modes_from_tangents(const beam::BladeModel& model, const beam::Tangents& t,
                                      const ModesOptions& o) {
  const int n = int(t.K.rows());
  const double Om = model.omega();
  const double ratio = t.K.diagonal().cwiseAbs().maxCoeff() / std::max(t.M.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  const double sigma = Om > 0 ? Om * Om : 1e-8 * ratio;
  const int basis = std::min(n, std::max(2 * o.count + 6, 24));
  const SparseTangents sp(t);
  std::vector<RealMode> real = symmetric_modes(model, t, sp, sigma, basis);
  std::vector<Mode> modes;
  if (!o.gyroscopic || Om == 0.0 || t.C.size() == 0) {
    for (int i = 0; i < int(real.size()) && i < o.count; ++i)
      modes.push_back(make_mode(model, sp.M, real[i].x, real[i].omega));
  } else {
    // Coriolis coupling on the basis of the symmetric modes: a quadratic eigenproblem, solved in
    // first-order form; the basis is much larger than the modes reported.
    const int nb = int(real.size());
    Eigen::MatrixXd Phi(n, nb);
    for (int i = 0; i < nb; ++i) Phi.col(i) = real[i].x;
    const RowMatrix PhiRows = Phi;
    const Eigen::MatrixXd Kr = project(sp.K, Phi, PhiRows), Cr = project(sp.C, Phi, PhiRows),
                          Mr = project(sp.M, Phi, PhiRows);
    const Eigen::MatrixXd Minv = Mr.inverse();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * nb, 2 * nb);
    A.topRightCorner(nb, nb).setIdentity();
    A.bottomLeftCorner(nb, nb) = -Minv * Kr;
    A.bottomRightCorner(nb, nb) = -Minv * Cr;
    // LAPACK's dgeev (about three times faster than Eigen's EigenSolver here), the displacement
    // half of the vectors; Eigen's when LAPACK reports a failure
    Eigen::VectorXcd values;
    Eigen::MatrixXcd V;
    try {
      numerics::NonsymmetricEigen es = numerics::nonsymmetric_eigen(A, true, nb);
      values = std::move(es.values);
      V = std::move(es.vectors);
    } catch (const std::runtime_error&) {
      Eigen::EigenSolver<Eigen::MatrixXd> es(A);
      values = es.eigenvalues();
      V = es.eigenvectors().topRows(nb);
    }
    struct Root {
      double omega;
      Eigen::VectorXcd z;
    };
    std::vector<Root> roots;
    for (int i = 0; i < 2 * nb; ++i) {
      const std::complex<double> s = values(i);
      if (s.imag() < 0 || (s.imag() == 0 && s.real() > 0)) continue;  // one of each pair
      roots.push_back({std::abs(s), V.col(i)});
    }
    std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) { return a.omega < b.omega; });
    for (int i = 0; i < int(roots.size()) && i < o.count; ++i) {
      Eigen::VectorXcd xc = Phi * roots[i].z;
      Eigen::Index k;
      xc.cwiseAbs().maxCoeff(&k);
      xc *= std::polar(1.0, -std::arg(xc(k)));  // rotate so that the largest dof is real
      modes.push_back(make_mode(model, sp.M, xc.real(), roots[i].omega));
    }
  }
  std::map<char, int> count;
  for (Mode& m : modes) m.label = std::to_string(++count[m.label[0]]) + m.label;
  return modes;
}

ModesResult solve_modes(const beam::BladeModel& model, const ModesOptions& o) {
  ModesResult r;
  r.equilibrium = solve_static(model, {});
  const beam::Tangents t = model.tangents(r.equilibrium.q);
  r.modes = modes_from_tangents(model, t, o);
  return r;
}

}  // namespace rota::structure
