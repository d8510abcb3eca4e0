#pragma once
// The reference point and axes about which a section's matrices are reported: the `reference`
// key of a section in the case file, overridden by `rota section --about POINT --axes AXES`.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "rota/section/section_solver.hpp"

namespace rota::input {

// As requested, before the section is solved (the centres are not known yet).
struct Reference {
  std::string point = "origin";  // a name of kReferencePoints, or "given" for the coordinates `at`
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  std::string axes = "section";  // a name of kReferenceAxes, or "angle" for `angle_deg`
  double angle_deg = 0.0;
};

extern const std::vector<std::string> kReferencePoints;  // origin, shear_center, tension_center, mass_center
extern const std::vector<std::string> kReferenceAxes;    // section, principal

// The command-line forms: POINT is a name or "X2,X3", AXES a name or an angle in degrees.
// Each throws std::invalid_argument with a message for the user.
void set_point(Reference& ref, const std::string& text);
void set_axes(Reference& ref, const std::string& text);

// A given point farther from the section (the centre of its bounding box lo..hi) than
// kMaxReferenceDistance times its size is refused: the matrices about it would lose every digit,
// or overflow to infinities and NaNs. The reason, for a point too far; nothing for a named one.
constexpr double kMaxReferenceDistance = 1e6;
std::optional<std::string> far_reference_point(const Reference& ref, const Eigen::Vector2d& lo,
                                               const Eigen::Vector2d& hi);

// A reference made concrete with the section's result.
struct ResolvedReference {
  std::string name;  // the point's name, as in Reference::point
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // in section coordinates
  double axes_deg = 0.0;  // rotation of the reference axes from x2 toward x3
};
ResolvedReference resolve(const Reference& ref, const section::SectionResult& result);

// The reported matrices of a result, about a resolved reference.
struct MatricesAbout {
  ResolvedReference reference;
  section::Matrix6 stiffness, compliance, mass_matrix;
  section::Matrix4 stiffness_4x4;
};
MatricesAbout matrices_about(const section::SectionResult& result, const ResolvedReference& ref);

}  // namespace rota::input
