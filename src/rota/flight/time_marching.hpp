#pragma once
// The periodic forced response in forward flight by marching the nonlinear modal equations in
// azimuth (trim held fixed): an independent check of the harmonic balance, which finds the same
// periodic solution without marching. The periodic state is found by shooting (Newton on the
// state at psi = 0, the Floquet monodromy its Jacobian) or by the plain march, revolution after
// revolution until one repeats the last (as slow as the least damped mode decays).
// RK4 on the first-order form x = (y, y'), x' = (y', y''), with y'' solved from f(y, y', y'') = 0
// at every stage: f is affine in y'', so y'' <- y'' - M_r^-1 f converges to it with the modal mass
// M_r of the revolution's start (M changes little along a revolution: apparent mass, nonlinear
// inertia), at a rate |I - M_r^-1 M(psi)| per iteration.
#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <vector>

#include "rota/flight/fourier_series.hpp"
#include "rota/flight/hub_loads.hpp"
#include "rota/flight/modal_blade.hpp"
#include "rota/numerics/convergence.hpp"

namespace rota::flight {

// rk4: explicit, fourth order, its step bound by the fastest coordinate (the axial dofs: hundreds
// per rev); newmark: the generalized-alpha member of the Newmark family (rho_inf = 0.5), implicit,
// second order, unconditionally stable and dissipative at high frequency, Newton on y'' with its
// Jacobian refreshed every `jacobian_interval` steps: the one for a basis with the axial dofs.
enum class TimeScheme { rk4, newmark };

// shooting: a few revolutions whatever the damping; march: the transient left to decay.
enum class PeriodicSolver { shooting, march };

struct TimeMarchingOptions {
  TimeScheme scheme = TimeScheme::rk4;
  int jacobian_interval = 8;  // newmark: steps between Jacobian refreshes (and when Newton stalls)
  // RK4 steps per revolution; 0: the Floquet rule (automatic_steps_per_rev: the fastest
  // mode of the system at the start, axial dofs included; an explicit method must resolve it),
  // rounded up to a multiple of load_samples (so that the load samples fall on steps).
  int steps_per_rev = 0;
  PeriodicSolver solver = PeriodicSolver::shooting;
  int max_revolutions = 200;     // in all (shooting: the trial revolutions included)
  int max_shooting_iterations = 20;
  // periodicity: |x(2 pi (r + 1)) - x(2 pi r)|_inf <= tolerance |x|_inf + absolute_tolerance, x = (y, y')
  double tolerance = 1e-8;
  double absolute_tolerance = 1e-12;
  int harmonics = 8;        // of the FourierSeries fitted to the last revolution
  int load_samples = 24;    // root loads at psi_i = 2 pi i / n; a multiple of the blade count
  // the y'' solve: |M_r^-1 f|_inf <= acceleration_tolerance (|y''|_inf + |y|_inf) ends the iteration
  double acceleration_tolerance = 1e-11;
  int max_acceleration_iterations = 30;
  std::function<void(int revolution, double periodicity_error)> progress;
};

struct TimeMarchingResult {
  FourierSeries response;          // y(psi) of the last revolution
  std::vector<Eigen::VectorXd> samples;   // y at psi_k = 2 pi k / steps_per_rev, last revolution (refits)
  std::vector<Load6> root;         // one blade's root loads at psi_i = 2 pi i / load_samples (for hub_loads)
  int revolutions = 0;                    // marched
  double periodicity_error = 0.0;         // |x(2 pi) - x(0)|_inf / (|x|_inf + atol / tol) of the last revolution
  std::vector<double> history;            // the same after every revolution (shooting: every accepted iterate)
  std::vector<Eigen::VectorXd> starts;    // x = (y, y') at psi = 0 of every revolution, the first = the initial state
  int shooting_iterations = 0;            // Newton steps taken (shooting)
  int monodromies = 0;                    // Floquet monodromies computed as the shooting Jacobian
  int steps_per_rev = 0;
  int evaluations = 0;                    // ModalBlade::evaluate calls (plain and with derivatives)
  int mass_updates = 0;                   // of them with derivatives (M_r)
  numerics::Convergence convergence;                // of the periodicity error (iterations: revolutions)
};

// From y(0) = y0, y'(0) = 0, or from a periodic series' state at psi = 0. Throws
// rota::ConvergenceError (with a summary of the periodicity error) when the solver does not reach
// the tolerance or the response diverges, std::invalid_argument on inconsistent sizes or samples.
TimeMarchingResult march_to_periodic(ModalBlade& blade, const Controls& controls, double mu,
                                     const Eigen::VectorXd& y0, const TimeMarchingOptions& options = {});
TimeMarchingResult march_to_periodic(ModalBlade& blade, const Controls& controls, double mu,
                                     const FourierSeries& start, const TimeMarchingOptions& options = {});

}  // namespace rota::flight
