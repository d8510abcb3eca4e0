// A mesh given node by node in the case file.
#include <string>

#include "rota/section/mesh_tools.hpp"

namespace rota::section {

SectionMesh build_user_mesh(const SectionSpec& spec, const MeshSpec& user, const MaterialTable& table) {
  if (user.elements.empty()) throw InputError(spec.where, "the mesh has no elements");
  SectionMesh mesh;
  MaterialLookup materials(table, mesh);
  mesh.nodes = user.nodes;
  const int region = add_region(mesh, "mesh");
  const size_t per_element = user.elements.front().nodes.size();
  for (size_t k = 0; k < user.elements.size(); ++k) {
    const MeshElementSpec& in = user.elements[k];
    const std::string name = "element " + std::to_string(k + 1);
    if (in.nodes.size() != 4 && in.nodes.size() != 8)
      throw InputError(in.where, name + " has " + std::to_string(in.nodes.size()) +
                                     " nodes: elements have 4 or 8");
    if (in.nodes.size() != per_element)
      throw InputError(in.where, name + ": all elements of a mesh must have the same number of nodes");
    for (int node : in.nodes)
      if (node < 0 || node >= int(user.nodes.size()))
        throw InputError(in.where, name + " uses node " + std::to_string(node + 1) +
                                       ", which is not defined");
    SectionElement e;
    e.nodes = in.nodes;
    e.material = materials.index(in.material, in.where);
    e.ply_angle_deg = in.angle_deg;  // fibre from x1 toward x2: s = x2, wall angle 0
    e.region = region;
    mesh.elements.push_back(std::move(e));
  }
  // Clockwise elements are reordered; repeated nodes make an element degenerate.
  check_elements(mesh, [&](int k) { return user.elements[k].where; });
  // Nodes that no element uses are allowed in the file but would leave the solver singular.
  remove_unused_nodes(mesh);
  return mesh;
}

}  // namespace rota::section
