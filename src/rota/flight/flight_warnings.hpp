#pragma once
// What a trimmed forward-flight solution shows that its equations cannot: angles of attack
// beyond stall (the linear lift has none), a collective no rotor flies at, an elastic twist that
// only a typing error in the torsional stiffness gives. Warnings, each a sentence that names the
// quantity; the solution itself stands.
#include <string>
#include <vector>

#include "rota/flight/forward_flight.hpp"

namespace rota::flight {

inline constexpr double kImplausibleCollectiveDeg = 30.0;
inline constexpr double kImplausibleTipTwistDeg = 20.0;

std::vector<std::string> flight_warnings(const ForwardFlightResult& r);

}  // namespace rota::flight
