// Validation: the uniform rotating cantilever of Hamza Cherif & Houmat (ICAS 2004, Table 2),
// consistent with Wright et al. (1982): first flapwise and first chordwise frequencies against
// the nondimensional speed mu = Omega sqrt(m L^4 / EI), zero hub radius, slenderness 70.
// Data: tests/data/beams/rotating_uniform_cantilever.json.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rota/structure/free_vibration.hpp"

using namespace rota;
using namespace rota::beam;

// The reference beam is extensible with slenderness L/r = 70, i.e. EA / EI = 70^2 / L^2: the
// chordwise mode couples through Coriolis forces with the axial motion, which lowers it (up to
// 1.5 % at mu = 10 compared with the inextensible sqrt(omega_flap^2 - Omega^2)). EI, m and L are
// 1; rotary inertia and shear flexibility are made negligible (Euler-Bernoulli reference).
// Tolerance 0.5 % (the target) with 20 elements. Measured: flap within 0.09 %, lag within 0.43 %
// (at mu = 10). Both are below the reference and grow as mu^2 / (EA/EI), which is what linearizing
// about the stretched equilibrium (about 1 % axial strain at mu = 10) instead of the undeformed
// beam would give; we have not confirmed that this is the reference's choice.
TEST(RotatingUniformCantilever, FirstFlapAndLagWithinHalfPercentAtEverySpeed) {
  const auto ref = test::load_json("beams/rotating_uniform_cantilever.json");
  const auto mu = ref["mu"].get<std::vector<double>>();
  const auto flap = ref["first_flapwise"].get<std::vector<double>>();
  const auto lag = ref["first_chordwise"].get<std::vector<double>>();
  EngineeringProperties p;
  p.EA = 70.0 * 70.0;
  p.EI_flap = p.EI_lag = 1.0;
  p.GJ = 1.0;
  p.mass = 1.0;
  p.k_m1 = p.k_m2 = 1e-4;
  for (size_t i = 0; i < mu.size(); ++i) {
    StructuralCase c;
    c.rotor.radius = 1.0;
    c.rotor.root_offset = 0.0;
    c.rotor.rpm = mu[i] * 60.0 / (2.0 * M_PI);  // Omega = mu with unit EI, m, L
    c.blade.elements = 20;
    c.blade.stations = {{0.0, from_engineering(p), "uniform"}};
    const auto modes = structure::solve_modes(BladeModel(c), {6, true}).modes;
    double wf = 0, wl = 0;
    for (const auto& m : modes) {
      if (m.label == "1F") wf = 2 * M_PI * m.frequency_hz;
      if (m.label == "1L") wl = 2 * M_PI * m.frequency_hz;
    }
    EXPECT_LT(test::rel_err(wf, flap[i]), 5e-3) << "mu " << mu[i] << ": flap " << wf << " vs " << flap[i];
    EXPECT_LT(test::rel_err(wl, lag[i]), 5e-3) << "mu " << mu[i] << ": lag " << wl << " vs " << lag[i];
    std::printf("mu %4.1f  flap %.5f (ref %.5f, %+.3f %%)  lag %.5f (ref %.5f, %+.3f %%)\n", mu[i], wf, flap[i],
                100 * (wf / flap[i] - 1), wl, lag[i], 100 * (wl / lag[i] - 1));
  }
}
