#pragma once
// Tools shared by the section geometry builders (build_*.cpp): a structured patch mesher, a
// node-merging pass that joins patches into one conforming mesh, an element orientation check,
// and a conformity count used by the tests.
#include <Eigen/Dense>
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "rota/core/error.hpp"
#include "rota/section/section_mesh.hpp"
#include "rota/section/section_spec.hpp"

namespace rota::section {

// A patch is a map (xi along the wall, eta through the thickness), both in [0, 1], -> (x2, x3).
using PatchMap = std::function<Eigen::Vector2d(double xi, double eta)>;

// Material and fibre angle of one through-thickness sub-layer of a patch.
struct PatchLayer {
  int material = 0;
  double ply_angle_deg = 0.0;
};

struct Patch {
  PatchMap map;
  std::vector<double> xi;          // grid lines along the wall, increasing from 0 to 1
  std::vector<double> eta;         // grid lines through the thickness, increasing from 0 to 1
  std::vector<PatchLayer> layers;  // one per eta interval
  int region = 0;
  // Each element's wall_angle_deg is the direction of d(map)/d(xi) at its centre plus this
  // offset (180 when the wall direction s runs against xi).
  double wall_angle_offset_deg = 0.0;
};

// Appends the patch's (n_xi - 1) x (n_eta - 1) elements of the given order (1 or 2). For order 2
// the mid-side nodes come from the map, so curved walls are exact. Nodes are shared inside the
// patch only; merge_coincident_nodes joins patches. Orientation is fixed by check_elements.
void add_patch(SectionMesh& mesh, const Patch& patch, int order);

// Breakpoints 0 = b0 < b1 < ... = 1 with interval k cut into counts[k] equal parts.
std::vector<double> subdivide(const std::vector<double>& breaks, const std::vector<int>& counts);
std::vector<double> subdivide(const std::vector<double>& breaks, int count_each);

// Total thickness of a layup; InputError (at the ply, or at `owner` for an empty layup) for an
// empty layup or a ply that is not thicker than zero. `what` names the wall in messages.
double layup_thickness(const Layup& plies, const SourceLocation& owner, const std::string& what);
// Ply-interface depths as fractions of the total thickness: 0, t1/T, (t1+t2)/T, ..., 1.
std::vector<double> ply_fractions(const Layup& plies);
// Sorted union of fraction lists; values closer than 1e-6 are taken as one (no sliver layers).
std::vector<double> union_fractions(const std::vector<std::vector<double>>& lists);

// Indices into mesh.materials, copying each material from the table on its first use.
class MaterialLookup {
 public:
  MaterialLookup(const MaterialTable& table, SectionMesh& mesh) : table_(table), mesh_(mesh) {}
  int index(const std::string& name, const SourceLocation& where);

 private:
  const MaterialTable& table_;
  SectionMesh& mesh_;
  std::map<std::string, int> used_;
};

// For each interval of the grid `eta` (fractions of the layup thickness), the material and angle
// of the ply of `plies` that the interval's middle falls in.
std::vector<PatchLayer> layers_for(const Layup& plies, const std::vector<double>& eta,
                                   MaterialLookup& materials);

int add_region(SectionMesh& mesh, const std::string& name);

// Joins nodes closer than relative_tolerance x (section bounding-box diagonal) and drops nodes
// that no element uses.
void merge_coincident_nodes(SectionMesh& mesh, double relative_tolerance = 1e-9);
void remove_unused_nodes(SectionMesh& mesh);

// Every element must have a positive Jacobian at its corners and centre: a clockwise element is
// reordered, a degenerate or folded one throws InputError at where_of(element index).
void check_elements(SectionMesh& mesh, const std::function<SourceLocation(int)>& where_of);

// The last steps of every generated mesh: merge the patches, then check the elements.
void finish_generated_mesh(SectionMesh& mesh, const SourceLocation& where);

// Area of one element by 3x3 Gauss quadrature.
double element_area(const SectionMesh& mesh, const SectionElement& element);
// The Jacobian determinant d(x2, x3)/d(r, s) at natural coordinates (r, s) in [-1, 1]^2.
double jacobian_determinant(const SectionMesh& mesh, const SectionElement& element, double r,
                            double s);

// An element edge: its two corner nodes and, for 8-node elements, its mid-side node (else -1).
struct MeshEdge {
  int a = 0, b = 0, mid = -1;
};
std::array<MeshEdge, 4> element_edges(const SectionElement& element);

// Conformity of a mesh. An edge used by one element lies on the boundary, by two is interior.
// Unmatched counts what a conforming mesh never has: edges used by three or more elements,
// two elements disagreeing on a mid-side node, and boundary nodes touching other than two
// boundary edges (a hanging node: the long edge and the two short ones all look like boundary).
struct Conformity {
  int interior_edges = 0;
  int boundary_edges = 0;
  int unmatched_edges = 0;
};
Conformity check_conformity(const SectionMesh& mesh);
std::vector<MeshEdge> boundary_edges(const SectionMesh& mesh);

// Builders of each section type (build_*.cpp), dispatched by build_section_mesh.
SectionMesh build_box(const SectionSpec& spec, const BoxSpec& box, const MaterialTable& table);
SectionMesh build_rectangle(const SectionSpec& spec, const RectangleSpec& rect,
                            const MaterialTable& table);
SectionMesh build_tube(const SectionSpec& spec, const TubeSpec& tube, const MaterialTable& table);
SectionMesh build_contour(const SectionSpec& spec, const ContourSpec& contour,
                          const MaterialTable& table);
SectionMesh build_user_mesh(const SectionSpec& spec, const MeshSpec& user,
                            const MaterialTable& table);

}  // namespace rota::section
