#pragma once
// Standard plots of a section, drawn by tools/plot_section.py (matplotlib) from the CSV tables.
#include <filesystem>
#include <string>

namespace rota::io {

// The tools directory: $ROTA_TOOLS_DIR, else the source tree's tools/.
std::filesystem::path tools_dir();

// Runs `/usr/bin/python3 TOOLS/plot_section.py DIR NAME`, which reads DIR/NAME_nodes.csv and
// DIR/NAME_elements.csv and writes DIR/NAME_mesh.png and DIR/NAME_warping.png. Plots are a
// convenience: when python3 or the script is missing or fails, this logs a warning to stderr and
// returns false; the results are written regardless.
bool draw_section_plots(const std::filesystem::path& dir, const std::string& name);

}  // namespace rota::io
