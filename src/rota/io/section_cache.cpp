#include "rota/io/section_cache.hpp"

#include <deque>
#include <map>
#include <mutex>
#include <string>

#include "rota/beam/section_link.hpp"
#include "rota/core/sha256.hpp"
#include "rota/section/section_solver.hpp"

namespace rota::io {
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

struct Cache {
  std::mutex mutex;
  std::map<std::string, beam::BeamSection> entries;
  std::deque<std::string> order;  // oldest first
  SectionCacheStats stats;
};
Cache& cache() {
  static Cache c;
  return c;
}

}  // namespace

beam::BeamSection analysed_section(const section::SectionMesh& mesh, bool* cached) {
  const std::string key = mesh_key(mesh);
  if (cached) *cached = false;
  Cache& c = cache();
  {
    const std::lock_guard<std::mutex> lock(c.mutex);
    if (const auto it = c.entries.find(key); it != c.entries.end()) {
      ++c.stats.hits;
      if (cached) *cached = true;
      return it->second;
    }
    ++c.stats.misses;
  }
  // analysed outside the lock: other threads' sections meanwhile (two threads may analyse the
  // same new section at once; both get the same result)
  beam::BeamSection b = beam::from_section_result(section::analyze_section(mesh));
  const std::lock_guard<std::mutex> lock(c.mutex);
  if (c.entries.emplace(key, b).second) {
    c.order.push_back(key);
    if (c.order.size() > kSectionCacheSize) {
      c.entries.erase(c.order.front());
      c.order.pop_front();
    }
  }
  return b;
}

SectionCacheStats section_cache_stats() {
  const std::lock_guard<std::mutex> lock(cache().mutex);
  return cache().stats;
}

void clear_section_cache() {
  Cache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  c.entries.clear();
  c.order.clear();
  c.stats = {};
}

}  // namespace rota::io
