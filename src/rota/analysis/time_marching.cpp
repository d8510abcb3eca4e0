#include "rota/analysis/time_marching.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rota/analysis/convergence.hpp"
#include "rota/analysis/floquet.hpp"
#include "rota/analysis/harmonic_balance.hpp"
#include "rota/core/error.hpp"

namespace rota::analysis {
namespace {

double inf_norm(const Eigen::VectorXd& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

// The round-off floor of an acceleration correction d = M^-1 f: f's floor (the modal equations'
// cancelling terms) through |M^-1|_inf.
double correction_floor(double f_terms, const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  return roundoff_floor(f_terms) * lu.inverse().cwiseAbs().rowwise().sum().maxCoeff();
}

// One acceleration correction's decision: relative to the state's scale, against the tolerance,
// or at the floor of the correction once it stalls.
ResidualPart correction_part(double step, double floor, double scale, double tolerance) {
  const double s = std::max(scale, 1e-300);
  return {step / s, floor / s, tolerance};
}

// y'' from f(y, y', y'') = 0 at one azimuth, by the fixed point y'' <- y'' - M_r^-1 f.
class AccelerationSolver {
 public:
  AccelerationSolver(rotor::ModalBlade& blade, const rotor::Controls& u, double mu, const TimeMarchingOptions& o)
      : blade_(blade), u_(u), mu_(mu), o_(o), f_terms_(modal_reference_terms(blade)) {}

  // The modal mass at this state: the iteration matrix until the next refresh.
  void refresh_mass(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, const Eigen::VectorXd& ypp) {
    const rotor::ModalEvaluation ev = blade_.evaluate(u_, mu_, psi, y, yp, ypp, true);
    ++evaluations, ++mass_updates;
    mass_.compute(ev.M);
    floor_ = correction_floor(f_terms_, mass_);
  }

  // ypp: the starting guess in, the acceleration out. Returns the evaluation at the last iterate
  // before its (converged, below the tolerance) correction: its root loads are those of the
  // state to that tolerance.
  rotor::ModalEvaluation solve(double psi, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& ypp) {
    bool refreshed = false;
    double previous = INFINITY;
    ConvergenceTest test;
    for (int it = 0; it < o_.max_acceleration_iterations; ++it) {
      rotor::ModalEvaluation ev = blade_.evaluate(u_, mu_, psi, y, yp, ypp, false);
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
  rotor::ModalBlade& blade_;
  const rotor::Controls& u_;
  double mu_;
  const TimeMarchingOptions& o_;
  double f_terms_ = 0.0, floor_ = 0.0;  // the modal equations' terms; the correction's floor
  Eigen::PartialPivLU<Eigen::MatrixXd> mass_;
};

// The first-order system matrix at psi = 0 (for the step rule: its fastest mode).
Eigen::MatrixXd first_order(rotor::ModalBlade& blade, const rotor::Controls& u, double mu, const Eigen::VectorXd& y,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  const rotor::ModalEvaluation ev = blade.evaluate(u, mu, 0.0, y, v, a, true);
  const int m = blade.modes();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(ev.M);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  A.topRightCorner(m, m).setIdentity();
  A.bottomLeftCorner(m, m) = -lu.solve(ev.K);
  A.bottomRightCorner(m, m) = -lu.solve(ev.C);
  if (!A.allFinite()) throw ConvergenceError("time marching: the modal equations are not finite at the start");
  return A;
}

std::string history_text(const std::vector<double>& h) {
  std::ostringstream s;
  s.precision(3);
  for (std::size_t i = 0; i < h.size(); ++i) s << (i ? " " : "") << h[i];
  return s.str();
}

// The end of a revolution: its periodicity error against the last start recorded; when within
// the tolerance, the result filled in from the revolution's samples (true).
// The error's round-off floor (it is relative to |x|): the revolution's N steps each add round-off
// of the state's size, accumulated at worst linearly.
bool periodic(TimeMarchingResult& out, const Eigen::VectorXd& x, int rev, std::vector<Eigen::VectorXd>& samples,
              std::vector<rotor::Load6>& root, const TimeMarchingOptions& o, ConvergenceTest& test) {
  const double e = inf_norm(x - out.starts.back()) / (inf_norm(x) + o.absolute_tolerance / o.tolerance);
  out.history.push_back(e);
  out.starts.push_back(x);
  if (o.progress) o.progress(rev, e);
  const bool last = rev >= o.max_revolutions;
  if (!test.check(ResidualPart{e, roundoff_floor(out.steps_per_rev), o.tolerance}, rev, last)) return false;
  out.convergence = test.result();
  out.revolutions = rev;
  out.periodicity_error = e;
  out.response = rotor::FourierSeries::fit(samples, o.harmonics);
  out.samples = std::move(samples);
  out.root = std::move(root);
  return true;
}

// The generalized-alpha method (Chung and Hulbert 1993; see TimeScheme::newmark), N steps per rev;
// root loads at n azimuths. The equations are met at the intermediate point: accelerations at
// n + 1 - alpha_m, the rest at n + 1 - alpha_f. rho_inf = 0.5 damps the axial dofs' free
// oscillation (hundreds per rev, which the trapezoidal rule would keep ringing forever) while the
// modes below 10/rev keep second-order accuracy and a numerical damping of order (omega h)^3.
TimeMarchingResult march_newmark(rotor::ModalBlade& blade, const rotor::Controls& u, double mu, Eigen::VectorXd y,
                                 Eigen::VectorXd v, Eigen::VectorXd a, const TimeMarchingOptions& o) {
  const int m = blade.modes(), n = o.load_samples;
  int N = o.steps_per_rev > 0 ? o.steps_per_rev : 144;
  N = n * ((N + n - 1) / n);
  const double h = 2.0 * M_PI / N, rho = 0.5;
  const double am = (2.0 * rho - 1.0) / (rho + 1.0), af = rho / (rho + 1.0);
  const double gamma = 0.5 - am + af, beta = 0.25 * (1.0 - am + af) * (1.0 - am + af);
  TimeMarchingResult out;
  out.steps_per_rev = N;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  const double f_terms = modal_reference_terms(blade);
  double floor = 0.0;  // of an acceleration correction with the current iteration matrix
  auto refresh = [&](double psi, const Eigen::VectorXd& yy, const Eigen::VectorXd& vv, const Eigen::VectorXd& aa) {
    const rotor::ModalEvaluation ev = blade.evaluate(u, mu, psi, yy, vv, aa, true);
    lu.compute((1.0 - am) * ev.M + (1.0 - af) * ((gamma * h) * ev.C + (beta * h * h) * ev.K));
    floor = correction_floor(f_terms, lu);
    ++out.mass_updates, ++out.evaluations;
  };
  auto state = [&] {
    Eigen::VectorXd x(2 * m);
    x << y, v;
    return x;
  };
  // a consistent start: y'' from f(y, y', y'') = 0 at psi = 0
  refresh(0.0, y, v, a);
  for (int it = 0; it < o.max_acceleration_iterations; ++it) {
    const Eigen::VectorXd da = lu.solve(blade.evaluate(u, mu, 0.0, y, v, a, false).f);
    ++out.evaluations;
    a -= da;
    if (inf_norm(da) <= o.acceleration_tolerance * (inf_norm(a) + inf_norm(y) + 1e-300)) break;
  }
  out.starts.push_back(state());
  ConvergenceTest periodicity;
  std::vector<Eigen::VectorXd> samples(N);
  std::vector<rotor::Load6> root(n);
  const int per_sample = N / n;
  for (int rev = 1; rev <= o.max_revolutions; ++rev) {
    for (int k = 0; k < N; ++k) {
      samples[k] = y;
      const double psi1 = (k + 1) * h;
      if (k % o.jacobian_interval == 0) refresh(k * h, y, v, a);
      const Eigen::VectorXd yp = y + h * v + (h * h * (0.5 - beta)) * a, vp = v + (h * (1.0 - gamma)) * a;
      Eigen::VectorXd a1 = a;
      rotor::ModalEvaluation ev;
      bool converged = false;
      ConvergenceTest step_test;
      for (int it = 0; it < o.max_acceleration_iterations && !converged; ++it) {
        const Eigen::VectorXd y1 = yp + (beta * h * h) * a1, v1 = vp + (gamma * h) * a1;
        ev = blade.evaluate(u, mu, k * h + (1.0 - af) * h, (1.0 - af) * y1 + af * y, (1.0 - af) * v1 + af * v,
                            (1.0 - am) * a1 + am * a, false);
        ++out.evaluations;
        const Eigen::VectorXd da = lu.solve(ev.f);
        a1 -= da;
        converged = step_test.check(correction_part(inf_norm(da), floor, inf_norm(a1) + inf_norm(y), o.acceleration_tolerance),
                                    it, it + 1 == o.max_acceleration_iterations);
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
        Eigen::VectorXd ac = a;
        for (int it = 0; it < 8; ++it) {
          ev = blade.evaluate(u, mu, psi1, y, v, ac, false);
          ++out.evaluations;
          const Eigen::VectorXd da = lu.solve(ev.f);
          ac -= da;
          if (inf_norm(da) <= o.acceleration_tolerance * (inf_norm(ac) + inf_norm(y) + 1e-300)) break;
        }
        root[((k + 1) / per_sample) % n] = blade.evaluate(u, mu, psi1, y, v, ac, false).root;
        ++out.evaluations;
      }
    }
    if (periodic(out, state(), rev, samples, root, o, periodicity)) return out;
  }
  throw ConvergenceError("time marching: no periodic response in " + std::to_string(o.max_revolutions) +
                         " revolutions (periodicity error " + periodicity.summary() +
                         "); try more revolutions or structural damping");
}

TimeMarchingResult march(rotor::ModalBlade& blade, const rotor::Controls& u, double mu, Eigen::VectorXd y,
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
  if (o.scheme == TimeScheme::newmark) return march_newmark(blade, u, mu, y, v, a, o);
  int N = o.steps_per_rev > 0 ? o.steps_per_rev : automatic_steps_per_rev(first_order(blade, u, mu, y, v, a));
  N = n * ((N + n - 1) / n);  // the load samples on steps
  if (N < 2 * o.harmonics + 2)
    throw std::invalid_argument("time marching: too few steps per revolution for the harmonics asked");
  const double h = 2.0 * M_PI / N;

  TimeMarchingResult out;
  out.steps_per_rev = N;
  AccelerationSolver acc(blade, u, mu, o);
  auto state = [&] {
    Eigen::VectorXd x(2 * m);
    x << y, v;
    return x;
  };
  out.starts.push_back(state());
  ConvergenceTest periodicity;
  std::vector<Eigen::VectorXd> samples(N);
  std::vector<rotor::Load6> root(n);
  for (int rev = 1; rev <= o.max_revolutions; ++rev) {
    acc.refresh_mass(0.0, y, v, a);
    for (int k = 0; k < N; ++k) {
      const double psi = k * h;
      samples[k] = y;
      Eigen::VectorXd a1 = a;
      const rotor::ModalEvaluation ev = acc.solve(psi, y, v, a1);
      if (k % (N / n) == 0) root[k / (N / n)] = ev.root;
      const Eigen::VectorXd y2 = y + 0.5 * h * v, v2 = v + 0.5 * h * a1;
      Eigen::VectorXd a2 = a1;
      acc.solve(psi + 0.5 * h, y2, v2, a2);
      const Eigen::VectorXd y3 = y + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
      Eigen::VectorXd a3 = a2;
      acc.solve(psi + 0.5 * h, y3, v3, a3);
      const Eigen::VectorXd y4 = y + h * v3, v4 = v + h * a3;
      Eigen::VectorXd a4 = a3;
      acc.solve(psi + h, y4, v4, a4);
      y += (h / 6.0) * (v + 2.0 * v2 + 2.0 * v3 + v4);
      v += (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      a = a4;  // the guess for the next step's first stage (a at psi + h of a nearby state)
      if (!y.allFinite() || !v.allFinite())
        throw ConvergenceError("time marching: the response diverged in revolution " + std::to_string(rev) +
                               "; periodicity error by revolution: " + history_text(out.history));
    }
    if (periodic(out, state(), rev, samples, root, o, periodicity)) {
      out.evaluations = acc.evaluations;
      out.mass_updates = acc.mass_updates;
      return out;
    }
  }
  throw ConvergenceError("time marching: no periodic response in " + std::to_string(o.max_revolutions) +
                         " revolutions (periodicity error " + periodicity.summary() +
                         "); try more revolutions or structural damping");
}

}  // namespace

TimeMarchingResult march_to_periodic(rotor::ModalBlade& blade, const rotor::Controls& u, double mu,
                                     const Eigen::VectorXd& y0, const TimeMarchingOptions& o) {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(y0.size());
  return march(blade, u, mu, y0, z, z, o);
}

TimeMarchingResult march_to_periodic(rotor::ModalBlade& blade, const rotor::Controls& u, double mu,
                                     const rotor::FourierSeries& start, const TimeMarchingOptions& o) {
  return march(blade, u, mu, start.value(0.0), start.rate(0.0), start.acceleration(0.0), o);
}

}  // namespace rota::analysis
