#pragma once
// Machine-readable outputs of a section analysis: the JSON result and the CSV tables.
#include <filesystem>
#include <string>

#include "rota/input/reference.hpp"
#include "rota/output/file_writing.hpp"  // write_file_atomic, for the writers that include this
#include "rota/input/schema.hpp"
#include "rota/section/section_mesh.hpp"
#include "rota/section/section_solver.hpp"

namespace rota::output {

// Labels of the unit system named in the case file (no conversion is ever done).
struct UnitLabels {
  std::string force, length, mass;
};
UnitLabels unit_labels(const std::string& units);  // "SI" or "US"

// The result of one section: matrices as lists of rows, about the reference of `about`; points
// as [x2, x3] in section coordinates.
input::Json section_result_json(const section::SectionMesh& mesh, const section::SectionResult& result,
                         const input::MatricesAbout& about, const std::string& units);

// DIR/NAME_stiffness.csv (about the reference of `about`), DIR/NAME_nodes.csv (coordinates and warping of the six unit load
// cases), DIR/NAME_elements.csv (connectivity, material, angles, region).
void write_section_csvs(const std::filesystem::path& dir, const std::string& name,
                        const section::SectionMesh& mesh, const section::SectionResult& result,
                        const input::MatricesAbout& about);

}  // namespace rota::output
