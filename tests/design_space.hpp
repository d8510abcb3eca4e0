#pragma once
// The optimizer's design space on the shipped two-cell composite blade
// (examples/forward_flight/composite_two_cell_baseline.yaml, mu = 0.3): the horizontal-wall ply
// angle Lambda_h and the vertical-wall and web ply angle Lambda_v in [-90, 90] deg, the tip sweep
// in [0, 40] deg and the tip anhedral in [-20, 20] deg, sampled by a fixed-seed Latin hypercube.
// Shared by the test that every design trims or says why (tests/verification/
// test_design_space_trim.cpp) and the benchmark that times them (bench/bench_design_space.cpp).
#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

#include "rota/optimize/blade_design.hpp"

namespace rota::test {

inline constexpr unsigned kDesignSpaceSeed = 20261219;

// Each column a random permutation of the n strata, each point uniform in its stratum.
inline std::vector<Eigen::Vector4d> design_space_latin_hypercube(int n, unsigned seed = kDesignSpaceSeed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector4d lo(-90, -90, 0, -20), hi(90, 90, 40, 20);
  std::vector<Eigen::Vector4d> x(static_cast<std::size_t>(n));
  for (int j = 0; j < 4; ++j) {
    std::vector<int> perm(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) perm[std::size_t(i)] = i;
    std::shuffle(perm.begin(), perm.end(), rng);
    for (int i = 0; i < n; ++i) x[std::size_t(i)](j) = lo(j) + (hi(j) - lo(j)) * (perm[std::size_t(i)] + u(rng)) / n;
  }
  return x;
}

// The four variables as case paths (tied as in `rota sweep --param`).
inline std::vector<optimize::DesignVariable> design_space_variables() {
  return {{"lambda_h", "sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle", -90, 90, 0, 18},
          {"lambda_v", "sections.spar.walls.right.1.angle,-sections.spar.walls.left.1.angle,sections.spar.webs.0.plies.*.angle",
           -90, 90, 0, 18},
          {"sweep", "blade.tip.sweep_deg", 0, 40, 0, 4},
          {"anhedral", "blade.tip.anhedral_deg", -20, 20, 0, 4}};
}

}  // namespace rota::test
