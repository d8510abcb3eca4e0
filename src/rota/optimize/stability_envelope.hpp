#pragma once
// The Kreisselmeier-Steinhauser envelope of a set of values (e.g. the real parts of the Floquet
// exponents): max + ln(sum exp(rho (v_i - max))) / rho. It lies between the largest value and
// that plus ln(n) / rho, and it is smooth where the largest changes from one mode to another,
// where the largest value itself has a kink (a coalescence): an optimizer's gradient stays useful.
#include <vector>

namespace rota::optimize {

double ks_envelope(const std::vector<double>& values, double rho);

}  // namespace rota::optimize
