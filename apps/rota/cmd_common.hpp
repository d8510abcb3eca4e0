#pragma once
// What the subcommands of `rota` share: their options, entry points and small helpers.
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rota/beam/blade_input.hpp"
#include "rota/core/sha256.hpp"  // sha256_hex for the result headers
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/schema.hpp"
#include "rota/output/output_set.hpp"

namespace rota::app {

// A command-line value found wrong only once the case is read or solved (a reference point far
// from the section): exit code 2, like bad input; what() names the option.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SectionOptions {
  std::string case_file;
  std::string section;    // empty: every section
  bool json = false;      // one JSON document on stdout
  std::string out_dir;    // empty: write no files
  bool plots = true;
  std::optional<int> order;  // overrides every generated section's mesh order
  std::string about;  // overrides every section's reference point (input::set_point form); empty: keep
  std::string axes;   // overrides every section's reference axes (input::set_axes form); empty: keep
};

// Options of the blade analyses: `rota static`, `rota modes`, `rota fan`.
struct BladeOptions {
  std::string case_file;
  bool json = false;        // one JSON document on stdout
  std::string out_dir;      // empty: write no files
  bool plots = true;
  std::optional<int> count;  // modes, fan: number of modes (overrides modes.count)
  std::string rpm;           // fan: START:STOP:STEP (empty: from the case's rpm)
};

// Options of `rota sweep`.
struct SweepOptions {
  std::string case_file;
  std::string param;     // the number to vary: a path in the case file (input/case_edit.hpp)
  std::string values;    // A:B:N (parse_sweep_values)
  std::string analysis;  // a name of sweep_analyses(); empty: default_sweep_analysis()
  bool json = false;     // one JSON document on stdout
  std::string out_dir;   // empty: write no files
  bool plots = true;
  int threads = 0;       // points solved at once; 0: the hardware concurrency
};

// Options of `rota trim` and `rota floquet`.
struct FlightOptions {
  std::string case_file;
  bool json = false;
  std::string out_dir;
  bool plots = true;
  std::string method = "harmonic-balance";  // or "time-marching" (the response at the trimmed controls)
  std::string periodic_solver = "shooting";  // time-marching: or "march"
  std::vector<std::string> sensitivities;   // trim: case paths (input/case_edit.hpp) to differentiate by
  std::string sensitivity_method = "direct";  // flight::sensitivity_method
  int threads = 1;                          // ForwardFlightOptions::threads, FloquetOptions::threads
};

// Options of `rota optimize`.
struct OptimizeOptions {
  std::string case_file;
  bool json = false;
  std::string out_dir;     // empty: the --resume directory, or no files
  bool plots = true;
  int threads = 1;         // the design variables' pieces of a gradient at once
  std::string resume_dir;  // continue from DIR/checkpoint.json
};

// Each returns the process exit code; bad input throws rota::InputError.
int run_schema();
int run_check(const std::string& case_file);
int run_section(const SectionOptions& options);
int run_static(const BladeOptions& options);
int run_modes(const BladeOptions& options);
int run_fan(const BladeOptions& options);
int run_hover(const BladeOptions& options);
int run_trim(const FlightOptions& options);
int run_floquet(const FlightOptions& options);
int run_sweep(const SweepOptions& options);
int run_optimize(const OptimizeOptions& options);  // 130 when interrupted (its checkpoint written)  // 3 when any point failed, after writing everything

// A case file with its blade read and resolved into the structural model's input.
struct BladeRun {
  std::string text;  // the file, for its hash
  input::Case c;
  input::BladeSpec spec;
  beam::StructuralCase structure;
};
// Reads the case and checks it has a blade (InputError otherwise); `structure` is left empty.
BladeRun read_blade_run(const std::string& case_file);
// Resolves run.structure: sections analysed, a uniform blade tuned (ConvergenceError when that fails).
void resolve(BladeRun& run);
// Both.
BladeRun load_blade_run(const std::string& case_file);
// read_blade_run from case text already in memory (`file` names it in error locations).
BladeRun parse_blade_run(const std::string& text, const std::string& file);

// The first keys of a blade result document: rota_version, command, case, input_sha256, units
// (output::blade_units_json), wall_time_s, rotor {rpm, omega_rad_s, radius, root_offset}; then the
// keys of `body`.
input::Json result_document(const std::string& command, const BladeRun& run, double wall_time_s,
                         const input::Json& body);
// "Rotor: R = 4.91 m, root offset 0.25 m, 425 rpm (44.51 rad/s); 10 elements + tip 2" and the units.
void print_blade_header(const std::string& title, const BladeRun& run);
// Seconds since `t0`.
double seconds_since(std::chrono::steady_clock::time_point t0);

// The speeds of `rota fan --rpm START:STOP:STEP`: START, START + STEP, ... up to STOP.
// Throws std::invalid_argument with a message for the user (STEP > 0, STOP >= START >= 0).
std::vector<double> parse_rpm_range(const std::string& text);
constexpr int kMaxFanSpeeds = 1000;

// The values of `rota sweep --values A:B:N`: N equally spaced values from A to B, both included
// (N = 1: A alone). Throws std::invalid_argument with a message for the user.
std::vector<double> parse_sweep_values(const std::string& text);
constexpr int kMaxSweepPoints = 10000;

// The outputs of `-o DIR` (output/output_set.hpp), checked and opened before anything is
// computed; nothing without -o.
std::optional<output::OutputSet> open_outputs(const std::string& out_dir);
// At the end of a run whose results are complete: stdout checked (checked_stdout.hpp), then the
// new files swapped in as DIR, "results written to DIR".
void commit_outputs(std::optional<output::OutputSet>& outputs);

// The whole file, or InputError when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace rota::app
