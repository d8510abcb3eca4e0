#pragma once
// Free vibration of the rotating blade about its static equilibrium: the equations linearized
// there, M q'' + G q' + K q = 0 with the Coriolis (gyroscopic) G and the centrifugal terms in K.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "rota/structure/static_equilibrium.hpp"

namespace rota::structure {

struct Participation {
  double flap = 0, lag = 0, torsion = 0, axial = 0;  // kinetic-energy shares, sum 1
};

struct ModeShapeAtNode {
  double r = 0, s = 0;
  double flap = 0, lag = 0, torsion = 0, axial = 0;  // w, v, phi, u (element frame), normalized
};

struct Mode {
  double frequency_hz = 0.0;
  double frequency_per_rev = 0.0;  // 0 when the rotor does not turn
  std::string label;               // "1F", "1L", "1T", "1A", ... by kinetic-energy participation
  Participation participation;
  Eigen::VectorXd shape;           // global dofs, max |flap, lag, torsion| displacement = 1
  std::vector<ModeShapeAtNode> nodes;
};

struct ModesOptions {
  int count = 10;
  bool gyroscopic = true;  // include the Coriolis coupling (complex eigenproblem, reduced basis)
};

struct ModesResult {
  StaticResult equilibrium;
  std::vector<Mode> modes;  // ascending frequency
};

ModesResult solve_modes(const beam::BladeModel& model, const ModesOptions& options = {});

// Frequencies and mode data from given linearized matrices (used by solve_modes and the fan).
std::vector<Mode> modes_from_tangents(const beam::BladeModel& model, const beam::Tangents& t,
                                      const ModesOptions& options);

}  // namespace rota::structure
