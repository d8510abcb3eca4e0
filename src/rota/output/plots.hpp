#pragma once
// Standard plots of a section and of the blade analyses, drawn by tools/plot_section.py and
// tools/plot_blade.py (matplotlib) from the CSV tables.
#include <filesystem>
#include <string>

namespace rota::output {

// The tools directory: $ROTA_TOOLS_DIR, else the source tree's tools/.
std::filesystem::path tools_dir();

// Each plot script is a child process of rota that dies with it, and is killed (with a warning)
// when it has not finished in this many seconds: $ROTA_PLOT_TIMEOUT, else 120.
double plot_timeout_s();
constexpr double kDefaultPlotTimeoutS = 120.0;

// Runs `/usr/bin/python3 TOOLS/plot_section.py DIR NAME`, which reads DIR/NAME_nodes.csv and
// DIR/NAME_elements.csv and writes DIR/NAME_mesh.png and DIR/NAME_warping.png. Plots are a
// convenience: when python3 or the script is missing, fails or does not finish in time, this logs
// a warning to stderr and returns false; the results are written regardless.
bool draw_section_plots(const std::filesystem::path& dir, const std::string& name);

// Runs `/usr/bin/python3 TOOLS/plot_blade.py KIND DIR` for KIND `static` (reads
// DIR/deflections.csv, writes DIR/deflection.png), `modes` (DIR/modes.csv and
// DIR/mode_shapes.csv, writes DIR/mode_shapes.png) or `fan` (DIR/fan.csv, writes DIR/fan.png).
// Like draw_section_plots, a failure is a warning and returns false.
bool draw_blade_plots(const std::filesystem::path& dir, const std::string& kind);

// Runs `/usr/bin/python3 TOOLS/plot_sweep.py DIR`, which reads DIR/sweep.csv and DIR/result.json
// and writes the sweep plots (tools/plot_sweep.py lists them). A failure is a warning, as above.
bool draw_sweep_plots(const std::filesystem::path& dir);

// Runs `/usr/bin/python3 TOOLS/plot_optimization.py DIR`, which reads DIR/result.json and writes
// DIR/history.png (objective and largest constraint by iteration), DIR/design.png (the design
// variables by iteration) and DIR/hub_loads.png (each N_b/rev hub load, baseline beside optimum).
bool draw_optimization_plots(const std::filesystem::path& dir);

}  // namespace rota::output
