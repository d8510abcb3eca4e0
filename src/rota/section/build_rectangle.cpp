// Solid rectangle of one material, centred at the origin.
#include <algorithm>
#include <cmath>

#include "rota/section/mesh_tools.hpp"

namespace rota::section {

SectionMesh build_rectangle(const SectionSpec& spec, const RectangleSpec& rect,
                            const MaterialTable& table) {
  const double w = rect.width, h = rect.height;
  if (!(w > 0 && h > 0)) throw InputError(spec.where, "rectangle width and height must be positive");
  // Divisions per side when given; else from the element size; else 10 along the shorter side
  // and proportionally many along the longer, so the elements are near square.
  int n2, n3;
  if (spec.mesh.divisions > 0) {
    n2 = n3 = spec.mesh.divisions;
  } else {
    const double size = spec.mesh.element_size > 0 ? spec.mesh.element_size : std::min(w, h) / 10;
    n2 = std::max(1, int(std::ceil(w / size - 1e-9)));
    n3 = std::max(1, int(std::ceil(h / size - 1e-9)));
  }
  SectionMesh mesh;
  MaterialLookup materials(table, mesh);
  Patch patch;
  patch.map = [w, h](double xi, double eta) {
    return Eigen::Vector2d(-0.5 * w + xi * w, -0.5 * h + eta * h);
  };
  patch.xi = subdivide({0.0, 1.0}, n2);
  patch.eta = subdivide({0.0, 1.0}, n3);
  // s = x2 (wall angle 0); the fibre is rotated from x1 toward x2 by the given angle.
  patch.layers.assign(n3, PatchLayer{materials.index(rect.material, spec.where), rect.angle_deg});
  patch.region = add_region(mesh, "solid");
  add_patch(mesh, patch, spec.mesh.order);
  finish_generated_mesh(mesh, spec.where);
  return mesh;
}

}  // namespace rota::section
