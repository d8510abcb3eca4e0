#pragma once
// The trim equations of forward flight (docs/theory-forward-flight.md §5) in coefficient form: the mean hub loads
// of the rotor divided by rho pi R^2 (Omega R)^2 (and R for moments), against the helicopter's
// weight and fuselage drag, and the momentum inflow. Which equations and which unknowns depend
// on the kind of trim.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "rota/flight/flight.hpp"
#include "rota/flight/hub_loads.hpp"

namespace rota::flight {

// The five trim variables in a fixed order, and the unknowns of each kind of trim.
enum TrimVariable { kCollective = 0, kCyclicCos, kCyclicSin, kShaftAngle, kInflow, kTrimVariables };
using TrimVector = Eigen::Matrix<double, kTrimVariables, 1>;
TrimVector to_vector(const Controls& u);
Controls from_vector(const TrimVector& v);
std::vector<int> trim_unknowns(TrimKind kind);
std::string trim_variable_name(int v);

struct TrimInputs {
  Load6 hub_coefficients;  // mean hub loads / (rho pi R^2 (Omega R)^2 [R])
  double flap_1c = 0.0, flap_1s = 0.0;  // first harmonics of the tip flap deflection / (R - e)
  double solidity = 0.0;
};

// The residuals of the kind's equations (as many as its unknowns), all in coefficient units.
Eigen::VectorXd trim_residual(const FlightCondition& fc, const Controls& u, const TrimInputs& in);
// Their derivatives with respect to the hub coefficients (columns Fx..Mz) and the two flapping
// harmonics: linear in them, so exact.
Eigen::MatrixXd trim_residual_load_gradient(const FlightCondition& fc, const Controls& u,
                                            const TrimInputs& in);

// The roll angle phi of the helicopter (rad, > 0 toward the advancing side, about the shaft-normal
// x axis) at which the weight balances the rotor's lateral force, W cos(alpha) sin(phi) = -C_Fy: the
// lateral force equation of the propulsive trim, solved in closed form (the rotor's airloads do not
// depend on phi: the helicopter rolls about its flight path). 0 for the other kinds of trim.
double lateral_tilt(const FlightCondition& fc, double shaft_angle, const Load6& hub_coefficients);

// The fuselage drag coefficient D / (rho pi R^2 (Omega R)^2) = (mu / cos alpha)^2 f / (2 pi R^2).
double drag_coefficient(const FlightCondition& fc, double shaft_angle);

}  // namespace rota::flight
