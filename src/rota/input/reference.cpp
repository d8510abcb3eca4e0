// Reporting a section's matrices about another reference point and axes.
#include "rota/input/reference.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "rota/section/section_properties.hpp"

namespace rota::input {
namespace {

bool is_one_of(const std::vector<std::string>& names, const std::string& s) {
  return std::find(names.begin(), names.end(), s) != names.end();
}

// The whole of `s` as a finite number.
bool parse_number(const std::string& s, double& x) {
  const char* begin = s.c_str();
  char* end = nullptr;
  x = std::strtod(begin, &end);
  return end != begin && *end == '\0' && std::isfinite(x);
}

}  // namespace

const std::vector<std::string> kReferencePoints = {"origin", "shear_center", "tension_center", "mass_center"};
const std::vector<std::string> kReferenceAxes = {"section", "principal"};

void set_point(Reference& ref, const std::string& text) {
  if (is_one_of(kReferencePoints, text)) {
    ref.point = text;
    return;
  }
  const auto comma = text.find(',');
  double x2 = 0, x3 = 0;
  if (comma == std::string::npos || !parse_number(text.substr(0, comma), x2) ||
      !parse_number(text.substr(comma + 1), x3)) {
    throw std::invalid_argument(
        fmt::format("must be origin, shear_center, tension_center, mass_center or X2,X3 (two numbers), got `{}`", text));
  }
  ref.point = "given";
  ref.at = {x2, x3};
}

void set_axes(Reference& ref, const std::string& text) {
  if (is_one_of(kReferenceAxes, text)) {
    ref.axes = text;
    return;
  }
  if (!parse_number(text, ref.angle_deg)) {
    throw std::invalid_argument(fmt::format("must be section, principal or an angle in degrees, got `{}`", text));
  }
  ref.axes = "angle";
}

std::optional<std::string> far_reference_point(const Reference& ref, const Eigen::Vector2d& lo,
                                               const Eigen::Vector2d& hi) {
  if (ref.point != "given") return std::nullopt;
  const double size = (hi - lo).maxCoeff();
  const double distance = (ref.at - 0.5 * (lo + hi)).stableNorm();  // no overflow for 1e308
  if (size > 0 && distance <= kMaxReferenceDistance * size) return std::nullopt;
  return fmt::format("the reference point [{:g}, {:g}] is {:.3g} from the section, more than {:g} times its size "
                     "{:.3g}: the matrices about it would lose every digit; give a point near the section",
                     ref.at.x(), ref.at.y(), distance, kMaxReferenceDistance, size);
}

ResolvedReference resolve(const Reference& ref, const section::SectionResult& r) {
  ResolvedReference out{ref.point, ref.at, 0.0};
  if (ref.point == "origin") out.point.setZero();
  else if (ref.point == "shear_center") out.point = r.shear_center;
  else if (ref.point == "tension_center") out.point = r.tension_center;
  else if (ref.point == "mass_center") out.point = r.mass_center;
  if (ref.axes == "principal") out.axes_deg = r.principal_axis_deg;
  else if (ref.axes == "angle") out.axes_deg = ref.angle_deg;
  return out;
}

MatricesAbout matrices_about(const section::SectionResult& r, const ResolvedReference& ref) {
  MatricesAbout m;
  m.reference = ref;
  m.stiffness = section::transform_stiffness(r.stiffness, ref.point, ref.axes_deg);
  // The compliance maps resultants to strains, psi' = P psi: F' = P F P^T, with no inversion.
  const section::Matrix6 P = section::strain_transformation(ref.point, ref.axes_deg);
  m.compliance = P * r.compliance * P.transpose();
  m.stiffness_4x4 = section::classical_stiffness(m.compliance);
  m.mass_matrix = section::transform_mass(r.mass_matrix, ref.point, ref.axes_deg);
  return m;
}

}  // namespace rota::input
