// Thin-walled rectangular box with optional vertical webs.
//
// The four walls are joined by mitre lines from each outer corner to the matching inner corner,
// so each wall is a trapezoid per ply layer. All walls use one through-thickness grid (the union
// of every wall's ply-interface fractions) so that the nodes on the mitres match. The top and
// bottom walls' along-wall grids contain each web's faces and ply interfaces, so a web's end
// nodes are nodes of the wall's inner surface (a conforming T-junction).
#include <algorithm>
#include <cmath>
#include <string>

#include "rota/section/mesh_tools.hpp"

namespace rota::section {

namespace {

using Eigen::Vector2d;

struct WebGeometry {
  const Web* spec;
  int number;             // 1-based, as in the input
  double left, thickness;  // x2 of the left face, total thickness
  std::vector<double> eta;  // through-thickness grid, left face to right face
};

// Along-wall grid of one wall, as fractions of its inner-surface length: free stretches cut by
// the element size, and each web footprint cut exactly at the web's grid lines.
std::vector<double> wall_grid(const Vector2d& inner_start, const Vector2d& inner_end,
                              const std::vector<WebGeometry>& webs, bool has_webs, double size) {
  const double length = (inner_end - inner_start).norm();
  const Vector2d dir = (inner_end - inner_start) / length;
  std::vector<std::vector<double>> footprints;  // web grid lines as distances along the wall
  if (has_webs) {
    for (const WebGeometry& w : webs) {
      std::vector<double> u;
      for (double f : w.eta) u.push_back((Vector2d(w.left + f * w.thickness, 0) - inner_start).dot(dir));
      std::sort(u.begin(), u.end());
      footprints.push_back(u);
    }
    std::sort(footprints.begin(), footprints.end());
  }
  size = std::min(size, length / 4);  // at least four elements along every wall
  std::vector<double> breaks{0.0};
  std::vector<int> counts;
  auto free_stretch = [&](double to) {
    counts.push_back(std::max(1, int(std::ceil((to - breaks.back()) / size - 1e-9))));
    breaks.push_back(to);
  };
  for (const auto& u : footprints) {
    free_stretch(u.front());
    for (size_t k = 1; k < u.size(); ++k) {
      counts.push_back(1);
      breaks.push_back(u[k]);
    }
  }
  free_stretch(length);
  for (double& b : breaks) b /= length;
  return subdivide(breaks, counts);
}

}  // namespace

SectionMesh build_box(const SectionSpec& spec, const BoxSpec& box, const MaterialTable& table) {
  const MeshDensity& density = spec.mesh;
  if (!(box.width > 0 && box.height > 0))
    throw InputError(spec.where, "box width and height must be positive");
  const std::array<const Layup*, 4> layup = {&box.top, &box.left, &box.bottom, &box.right};
  const std::array<std::string, 4> names = {"top wall", "left wall", "bottom wall", "right wall"};
  std::array<double, 4> t;
  for (int w = 0; w < 4; ++w) {
    t[w] = layup_thickness(*layup[w], spec.where, "box " + names[w]);
    const bool vertical = w % 2 == 0;  // top and bottom walls are stacked along x3
    const double limit = 0.5 * (vertical ? box.height : box.width);
    if (t[w] >= limit)
      throw InputError(spec.where, "box " + names[w] + " is " + std::to_string(t[w]) +
                                       " thick: it must be less than half the box " +
                                       (vertical ? "height " : "width ") + std::to_string(2 * limit));
  }
  const double b = 0.5 * box.width, h = 0.5 * box.height;
  // Corners counter-clockwise from the top right; wall w runs from corner w to corner w + 1,
  // which is the counter-clockwise direction s (top wall toward -x2, left wall toward -x3, ...).
  const std::array<Vector2d, 4> outer = {Vector2d(b, h), Vector2d(-b, h), Vector2d(-b, -h),
                                         Vector2d(b, -h)};
  const std::array<Vector2d, 4> inner = {Vector2d(b - t[3], h - t[0]), Vector2d(-b + t[1], h - t[0]),
                                         Vector2d(-b + t[1], -h + t[2]),
                                         Vector2d(b - t[3], -h + t[2])};

  // Webs: sorted by position, each strictly between the side walls and clear of the others.
  const double tol = 1e-9 * std::hypot(box.width, box.height);
  std::vector<WebGeometry> webs;
  for (size_t k = 0; k < box.webs.size(); ++k) {
    const Web& web = box.webs[k];
    const std::string name = "web " + std::to_string(k + 1);
    const double tw = layup_thickness(web.plies, web.where, name);
    if (!(web.x2 > inner[1].x() && web.x2 < inner[0].x()))
      throw InputError(web.where, name + " at x2 = " + std::to_string(web.x2) +
                                      " is outside the box's inner surfaces (x2 from " +
                                      std::to_string(inner[1].x()) + " to " +
                                      std::to_string(inner[0].x()) + ")");
    if (web.x2 - 0.5 * tw < inner[1].x() + tol || web.x2 + 0.5 * tw > inner[0].x() - tol)
      throw InputError(web.where, name + " overlaps a side wall of the box");
    webs.push_back({&web, int(k + 1), web.x2 - 0.5 * tw, tw,
                    subdivide(ply_fractions(web.plies), density.elements_per_ply)});
  }
  std::sort(webs.begin(), webs.end(),
            [](const WebGeometry& a, const WebGeometry& c) { return a.left < c.left; });
  for (size_t k = 1; k < webs.size(); ++k)
    if (webs[k].left < webs[k - 1].left + webs[k - 1].thickness + tol)
      throw InputError(webs[k].spec->where, "web " + std::to_string(webs[k].number) +
                                                " overlaps web " + std::to_string(webs[k - 1].number));

  SectionMesh mesh;
  MaterialLookup materials(table, mesh);
  std::vector<std::vector<double>> fractions;
  for (const Layup* l : layup) fractions.push_back(ply_fractions(*l));
  const std::vector<double> eta = subdivide(union_fractions(fractions), density.elements_per_ply);

  for (int w = 0; w < 4; ++w) {
    const int next = (w + 1) % 4;
    const double size = density.element_size > 0 ? density.element_size : 2 * t[w];
    Patch patch;
    patch.map = [&, w, next](double xi, double e) -> Vector2d {
      const Vector2d start = outer[w] + e * (inner[w] - outer[w]);  // on the mitre
      const Vector2d end = outer[next] + e * (inner[next] - outer[next]);
      return start + xi * (end - start);
    };
    patch.xi = wall_grid(inner[w], inner[next], webs, w % 2 == 0, size);
    patch.eta = eta;
    patch.layers = layers_for(*layup[w], eta, materials);
    patch.region = add_region(mesh, names[w]);
    add_patch(mesh, patch, density.order);
  }

  const double bottom = inner[2].y(), top = inner[0].y();
  for (const WebGeometry& web : webs) {
    const double size = density.element_size > 0 ? density.element_size : 2 * web.thickness;
    Patch patch;
    // s runs up the web (+x3); eta runs from the left face to the right face, which makes the
    // elements clockwise: check_elements reorders them.
    patch.map = [&web, bottom, top](double xi, double e) {
      return Vector2d(web.left + e * web.thickness, bottom + xi * (top - bottom));
    };
    patch.xi = subdivide({0.0, 1.0}, std::max(4, int(std::ceil((top - bottom) / size - 1e-9))));
    patch.eta = web.eta;
    patch.layers = layers_for(web.spec->plies, web.eta, materials);
    patch.region = add_region(mesh, "web " + std::to_string(web.number));
    add_patch(mesh, patch, density.order);
  }
  finish_generated_mesh(mesh, spec.where);
  return mesh;
}

}  // namespace rota::section
