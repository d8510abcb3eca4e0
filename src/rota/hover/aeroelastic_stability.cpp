#include "rota/hover/aeroelastic_stability.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Spectra/GenEigsRealShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/numerics/blas_threads.hpp"
#include "rota/numerics/dense_eigen.hpp"
#include "rota/numerics/lapack.hpp"
#include "rota/structure/mode_labels.hpp"

namespace rota::hover {
namespace {

// The dynamic dofs d and the quasi-static ones s (axial under substitution, and massless dofs,
// whose equations carry no inertia or damping), with x_s = S x_d from the s rows of K x = 0.
struct Condensation {
  std::vector<int> d, s;
  Eigen::MatrixXd T;  // n x |d|: x = T x_d
  bool identity() const { return s.empty(); }
};

Condensation condensation(const beam::BladeModel& model, const beam::Tangents& t, bool substitute_axial) {
  const int n = int(t.K.rows());
  const double mmax = t.M.diagonal().cwiseAbs().maxCoeff();
  Condensation c;
  for (int i = 0; i < n; ++i) {
    const bool axial = substitute_axial && model.dof_fields()[i] == beam::DofField::axial;
    const bool massless = t.M.row(i).cwiseAbs().maxCoeff() <= 1e-14 * mmax && t.C.row(i).cwiseAbs().maxCoeff() == 0.0 &&
                          t.C.col(i).cwiseAbs().maxCoeff() == 0.0;
    (axial || massless ? c.s : c.d).push_back(i);
  }
  c.T = Eigen::MatrixXd::Zero(n, c.d.size());
  for (std::size_t j = 0; j < c.d.size(); ++j) c.T(c.d[j], j) = 1.0;
  if (c.s.empty()) return c;
  Eigen::MatrixXd Kss(c.s.size(), c.s.size()), Ksd(c.s.size(), c.d.size());
  for (std::size_t a = 0; a < c.s.size(); ++a) {
    for (std::size_t b = 0; b < c.s.size(); ++b) Kss(a, b) = t.K(c.s[a], c.s[b]);
    for (std::size_t b = 0; b < c.d.size(); ++b) Ksd(a, b) = t.K(c.s[a], c.d[b]);
  }
  const Eigen::MatrixXd S = -Kss.partialPivLu().solve(Ksd);
  for (std::size_t a = 0; a < c.s.size(); ++a) c.T.row(c.s[a]) = S.row(a);
  return c;
}

Eigen::MatrixXd rows(const Eigen::MatrixXd& A, const std::vector<int>& r) {
  Eigen::MatrixXd out(r.size(), A.cols());
  for (std::size_t i = 0; i < r.size(); ++i) out.row(i) = A.row(r[i]);
  return out;
}

struct Basis {
  Eigen::MatrixXd left, right;  // reduced X = left X right
  Eigen::VectorXd omega;        // modal: structural frequency of each basis vector (rad/s)
};

// The structural rotating modes (no airloads) on the condensed system, lowest first.
Basis modal_basis(const beam::BladeModel& model, const beam::Tangents& ts, const Condensation& c,
                  const StabilityOptions& o) {
  Basis b;
  Eigen::MatrixXd Phi;
  // the structural modes: the basis and, when asked, enough further ones to find axial modes
  std::vector<structure::Mode> modes;
  if (c.identity() || o.axial_modes > 0) {
    structure::ModesOptions mo;
    mo.gyroscopic = false;
    // with axial modes asked, every structural mode (the dense solve): the first axial mode of a
    // blade can lie far above its bending and torsion modes (the 42nd mode of the composite
    // blade of bench/bench_hover.cpp); a search among the lowest 30 used to miss it
    mo.count = o.axial_modes > 0 ? int(ts.K.rows()) : o.modes;
    modes = structure::modes_from_tangents(model, ts, mo);
  }
  if (c.identity()) {
    const std::size_t k = std::min<std::size_t>(modes.size(), std::size_t(o.modes));
    Phi.resize(ts.K.rows(), k);
    b.omega.resize(k);
    for (std::size_t i = 0; i < k; ++i) {
      Phi.col(i) = modes[i].shape;
      b.omega(i) = 2.0 * M_PI * modes[i].frequency_hz;
    }
  } else {
    const Eigen::MatrixXd Kg = c.T.transpose() * ts.K * c.T, Mg = c.T.transpose() * ts.M * c.T;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Kg + Kg.transpose()), 0.5 * (Mg + Mg.transpose()));
    if (es.info() != Eigen::Success)
      throw ConvergenceError("stability: the structural modes of the condensed blade could not be computed");
    const int k = std::min<int>(o.modes, int(Kg.rows()));
    Phi = c.T * es.eigenvectors().leftCols(k);
    b.omega = es.eigenvalues().head(k).cwiseMax(0.0).cwiseSqrt();
  }
  if (o.axial_modes > 0) {  // "axial mode used": the lowest axial modes of the full structure
    const std::vector<structure::Mode>& all = modes;
    // axial modes that are not already among the basis modes (with the axial dofs kept, the
    // lowest o.modes modes are in it)
    const std::size_t first = c.identity() ? std::size_t(o.modes) : 0;
    int added = 0;
    for (std::size_t i = first; i < all.size(); ++i) {
      const structure::Mode& m = all[i];
      if (added == o.axial_modes) break;
      if (m.label.back() != 'A') continue;
      Phi.conservativeResize(Eigen::NoChange, Phi.cols() + 1);
      Phi.col(Phi.cols() - 1) = m.shape;
      b.omega.conservativeResize(b.omega.size() + 1);
      b.omega(b.omega.size() - 1) = 2.0 * M_PI * m.frequency_hz;
      ++added;
    }
    if (added < o.axial_modes)
      throw InputError({}, fmt::format("stability: {} axial mode(s) asked for the modal basis, but the blade has {}",
                                   o.axial_modes, added));
    b.left = Phi.transpose();  // a dynamic axial mode: the full equations, projected
    b.right = Phi;
    return b;
  }
  b.right = Phi;
  // substitution into the dynamic dofs' equations: rows d, then the modes' d part
  Eigen::MatrixXd Pd = Eigen::MatrixXd::Zero(c.d.size(), ts.K.rows());
  for (std::size_t j = 0; j < c.d.size(); ++j) Pd(j, c.d[j]) = 1.0;
  b.left = rows(Phi, c.d).transpose() * Pd;
  return b;
}

// The kinetic-energy participation of mode_labels.hpp, x_f^H M x_f of each field f, from the
// nonzeros of M that couple two dofs of the same field (the others never enter it).
class FieldMass {
 public:
  FieldMass(const beam::BladeModel& model, const Eigen::MatrixXd& M) {
    const auto& fields = model.dof_fields();
    for (int j = 0; j < int(M.cols()); ++j) {
      const int f = slot(fields[j]);
      if (f < 0) continue;
      for (int i = 0; i < int(M.rows()); ++i)
        if (M(i, j) != 0.0 && fields[i] == fields[j]) entries_[f].push_back({i, j, M(i, j)});
    }
  }
  structure::Participation participation(const Eigen::VectorXcd& x) const {
    double e[4];
    for (int f = 0; f < 4; ++f) {
      std::complex<double> sum = 0.0;
      for (const Entry& m : entries_[f]) sum += std::conj(x(m.i)) * (m.v * x(m.j));
      e[f] = std::abs(sum);
    }
    return structure::normalized({e[0], e[1], e[2], e[3]});
  }

 private:
  struct Entry {
    int i, j;
    double v;
  };
  static int slot(beam::DofField f) {
    return f == beam::DofField::flap      ? 0
           : f == beam::DofField::lag     ? 1
           : f == beam::DofField::torsion ? 2
           : f == beam::DofField::axial   ? 3
                                          : -1;
  }
  std::vector<Entry> entries_[4];
};

// The eigenvalues kept (one of each complex pair, Im s >= 0) with the blade-dof half of their
// first-order eigenvectors, columns in the order of `values`.
struct Spectrum {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;
};

// Every eigenvalue of M s^2 + C s + K (scaled: s per rev) by dgeev on the shift-inverted
// first-order matrix B = (A - sigma I)^-1, A = [[0, I], [-M^-1 K, -M^-1 C]], s = sigma + 1 / theta.
// Why inverted: dgeev's error is eps |B| absolute, so the low modes (large theta) come out to
// eps relative and the highest to eps |s| / |s_min|, where on A itself the low modes carry
// eps |A| ~ eps |s_max|^2 absolute: a near-rigid blade (stiffness 1e8 m Omega^2 R^4, lag at 4e4
// per rev) had its flap frequency off by 4 % in the direct form, 1.4e-4 in this one (the rest is
// the linearization's own round-off). sigma = 0
// when K is regular, else a small positive shift (a hinged blade's zero eigenvalue). B is formed
// through the n x n pencil P(sigma) = K + sigma C + sigma^2 M: rows 1..n are -P^-1 [C + sigma M, M],
// rows n+1..2n are [I, 0] + sigma (rows 1..n); its eigenvectors are A's.
Spectrum dense_spectrum(const Eigen::MatrixXd& K, const Eigen::MatrixXd& C, const Eigen::MatrixXd& M) {
  const int nb = int(K.rows());
  Spectrum out;
  if (nb == 0) return out;
  {
    // M singular: the first-order system has infinite eigenvalues (B: theta = 0), which no
    // structural model should have; refused as before the inversion
    Eigen::PartialPivLU<Eigen::MatrixXd> mlu(M);
    const Eigen::VectorXd d = mlu.matrixLU().diagonal().cwiseAbs();
    if (!d.allFinite() || !(d.minCoeff() > 1e3 * std::numeric_limits<double>::epsilon() * d.maxCoeff()))
      throw ConvergenceError("stability: the mass matrix of the linearized blade is singular");
  }
  for (const double sigma : {0.0, 0.1, 0.25}) {
    Eigen::MatrixXd P = K + sigma * C + sigma * sigma * M;
    Eigen::MatrixXd top(nb, 2 * nb);
    top.leftCols(nb) = C + sigma * M;
    top.rightCols(nb) = M;
    std::vector<int> pivots(nb);
    const int nrhs = 2 * nb;
    int info = 0;
    numerics::single_threaded_blas();
    // LAPACK's dgesv (partial pivoting, as Eigen's LU; OpenBLAS's kernels are several times
    // faster at this size)
    dgesv_(&nb, &nrhs, P.data(), &nb, pivots.data(), top.data(), &nb, &info);
    if (info != 0) continue;
    const Eigen::VectorXd d = P.diagonal().cwiseAbs();  // U's pivots: sigma (numerically) an eigenvalue?
    if (!(d.minCoeff() > 1e3 * std::numeric_limits<double>::epsilon() * d.maxCoeff())) continue;
    Eigen::MatrixXd B(2 * nb, 2 * nb);
    B.topRows(nb) = -top;
    B.bottomRows(nb) = sigma * B.topRows(nb);
    B.bottomLeftCorner(nb, nb).diagonal().array() += 1.0;
    if (!B.allFinite()) continue;
    numerics::NonsymmetricEigen es;
    try {
      es = numerics::nonsymmetric_eigen(B, true, nb);  // the displacement half of each vector
    } catch (const std::runtime_error& e) {
      throw ConvergenceError(std::string("stability: the eigenvalue solver did not converge: ") + e.what());
    }
    std::vector<int> kept;
    std::vector<std::complex<double>> s(2 * nb);
    for (int i = 0; i < 2 * nb; ++i) {
      s[i] = sigma + 1.0 / es.values(i);
      // Im s >= 0 is Im theta <= 0; a real theta's rounded imaginary part is exactly 0
      if (es.values(i).imag() <= 0.0) kept.push_back(i);
    }
    out.values.resize(kept.size());
    out.vectors.resize(nb, kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) {
      out.values(k) = {s[kept[k]].real(), std::abs(s[kept[k]].imag())};
      out.vectors.col(k) = es.vectors.col(kept[k]);
    }
    return out;
  }
  throw ConvergenceError("stability: the linearized blade has an eigenvalue at each of the shifts 0, 0.1 and 0.25 per rev");
}

// (A - sigma I)^-1 of the first-order matrix A = [[0, I], [-M^-1 K, -M^-1 C]] through the n x n
// pencil P(sigma) = K + sigma C + sigma^2 M: y1 = -P^-1 ((C + sigma M) x1 + M x2), y2 = x1 + sigma y1.
// Neither A nor M^-1 is formed; one LU of P, then two triangular solves and a product per step.
class PencilShiftSolve {
 public:
  using Scalar = double;
  PencilShiftSolve(const Eigen::MatrixXd& K, const Eigen::MatrixXd& C, const Eigen::MatrixXd& M, double sigma)
      : n_(K.rows()), sigma_(sigma), CM_(n_, 2 * n_), t_(n_) {
    CM_.leftCols(n_) = C + sigma * M;
    CM_.rightCols(n_) = M;
    lu_.compute(K + sigma * C + sigma * sigma * M);
  }
  // False when a pivot vanishes against the largest (relative to round-off): sigma is an eigenvalue
  // (K singular at sigma = 0: a hinged blade without offset has a zero lag eigenvalue), and the
  // solve would amplify the round-off in every other direction.
  bool regular() const {
    const Eigen::VectorXd d = lu_.matrixLU().diagonal().cwiseAbs();
    return d.allFinite() && d.minCoeff() > 1e3 * std::numeric_limits<double>::epsilon() * d.maxCoeff();
  }
  Eigen::Index rows() const { return 2 * n_; }
  Eigen::Index cols() const { return 2 * n_; }
  void set_shift(double) {}  // factored for sigma at construction
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Map<const Eigen::VectorXd> x(x_in, 2 * n_), x1(x_in, n_);
    Eigen::Map<Eigen::VectorXd> y1(y_out, n_), y2(y_out + n_, n_);
    t_.noalias() = CM_ * x;
    y1 = lu_.solve(t_);
    y1 = -y1;
    y2 = x1 + sigma_ * y1;
  }

 private:
  Eigen::Index n_;
  double sigma_;
  Eigen::MatrixXd CM_;  // [C + sigma M, M]
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  mutable Eigen::VectorXd t_;
};

// The modes the Arnoldi solve returns by default: the modal default's (`modes` itself belongs to
// the modal method).
constexpr int kDefaultModes = StabilityOptions{}.modes;

// The eigenvalues the Arnoldi solve returns: at least the lowest `eigenvalues` and every one up to
// max_frequency; by default every one up to 1.25 |s| of the highest of the lowest kDefaultModes
// modes (a complex pair is a mode, two real eigenvalues an overdamped one). `kept`: the
// eigenvalues found (Im s >= 0), ascending |s|, all of them below |s| = complete. Returns the |s|
// up to which eigenvalues are returned, or a negative value when the ones found do not reach it.
double returned_limit(const StabilityOptions& o, const std::vector<std::complex<double>>& kept, double complete) {
  double limit = -1.0;
  if (o.eigenvalues <= 0 && o.max_frequency <= 0) {
    int halves = 0;
    for (const auto& s : kept)
      if ((halves += s.imag() > 0.0 ? 2 : 1) >= 2 * kDefaultModes) {
        limit = 1.25 * std::abs(s);
        break;
      }
  } else {
    if (int(kept.size()) < o.eigenvalues) return -1.0;
    limit = std::max(o.eigenvalues > 0 ? std::abs(kept[o.eigenvalues - 1]) : 0.0, o.max_frequency);
  }
  return limit >= 0.0 && limit < complete ? limit : -1.0;
}

// How far each returned pair may be from satisfying (s^2 M + s C + K) x = 0: relative to the sizes
// of the three terms, plus the round-off of the products themselves, eps |K| |x| etc. (what
// remains of K x for a null vector of K). A check of the factored solves, independent of the
// iteration's own test: a shift at an eigenvalue spoils them to O(1). The converged pairs come
// within 1e-11 (the lowest) to 1e-7 (at 200 per rev, where the iteration's tolerance, relative to
// 1 / |s - sigma|, is loosest) of the terms, their eigenvalues within 1e-10 of the dense ones.
constexpr double kPencilResidual = 1e-6;
constexpr double kRoundoff = 1e3 * std::numeric_limits<double>::epsilon();

// The eigenvalues of the scaled pencil returned by StabilityOptions, and all of them, by
// shift-invert Arnoldi about a real shift: the Ritz values converge from the one nearest sigma
// outward, so those inside the disk |s - sigma| < r of the farthest converged one are all found
// (the farthest ring itself may be split: a complex pair cut by nev), and the disk |s| < r - |sigma|
// is complete. sigma = 0 when K is regular there (the disk is then centred on the origin of the
// |s| ordering); else a small positive shift, clear of the zero eigenvalue and of the damped
// (left half-plane) ones. `failure` set: no result; the caller solves densely.
Spectrum arnoldi_spectrum(const Eigen::MatrixXd& K, const Eigen::MatrixXd& C, const Eigen::MatrixXd& M,
                          const StabilityOptions& o, StabilityResult& out, std::string& failure) {
  const int n = 2 * int(K.rows());
  const bool by_default = o.eigenvalues <= 0 && o.max_frequency <= 0;
  if (n < 8) {
    failure = "the system is too small for Arnoldi";
    return {};
  }
  const Eigen::MatrixXd Ka = K.cwiseAbs(), Ca = C.cwiseAbs(), Ma = M.cwiseAbs();
  const int wanted = by_default ? kDefaultModes : std::max(o.eigenvalues, 10);
  for (const double sigma : {0.0, 0.1, 0.25}) {
    PencilShiftSolve op(K, C, M, sigma);
    if (!op.regular()) {
      failure = fmt::format("the pencil is singular at the shift {:g}", sigma);
      continue;
    }
    bool next_shift = false;
    // nev counts both members of each pair: twice the eigenvalues wanted and a margin (the
    // default's 1.25 |s| reaches one or two pairs further); a larger one costs more Arnoldi
    // steps and Schur decompositions of the Hessenberg matrix than it saves restarts
    for (int nev = std::min(n - 2, 2 * wanted + 4);; nev = std::min(n - 2, 2 * nev)) {
      const int ncv = std::min(n, std::max(2 * nev + 1, 20));
      Spectra::GenEigsRealShiftSolver<PencilShiftSolve> eigs(op, nev, ncv, sigma);
      Eigen::VectorXcd lam;
      Eigen::MatrixXcd Z;
      try {
        // Spectra's test is |residual| < tol |theta|, theta = 1 / (s - sigma), and the residual's
        // floor is eps max |theta|: wanted eigenvalues spread over more than 1 / (tol / eps) in
        // |s| (a stiff blade: flap at 0.9, lag at 1200 per rev) cannot pass 1e-12, so it is tried
        // at 1e-10 too; the low modes converge far past it, and every pair is checked against the
        // pencil below. A wider spread (a near-rigid blade) goes to the dense solve.
        bool converged = false;
        for (const double tol : {1e-12, 1e-10}) {
          eigs.init();
          eigs.compute(Spectra::SortRule::LargestMagn, o.arnoldi_restarts, tol);
          if ((converged = eigs.info() == Spectra::CompInfo::Successful)) break;
        }
        if (!converged) {
          failure = fmt::format("Arnoldi did not converge in {} restarts", o.arnoldi_restarts);
          return {};
        }
        lam = eigs.eigenvalues();
        Z = eigs.eigenvectors();
      } catch (const std::exception& e) {
        failure = fmt::format("Spectra failed: {}", e.what());
        return {};
      }
      double nearest = std::numeric_limits<double>::infinity(), farthest = 0.0;
      for (const auto& l : lam) {
        nearest = std::min(nearest, std::abs(l - sigma));
        farthest = std::max(farthest, std::abs(l - sigma));
      }
      // an eigenvalue (numerically) at the shift: the solves lose the others' accuracy
      if (nearest < 1e-6) {
        failure = fmt::format("an eigenvalue lies at the shift {:g}", sigma);
        next_shift = true;
        break;
      }
      // the farthest ring less a margin for the Ritz values' own error
      const double complete = farthest * (1.0 - 1e-6) - std::abs(sigma);
      std::vector<int> inside;
      for (int i = 0; i < int(lam.size()); ++i)
        if (lam(i).imag() >= 0.0 && std::abs(lam(i)) < complete) inside.push_back(i);
      std::sort(inside.begin(), inside.end(), [&](int a, int b) { return std::abs(lam(a)) < std::abs(lam(b)); });
      std::vector<std::complex<double>> kept;
      for (int i : inside) kept.push_back(lam(i));
      const double limit = returned_limit(o, kept, complete);
      if (limit < 0.0) {
        if (nev == n - 2) {
          failure = "more eigenvalues asked than Arnoldi can give";
          return {};
        }
        continue;  // a larger disk
      }
      Spectrum s;
      std::vector<int> keep;
      for (int i : inside)
        if (std::abs(lam(i)) <= limit) keep.push_back(i);
      s.values.resize(keep.size());
      s.vectors.resize(K.rows(), keep.size());
      for (std::size_t j = 0; j < keep.size(); ++j) {
        const std::complex<double> l = lam(keep[j]);
        const Eigen::VectorXcd x = Z.col(keep[j]).head(K.rows());
        // the pencil's own residual: a check of the solves independent of the iteration's
        const Eigen::VectorXcd kx = K * x, cx = C * x, mx = M * x;
        const double r = (kx + l * cx + l * l * mx).norm();
        const double scale = kx.norm() + std::abs(l) * cx.norm() + std::norm(l) * mx.norm();
        const Eigen::VectorXd ax = x.cwiseAbs();
        const double floor = (Ka * ax).norm() + std::abs(l) * (Ca * ax).norm() + std::norm(l) * (Ma * ax).norm();
        if (!(r <= kPencilResidual * scale + kRoundoff * floor)) {
          failure = fmt::format("an eigenpair at the shift {:g} does not satisfy the pencil (residual {:.1e})", sigma,
                                scale > 0 ? r / scale : r);
          next_shift = true;
          break;
        }
        s.values(j) = l;
        s.vectors.col(j) = x;
      }
      if (next_shift) break;
      out.complete_below = complete;
      out.shift = sigma;
      failure.clear();
      return s;
    }
  }
  return {};
}

}  // namespace

bool StabilityResult::stable() const {
  return std::all_of(eigenvalues.begin(), eigenvalues.end(),
                     [](const Eigenvalue& e) { return !e.unstable(); });
}

StabilityResult aeroelastic_stability(const beam::BladeModel& model, const Eigen::VectorXd& q,
                                      const StabilityOptions& o) {
  const double Om = model.omega();
  if (Om <= 0.0) throw ConvergenceError("stability: the rotor does not turn (rpm = 0); eigenvalues per rev are undefined");
  const beam::Tangents t = model.tangents(q, true);
  const Condensation c = condensation(model, t, o.axial == AxialTreatment::substitution);
  const int n = int(t.K.rows());

  StabilityResult out;
  Basis b;
  Eigen::MatrixXd Kr, Mr, Cr;
  if (o.method == StabilityMethod::full) {
    // Pd X T with the selection Pd and T = identity on d, S on s: X(d, d) + X(d, s) S
    out.method = "full";
    if (c.identity()) {
      Kr = t.K, Mr = t.M, Cr = t.C;
    } else {
      const Eigen::MatrixXd S = rows(c.T, c.s);
      auto reduced = [&](const Eigen::MatrixXd& X) {
        Eigen::MatrixXd Xdd(c.d.size(), c.d.size()), Xds(c.d.size(), c.s.size());
        for (std::size_t a = 0; a < c.d.size(); ++a) {
          for (std::size_t k = 0; k < c.d.size(); ++k) Xdd(a, k) = X(c.d[a], c.d[k]);
          for (std::size_t k = 0; k < c.s.size(); ++k) Xds(a, k) = X(c.d[a], c.s[k]);
        }
        Xdd.noalias() += Xds * S;
        return Xdd;
      };
      Kr = reduced(t.K), Mr = reduced(t.M), Cr = reduced(t.C);
    }
  } else {
    b = modal_basis(model, model.tangents(q, false), c, o);
    out.method = "modal";
    Kr = b.left * t.K * b.right, Mr = b.left * t.M * b.right, Cr = b.left * t.C * b.right;
  }
  if (o.method == StabilityMethod::modal && o.structural_damping > 0)
    for (int i = 0; i < Cr.rows(); ++i) Cr(i, i) += 2.0 * o.structural_damping * b.omega(i) * Mr(i, i);
  const int nb = int(Kr.rows());
  out.basis = nb;

  // first-order form in time scaled by Omega: eigenvalues come out per rev
  const Eigen::MatrixXd Ks = Kr / (Om * Om), Cs = Cr / Om;
  Spectrum sp;
  const bool arnoldi = o.method == StabilityMethod::full &&
                       (o.solver == EigenSolver::arnoldi || (o.solver == EigenSolver::automatic && nb > kArnoldiDofs));
  if (arnoldi) {
    sp = arnoldi_spectrum(Ks, Cs, Mr, o, out, out.fallback);
    out.solver = "arnoldi";
  }
  if (!arnoldi || !out.fallback.empty()) {
    sp = dense_spectrum(Ks, Cs, Mr);
    out.solver = "dense";
    out.complete_below = std::numeric_limits<double>::infinity();
    out.shift = 0.0;
  }

  // the blade dofs of the kept eigenvectors, all at once
  const Eigen::Index nk = sp.values.size();
  Eigen::MatrixXd Vr = sp.vectors.real(), Vi = sp.vectors.imag();
  Eigen::MatrixXd Xr, Xi;
  if (o.method == StabilityMethod::full) {
    if (c.identity()) {
      Xr = std::move(Vr), Xi = std::move(Vi);
    } else {
      Xr.resize(n, nk), Xi.resize(n, nk);
      const Eigen::MatrixXd S = rows(c.T, c.s);
      const Eigen::MatrixXd Sr = S * Vr, Si = S * Vi;
      for (std::size_t a = 0; a < c.d.size(); ++a) Xr.row(c.d[a]) = Vr.row(a), Xi.row(c.d[a]) = Vi.row(a);
      for (std::size_t a = 0; a < c.s.size(); ++a) Xr.row(c.s[a]) = Sr.row(a), Xi.row(c.s[a]) = Si.row(a);
    }
  } else {
    Xr = b.right * Vr, Xi = b.right * Vi;
  }
  const FieldMass fm(model, t.M);
  for (Eigen::Index k = 0; k < nk; ++k) {
    const std::complex<double> s = sp.values(k);
    Eigenvalue e;
    e.s = s;
    e.frequency_hz = s.imag() * Om / (2.0 * M_PI);
    e.damping_ratio = std::abs(s) > 0 ? -s.real() / std::abs(s) : 0.0;
    Eigen::VectorXcd x(n);
    for (int i = 0; i < n; ++i) x(i) = {Xr(i, k), Xi(i, k)};
    Eigen::Index big;
    x.cwiseAbs().maxCoeff(&big);
    if (std::abs(x(big)) > 0) x /= x(big);  // largest dof real and 1
    e.participation = fm.participation(x);
    e.shape = std::move(x);
    out.eigenvalues.push_back(std::move(e));
  }
  std::sort(out.eigenvalues.begin(), out.eigenvalues.end(),
            [](const Eigenvalue& a, const Eigenvalue& b) { return std::abs(a.s) < std::abs(b.s); });
  std::vector<char> letters;
  for (const Eigenvalue& e : out.eigenvalues) letters.push_back(structure::dominant_field(e.participation));
  const std::vector<std::string> labels = structure::numbered_labels(letters);
  for (std::size_t i = 0; i < labels.size(); ++i) out.eigenvalues[i].label = labels[i];
  return out;
}

}  // namespace rota::hover
