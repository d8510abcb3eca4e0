#include "rota/section/mesh_tools.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <unordered_map>

namespace rota::section {

namespace {

// Natural coordinates of the nodes: corners counter-clockwise, then mid-sides of 0-1, 1-2, 2-3, 3-0.
constexpr double kNodeR[8] = {-1, 1, 1, -1, 0, 1, 0, -1};
constexpr double kNodeS[8] = {-1, -1, 1, 1, -1, 0, 1, 0};

// Derivatives of the 4-node bilinear or 8-node serendipity shape functions at (r, s).
void shape_derivatives(int n, double r, double s, double* dr, double* ds) {
  for (int i = 0; i < n; ++i) {
    const double ri = kNodeR[i], si = kNodeS[i];
    if (n == 4) {
      dr[i] = 0.25 * ri * (1 + s * si);
      ds[i] = 0.25 * si * (1 + r * ri);
    } else if (i < 4) {
      dr[i] = 0.25 * ri * (1 + s * si) * (2 * r * ri + s * si);
      ds[i] = 0.25 * si * (1 + r * ri) * (r * ri + 2 * s * si);
    } else if (ri == 0) {
      dr[i] = -r * (1 + s * si);
      ds[i] = 0.5 * si * (1 - r * r);
    } else {
      dr[i] = 0.5 * ri * (1 - s * s);
      ds[i] = -s * (1 + r * ri);
    }
  }
}

double normalized_degrees(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg < 0) deg += 360.0;
  if (deg > 360.0 - 1e-9) deg = 0.0;  // a wall along +x2 computed as -1e-15 deg is 0, not 360
  return deg;
}

// Size of the element: its bounding-box diagonal (a length scale for the degeneracy test).
double element_size(const SectionMesh& mesh, const SectionElement& e) {
  Eigen::Vector2d lo = mesh.nodes[e.nodes[0]], hi = lo;
  for (int n : e.nodes) {
    lo = lo.cwiseMin(mesh.nodes[n]);
    hi = hi.cwiseMax(mesh.nodes[n]);
  }
  return (hi - lo).norm();
}

}  // namespace

void add_patch(SectionMesh& mesh, const Patch& patch, int order) {
  const int ns = int(patch.xi.size()) - 1, nt = int(patch.eta.size()) - 1;
  // Refined parameter grid: for order 2 the mid-points of the intervals are grid lines too.
  auto refine = [order](const std::vector<double>& g) {
    std::vector<double> r;
    for (size_t i = 0; i < g.size(); ++i) {
      if (order == 2 && i > 0) r.push_back(0.5 * (g[i - 1] + g[i]));
      r.push_back(g[i]);
    }
    return r;
  };
  const std::vector<double> xi = refine(patch.xi), eta = refine(patch.eta);
  const int nx = int(xi.size());
  std::vector<int> node_at(xi.size() * eta.size(), -1);
  auto node = [&](int a, int b) {
    int& id = node_at[size_t(b) * nx + a];
    if (id < 0) {
      id = int(mesh.nodes.size());
      mesh.nodes.push_back(patch.map(xi[a], eta[b]));
    }
    return id;
  };
  for (int j = 0; j < nt; ++j) {
    for (int i = 0; i < ns; ++i) {
      const int a0 = order * i, a1 = order * (i + 1), b0 = order * j, b1 = order * (j + 1);
      SectionElement e;
      e.nodes = {node(a0, b0), node(a1, b0), node(a1, b1), node(a0, b1)};
      if (order == 2)
        e.nodes.insert(e.nodes.end(),
                       {node(a0 + 1, b0), node(a1, b0 + 1), node(a0 + 1, b1), node(a0, b0 + 1)});
      e.material = patch.layers[j].material;
      e.ply_angle_deg = patch.layers[j].ply_angle_deg;
      e.region = patch.region;
      // Wall direction: the tangent of the map along xi at the element centre.
      const double xc = 0.5 * (patch.xi[i] + patch.xi[i + 1]);
      const double ec = 0.5 * (patch.eta[j] + patch.eta[j + 1]);
      const double h = 1e-6 * (patch.xi[i + 1] - patch.xi[i]);
      const Eigen::Vector2d t = patch.map(xc + h, ec) - patch.map(xc - h, ec);
      e.wall_angle_deg = normalized_degrees(std::atan2(t.y(), t.x()) * 180.0 / std::numbers::pi +
                                            patch.wall_angle_offset_deg);
      mesh.elements.push_back(std::move(e));
    }
  }
}

std::vector<double> subdivide(const std::vector<double>& breaks, const std::vector<int>& counts) {
  std::vector<double> g{breaks.front()};
  for (size_t k = 0; k + 1 < breaks.size(); ++k)
    for (int m = 1; m <= counts[k]; ++m)
      g.push_back(m == counts[k] ? breaks[k + 1]
                                 : breaks[k] + (breaks[k + 1] - breaks[k]) * m / counts[k]);
  return g;
}

std::vector<double> subdivide(const std::vector<double>& breaks, int count_each) {
  return subdivide(breaks, std::vector<int>(breaks.size() - 1, count_each));
}

double layup_thickness(const Layup& plies, const SourceLocation& owner, const std::string& what) {
  if (plies.empty()) throw InputError(owner, what + " has no plies");
  double t = 0.0;
  for (const Ply& p : plies) {
    if (!(p.thickness > 0.0))
      throw InputError(p.where, what + ": ply thickness must be positive, got " +
                                    std::to_string(p.thickness));
    t += p.thickness;
  }
  return t;
}

std::vector<double> ply_fractions(const Layup& plies) {
  double total = 0.0;
  for (const Ply& p : plies) total += p.thickness;
  std::vector<double> f{0.0};
  double depth = 0.0;
  for (size_t k = 0; k + 1 < plies.size(); ++k) f.push_back((depth += plies[k].thickness) / total);
  f.push_back(1.0);
  return f;
}

std::vector<double> union_fractions(const std::vector<std::vector<double>>& lists) {
  std::vector<double> all;
  for (const auto& l : lists) all.insert(all.end(), l.begin(), l.end());
  std::sort(all.begin(), all.end());
  std::vector<double> u;
  for (double f : all)
    if (u.empty() || f - u.back() > 1e-6) u.push_back(f);
  u.back() = 1.0;  // a last interface within 1e-6 of the surface is the surface
  return u;
}

int MaterialLookup::index(const std::string& name, const SourceLocation& where) {
  if (auto used = used_.find(name); used != used_.end()) return used->second;
  auto it = table_.find(name);
  if (it == table_.end()) throw InputError(where, "unknown material '" + name + "'");
  mesh_.materials.push_back(it->second);
  return used_[name] = int(mesh_.materials.size()) - 1;
}

std::vector<PatchLayer> layers_for(const Layup& plies, const std::vector<double>& eta,
                                   MaterialLookup& materials) {
  const std::vector<double> f = ply_fractions(plies);
  std::vector<PatchLayer> layers;
  for (size_t j = 0; j + 1 < eta.size(); ++j) {
    const double mid = 0.5 * (eta[j] + eta[j + 1]);
    size_t k = 0;
    while (k + 1 < plies.size() && mid > f[k + 1]) ++k;
    layers.push_back({materials.index(plies[k].material, plies[k].where), plies[k].angle_deg});
  }
  return layers;
}

int add_region(SectionMesh& mesh, const std::string& name) {
  mesh.regions.push_back(name);
  return int(mesh.regions.size()) - 1;
}

void merge_coincident_nodes(SectionMesh& mesh, double relative_tolerance) {
  if (mesh.nodes.empty()) return;
  Eigen::Vector2d lo = mesh.nodes[0], hi = lo;
  for (const auto& p : mesh.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double tol = std::max(relative_tolerance * (hi - lo).norm(), 1e-300);
  // Spatial hash with cells of the tolerance: a coincident node is in one of the 3 x 3 cells around.
  auto cell = [&](const Eigen::Vector2d& p) {
    return std::pair<long long, long long>(std::llround((p.x() - lo.x()) / tol),
                                           std::llround((p.y() - lo.y()) / tol));
  };
  struct CellHash {
    size_t operator()(const std::pair<long long, long long>& c) const {
      return std::hash<long long>()(c.first * 1000003LL ^ c.second);
    }
  };
  std::unordered_map<std::pair<long long, long long>, std::vector<int>, CellHash> grid;
  std::vector<int> new_index(mesh.nodes.size());
  std::vector<Eigen::Vector2d> kept;
  for (size_t i = 0; i < mesh.nodes.size(); ++i) {
    const Eigen::Vector2d& p = mesh.nodes[i];
    const auto [cx, cy] = cell(p);
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx)
      for (long long dy = -1; dy <= 1 && found < 0; ++dy) {
        auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (int k : it->second)
          if ((kept[k] - p).norm() <= tol) {
            found = k;
            break;
          }
      }
    if (found < 0) {
      found = int(kept.size());
      kept.push_back(p);
      grid[{cx, cy}].push_back(found);
    }
    new_index[i] = found;
  }
  for (auto& e : mesh.elements)
    for (int& n : e.nodes) n = new_index[n];
  mesh.nodes = std::move(kept);
  remove_unused_nodes(mesh);
}

void remove_unused_nodes(SectionMesh& mesh) {
  std::vector<int> new_index(mesh.nodes.size(), -1);
  std::vector<Eigen::Vector2d> kept;
  for (auto& e : mesh.elements)
    for (int& n : e.nodes) {
      if (new_index[n] < 0) {
        new_index[n] = int(kept.size());
        kept.push_back(mesh.nodes[n]);
      }
      n = new_index[n];
    }
  mesh.nodes = std::move(kept);
}

double jacobian_determinant(const SectionMesh& mesh, const SectionElement& element, double r,
                            double s) {
  const int n = int(element.nodes.size());
  double dr[8], ds[8];
  shape_derivatives(n, r, s, dr, ds);
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& x = mesh.nodes[element.nodes[i]];
    J.col(0) += dr[i] * x;
    J.col(1) += ds[i] * x;
  }
  return J.determinant();
}

void check_elements(SectionMesh& mesh, const std::function<SourceLocation(int)>& where_of) {
  constexpr double kPoints[5][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, 0}};
  for (size_t k = 0; k < mesh.elements.size(); ++k) {
    SectionElement& e = mesh.elements[k];
    auto extremes = [&] {
      double lo = INFINITY, hi = -INFINITY;
      for (const auto& p : kPoints) {
        const double det = jacobian_determinant(mesh, e, p[0], p[1]);
        lo = std::min(lo, det);
        hi = std::max(hi, det);
      }
      return std::pair(lo, hi);
    };
    // Relative to the element's size squared, so the test does not depend on the units.
    const double eps = 1e-10 * std::pow(element_size(mesh, e), 2);
    if (extremes().second < -eps) {
      // Clockwise: reverse the corner order, keeping each mid-side node on its edge.
      std::vector<int>& v = e.nodes;
      if (v.size() == 4) v = {v[0], v[3], v[2], v[1]};
      else v = {v[0], v[3], v[2], v[1], v[7], v[6], v[5], v[4]};
    }
    if (!(extremes().first > eps))
      throw InputError(where_of(int(k)), "element " + std::to_string(k + 1) +
                                             " is degenerate or folded (its Jacobian is not "
                                             "positive at every corner and the centre)");
  }
}

void finish_generated_mesh(SectionMesh& mesh, const SourceLocation& where) {
  merge_coincident_nodes(mesh);
  check_elements(mesh, [&](int) { return where; });
}

double element_area(const SectionMesh& mesh, const SectionElement& element) {
  const double g = std::sqrt(0.6);
  const double pts[3] = {-g, 0.0, g}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  double area = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) area += w[i] * w[j] * jacobian_determinant(mesh, element, pts[i], pts[j]);
  return area;
}

std::array<MeshEdge, 4> element_edges(const SectionElement& e) {
  std::array<MeshEdge, 4> edges;
  for (int k = 0; k < 4; ++k)
    edges[k] = {e.nodes[k], e.nodes[(k + 1) % 4], e.nodes.size() == 8 ? e.nodes[4 + k] : -1};
  return edges;
}

namespace {

struct EdgeUse {
  MeshEdge edge;
  int count = 0;
  bool mid_mismatch = false;
};

std::map<std::pair<int, int>, EdgeUse> edge_uses(const SectionMesh& mesh) {
  std::map<std::pair<int, int>, EdgeUse> uses;
  for (const auto& e : mesh.elements)
    for (const MeshEdge& edge : element_edges(e)) {
      EdgeUse& u = uses[{std::min(edge.a, edge.b), std::max(edge.a, edge.b)}];
      if (u.count++ == 0) u.edge = edge;
      else if (u.edge.mid != edge.mid) u.mid_mismatch = true;
    }
  return uses;
}

}  // namespace

Conformity check_conformity(const SectionMesh& mesh) {
  Conformity c;
  std::vector<int> boundary_degree(mesh.nodes.size(), 0);
  for (const auto& [key, use] : edge_uses(mesh)) {
    if (use.count == 1) {
      ++c.boundary_edges;
      ++boundary_degree[use.edge.a];
      ++boundary_degree[use.edge.b];
    } else if (use.count == 2) {
      ++c.interior_edges;
    }
    if (use.count > 2 || use.mid_mismatch) ++c.unmatched_edges;
  }
  for (const auto& [key, use] : edge_uses(mesh))
    if (use.count == 1 && (boundary_degree[use.edge.a] != 2 || boundary_degree[use.edge.b] != 2))
      ++c.unmatched_edges;
  return c;
}

std::vector<MeshEdge> boundary_edges(const SectionMesh& mesh) {
  std::vector<MeshEdge> edges;
  for (const auto& [key, use] : edge_uses(mesh))
    if (use.count == 1) edges.push_back(use.edge);
  return edges;
}

}  // namespace rota::section
