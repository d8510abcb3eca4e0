#pragma once
// The geometry description of a cross section, as read from a case file.
// The io layer fills these; geometry builders (section/build_*.cpp) turn them into a SectionMesh.
#include <Eigen/Dense>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/section/material.hpp"

namespace rota::section {

// One ply of a laminated wall (the io layer expands `repeat`).
struct Ply {
  std::string material;
  double thickness = 0.0;
  double angle_deg = 0.0;  // from x1 toward the wall direction s (see docs/conventions.md)
  SourceLocation where;
};
using Layup = std::vector<Ply>;  // box and tube: from the outer surface inward; contour: from the
                                 // right-hand side of the direction of travel

// Mesh density, common to every section type.
struct MeshDensity {
  int order = 2;                 // 1: 4-node, 2: 8-node serendipity quadrilaterals
  int elements_per_ply = 1;      // through the thickness of each ply
  double element_size = 0.0;     // target element length along walls; 0: automatic
  int divisions = 0;             // rectangle/solid: elements per side (0: automatic)
};

// Thin-walled rectangular box, outer dimensions, optional vertical webs (multi-cell).
struct Web {
  double x2 = 0.0;  // web mid-plane position
  Layup plies;      // from the left face (smaller x2) to the right face
  SourceLocation where;
};
struct BoxSpec {
  double width = 0.0;   // along x2
  double height = 0.0;  // along x3
  Layup top, bottom, left, right;
  std::vector<Web> webs;
};

// Solid rectangle of one material.
struct RectangleSpec {
  double width = 0.0, height = 0.0;
  std::string material;
  double angle_deg = 0.0;  // fibre rotated from x1 toward x2
};

// Thin- or thick-walled circular tube centred at the origin.
struct TubeSpec {
  double outer_radius = 0.0;
  Layup plies;  // from the outer surface inward
};

// A wall given by its mid-line: line segments and circular arcs joined end to end.
struct ContourSegment {
  enum class Kind { line, arc } kind = Kind::line;
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // line
  Eigen::Vector2d center = Eigen::Vector2d::Zero();                               // arc
  double radius = 0.0, from_deg = 0.0, to_deg = 0.0;  // arc, angles from x2 toward x3
  Layup plies;  // centred on the mid-line
  SourceLocation where;
};
struct ContourSpec {
  bool closed = false;
  std::vector<ContourSegment> segments;
};

// A user mesh (1-based node numbers in the file; 0-based here).
struct MeshElementSpec {
  std::vector<int> nodes;
  std::string material;
  double angle_deg = 0.0;  // fibre rotated from x1 toward x2
  SourceLocation where;
};
struct MeshSpec {
  std::vector<Eigen::Vector2d> nodes;
  std::vector<MeshElementSpec> elements;
};

struct SectionSpec {
  std::string name;
  std::variant<BoxSpec, RectangleSpec, TubeSpec, ContourSpec, MeshSpec> geometry;
  MeshDensity mesh;
  SourceLocation where;  // of the section's entry in the case file
};

using MaterialTable = std::map<std::string, Material>;

// Builds the finite-element mesh of a section. Geometry that cannot be meshed (webs outside the
// box, plies thicker than the box, unknown materials, degenerate elements) throws InputError
// located at the offending entry.
struct SectionMesh;
SectionMesh build_section_mesh(const SectionSpec& spec, const MaterialTable& materials);

}  // namespace rota::section
