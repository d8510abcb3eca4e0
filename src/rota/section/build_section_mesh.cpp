// Dispatches a section's geometry to its builder (build_*.cpp).
#include <type_traits>

#include "rota/section/mesh_tools.hpp"

namespace rota::section {

SectionMesh build_section_mesh(const SectionSpec& spec, const MaterialTable& materials) {
  const MeshDensity& m = spec.mesh;
  if (m.order != 1 && m.order != 2)
    throw InputError(spec.where, "mesh order must be 1 or 2, got " + std::to_string(m.order));
  if (m.elements_per_ply < 1)
    throw InputError(spec.where, "mesh elements_per_ply must be at least 1");
  if (m.element_size < 0) throw InputError(spec.where, "mesh element_size must not be negative");
  if (m.divisions < 0) throw InputError(spec.where, "mesh divisions must not be negative");
  return std::visit(
      [&](const auto& geometry) -> SectionMesh {
        using G = std::decay_t<decltype(geometry)>;
        if constexpr (std::is_same_v<G, BoxSpec>) return build_box(spec, geometry, materials);
        else if constexpr (std::is_same_v<G, RectangleSpec>) return build_rectangle(spec, geometry, materials);
        else if constexpr (std::is_same_v<G, TubeSpec>) return build_tube(spec, geometry, materials);
        else if constexpr (std::is_same_v<G, ContourSpec>) return build_contour(spec, geometry, materials);
        else return build_user_mesh(spec, geometry, materials);
      },
      spec.geometry);
}

}  // namespace rota::section
