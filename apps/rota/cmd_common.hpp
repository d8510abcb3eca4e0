#pragma once
// What the subcommands of `rota` share: their options, entry points and small helpers.
#include <optional>
#include <string>

namespace rota::app {

struct SectionOptions {
  std::string case_file;
  std::string section;    // empty: every section
  bool json = false;      // one JSON document on stdout
  std::string out_dir;    // empty: write no files
  bool plots = true;
  std::optional<int> order;  // overrides every generated section's mesh order
  std::string about;  // overrides every section's reference point (io::set_point form); empty: keep
  std::string axes;   // overrides every section's reference axes (io::set_axes form); empty: keep
};

// Each returns the process exit code; bad input throws rota::InputError.
int run_schema();
int run_check(const std::string& case_file);
int run_section(const SectionOptions& options);

// The whole file, or InputError when it cannot be read.
std::string read_file(const std::string& path);
// SHA-256 of `data` as 64 lower-case hex digits (the input hash recorded in results).
std::string sha256_hex(const std::string& data);

}  // namespace rota::app
