#include "rota/optimize/design_evaluation.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "rota/core/error.hpp"
#include "rota/core/parallel_for.hpp"
#include "rota/hover/hover_analysis.hpp"
#include "rota/optimize/stability_envelope.hpp"

namespace rota::optimize {
namespace {

using flight::Load6;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The steps of the difference quotients, per unit of a variable's scale: the hub loads' step is
// that of the direct sensitivities (their residual differences are exact to round-off); the
// re-analyses' is larger, so that their convergence tolerance (1e-9) stays far below the change.
constexpr double kSensitivityStep = 1e-4, kReanalysisStep = 1e-3;

// The objective's measure of the harmonic (c, s), and its gradient with respect to c and s.
double measure(const VibrationObjective& o, const Load6& c, const Load6& s, Load6* gc = nullptr, Load6* gs = nullptr) {
  const Load6 a2 = c.array().square() + s.array().square();
  if (o.norm == HubLoadNorm::weighted) {
    const Load6 w = Eigen::Map<const Load6>(o.weights.data());
    if (gc) *gc = 2 * w.cwiseProduct(c), *gs = 2 * w.cwiseProduct(s);
    return w.dot(a2);
  }
  // |shears| (+ |moments|): each norm's gradient is the vector over its norm
  const double nf = std::sqrt(a2.head<3>().sum()), nm = std::sqrt(a2.tail<3>().sum());
  const bool moments = o.norm == HubLoadNorm::j2;
  if (gc) {
    gc->setZero(), gs->setZero();
    if (nf > 0) gc->head<3>() = c.head<3>() / nf, gs->head<3>() = s.head<3>() / nf;
    if (moments && nm > 0) gc->tail<3>() = c.tail<3>() / nm, gs->tail<3>() = s.tail<3>() / nm;
  }
  return nf + (moments ? nm : 0.0);
}

// The extra outputs of a forward-flight solution: the objective's harmonic of the hub loads
// (cos, then sin; nondimensional) and, with Floquet options, the envelope of the exponents' real
// parts. `floquet_out` receives the Floquet result.
Eigen::VectorXd flight_extras(const flight::ForwardFlightResult& r, int harmonic,
                              const flight::FloquetOptions* fo, double rho,
                              flight::FloquetResult* floquet_out = nullptr) {
  Eigen::VectorXd e(fo ? 13 : 12);
  const flight::HubLoadHarmonic& h = r.hub.harmonic(harmonic);
  e.head<3>() = h.cosine.head<3>() / r.force_scale;
  e.segment<3>(3) = h.cosine.tail<3>() / r.moment_scale;
  e.segment<3>(6) = h.sine.head<3>() / r.force_scale;
  e.segment<3>(9) = h.sine.tail<3>() / r.moment_scale;
  if (fo) {
    flight::FloquetResult fl = flight::floquet_stability(*r.blade, r.controls, r.condition.advance_ratio,
                                                             r.response, *fo);
    std::vector<double> re;
    for (const flight::FloquetExponent& x : fl.exponents) re.push_back(x.s.real());
    e(12) = ks_envelope(re, rho);
    if (floquet_out) *floquet_out = std::move(fl);
  }
  return e;
}

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double c = a.dot(b);
  return c * c / (a.squaredNorm() * b.squaredNorm());
}

std::vector<structure::Mode> in_vacuo_modes(const flight::DesignPoint& d, const structure::ModesOptions& o) {
  beam::StructuralCase s = d.structure;
  s.aero.enabled = false;  // in vacuo
  const beam::BladeModel model(s);
  return structure::solve_modes(model, o).modes;
}

}  // namespace

bool DesignReport::feasible() const {
  for (const ConstraintValue& c : constraints)
    if (!c.satisfied) return false;
  return ok;
}

double DesignReport::max_constraint() const {
  double m = -std::numeric_limits<double>::infinity();
  for (const ConstraintValue& c : constraints) m = std::max(m, c.g);
  return m;
}

DesignEvaluator::DesignEvaluator(BladeDesignProblem problem, DesignBuilder builder, int threads)
    : problem_(std::move(problem)), builder_(std::move(builder)), threads_(std::max(1, threads)) {
  const BladeDesignProblem& p = problem_;
  if (p.variables.empty()) throw std::invalid_argument("no design variables");
  if (p.conditions.empty()) throw std::invalid_argument("no flight condition");
  Eigen::VectorXd x0(Eigen::Index(p.variables.size()));
  for (std::size_t i = 0; i < p.variables.size(); ++i) x0(Eigen::Index(i)) = p.variables[i].initial;
  const flight::DesignPoint d0 = builder_(x0);
  harmonic_ = p.objective.harmonic > 0 ? p.objective.harmonic : d0.structure.rotor.blades;

  // the followed modes: the baseline's, by label, among enough modes for the hover band too
  structure::ModesOptions mo = p.settings.modes;
  mo.count = std::max(mo.count, p.settings.flight.basis.modes);
  problem_.settings.modes = mo;
  const std::vector<structure::Mode> modes = in_vacuo_modes(d0, mo);
  hover_band_ = 1.2 * modes.at(std::size_t(p.settings.flight.basis.modes - 1)).frequency_per_rev;
  for (std::size_t j = 0; j < p.constraints.frequencies.size(); ++j) {
    const std::string& label = p.constraints.frequencies[j].mode;
    std::string known;
    const structure::Mode* found = nullptr;
    for (const structure::Mode& m : modes) {
      known += (known.empty() ? "" : ", ") + m.label;
      if (!found && m.label == label) found = &m;
    }
    if (!found)
      throw UnknownModeError(int(j), fmt::format("the baseline design has no mode `{}` among its lowest {} rotating "
                                                 "modes in vacuo ({})", label, modes.size(), known));
    mode_shapes0_.push_back(found->shape);
  }

  // the constraints' names, in the order of DesignReport::constraints
  for (const FrequencyConstraint& f : p.constraints.frequencies) {
    if (f.lower_per_rev) constraint_names_.push_back(fmt::format("frequency {} >= {:g}/rev", f.mode, *f.lower_per_rev));
    if (f.upper_per_rev) constraint_names_.push_back(fmt::format("frequency {} <= {:g}/rev", f.mode, *f.upper_per_rev));
  }
  if (p.constraints.floquet)
    for (std::size_t c = 0; c < p.conditions.size(); ++c)
      constraint_names_.push_back(p.conditions.size() == 1 ? std::string("floquet stability")
                                                           : fmt::format("floquet stability, condition {}", c + 1));
  if (p.constraints.hover) constraint_names_.push_back("hover stability");

  measure0_.assign(p.conditions.size(), 1.0);  // so that the baseline's own analysis gives its measures
  baseline_ = analyse(x0, false);
  if (!baseline_.ok) throw ConvergenceError("the baseline design cannot be analysed: " + baseline_.failure);
  for (std::size_t c = 0; c < p.conditions.size(); ++c) {
    measure0_[c] = baseline_.conditions[c].measure;
    if (!(measure0_[c] > 0)) throw ConvergenceError("the baseline design's hub-load measure is zero: nothing to reduce");
  }
  baseline_.objective = 0.0;  // now relative to itself
  for (std::size_t c = 0; c < p.conditions.size(); ++c) baseline_.objective += p.conditions[c].weight;
}

DesignReport DesignEvaluator::evaluate(const Eigen::VectorXd& x, bool gradient) const {
  if (!gradient && x.size() == baseline_.x.size() && x == baseline_.x) return baseline_;
  return analyse(x, gradient);
}

DesignReport DesignEvaluator::analyse(const Eigen::VectorXd& x, bool gradient) const {
  const BladeDesignProblem& p = problem_;
  const int n = int(x.size());
  DesignReport rep;
  rep.x = x;
  std::vector<Eigen::VectorXd> d_measure(p.conditions.size(), Eigen::VectorXd::Zero(n)),
      d_envelope(p.conditions.size(), Eigen::VectorXd::Zero(n));
  Eigen::MatrixXd d_frequency = Eigen::MatrixXd::Zero(Eigen::Index(p.constraints.frequencies.size()), n);
  Eigen::VectorXd d_hover = Eigen::VectorXd::Zero(n);
  auto point = [&](const Eigen::VectorXd& y, const flight::FlightCondition& fc) {
    flight::DesignPoint d = builder_(y);
    d.flight = fc;
    return d;
  };
  auto step = [&](int i, double per_scale) { return per_scale * p.variables[std::size_t(i)].scale; };
  auto shifted = [&](int i, double h) {
    Eigen::VectorXd y = x;
    y(i) += h;
    return y;
  };
  std::shared_ptr<const Solved> cached;
  {
    const std::lock_guard<std::mutex> lock(cache_mutex_);
    if (last_ && last_->x.size() == x.size() && last_->x == x) cached = last_;
  }
  auto solved = std::make_shared<Solved>();
  solved->x = x;
  try {
    // forward flight at every condition: hub loads, Floquet, their sensitivities
    for (std::size_t c = 0; c < p.conditions.size(); ++c) {
      const FlightPoint& fp = p.conditions[c];
      const auto t0 = std::chrono::steady_clock::now();
      const bool floquet = p.constraints.floquet.has_value();
      SolvedCondition sc;
      if (cached) {
        sc = cached->conditions[c];
      } else {
        const flight::DesignPoint d = point(x, fp.flight);
        // the design's own trim and Floquet: their azimuths on the evaluator's threads (the
        // variables' pieces below are parallel instead); same results on any count
        flight::ForwardFlightOptions ffo = p.settings.flight;
        ffo.threads = threads_;
        auto r = std::make_shared<flight::ForwardFlightResult>(flight::solve_forward_flight(d.structure, d.flight, ffo));
        if (int(r->hub.harmonics.size()) < harmonic_)
          throw std::invalid_argument(fmt::format("the objective's harmonic {}/rev is above the {}/rev the solution's "
                                                  "azimuths resolve", harmonic_, r->hub.harmonics.size()));
        flight::FloquetOptions fo = p.settings.floquet;
        fo.threads = threads_;
        flight::FloquetResult fl;
        sc.extras = flight_extras(*r, harmonic_, floquet ? &fo : nullptr, p.ks_rho, &fl);
        if (floquet) {
          sc.floquet_steps = fl.steps_per_rev;
          sc.floquet_magnus = fl.integrator == "magnus";
          sc.least_damped_real = fl.exponents.front().s.real();
          sc.least_damped_label = fl.exponents.front().label;
        }
        sc.flight = std::move(r);
      }
      solved->conditions.push_back(sc);
      const flight::ForwardFlightResult& r = *sc.flight;
      const Eigen::VectorXd& e = sc.extras;
      flight::FloquetOptions fo = p.settings.floquet;
      fo.steps_per_rev = sc.floquet_steps;  // the neighbours on the design's grid: a smooth difference
      fo.integrator = sc.floquet_magnus ? flight::MonodromyIntegrator::magnus : flight::MonodromyIntegrator::rk4;
      fo.liouville = flight::LiouvilleCheck::report;  // (the design's own grid passed the check)
      ConditionResult cr;
      cr.weight = fp.weight;
      cr.advance_ratio = fp.flight.advance_ratio;
      cr.controls = r.controls;
      cr.cosine = e.head<6>(), cr.sine = e.segment<6>(6);
      Load6 gc, gs;
      cr.measure = measure(p.objective, cr.cosine, cr.sine, &gc, &gs);
      if (floquet) {
        cr.envelope = e(12);
        cr.least_damped_real = sc.least_damped_real;
        cr.least_damped_label = sc.least_damped_label;
      }
      rep.analysis_seconds += seconds_since(t0);
      if (gradient) {
        const auto t1 = std::chrono::steady_clock::now();
        std::vector<flight::DesignParameter> params;
        for (int i = 0; i < n; ++i) {
          flight::DesignParameter dp;
          dp.name = p.variables[std::size_t(i)].name;
          dp.value = x(i);
          dp.step = step(i, kSensitivityStep);
          dp.at = [this, x, i, fc = fp.flight](double v) {
            Eigen::VectorXd y = x;
            y(i) = v;
            flight::DesignPoint dd = builder_(y);
            dd.flight = fc;
            return dd;
          };
          params.push_back(std::move(dp));
        }
        flight::SensitivityOptions so;
        so.method = flight::SensitivityMethod::direct;
        so.flight = p.settings.flight;
        so.threads = threads_;
        so.extra_at_baseline = false;
        const int harmonic = harmonic_;
        const double rho = p.ks_rho;
        so.extra_outputs = [harmonic, rho, floquet, fo](const flight::ForwardFlightResult& rr) {
          return flight_extras(rr, harmonic, floquet ? &fo : nullptr, rho);
        };
        const flight::FlightSensitivity s = flight::flight_sensitivities(r, params, so);
        for (int i = 0; i < n; ++i) {
          const Eigen::VectorXd& de = s.parameters[std::size_t(i)].extra;
          d_measure[c](i) = gc.dot(de.head<6>()) + gs.dot(de.segment<6>(6));
          if (floquet) d_envelope[c](i) = de(12);
        }
        rep.sensitivity_seconds += seconds_since(t1);
      }
      rep.objective += fp.weight * cr.measure / measure0_[c];
      rep.conditions.push_back(std::move(cr));
    }

    // the followed rotating frequencies in vacuo
    if (!p.constraints.frequencies.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      auto frequencies = [&](const Eigen::VectorXd& y) {
        const std::vector<structure::Mode> modes = in_vacuo_modes(builder_(y), p.settings.modes);
        std::vector<TrackedFrequency> out;
        for (std::size_t j = 0; j < mode_shapes0_.size(); ++j) {
          TrackedFrequency t;
          t.mode = p.constraints.frequencies[j].mode;
          t.mac = -1.0;
          for (const structure::Mode& m : modes) {
            const double v = mac(m.shape, mode_shapes0_[j]);
            if (v > t.mac) t.mac = v, t.label = m.label, t.per_rev = m.frequency_per_rev;
          }
          out.push_back(t);
        }
        return out;
      };
      rep.frequencies = cached ? cached->frequencies : frequencies(x);
      solved->frequencies = rep.frequencies;
      if (gradient) {
        parallel_for(n, threads_, [&](int i) {
          const double h = step(i, kReanalysisStep);
          const std::vector<TrackedFrequency> fp = frequencies(shifted(i, h)), fm = frequencies(shifted(i, -h));
          for (std::size_t j = 0; j < fp.size(); ++j)
            d_frequency(Eigen::Index(j), i) = (fp[j].per_rev - fm[j].per_rev) / (2 * h);
        });
      }
      rep.frequency_seconds = seconds_since(t0);
    }

    // hover stability at the given thrust: the retained modes' real parts, their envelope
    if (p.constraints.hover) {
      const auto t0 = std::chrono::steady_clock::now();
      hover::HoverOptions ho = p.settings.hover;
      ho.collective_deg.reset(), ho.thrust_coefficient.reset();
      ho.ct_over_sigma = p.constraints.hover->ct_over_sigma;
      ho.start.reset();
      auto hover = [&](const Eigen::VectorXd& y, double* least) {
        const flight::DesignPoint d = builder_(y);
        // an Arnoldi solve returns at least the retained modes' band
        hover::StabilityOptions so = p.settings.stability;
        so.max_frequency = std::max(so.max_frequency, hover_band_);
        const hover::HoverAnalysis a = hover::hover_analysis(d.structure, ho, so);
        std::vector<double> re;
        for (const hover::Eigenvalue& ev : a.stability.eigenvalues)
          if (std::abs(ev.s) <= hover_band_) re.push_back(ev.s.real());
        if (re.empty()) throw ConvergenceError("hover stability: no eigenvalue in the retained modes' band");
        if (least) *least = *std::max_element(re.begin(), re.end());
        return ks_envelope(re, p.ks_rho);
      };
      if (cached) {
        rep.hover_envelope = cached->hover_envelope, rep.hover_least_damped = cached->hover_least_damped;
      } else {
        double least = 0.0;
        rep.hover_envelope = hover(x, &least);
        rep.hover_least_damped = least;
      }
      solved->hover_envelope = rep.hover_envelope, solved->hover_least_damped = rep.hover_least_damped;
      if (gradient) {
        parallel_for(n, threads_, [&](int i) {
          const double h = step(i, kReanalysisStep);
          d_hover(i) = (hover(shifted(i, h), nullptr) - hover(shifted(i, -h), nullptr)) / (2 * h);
        });
      }
      rep.hover_seconds = seconds_since(t0);
    }
  } catch (const ConvergenceError& e) {
    rep.ok = false;
    rep.failure = e.what();
    return rep;
  } catch (const InputError& e) {
    rep.ok = false;
    rep.failure = std::string("the design is not a valid case: ") + e.what();
    return rep;
  }
  rep.ok = true;
  {
    const std::lock_guard<std::mutex> lock(cache_mutex_);
    last_ = solved;
  }

  // the constraints, g <= 0, in the order of constraint_names()
  const int m = int(constraint_names_.size());
  rep.constraint_jacobian = Eigen::MatrixXd::Zero(m, n);
  int k = 0;
  auto add = [&](double value, double limit, double g, const Eigen::VectorXd& dg) {
    ConstraintValue cv;
    cv.name = constraint_names_[std::size_t(k)];
    cv.value = value, cv.limit = limit, cv.g = g;
    cv.satisfied = g <= kFeasibility;
    rep.constraints.push_back(cv);
    rep.constraint_jacobian.row(k++) = dg.transpose();
  };
  for (std::size_t j = 0; j < p.constraints.frequencies.size(); ++j) {
    const FrequencyConstraint& f = p.constraints.frequencies[j];
    const double w = rep.frequencies[j].per_rev;
    const Eigen::VectorXd dw = d_frequency.row(Eigen::Index(j)).transpose();
    if (f.lower_per_rev) add(w, *f.lower_per_rev, 1.0 - w / *f.lower_per_rev, -dw / *f.lower_per_rev);
    if (f.upper_per_rev) add(w, *f.upper_per_rev, w / *f.upper_per_rev - 1.0, dw / *f.upper_per_rev);
  }
  if (p.constraints.floquet) {
    const double lim = p.constraints.floquet->max_real_per_rev;
    for (std::size_t c = 0; c < p.conditions.size(); ++c)
      add(*rep.conditions[c].envelope, lim, (*rep.conditions[c].envelope - lim) / kStabilityScale,
          d_envelope[c] / kStabilityScale);
  }
  if (p.constraints.hover) {
    const double lim = p.constraints.hover->max_real_per_rev;
    add(*rep.hover_envelope, lim, (*rep.hover_envelope - lim) / kStabilityScale, d_hover / kStabilityScale);
  }
  if (gradient) {
    rep.has_gradient = true;
    rep.objective_gradient = Eigen::VectorXd::Zero(n);
    for (std::size_t c = 0; c < p.conditions.size(); ++c)
      rep.objective_gradient += p.conditions[c].weight / measure0_[c] * d_measure[c];
  } else {
    rep.constraint_jacobian.resize(0, 0);
  }
  return rep;
}

}  // namespace rota::optimize
