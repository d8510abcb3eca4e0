#include "rota/analysis/aeroelastic_stability.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rota/analysis/mode_labels.hpp"
#include "rota/core/blas_threads.hpp"
#include "rota/core/dense_eigen.hpp"
#include "rota/core/error.hpp"
#include "rota/core/lapack.hpp"

namespace rota::analysis {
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
  std::vector<Mode> modes;
  if (c.identity() || o.axial_modes > 0) {
    ModesOptions mo;
    mo.gyroscopic = false;
    // with axial modes asked, every structural mode (the dense solve): the first axial mode of a
    // blade can lie far above its bending and torsion modes (the 42nd mode of the composite
    // blade of bench/bench_hover.cpp); a search among the lowest 30 used to miss it
    mo.count = o.axial_modes > 0 ? int(ts.K.rows()) : o.modes;
    modes = modes_from_tangents(model, ts, mo);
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
    const std::vector<Mode>& all = modes;
    // axial modes that are not already among the basis modes (with the axial dofs kept, the
    // lowest o.modes modes are in it)
    const std::size_t first = c.identity() ? std::size_t(o.modes) : 0;
    int added = 0;
    for (std::size_t i = first; i < all.size(); ++i) {
      const Mode& m = all[i];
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
  Participation participation(const Eigen::VectorXcd& x) const {
    double e[4];
    for (int f = 0; f < 4; ++f) {
      std::complex<double> sum = 0.0;
      for (const Entry& m : entries_[f]) sum += std::conj(x(m.i)) * (m.v * x(m.j));
      e[f] = std::abs(sum);
    }
    return normalized({e[0], e[1], e[2], e[3]});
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
  // M^-1 [K C] by LAPACK's dgesv (partial pivoting, as Eigen's LU; OpenBLAS's kernels are several
  // times faster at this size)
  Eigen::MatrixXd KC(nb, 2 * nb);
  KC.leftCols(nb) = Kr / (Om * Om);
  KC.rightCols(nb) = Cr / Om;
  if (nb > 0) {
    Eigen::MatrixXd lu = Mr;
    std::vector<int> pivots(nb);
    const int nrhs = 2 * nb;
    int info = 0;
    single_threaded_blas();
    dgesv_(&nb, &nrhs, lu.data(), &nb, pivots.data(), KC.data(), &nb, &info);
    if (info != 0) throw ConvergenceError("stability: the mass matrix of the linearized blade is singular");
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * nb, 2 * nb);
  A.topRightCorner(nb, nb).setIdentity();
  A.bottomRows(nb) = -KC;
  if (!A.allFinite()) throw ConvergenceError("stability: the mass matrix of the linearized blade is singular");
  NonsymmetricEigen es;
  try {
    es = nonsymmetric_eigen(A, true, nb);  // the displacement half of each vector
  } catch (const std::runtime_error& e) {
    throw ConvergenceError(std::string("stability: the eigenvalue solver did not converge: ") + e.what());
  }

  // the blade dofs of the kept eigenvectors (one of each pair: Im s >= 0), all at once
  std::vector<int> kept;
  for (int i = 0; i < 2 * nb; ++i)
    if (es.values(i).imag() >= 0.0) kept.push_back(i);
  Eigen::MatrixXd Vr(nb, kept.size()), Vi(nb, kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    Vr.col(k) = es.vectors.col(kept[k]).real();
    Vi.col(k) = es.vectors.col(kept[k]).imag();
  }
  Eigen::MatrixXd Xr, Xi;
  if (o.method == StabilityMethod::full) {
    if (c.identity()) {
      Xr = std::move(Vr), Xi = std::move(Vi);
    } else {
      Xr.resize(n, kept.size()), Xi.resize(n, kept.size());
      const Eigen::MatrixXd S = rows(c.T, c.s);
      const Eigen::MatrixXd Sr = S * Vr, Si = S * Vi;
      for (std::size_t a = 0; a < c.d.size(); ++a) Xr.row(c.d[a]) = Vr.row(a), Xi.row(c.d[a]) = Vi.row(a);
      for (std::size_t a = 0; a < c.s.size(); ++a) Xr.row(c.s[a]) = Sr.row(a), Xi.row(c.s[a]) = Si.row(a);
    }
  } else {
    Xr = b.right * Vr, Xi = b.right * Vi;
  }
  const FieldMass fm(model, t.M);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const std::complex<double> s = es.values(kept[k]);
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
  for (const Eigenvalue& e : out.eigenvalues) letters.push_back(dominant_field(e.participation));
  const std::vector<std::string> labels = numbered_labels(letters);
  for (std::size_t i = 0; i < labels.size(); ++i) out.eigenvalues[i].label = labels[i];
  return out;
}

}  // namespace rota::analysis
