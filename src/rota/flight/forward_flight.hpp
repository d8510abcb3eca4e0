#pragma once
// Forward flight (docs/theory-forward-flight.md §5): the coupled trim and periodic aeroelastic response of the
// blade by harmonic balance in a basis of its rotating modes, solved together with the trim
// equations by Newton's method, started from a rigid-blade trim; then the hub loads of the N_b
// blades by force summation and the tip response.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rota/beam/blade_input.hpp"
#include "rota/flight/flight.hpp"
#include "rota/flight/harmonic_balance.hpp"
#include "rota/flight/hub_loads.hpp"
#include "rota/flight/modal_blade.hpp"
#include "rota/flight/rigid_trim.hpp"
#include "rota/flight/trim_equations.hpp"
#include "rota/hover/rotor_parameters.hpp"
#include "rota/numerics/convergence.hpp"

namespace rota::flight {

constexpr int kDirectStallIterations = 6;
constexpr double kTrimTrust = 0.05;
// The continuation's intermediate steps (each only the start of the next) stop at this |f|.
constexpr double kContinuationTolerance = 1e-6;

struct ForwardFlightOptions {
  ModalBasisOptions basis;  // 8 modes by default
  int harmonics = 6;               // N_h
  int azimuths = 0;                // sampling points of the balance; 0: default_azimuths
  int max_iterations = 30;         // Newton iterations (each continuation step)
  double tolerance = 1e-9;         // |f| relative to the forcing, and the trim equations (coefficients)
  bool continuation = true;        // when the direct solution fails: step the advance ratio up from hover
  // A solve is given up when the square root of its merit has not halved in this many
  // iterations (0: never, it runs to max_iterations). solve_forward_flight's direct attempt, which
  // has the continuation to fall back on, uses kDirectStallIterations: a stalled Newton from a
  // poor start costs more than the continuation does.
  int stall_iterations = 0;
  // A trust region on the trim variables (angles in rad, the inflow) in a solve from rest: a Newton
  // step moving any by more than this is scaled down to it (0: whole steps). The linearized trim
  // can be poor far from the solution; solve_forward_flight's second direct attempt uses
  // kTrimTrust (2.9 deg).
  double trim_trust = 0.0;
  std::function<void(const std::string&)> progress;  // one line per iteration
  int threads = 1;  // for the blade evaluations at the azimuths (the results do not depend on it)
};

struct TipSample {
  double psi = 0.0;
  double lag = 0.0, flap = 0.0, twist = 0.0;  // u2, u3 (blade frame) and elastic twist at the tip
};

struct ForwardFlightResult {
  FlightCondition condition;
  Controls controls;     // trimmed
  Controls rigid_start;  // the rigid-blade trim it started from
  double thrust_coefficient = 0.0, ct_over_sigma = 0.0;
  double flap_1c = 0.0, flap_1s = 0.0;  // tip flap deflection harmonics / (R - e)
  hover::RotorParameters rotor;
  std::shared_ptr<ModalBlade> blade;  // the modal blade (for Floquet)
  FourierSeries response;             // modal coordinates against azimuth
  HubLoads hub;
  double reference_mass_per_length = 0.0;    // m0: the blade's mean mass per length
  double max_angle_of_attack_deg = 0.0;      // over the disk (24 azimuths), outboard of 25 % R
  double force_scale = 0.0, moment_scale = 0.0;  // m0 Omega^2 R^2, m0 Omega^2 R^3
  std::vector<TipSample> tip;
  int iterations = 0, continuation_steps = 0, harmonics = 0, azimuths = 0;
  std::vector<double> residual_history;      // max |f| / forcing after each iteration
  std::vector<double> trim_residual_history; // max |trim equations|
  numerics::Convergence convergence;                   // of the last coupled solution (max |f| / forcing or |trim|)
};

// The vibration objective of docs/theory-optimization.md in its default form: the N_b/rev hub shears and
// moments, nondimensional, J = sqrt(Fx^2 + Fy^2 + Fz^2) + sqrt(Mx^2 + My^2 + Mz^2).
double vibration_objective(const ForwardFlightResult& r);

// Throws ConvergenceError when the coupled trim and response cannot be found.
ForwardFlightResult solve_forward_flight(const beam::StructuralCase& c, const FlightCondition& fc,
                                         const ForwardFlightOptions& o = {});

// The coupled equations of forward flight for one modal blade and flight condition: the unknowns
// x = (Y, the trim kind's unknowns), the residual F = (harmonic-balance f, trim equations). Used by
// the Newton solution (solve_coupled) and by the sensitivities (flight_sensitivity.hpp). Everything
// the equations take from the design is read from the blade: the coefficient scales, the tip flap
// deflection per mode, the solidity.
class CoupledEquations {
 public:
  CoupledEquations(ModalBlade& blade, const FlightCondition& fc, const HarmonicBalance& hb);

  struct State {
    HarmonicBalanceEvaluation hb;
    TrimInputs in;
    Eigen::VectorXd trim;  // the trim equations' residuals
  };
  // With derivatives: hb.d_residual and hb.d_mean_hub (the blade-blade and trim-blade blocks).
  State evaluate(const Eigen::VectorXd& Y, const Controls& u, bool derivatives) const;
  // dF/dx at (Y, u), s the state there (its derivatives computed first when it lacks them):
  // blade-blade exact (AD); blade-trim and trim-trim by forward differences in the controls from
  // the state (they enter through the blade frame's geometry); trim-blade exact (linear in the loads).
  // central: central differences for those columns (nt more evaluations; the sensitivities'
  // accuracy: forward ones are accurate to ~1e-6, enough for Newton's steps).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& Y, const Controls& u, State& s, bool central = false) const;
  // F = (f, trim equations) of a state.
  Eigen::VectorXd residual(const State& s) const;

  int size() const { return hb_.size() + trim_size(); }  // of x and F
  int trim_size() const { return int(unknowns_.size()); }
  const std::vector<int>& unknowns() const { return unknowns_; }  // TrimVariable of each trim unknown
  Eigen::VectorXd trim_vector(const Controls& u) const;  // the trim unknowns of u
  Controls with_trim(const Controls& u, const Eigen::VectorXd& t) const;  // u, its unknowns set to t
  double thrust_coefficient(const State& s) const { return s.in.hub_coefficients(2); }
  ModalBlade& blade() const { return blade_; }
  const HarmonicBalance& balance() const { return hb_; }
  const FlightCondition& condition() const { return fc_; }

 private:
  ModalBlade& blade_;
  FlightCondition fc_;
  const HarmonicBalance& hb_;
  std::vector<int> unknowns_;
  double force_scale_ = 1.0, moment_scale_ = 1.0;  // rho pi R^2 (Omega R)^2 and that times R
  Eigen::VectorXd tip_flap_;                        // tip flap deflection / (R - e) per coordinate
  double solidity_ = 0.0;
};

// The reference of forward flight for a design: the rigid-blade trim it starts from, and the
// blade model about which the modes are computed (the hover equilibrium's at the rigid trim's
// collective and inflow; forward flight sets the pitch and the inflow at each azimuth).
struct FlightReference {
  RigidTrimInputs rigid;
  Controls rigid_start;
  hover::RotorParameters rotor;
};
FlightReference flight_reference(const beam::StructuralCase& c, const FlightCondition& fc);
// The blade model of a design set up as the hover reference is (collective and inflow of `at`).
beam::BladeModel reference_model(const beam::StructuralCase& c, const Controls& at);
// The modal blade of forward flight: the hover equilibrium at the reference's rigid collective and
// inflow, and the rotating modes in vacuo about it.
std::shared_ptr<ModalBlade> reference_blade(const beam::StructuralCase& c, const FlightReference& ref,
                                                   const ModalBasisOptions& o);

// The forward flight of a given modal blade from a given start: the coupled solution (without
// continuation) and the result's loads and response. `rigid_start` only fills the result's field.
// For re-solves of neighbouring designs warm-started from a solution (flight_sensitivity.hpp).
ForwardFlightResult solve_forward_flight_from(std::shared_ptr<ModalBlade> blade,
                                              const FlightCondition& fc, const ForwardFlightOptions& o,
                                              Eigen::VectorXd Y, Controls u, const Controls& rigid_start);

// The result's response, thrust, hub loads, scales and tip response at the state (Y, u) of its
// blade (r.blade, r.condition, r.harmonics and r.azimuths set): what solve_forward_flight reports
// after the coupled solution. `at` is the balance's evaluation there, flap_1c/1s the tip flapping.
void fill_flight_result(ForwardFlightResult& r, const HarmonicBalance& hb, const Eigen::VectorXd& Y,
                        const Controls& u, const HarmonicBalanceEvaluation& at, double flap_1c, double flap_1s);

// The coupled Newton solution for a given modal blade from given controls and harmonics (used by
// solve_forward_flight and by the continuation); Y and u are updated in place.
struct CoupledSolution {
  int iterations = 0;
  std::vector<double> residual_history, trim_residual_history;
  HarmonicBalanceEvaluation last;
  double flap_1c = 0.0, flap_1s = 0.0;
  numerics::Convergence convergence;
};
CoupledSolution solve_coupled(ModalBlade& blade, const FlightCondition& fc, const HarmonicBalance& hb,
                              Eigen::VectorXd& Y, Controls& u, const ForwardFlightOptions& o);

}  // namespace rota::flight
