#pragma once
// Forward flight (MODEL.md 9.5-9.8): the coupled trim and periodic aeroelastic response of the
// blade by harmonic balance in a basis of its rotating modes, solved together with the trim
// equations by Newton's method, started from a rigid-blade trim; then the hub loads of the N_b
// blades by force summation and the tip response.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rota/analysis/harmonic_balance.hpp"
#include "rota/analysis/rotor_parameters.hpp"
#include "rota/beam/blade_input.hpp"
#include "rota/rotor/flight.hpp"
#include "rota/rotor/hub_loads.hpp"
#include "rota/rotor/modal_blade.hpp"

namespace rota::analysis {

struct ForwardFlightOptions {
  rotor::ModalBasisOptions basis;  // 8 modes by default
  int harmonics = 6;               // N_h
  int azimuths = 0;                // sampling points of the balance; 0: default_azimuths
  int max_iterations = 30;         // Newton iterations (each continuation step)
  double tolerance = 1e-9;         // |f| relative to the forcing, and the trim equations (coefficients)
  bool continuation = true;        // when the direct solution fails: step the advance ratio up from hover
  std::function<void(const std::string&)> progress;  // one line per iteration
};

struct TipSample {
  double psi = 0.0;
  double lag = 0.0, flap = 0.0, twist = 0.0;  // u2, u3 (blade frame) and elastic twist at the tip
};

struct ForwardFlightResult {
  rotor::FlightCondition condition;
  rotor::Controls controls;     // trimmed
  rotor::Controls rigid_start;  // the rigid-blade trim it started from
  double thrust_coefficient = 0.0, ct_over_sigma = 0.0;
  double flap_1c = 0.0, flap_1s = 0.0;  // tip flap deflection harmonics / (R - e)
  RotorParameters rotor;
  std::shared_ptr<rotor::ModalBlade> blade;  // the modal blade (for Floquet)
  rotor::FourierSeries response;             // modal coordinates against azimuth
  rotor::HubLoads hub;
  double reference_mass_per_length = 0.0;    // m0: the blade's mean mass per length
  double force_scale = 0.0, moment_scale = 0.0;  // m0 Omega^2 R^2, m0 Omega^2 R^3
  std::vector<TipSample> tip;
  int iterations = 0, continuation_steps = 0, harmonics = 0, azimuths = 0;
  std::vector<double> residual_history;      // max |f| / forcing after each iteration
  std::vector<double> trim_residual_history; // max |trim equations|
};

// Throws ConvergenceError when the coupled trim and response cannot be found.
ForwardFlightResult solve_forward_flight(const beam::StructuralCase& c, const rotor::FlightCondition& fc,
                                         const ForwardFlightOptions& o = {});

// The coupled Newton solution for a given modal blade from given controls and harmonics (used by
// solve_forward_flight and by the continuation); Y and u are updated in place.
struct CoupledSolution {
  int iterations = 0;
  std::vector<double> residual_history, trim_residual_history;
  HarmonicBalanceEvaluation last;
  double flap_1c = 0.0, flap_1s = 0.0;
};
CoupledSolution solve_coupled(rotor::ModalBlade& blade, const rotor::FlightCondition& fc, const HarmonicBalance& hb,
                              Eigen::VectorXd& Y, rotor::Controls& u, const ForwardFlightOptions& o);

}  // namespace rota::analysis
