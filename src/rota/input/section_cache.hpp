#pragma once
// The sections a run has analysed, kept by the content of their meshes: a sweep or an optimization
// re-reads its case at every point, and a step that leaves a section unchanged (a collective, a
// tip angle, an advance ratio) then finds its beam properties here instead of analysing it
// again. The key is the mesh itself (node coordinates, connectivity, every element's material
// constants and angles), hashed, so two spellings of one section share an entry and any change
// of it misses. Thread-safe; the oldest entries go beyond kSectionCacheSize.
#include <cstddef>

#include "rota/beam/beam_section.hpp"
#include "rota/core/keyed_cache.hpp"
#include "rota/section/section_mesh.hpp"

namespace rota::input {

constexpr std::size_t kSectionCacheSize = 64;

// The beam properties of the mesh's section (section::analyze_section, beam::from_section_result),
// from the cache when this mesh was analysed before (then *cached is set true).
beam::BeamSection analysed_section(const section::SectionMesh& mesh, bool* cached = nullptr);

using SectionCacheStats = CacheStats;
SectionCacheStats section_cache_stats();
void clear_section_cache();

}  // namespace rota::input
