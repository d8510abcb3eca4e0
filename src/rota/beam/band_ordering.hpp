#pragma once
// The blade's free dofs in the order of the elements that hold them, the order in which its
// tangent matrices are banded (numerics/banded_solver.hpp): each dof couples only with dofs a
// few places away.
#include <vector>

#include "rota/beam/blade_model.hpp"

namespace rota::beam {

// position -> dof
std::vector<int> element_band_ordering(const BladeModel& model);

}  // namespace rota::beam
