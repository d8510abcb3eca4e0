#include "rota/input/section_cache.hpp"

#include <string>

#include "rota/beam/section_link.hpp"
#include "rota/core/keyed_cache.hpp"
#include "rota/core/sha256.hpp"
#include "rota/section/section_solver.hpp"

namespace rota::input {
namespace {

template <typename T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// Every number of the mesh that the analysis reads, as bytes (the region names only label plots).
std::string mesh_key(const section::SectionMesh& m) {
  std::string s;
  put(s, m.nodes.size());
  for (const Eigen::Vector2d& p : m.nodes) put(s, p.x()), put(s, p.y());
  put(s, m.materials.size());
  for (const section::Material& mat : m.materials) {
    for (int i = 0; i < 36; ++i) put(s, mat.stiffness.data()[i]);
    put(s, mat.density);
  }
  put(s, m.elements.size());
  for (const section::SectionElement& e : m.elements) {
    put(s, e.nodes.size());
    for (int n : e.nodes) put(s, n);
    put(s, e.material), put(s, e.ply_angle_deg), put(s, e.wall_angle_deg);
  }
  return sha256_hex(s);
}

KeyedCache<beam::BeamSection>& cache() {
  static KeyedCache<beam::BeamSection> c(kSectionCacheSize);
  return c;
}

}  // namespace

beam::BeamSection analysed_section(const section::SectionMesh& mesh, bool* cached) {
  return cache().get(mesh_key(mesh), [&] { return beam::from_section_result(section::analyze_section(mesh)); }, cached);
}

SectionCacheStats section_cache_stats() { return cache().stats(); }

void clear_section_cache() { cache().clear(); }

}  // namespace rota::input
