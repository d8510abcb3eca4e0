// The section cache (input/section_cache.hpp) and the tuned-blade cache (input/blade_case.hpp): a case
// read again with its sections unchanged finds their beam properties without analysing them, bit
// for bit the same; a changed ply angle is analysed again and differs. The same for a uniform
// blade's tuning.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rota/input/blade_case.hpp"
#include "rota/input/case_edit.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/section_cache.hpp"

using namespace rota;

namespace {

std::string two_cell_text() {
  std::ifstream in(std::string(ROTA_EXAMPLES) + "/composite_blade_two_cell.yaml", std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

beam::StructuralCase resolved(const std::string& text) {
  const input::Case c = input::parse_case(text, "two_cell.yaml");
  return input::structural_case(c, input::required_blade(c));
}

}  // namespace

TEST(SectionCache, AnUnchangedSectionIsAnalysedOnce) {
  input::clear_section_cache();
  const std::string text = two_cell_text();
  const beam::StructuralCase a = resolved(text);
  const input::SectionCacheStats first = input::section_cache_stats();
  EXPECT_EQ(first.misses, 1);  // one named section, at every station
  // a number that feeds no section: the tip sweep
  const beam::StructuralCase b = resolved(input::with_parameter(text, "two_cell.yaml", "blade.tip.sweep_deg", 15.0));
  const input::SectionCacheStats second = input::section_cache_stats();
  EXPECT_EQ(second.misses, 1);
  EXPECT_EQ(second.hits, first.hits + 1);
  ASSERT_EQ(a.blade.stations.size(), b.blade.stations.size());
  for (std::size_t i = 0; i < a.blade.stations.size(); ++i) {
    EXPECT_EQ(a.blade.stations[i].section.stiffness, b.blade.stations[i].section.stiffness);
    EXPECT_EQ(a.blade.stations[i].section.mass, b.blade.stations[i].section.mass);
  }
}

TEST(SectionCache, AChangedPlyAngleIsAnalysedAgain) {
  input::clear_section_cache();
  const std::string text = two_cell_text();
  const beam::StructuralCase a = resolved(text);
  const std::string path = "sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle";
  const beam::StructuralCase b = resolved(input::with_parameter(text, "two_cell.yaml", path, 15.0));
  EXPECT_EQ(input::section_cache_stats().misses, 2);
  // a 15 deg angle changes the 6x6 by percents (its bending-torsion coupling, its bending stiffness)
  const beam::Matrix6& ka = a.blade.stations[0].section.stiffness;
  const beam::Matrix6& kb = b.blade.stations[0].section.stiffness;
  EXPECT_GT((ka - kb).norm(), 1e-3 * ka.norm());
}

// A uniform blade (examples/hover_isotropic_stiff_inplane.yaml) is tuned once for all the
// collectives of a sweep, bit for bit the same blade; a changed target frequency or rotor speed
// tunes it again, to a different blade.
TEST(TunedBladeCache, AUniformBladeIsTunedOnceWhileItsInputsDoNotChange) {
  input::clear_tuned_blade_cache();
  std::ifstream in(std::string(ROTA_EXAMPLES) + "/hover_isotropic_stiff_inplane.yaml", std::ios::binary);
  std::ostringstream t;
  t << in.rdbuf();
  const std::string text = t.str(), file = "uniform.yaml";
  auto tuned = [&](const std::string& path, double value) {
    const input::Case c = input::parse_case(input::with_parameter(text, file, path, value), file);
    return input::structural_case(c, input::required_blade(c));
  };
  const beam::StructuralCase a = tuned("hover.collective_deg", 4.0);
  const beam::StructuralCase b = tuned("hover.collective_deg", 9.0);
  EXPECT_EQ(input::tuned_blade_cache_stats().misses, 1);
  EXPECT_EQ(input::tuned_blade_cache_stats().hits, 1);
  EXPECT_EQ(a.blade.stations[0].section.stiffness, b.blade.stations[0].section.stiffness);
  const beam::StructuralCase c = tuned("blade.uniform.lag_per_rev", 1.4);
  const beam::StructuralCase d = tuned("rotor.rpm", 350.0);
  EXPECT_EQ(input::tuned_blade_cache_stats().misses, 3);
  const beam::Matrix6& ka = a.blade.stations[0].section.stiffness;
  EXPECT_GT((ka - c.blade.stations[0].section.stiffness).norm(), 1e-3 * ka.norm());
  EXPECT_GT((ka - d.blade.stations[0].section.stiffness).norm(), 1e-3 * ka.norm());
}
