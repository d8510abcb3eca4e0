#include "rota/structure/mode_labels.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace rota::structure {

Participation participation(const beam::BladeModel& model, const Eigen::MatrixXd& M, const Eigen::VectorXcd& x) {
  const auto& fields = model.dof_fields();
  auto energy = [&](beam::DofField f) {
    Eigen::VectorXcd xf = Eigen::VectorXcd::Zero(x.size());
    for (int i = 0; i < x.size(); ++i)
      if (fields[i] == f) xf(i) = x(i);
    return std::abs(xf.dot(M * xf));  // x^H M x
  };
  return normalized({energy(beam::DofField::flap), energy(beam::DofField::lag), energy(beam::DofField::torsion),
                     energy(beam::DofField::axial)});
}

Participation normalized(Participation p) {
  const double s = p.flap + p.lag + p.torsion + p.axial;
  if (s > 0) p.flap /= s, p.lag /= s, p.torsion /= s, p.axial /= s;
  return p;
}

char dominant_field(const Participation& p) {
  const double m = std::max({p.flap, p.lag, p.torsion, p.axial});
  return m == p.flap ? 'F' : m == p.lag ? 'L' : m == p.torsion ? 'T' : 'A';
}

std::vector<std::string> numbered_labels(const std::vector<char>& letters) {
  std::map<char, int> count;
  std::vector<std::string> out;
  for (char c : letters) out.push_back(std::to_string(++count[c]) + c);
  return out;
}

}  // namespace rota::structure
