#pragma once
// A uniform blade defined the literature's way: by its rotating fundamental flap, lag and torsion
// frequencies (per rev). The flap, lag and torsion stiffnesses are solved so that the model's
// frequencies are these.
#include <optional>

#include "rota/beam/blade_input.hpp"

namespace rota::structure {

struct UniformTarget {
  double flap_per_rev = 0;     // first flap frequency (per rev)
  double lag_per_rev = 0;      // first lag frequency (per rev)
  double torsion_per_rev = 0;  // first torsion frequency (per rev)
  double mass_per_length = 0;
  double radius_of_gyration = 0;  // polar mass radius of gyration k_m (torsional inertia m k_m^2)
  double axial_to_flap = 0;       // EA / EI_flap ratio (0: 1e4 / R^2 ... chosen so the axial mode is far)
  double k_A = 0;                 // tension-torsion radius (beam::EngineeringProperties::k_A; 0: (EI_flap + EI_lag) / EA)
};

// The case's blade replaced by one uniform section (stations at root and tip) whose EI_flap,
// EI_lag and GJ give the targets. Throws ConvergenceError if they cannot be met.
beam::StructuralCase tune_uniform_blade(const beam::StructuralCase& c, const UniformTarget& t);

}  // namespace rota::structure
