#include "rota/flight/time_marching.hpp"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "rota/core/error.hpp"
#include "rota/flight/floquet.hpp"
#include "rota/flight/harmonic_balance.hpp"
#include "rota/numerics/convergence.hpp"
#include "rota/numerics/trigonometric_interpolant.hpp"

namespace rota::flight {
namespace {

double inf_norm(const Eigen::VectorXd& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

// The round-off floor of an acceleration correction d = M^-1 f: f's floor (the modal equations'
// cancelling terms) through |M^-1|_inf.
double correction_floor(double f_terms, const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  return numerics::roundoff_floor(f_terms) * lu.inverse().cwiseAbs().rowwise().sum().maxCoeff();
}

// One acceleration correction's decision: relative to the state's scale, against the tolerance,
// or at the floor of the correction once it stalls.
numerics::ResidualPart correction_part(double step, double floor, double scale, double tolerance) {
  const double s = std::max(scale, 1e-300);
  return {step / s, floor / s, tolerance};
}

// y'' from f(y, y', y'') = 0 at one azimuth, by the fixed point y'' <- y'' - M_r^-1 f.
class AccelerationSolver {
 public:
  AccelerationSolver(ModalBlade& blade, const Controls& u, double mu, const TimeMarchingOptions& o)
      : blade_(blade), u_(u), mu_(mu), o_(o), f_terms_(modal_reference_terms(blade)) {}

  // The modal mass at this state: the iteration matrix until the next refresh.
  void refresh_mass(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, const Eigen::VectorXd& ypp) {
    const ModalEvaluation ev = blade_.evaluate(u_, mu_, psi, y, yp, ypp, true);
    ++evaluations, ++mass_updates;
    mass_.compute(ev.M);
    floor_ = correction_floor(f_terms_, mass_);
  }

  // ypp: the starting guess in, the acceleration out. Returns the evaluation at the last iterate
  // before its (converged, below the tolerance) correction: its root loads are those of the
  // state to that tolerance.
  ModalEvaluation solve(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& ypp) {
    bool refreshed = false;
    double previous = INFINITY;
    numerics::ConvergenceTest test;
    for (int it = 0; it < o_.max_acceleration_iterations; ++it) {
      ModalEvaluation ev = blade_.evaluate(u_, mu_, psi, y, yp, ypp, false);
      ++evaluations;
      const Eigen::VectorXd d = mass_.solve(ev.f);
      if (!d.allFinite())
        throw ConvergenceError("time marching: the modal equations are not finite at psi = " + std::to_string(psi) +
                               " rad (the response diverged)");
      ypp -= d;
      const double step = inf_norm(d), scale = inf_norm(ypp) + inf_norm(yp) + inf_norm(y);
      // stalled: M_r is too far from this azimuth's mass (refresh it), or, once refreshed (the
      // next correction exact but for round-off), at the round-off floor of f when it is within it
      const bool stalled = it > 0 && step > 0.25 * previous;
      if (test.check(correction_part(step, floor_, scale, o_.acceleration_tolerance), it, stalled && refreshed))
        return ev;
      if (stalled && !refreshed) {
        refresh_mass(psi, y, yp, ypp);
        refreshed = true;
      }
      previous = step;
    }
    throw ConvergenceError("time marching: the acceleration iteration did not converge at psi = " +
                           std::to_string(psi) + " rad (correction / state: " + test.summary() +
                           "); try more steps per revolution or more acceleration iterations");
  }

  int evaluations = 0, mass_updates = 0;

 private:
  ModalBlade& blade_;
  const Controls& u_;
  double mu_;
  const TimeMarchingOptions& o_;
  double f_terms_ = 0.0, floor_ = 0.0;  // the modal equations' terms; the correction's floor
  Eigen::PartialPivLU<Eigen::MatrixXd> mass_;
};

// The first-order system matrix at psi = 0 (for the step rule: its fastest mode).
Eigen::MatrixXd first_order(ModalBlade& blade, const Controls& u, double mu, const Eigen::VectorXd& y,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  const ModalEvaluation ev = blade.evaluate(u, mu, 0.0, y, v, a, true);
  const int m = blade.modes();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(ev.M);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  A.topRightCorner(m, m).setIdentity();
  A.bottomLeftCorner(m, m) = -lu.solve(ev.K);
  A.bottomRightCorner(m, m) = -lu.solve(ev.C);
  if (!A.allFinite()) throw ConvergenceError("time marching: the modal equations are not finite at the start");
  return A;
}

// The blade linearized along a revolution, [M C K](psi) (all coordinates, the axial ones too): at
// S azimuths of the series fitted to the revolution, trigonometrically interpolated between them.
class Linearization {
 public:
  Linearization(ModalBlade& blade, const Controls& u, double mu, const FourierSeries& y, int S)
      : n_(blade.modes()), mck_(samples(blade, u, mu, y, S)) {}
  // M, C, K at psi, side by side
  Eigen::MatrixXd operator()(double psi) const { return mck_(psi); }
  int size() const { return n_; }
  int evaluations = 0;

 private:
  static std::vector<Eigen::MatrixXd> samples(ModalBlade& blade, const Controls& u, double mu,
                                              const FourierSeries& y, int S) {
    const int n = blade.modes();
    std::vector<Eigen::MatrixXd> out(S, Eigen::MatrixXd(n, 3 * n));
    for (int s = 0; s < S; ++s) {
      const double psi = 2.0 * M_PI * s / S;
      const ModalEvaluation ev = blade.evaluate(u, mu, psi, y.value(psi), y.rate(psi), y.acceleration(psi), true);
      out[s] << ev.M, ev.C, ev.K;
    }
    return out;
  }
  int n_;
  numerics::TrigonometricInterpolant mck_;
};

// The state at psi = 2 pi r (with its acceleration) and what a revolution records on the way.
struct Revolution {
  Eigen::VectorXd y, v, a;
  std::vector<Eigen::VectorXd> samples;  // y at psi_k = 2 pi k / N
  std::vector<Load6> root;        // at psi_i = 2 pi i / n
};

// One revolution of a scheme from a state: the periodicity map x(0) -> x(2 pi) that marching
// iterates and shooting solves.
class Scheme {
 public:
  virtual ~Scheme() = default;
  // consistent: solve y''(0) from the equations first (a start not reached by marching)
  virtual Revolution run(const Eigen::VectorXd& y, const Eigen::VectorXd& v, Eigen::VectorXd a, int rev,
                         bool consistent) = 0;
  // d x(2 pi) / d x(0), x = (y, y'): the same steps on the linearized equations (the Jacobian of
  // this discrete map, not of the exact flow: a lightly damped fast mode's phase error per
  // revolution is the scheme's own, and Newton must see it)
  virtual Eigen::MatrixXd jacobian(const Linearization& L) const = 0;
  int steps_per_rev = 0, evaluations = 0, mass_updates = 0;
};

// RK4 on the first-order form, y'' by the acceleration iteration at every stage.
class Rk4Scheme : public Scheme {
 public:
  Rk4Scheme(ModalBlade& blade, const Controls& u, double mu, const TimeMarchingOptions& o, int N)
      : acc_(blade, u, mu, o), n_(o.load_samples) {
    steps_per_rev = N;
  }
  Revolution run(const Eigen::VectorXd& y0, const Eigen::VectorXd& v0, Eigen::VectorXd a, int rev, bool) override {
    const int N = steps_per_rev;
    const double h = 2.0 * M_PI / N;
    Revolution out;
    out.samples.resize(N);
    out.root.resize(n_);
    Eigen::VectorXd y = y0, v = v0;
    acc_.refresh_mass(0.0, y, v, a);
    for (int k = 0; k < N; ++k) {
      const double psi = k * h;
      out.samples[k] = y;
      Eigen::VectorXd a1 = a;
      const ModalEvaluation ev = acc_.solve(psi, y, v, a1);
      if (k % (N / n_) == 0) out.root[k / (N / n_)] = ev.root;
      const Eigen::VectorXd y2 = y + 0.5 * h * v, v2 = v + 0.5 * h * a1;
      Eigen::VectorXd a2 = a1;
      acc_.solve(psi + 0.5 * h, y2, v2, a2);
      const Eigen::VectorXd y3 = y + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
      Eigen::VectorXd a3 = a2;
      acc_.solve(psi + 0.5 * h, y3, v3, a3);
      const Eigen::VectorXd y4 = y + h * v3, v4 = v + h * a3;
      Eigen::VectorXd a4 = a3;
      acc_.solve(psi + h, y4, v4, a4);
      y += (h / 6.0) * (v + 2.0 * v2 + 2.0 * v3 + v4);
      v += (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      a = a4;  // the guess for the next step's first stage (a at psi + h of a nearby state)
      if (!y.allFinite() || !v.allFinite())
        throw ConvergenceError("time marching: the response diverged in revolution " + std::to_string(rev));
    }
    evaluations = acc_.evaluations, mass_updates = acc_.mass_updates;
    out.y = std::move(y), out.v = std::move(v), out.a = std::move(a);
    return out;
  }

  Eigen::MatrixXd jacobian(const Linearization& L) const override {
    const int n = L.size(), N = steps_per_rev;
    const double h = 2.0 * M_PI / N;
    auto system = [&](double psi) {  // [[0, I], [-M^-1 K, -M^-1 C]]
      const Eigen::MatrixXd mck = L(psi);
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(mck.leftCols(n));
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
      A.topRightCorner(n, n).setIdentity();
      A.bottomLeftCorner(n, n) = -lu.solve(mck.rightCols(n));
      A.bottomRightCorner(n, n) = -lu.solve(mck.middleCols(n, n));
      return A;
    };
    Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(2 * n, 2 * n), A0 = system(0.0);
    for (int k = 0; k < N; ++k) {
      const Eigen::MatrixXd Am = system((k + 0.5) * h), A1 = system((k + 1) * h);
      const Eigen::MatrixXd k1 = A0 * Phi, k2 = Am * (Phi + 0.5 * h * k1), k3 = Am * (Phi + 0.5 * h * k2);
      const Eigen::MatrixXd k4 = A1 * (Phi + h * k3);
      Phi += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      A0 = A1;
    }
    return Phi;
  }

 private:
  AccelerationSolver acc_;
  int n_;
};

// The generalized-alpha method (Chung and Hulbert 1993; see TimeScheme::newmark), N steps per rev;
// root loads at n azimuths. The equations are met at the intermediate point: accelerations at
// n + 1 - alpha_m, the rest at n + 1 - alpha_f. rho_inf = 0.5 damps the axial dofs' free
// oscillation (hundreds per rev, which the trapezoidal rule would keep ringing forever) while the
// modes below 10/rev keep second-order accuracy and a numerical damping of order (omega h)^3.
class NewmarkScheme : public Scheme {
 public:
  NewmarkScheme(ModalBlade& blade, const Controls& u, double mu, const TimeMarchingOptions& o, int N)
      : blade_(blade), u_(u), mu_(mu), o_(o), f_terms_(modal_reference_terms(blade)) {
    steps_per_rev = N;
    const double rho = 0.5;
    am_ = (2.0 * rho - 1.0) / (rho + 1.0), af_ = rho / (rho + 1.0);
    gamma_ = 0.5 - am_ + af_, beta_ = 0.25 * (1.0 - am_ + af_) * (1.0 - am_ + af_);
  }

  Revolution run(const Eigen::VectorXd& y0, const Eigen::VectorXd& v0, Eigen::VectorXd a, int rev,
                 bool consistent) override {
    const int N = steps_per_rev, n = o_.load_samples, per_sample = N / n;
    const double h = 2.0 * M_PI / N, am = am_, af = af_, gamma = gamma_, beta = beta_;
    Eigen::VectorXd y = y0, v = v0;
    if (consistent) {  // y'' from f(y, y', y'') = 0 at psi = 0
      refresh(0.0, y, v, a);
      a = accelerate(0.0, y, v, a, o_.max_acceleration_iterations);
    }
    Revolution out;
    out.samples.resize(N);
    out.root.resize(n);
    for (int k = 0; k < N; ++k) {
      out.samples[k] = y;
      const double psi1 = (k + 1) * h;
      if (k % o_.jacobian_interval == 0) refresh(k * h, y, v, a);
      const Eigen::VectorXd yp = y + h * v + (h * h * (0.5 - beta)) * a, vp = v + (h * (1.0 - gamma)) * a;
      Eigen::VectorXd a1 = a;
      bool converged = false;
      numerics::ConvergenceTest step_test;
      for (int it = 0; it < o_.max_acceleration_iterations && !converged; ++it) {
        const Eigen::VectorXd y1 = yp + (beta * h * h) * a1, v1 = vp + (gamma * h) * a1;
        const ModalEvaluation ev =
            blade_.evaluate(u_, mu_, k * h + (1.0 - af) * h, (1.0 - af) * y1 + af * y, (1.0 - af) * v1 + af * v,
                            (1.0 - am) * a1 + am * a, false);
        ++evaluations;
        const Eigen::VectorXd da = lu_.solve(ev.f);
        a1 -= da;
        converged = step_test.check(
            correction_part(inf_norm(da), floor_, inf_norm(a1) + inf_norm(y), o_.acceleration_tolerance), it,
            it + 1 == o_.max_acceleration_iterations);
        if (!converged && it == 5) refresh(psi1, yp + (beta * h * h) * a1, vp + (gamma * h) * a1, a1);
      }
      if (!converged || !a1.allFinite())
        throw ConvergenceError("time marching: the implicit step did not converge in revolution " + std::to_string(rev) +
                               " (correction / state: " + step_test.summary() +
                               "); try more steps per revolution or more acceleration iterations");
      y = yp + (beta * h * h) * a1;
      v = vp + (gamma * h) * a1;
      a = a1;
      if ((k + 1) % per_sample == 0) {
        // the method's own acceleration is first-order accurate only; the inertial loads take
        // the acceleration that meets the equations at psi_n+1 with y, y' there
        const Eigen::VectorXd ac = accelerate(psi1, y, v, a, 8);
        out.root[((k + 1) / per_sample) % n] = blade_.evaluate(u_, mu_, psi1, y, v, ac, false).root;
        ++evaluations;
      }
    }
    out.y = std::move(y), out.v = std::move(v), out.a = std::move(a);
    return out;
  }

  // The generalized-alpha step on M da + C dv + K dy = 0, the revolution started consistently
  // (da(0) from the equations, as run() does).
  Eigen::MatrixXd jacobian(const Linearization& L) const override {
    const int n = L.size(), N = steps_per_rev;
    const double h = 2.0 * M_PI / N, am = am_, af = af_, gamma = gamma_, beta = beta_;
    Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(n, 2 * n), V = Y;
    Y.leftCols(n).setIdentity();
    V.rightCols(n).setIdentity();
    const Eigen::MatrixXd mck0 = L(0.0);
    Eigen::MatrixXd A = -mck0.leftCols(n).partialPivLu().solve(mck0.middleCols(n, n) * V + mck0.rightCols(n) * Y);
    for (int k = 0; k < N; ++k) {
      const Eigen::MatrixXd mck = L((k + 1.0 - af) * h);
      const auto Mk = mck.leftCols(n), Ck = mck.middleCols(n, n), Kk = mck.rightCols(n);
      const Eigen::MatrixXd Yp = Y + h * V + (h * h * (0.5 - beta)) * A, Vp = V + (h * (1.0 - gamma)) * A;
      const Eigen::MatrixXd S = (1.0 - am) * Mk + (1.0 - af) * ((gamma * h) * Ck + (beta * h * h) * Kk);
      const Eigen::MatrixXd A1 = -S.partialPivLu().solve(am * (Mk * A) + Ck * ((1.0 - af) * Vp + af * V) +
                                                          Kk * ((1.0 - af) * Yp + af * Y));
      Y = Yp + (beta * h * h) * A1;
      V = Vp + (gamma * h) * A1;
      A = A1;
    }
    Eigen::MatrixXd Phi(2 * n, 2 * n);
    Phi << Y, V;
    return Phi;
  }

 private:
  void refresh(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
    const double h = 2.0 * M_PI / steps_per_rev;
    const ModalEvaluation ev = blade_.evaluate(u_, mu_, psi, y, v, a, true);
    lu_.compute((1.0 - am_) * ev.M + (1.0 - af_) * ((gamma_ * h) * ev.C + (beta_ * h * h) * ev.K));
    floor_ = correction_floor(f_terms_, lu_);
    ++mass_updates, ++evaluations;
  }
  // y'' meeting the equations at (psi, y, v), by the fixed point with the current iteration matrix
  Eigen::VectorXd accelerate(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& v, Eigen::VectorXd a,
                             int iterations) {
    for (int it = 0; it < iterations; ++it) {
      const Eigen::VectorXd da = lu_.solve(blade_.evaluate(u_, mu_, psi, y, v, a, false).f);
      ++evaluations;
      a -= da;
      if (inf_norm(da) <= o_.acceleration_tolerance * (inf_norm(a) + inf_norm(y) + 1e-300)) break;
    }
    return a;
  }

  ModalBlade& blade_;
  const Controls& u_;
  double mu_;
  const TimeMarchingOptions& o_;
  double f_terms_, floor_ = 0.0;
  double am_, af_, gamma_, beta_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

Eigen::VectorXd stacked(const Eigen::VectorXd& y, const Eigen::VectorXd& v) {
  Eigen::VectorXd x(y.size() + v.size());
  x << y, v;
  return x;
}

// The periodicity error of a revolution from x0 that ends at x1, relative to the state's size.
double periodicity(const Eigen::VectorXd& x0, const Eigen::VectorXd& x1, const TimeMarchingOptions& o) {
  return inf_norm(x1 - x0) / (inf_norm(x1) + o.absolute_tolerance / o.tolerance);
}

// The result from the revolution that met the tolerance.
void fill(TimeMarchingResult& out, Revolution& rev, double e, const numerics::ConvergenceTest& test, const Scheme& s,
          const TimeMarchingOptions& o) {
  out.convergence = test.result();
  out.periodicity_error = e;
  out.response = FourierSeries::fit(rev.samples, o.harmonics);
  out.samples = std::move(rev.samples);
  out.root = std::move(rev.root);
  out.evaluations = s.evaluations;
  out.mass_updates = s.mass_updates;
}

std::string not_periodic(const char* how, int revolutions, const numerics::ConvergenceTest& test, const char* advice) {
  return std::string("time marching: no periodic response ") + how + " in " + std::to_string(revolutions) +
         " revolutions (periodicity error " + test.summary() + "); " + advice;
}

// The plain march: a revolution repeats the last one to the tolerance. The error's round-off floor
// (it is relative to |x|): the revolution's N steps each add round-off of the state's size,
// accumulated at worst linearly.
TimeMarchingResult plain_march(Scheme& scheme, Eigen::VectorXd y, Eigen::VectorXd v, Eigen::VectorXd a,
                               const TimeMarchingOptions& o) {
  TimeMarchingResult out;
  out.steps_per_rev = scheme.steps_per_rev;
  out.starts.push_back(stacked(y, v));
  numerics::ConvergenceTest test;
  for (int rev = 1; rev <= o.max_revolutions; ++rev) {
    Revolution r = scheme.run(y, v, a, rev, rev == 1);
    const Eigen::VectorXd x1 = stacked(r.y, r.v);
    const double e = periodicity(out.starts.back(), x1, o);
    out.history.push_back(e);
    out.starts.push_back(x1);
    out.revolutions = rev;
    if (o.progress) o.progress(rev, e);
    if (test.check(numerics::ResidualPart{e, numerics::roundoff_floor(scheme.steps_per_rev), o.tolerance}, rev, rev >= o.max_revolutions)) {
      fill(out, r, e, test, scheme, o);
      return out;
    }
    y = std::move(r.y), v = std::move(r.v), a = std::move(r.a);
  }
  throw ConvergenceError(not_periodic("by marching", o.max_revolutions, test,
                                      "try shooting, more revolutions or structural damping"));
}

// Shooting: Newton on the state at psi = 0 for x(2 pi) = x(0), x = (y, y') with every coordinate
// (the axial ones too), on the Jacobian of the scheme's own revolution about the last revolution
// marched, (Phi - I) dx = -(x(2 pi) - x(0)). A Jacobian costs a few tens of linearizations of the
// blade and small dense solves, a fraction of a revolution: it is rebuilt at every step (Newton,
// not a chord). A step that does not reduce the error is halved.
TimeMarchingResult shoot(Scheme& scheme, ModalBlade& blade, const Controls& u, double mu,
                         Eigen::VectorXd y, Eigen::VectorXd v, Eigen::VectorXd a, const TimeMarchingOptions& o) {
  const int M = blade.modes();
  TimeMarchingResult out;
  out.steps_per_rev = scheme.steps_per_rev;
  out.starts.push_back(stacked(y, v));
  numerics::ConvergenceTest test;
  const double floor = numerics::roundoff_floor(scheme.steps_per_rev);
  int rev = 1;
  Revolution r = scheme.run(y, v, a, rev, true);
  double e = periodicity(out.starts.back(), stacked(r.y, r.v), o);
  // the linearization along the revolution: its series (the harmonics asked for) sampled at
  // twice the Nyquist rate of those harmonics
  const int samples = std::max(24, 4 * o.harmonics);
  for (int it = 0;; ++it) {
    out.history.push_back(e);
    out.revolutions = rev;
    if (o.progress) o.progress(rev, e);
    const bool last = it >= o.max_shooting_iterations || rev >= o.max_revolutions;
    if (test.check(numerics::ResidualPart{e, floor, o.tolerance}, it, last)) {
      out.shooting_iterations = it;
      fill(out, r, e, test, scheme, o);
      return out;
    }
    if (last) break;
    const Linearization L(blade, u, mu, FourierSeries::fit(r.samples, o.harmonics), samples);
    scheme.evaluations += samples;
    ++out.monodromies;
    const Eigen::PartialPivLU<Eigen::MatrixXd> J(scheme.jacobian(L) - Eigen::MatrixXd::Identity(2 * M, 2 * M));
    const Eigen::VectorXd dx = -J.solve(stacked(r.y, r.v) - stacked(y, v));
    if (!dx.allFinite())
      throw ConvergenceError("time marching: the shooting step is not finite (a Floquet multiplier at 1: a neutral "
                             "mode has no unique periodic response); try the plain march or structural damping");
    bool accepted = false;
    for (double t = 1.0; t >= 1.0 / 16.0 && rev < o.max_revolutions; t *= 0.5) {
      const Eigen::VectorXd y1 = y + t * dx.head(M), v1 = v + t * dx.tail(M);
      out.starts.push_back(stacked(y1, v1));
      Revolution r1 = scheme.run(y1, v1, r.a, ++rev, true);
      const double e1 = periodicity(out.starts.back(), stacked(r1.y, r1.v), o);
      if (e1 < e || e1 <= numerics::kFloorBand * floor) {
        y = y1, v = v1, r = std::move(r1), e = e1;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;  // no descent along the Newton direction
  }
  throw ConvergenceError(not_periodic("by shooting", rev, test,
                                      "try the plain march (more revolutions), structural damping or more harmonics"));
}

TimeMarchingResult march(ModalBlade& blade, const Controls& u, double mu, Eigen::VectorXd y,
                         Eigen::VectorXd v, Eigen::VectorXd a, const TimeMarchingOptions& o) {
  const int m = blade.modes();
  if (y.size() != m || v.size() != m || a.size() != m)
    throw std::invalid_argument("time marching: the start has " + std::to_string(y.size()) +
                                " components, the basis " + std::to_string(m) + " modes");
  const int blades = blade.model().input().rotor.blades;
  const int n = o.load_samples;
  if (n <= 0 || blades <= 0 || n % blades != 0)
    throw std::invalid_argument("time marching: load_samples (" + std::to_string(n) + ") must be a multiple of the " +
                                std::to_string(blades) + " blades");
  std::unique_ptr<Scheme> scheme;
  if (o.scheme == TimeScheme::newmark) {
    const int N = o.steps_per_rev > 0 ? o.steps_per_rev : 144;
    scheme = std::make_unique<NewmarkScheme>(blade, u, mu, o, n * ((N + n - 1) / n));
  } else {
    int N = o.steps_per_rev > 0 ? o.steps_per_rev : automatic_steps_per_rev(first_order(blade, u, mu, y, v, a));
    N = n * ((N + n - 1) / n);  // the load samples on steps
    if (N < 2 * o.harmonics + 2)
      throw std::invalid_argument("time marching: too few steps per revolution for the harmonics asked");
    scheme = std::make_unique<Rk4Scheme>(blade, u, mu, o, N);
  }
  if (o.solver == PeriodicSolver::shooting) return shoot(*scheme, blade, u, mu, y, v, a, o);
  return plain_march(*scheme, y, v, a, o);
}

}  // namespace

TimeMarchingResult march_to_periodic(ModalBlade& blade, const Controls& u, double mu,
                                     const Eigen::VectorXd& y0, const TimeMarchingOptions& o) {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(y0.size());
  return march(blade, u, mu, y0, z, z, o);
}

TimeMarchingResult march_to_periodic(ModalBlade& blade, const Controls& u, double mu,
                                     const FourierSeries& start, const TimeMarchingOptions& o) {
  return march(blade, u, mu, start.value(0.0), start.rate(0.0), start.acceleration(0.0), o);
}

}  // namespace rota::flight
