#include "rota/flight/flight_sensitivity.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "rota/core/error.hpp"
#include "rota/core/parallel_for.hpp"

namespace rota::flight {
namespace {

constexpr double kDeg = M_PI / 180.0;
const char* const kLoadNames[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The blade of a neighbouring design on the baseline's modal basis, its model set up as the
// baseline's was (the hover reference at the baseline's rigid collective and inflow; forward
// flight replaces the pitch and the inflow at every azimuth anyway).
std::shared_ptr<ModalBlade> blade_on_basis(const DesignPoint& d, const ForwardFlightResult& base) {
  return std::make_shared<ModalBlade>(reference_model(d.structure, base.rigid_start), base.blade->basis());
}

// The blade of a neighbouring design on its own basis, as solve_forward_flight builds it (its
// rigid trim, hover reference and modes), each mode's sign that of the baseline's mode it
// continues, so that the coordinates keep their meaning from one design to the next. Throws
// ConvergenceError when a mode is not the continuation of the baseline's (modes crossing).
std::shared_ptr<ModalBlade> blade_on_own_basis(const DesignPoint& d, const ForwardFlightResult& base,
                                                      const ModalBasisOptions& bo) {
  if (!d.structure.aero.enabled) throw ConvergenceError("forward flight needs the blade's aerodynamics (an `aero` block)");
  const auto blade = reference_blade(d.structure, flight_reference(d.structure, d.flight), bo);
  const ModalBasis& b0 = base.blade->basis();
  ModalBasis b = blade->basis();
  if (b.size() != b0.size() || b.shapes.rows() != b0.shapes.rows())
    throw ConvergenceError("sensitivities: the rebuilt basis has another number of coordinates");
  for (int j = 0; j < b.mode_count; ++j) {
    const double c = b.shapes.col(j).dot(b0.shapes.col(j));
    const double mac = c * c / (b.shapes.col(j).squaredNorm() * b0.shapes.col(j).squaredNorm());
    if (mac < 0.5)
      throw ConvergenceError(fmt::format("sensitivities: mode {} ({}) of the rebuilt basis does not continue the "
                                         "baseline's (MAC {:.2f}): modes cross; use a fixed-basis method",
                                         j + 1, b0.labels[j], mac));
    if (c < 0) b.shapes.col(j) *= -1.0;
  }
  return std::make_shared<ModalBlade>(blade->model(), std::move(b));
}

// The outputs of a solution with its extra outputs (empty without them), stacked.
struct StackedOutputs {
  Eigen::VectorXd flight, extra;
};
using ExtraOutputs = std::function<Eigen::VectorXd(const ForwardFlightResult&)>;
StackedOutputs stacked(const ForwardFlightResult& r, const ExtraOutputs& extra) {
  return {flight_outputs(r).vector(), extra ? extra(r) : Eigen::VectorXd()};
}

// The outputs of the state (Y, u) of a blade: the forward-flight result filled there, so that the
// outputs are computed exactly as solve_forward_flight computes them.
StackedOutputs outputs_at(const std::shared_ptr<ModalBlade>& blade, const CoupledEquations& eq,
                          const ForwardFlightResult& base, const Eigen::VectorXd& Y, const Controls& u,
                          const ExtraOutputs& extra) {
  const CoupledEquations::State s = eq.evaluate(Y, u, false);
  ForwardFlightResult r;
  r.condition = eq.condition();
  r.rotor = hover::rotor_parameters(blade->model());
  r.blade = blade;
  r.harmonics = base.harmonics, r.azimuths = base.azimuths;
  fill_flight_result(r, eq.balance(), Y, u, s.hb, s.in.flap_1c, s.in.flap_1s);
  return stacked(r, extra);
}

// The direct method: one Jacobian at the baseline, then per parameter dF/dp and the outputs'
// directional differences, the blades of p +- h on their own bases (rebuild) or on the baseline's.
class DirectSensitivity {
 public:
  DirectSensitivity(const ForwardFlightResult& base, bool rebuild, const ModalBasisOptions& bo,
                    ExtraOutputs extra)
      : base_(base),
        rebuild_(rebuild),
        basis_options_(bo),
        hb_(base.blade->modes(), base.harmonics, base.azimuths, base.blade->model().input().rotor.blades),
        blade_(*base.blade),
        eq_(blade_, base.condition, hb_),
        Y_(hb_.stacked(base.response)),
        extra_(std::move(extra)) {
    CoupledEquations::State s = eq_.evaluate(Y_, base.controls, true);
    lu_.compute(eq_.jacobian(Y_, base.controls, s, true));
  }

  // d (flight outputs, extra outputs) / dp by the stencil (offsets k_i h, weights w_i / h); const
  // and on blades of its own: parameters may be differentiated on several threads at once.
  StackedOutputs derivative(const DesignParameter& p, double h, const DifferenceStencil& st) const {
    std::vector<DesignPoint> d;
    std::vector<std::shared_ptr<ModalBlade>> b;
    std::vector<CoupledEquations> e;
    for (double k : st.offsets) d.push_back(p.at(p.value + k * h));
    for (const DesignPoint& di : d) b.push_back(blade_for(di));
    for (std::size_t i = 0; i < d.size(); ++i) e.emplace_back(*b[i], d[i].flight, hb_);
    const Controls& u = base_.controls;
    Eigen::VectorXd dF = Eigen::VectorXd::Zero(Y_.size() + eq_.trim_size());
    for (std::size_t i = 0; i < d.size(); ++i) dF += st.weights[i] / h * e[i].residual(e[i].evaluate(Y_, u, false));
    const Eigen::VectorXd dx = -lu_.solve(dF);
    // the total derivative of the outputs along the tangent (p, x(p))
    const int N = hb_.size();
    const Eigen::VectorXd t = eq_.trim_vector(u), dt = dx.tail(eq_.trim_size());
    StackedOutputs out;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double s = st.offsets[i] * h;
      const StackedOutputs o = outputs_at(b[i], e[i], base_, Y_ + s * dx.head(N), e[i].with_trim(u, t + s * dt), extra_);
      if (i == 0) out = {Eigen::VectorXd::Zero(o.flight.size()), Eigen::VectorXd::Zero(o.extra.size())};
      out.flight += st.weights[i] / h * o.flight;
      out.extra += st.weights[i] / h * o.extra;
    }
    return out;
  }

 private:
  std::shared_ptr<ModalBlade> blade_for(const DesignPoint& d) const {
    return rebuild_ ? blade_on_own_basis(d, base_, basis_options_) : blade_on_basis(d, base_);
  }
  const ForwardFlightResult& base_;
  bool rebuild_;
  ModalBasisOptions basis_options_;
  HarmonicBalance hb_;
  mutable ModalBlade blade_;  // evaluations move its pitch and air
  CoupledEquations eq_;
  Eigen::VectorXd Y_;
  ExtraOutputs extra_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

// The baseline's response on another basis, stacked for the balance.
Eigen::VectorXd response_on(const ModalBasis& to, const ForwardFlightResult& base, const HarmonicBalance& hb) {
  FourierSeries s = base.response;
  s.coefficients = coefficients_on_basis(base.blade->basis(), to, base.response.coefficients);
  return hb.stacked(s);
}

// The finite-difference methods: re-solves of the neighbouring designs warm-started from the
// baseline's solution, on its basis or on their own.
StackedOutputs resolved_outputs(const DesignPoint& d, const ForwardFlightResult& base, const SensitivityOptions& o,
                                numerics::Convergence& convergence) {
  ForwardFlightOptions fo = o.flight;
  fo.harmonics = base.harmonics, fo.azimuths = base.azimuths;
  fo.tolerance = o.resolve_tolerance;
  fo.continuation = false;
  fo.progress = nullptr;
  const int nb = d.structure.rotor.blades;
  const HarmonicBalance hb(base.blade->modes(), base.harmonics, base.azimuths, nb);
  if (o.method == SensitivityMethod::fixed_basis_fd) {
    const ForwardFlightResult r = solve_forward_flight_from(blade_on_basis(d, base), d.flight, fo,
                                                            hb.stacked(base.response), base.controls, base.rigid_start);
    convergence = r.convergence;
    return stacked(r, o.extra_outputs);
  }
  // rebuilt: the reference and the modes of the design itself, as solve_forward_flight builds them
  if (!d.structure.aero.enabled) throw ConvergenceError("forward flight needs the blade's aerodynamics (an `aero` block)");
  const FlightReference ref = flight_reference(d.structure, d.flight);
  const auto blade = reference_blade(d.structure, ref, o.flight.basis);
  if (blade->modes() != base.blade->modes())
    throw ConvergenceError("sensitivities: the rebuilt basis has another number of coordinates");
  const ForwardFlightResult r =
      solve_forward_flight_from(blade, d.flight, fo, response_on(blade->basis(), base, hb), base.controls, ref.rigid_start);
  convergence = r.convergence;
  return stacked(r, o.extra_outputs);
}

}  // namespace

DifferenceStencil difference_stencil(const DesignParameter& p, double h) {
  // whether p.value + k h is a design at all: the case's own checks decide (InputError)
  auto inside = [&](double k, std::string& why) {
    try {
      (void)p.at(p.value + k * h);
      return true;
    } catch (const InputError& e) {
      why = e.what();
      return false;
    }
  };
  std::string up, down, far;
  const bool has_up = inside(1.0, up), has_down = inside(-1.0, down);
  if (has_up && has_down) return {"central", "", {1.0, -1.0}, {0.5, -0.5}};
  // second-order one-sided: f'(x) = (-3 f(x) + 4 f(x + h) - f(x + 2 h)) / 2h
  if (has_up && inside(2.0, far))
    return {"forward", fmt::format("{} - {:g} is outside the case's domain: {}", p.name, h, down), {0.0, 1.0, 2.0},
            {-1.5, 2.0, -0.5}};
  if (has_down && inside(-2.0, far))
    return {"backward", fmt::format("{} + {:g} is outside the case's domain: {}", p.name, h, up), {0.0, -1.0, -2.0},
            {1.5, -2.0, 0.5}};
  throw std::invalid_argument(fmt::format(
      "sensitivity to {}: no difference fits in the case's domain at {:g} with the step {:g} (value + step{}; "
      "value - step{})",
      p.name, p.value, h, has_up ? ": inside, + 2 step: " + far : ": " + up, has_down ? ": inside, - 2 step: " + far : ": " + down));
}

double difference_step(const DesignParameter& p) {
  if (p.step > 0.0) return p.step;
  return kRelativeStep * (p.value != 0.0 ? std::abs(p.value) : p.zero_scale);
}

const std::vector<std::string>& FlightOutputs::names() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v = {"collective", "cyclic_cos", "cyclic_sin", "shaft_angle", "inflow",
                                  "thrust_coefficient", "flap_1c", "flap_1s"};
    for (const char* l : kLoadNames) v.push_back(std::string(l) + "_cos"), v.push_back(std::string(l) + "_sin");
    v.push_back("objective");
    return v;
  }();
  return n;
}

Eigen::VectorXd FlightOutputs::vector() const {
  Eigen::VectorXd v(kSize);
  const Controls& u = controls;
  v.head<8>() << u.collective, u.cyclic_cos, u.cyclic_sin, u.shaft_angle, u.inflow, thrust_coefficient, flap_1c, flap_1s;
  for (int k = 0; k < 6; ++k) v(8 + 2 * k) = hub_cos(k), v(9 + 2 * k) = hub_sin(k);
  v(20) = objective;
  return v;
}

FlightOutputs FlightOutputs::from_vector(const Eigen::VectorXd& v) {
  FlightOutputs o;
  o.controls = {v(0), v(1), v(2), v(3), v(4)};
  o.thrust_coefficient = v(5), o.flap_1c = v(6), o.flap_1s = v(7);
  for (int k = 0; k < 6; ++k) o.hub_cos(k) = v(8 + 2 * k), o.hub_sin(k) = v(9 + 2 * k);
  o.objective = v(20);
  return o;
}

FlightOutputs flight_outputs(const ForwardFlightResult& r) {
  FlightOutputs o;
  o.controls = r.controls;
  o.thrust_coefficient = r.thrust_coefficient;
  o.flap_1c = r.flap_1c, o.flap_1s = r.flap_1s;
  const HubLoadHarmonic& h = r.hub.harmonic(r.hub.blades);
  o.hub_cos << h.cosine.head<3>() / r.force_scale, h.cosine.tail<3>() / r.moment_scale;
  o.hub_sin << h.sine.head<3>() / r.force_scale, h.sine.tail<3>() / r.moment_scale;
  o.objective = vibration_objective(r);
  return o;
}

SensitivityMethod sensitivity_method(const std::string& name) {
  if (name == "direct") return SensitivityMethod::direct;
  if (name == "direct-fixed-basis") return SensitivityMethod::direct_fixed_basis;
  if (name == "fixed-basis-fd") return SensitivityMethod::fixed_basis_fd;
  if (name == "rebuilt-basis-fd") return SensitivityMethod::rebuilt_basis_fd;
  throw std::invalid_argument("unknown sensitivity method `" + name +
                              "` (direct, direct-fixed-basis, fixed-basis-fd, rebuilt-basis-fd)");
}

std::string sensitivity_method_name(SensitivityMethod m) {
  switch (m) {
    case SensitivityMethod::direct: return "direct";
    case SensitivityMethod::direct_fixed_basis: return "direct-fixed-basis";
    case SensitivityMethod::fixed_basis_fd: return "fixed-basis-fd";
    case SensitivityMethod::rebuilt_basis_fd: return "rebuilt-basis-fd";
  }
  return "";
}

FlightSensitivity flight_sensitivities(const ForwardFlightResult& base, const std::vector<DesignParameter>& params,
                                       const SensitivityOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  FlightSensitivity out;
  out.method = o.method;
  out.baseline = flight_outputs(base);
  if (o.extra_outputs && o.extra_at_baseline) out.extra_baseline = o.extra_outputs(base);
  out.convergence = base.convergence;
  std::unique_ptr<DirectSensitivity> direct;
  if (o.method == SensitivityMethod::direct || o.method == SensitivityMethod::direct_fixed_basis)
    direct = std::make_unique<DirectSensitivity>(base, o.method == SensitivityMethod::direct, o.flight.basis,
                                                 o.extra_outputs);
  out.setup_seconds = seconds_since(t0);
  out.parameters.resize(params.size());
  auto differentiate = [&](std::size_t j) {
    const DesignParameter& p = params[j];
    const auto t1 = std::chrono::steady_clock::now();
    ParameterSensitivity& ps = out.parameters[j];
    ps.name = p.name, ps.value = p.value;
    StackedOutputs d;
    ps.step = (direct ? 1.0 : o.resolve_step_factor) * difference_step(p);
    const DifferenceStencil st = difference_stencil(p, ps.step);
    ps.difference = st.kind, ps.difference_reason = st.reason;
    if (direct) {
      d = direct->derivative(p, ps.step, st);
    } else {
      for (std::size_t i = 0; i < st.offsets.size(); ++i) {
        numerics::Convergence ci;
        const StackedOutputs f = resolved_outputs(p.at(p.value + st.offsets[i] * ps.step), base, o, ci);
        // the re-solve that is further from its tolerance
        if (!ps.convergence || ci.residual / std::max(ci.tolerance, 1e-300) >=
                                   ps.convergence->residual / std::max(ps.convergence->tolerance, 1e-300))
          ps.convergence = ci;
        if (i == 0) d = {Eigen::VectorXd::Zero(f.flight.size()), Eigen::VectorXd::Zero(f.extra.size())};
        d.flight += st.weights[i] / ps.step * f.flight;
        d.extra += st.weights[i] / ps.step * f.extra;
      }
    }
    ps.derivative = FlightOutputs::from_vector(d.flight);
    ps.extra = d.extra;
    ps.seconds = seconds_since(t1);
  };
  parallel_for(int(params.size()), o.threads, [&](int j) { differentiate(std::size_t(j)); });
  if (o.progress)
    for (const ParameterSensitivity& ps : out.parameters)
      o.progress(fmt::format("  sensitivity to {} ({}, {} difference, step {:.3g}): d collective {:.4e} deg, d objective {:.4e}; {:.2f} s",
                             ps.name, sensitivity_method_name(o.method), ps.difference, ps.step,
                             ps.derivative.controls.collective / kDeg, ps.derivative.objective, ps.seconds));
  out.seconds = seconds_since(t0);
  return out;
}

}  // namespace rota::flight
