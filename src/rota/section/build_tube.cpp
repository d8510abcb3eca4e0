// Circular tube centred at the origin, plies from the outer surface inward.
#include <cmath>
#include <numbers>

#include "rota/section/mesh_tools.hpp"

namespace rota::section {

SectionMesh build_tube(const SectionSpec& spec, const TubeSpec& tube, const MaterialTable& table) {
  const double R = tube.outer_radius;
  if (!(R > 0)) throw InputError(spec.where, "tube outer radius must be positive");
  const double T = layup_thickness(tube.plies, spec.where, "tube");
  if (T >= R)
    throw InputError(spec.where, "tube plies are " + std::to_string(T) +
                                     " thick: they must be thinner than the outer radius " +
                                     std::to_string(R));
  const double two_pi = 2 * std::numbers::pi;
  // 72 elements (5 degrees each) unless an element size is asked for; never fewer than 8.
  const int around = spec.mesh.element_size > 0
                         ? std::max(8, int(std::ceil(two_pi * (R - 0.5 * T) / spec.mesh.element_size - 1e-9)))
                         : 72;
  SectionMesh mesh;
  MaterialLookup materials(table, mesh);
  Patch patch;
  // xi runs counter-clockwise from +x2 (the direction s), eta from the outer surface inward.
  patch.map = [R, T, two_pi](double xi, double eta) {
    const double r = R - eta * T, theta = two_pi * xi;
    return Eigen::Vector2d(r * std::cos(theta), r * std::sin(theta));
  };
  patch.xi = subdivide({0.0, 1.0}, around);
  patch.eta = subdivide(ply_fractions(tube.plies), spec.mesh.elements_per_ply);
  patch.layers = layers_for(tube.plies, patch.eta, materials);
  patch.region = add_region(mesh, "tube");
  add_patch(mesh, patch, spec.mesh.order);
  finish_generated_mesh(mesh, spec.where);  // also closes the seam at xi = 0 = 1
  return mesh;
}

}  // namespace rota::section
