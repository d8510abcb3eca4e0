#include "rota/flight/flight_warnings.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rota/aero/airfoil.hpp"

namespace rota::flight {

std::vector<std::string> flight_warnings(const ForwardFlightResult& r) {
  constexpr double kDeg = M_PI / 180.0;
  std::vector<std::string> w;
  if (r.max_angle_of_attack_deg > aero::kStallWarningDeg)
    w.push_back(fmt::format("the angle of attack reaches {:.1f} deg over the disk: the linear lift has no stall, so "
                            "lift and damping there are overestimated",
                            r.max_angle_of_attack_deg));
  if (std::abs(r.controls.collective) > kImplausibleCollectiveDeg * kDeg)
    w.push_back(fmt::format("the trimmed collective is {:.1f} deg: no rotor flies there; check the blade's "
                            "stiffnesses and the flight condition",
                            r.controls.collective / kDeg));
  double twist = 0.0;
  for (const TipSample& t : r.tip) twist = std::max(twist, std::abs(t.twist));
  if (twist > kImplausibleTipTwistDeg * kDeg)
    w.push_back(fmt::format("the tip twists elastically by up to {:.1f} deg over the revolution: check the "
                            "torsional stiffness (GJ) of the blade",
                            twist / kDeg));
  return w;
}

}  // namespace rota::flight
