#pragma once
// The finite-element mesh of a beam cross section: what the geometry builders produce and the
// section solver consumes.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "rota/section/material.hpp"

namespace rota::section {

// One isoparametric quadrilateral.
// Node order: corners counter-clockwise (seen from the blade tip: x2 right, x3 up), then for
// 8-node serendipity elements the mid-side nodes of edges 0-1, 1-2, 2-3, 3-0.
struct SectionElement {
  std::vector<int> nodes;       // 0-based indices into SectionMesh::nodes; size 4 or 8
  int material = 0;             // index into SectionMesh::materials
  double ply_angle_deg = 0.0;   // fibre angle from x1 toward the wall direction s
  double wall_angle_deg = 0.0;  // direction of s in the section plane, from x2 toward x3
  int region = 0;               // index into SectionMesh::regions (a wall, web or ply group), for plots
};

struct SectionMesh {
  std::vector<Eigen::Vector2d> nodes;  // (x2, x3)
  std::vector<SectionElement> elements;
  std::vector<Material> materials;
  std::vector<std::string> regions;  // names of regions, e.g. "top wall", "web 1"

  int nodes_per_element() const { return elements.empty() ? 0 : int(elements.front().nodes.size()); }
};

}  // namespace rota::section
