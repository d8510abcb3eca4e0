// The blade part of the case file and the blade commands of `rota`: broken blade inputs (exit
// code 2, `error: FILE:LINE:COL: ...` at the offending line, from `rota check` and `rota static`
// alike), a seeded mutation test of a valid blade case, and end-to-end runs of `rota static`,
// `rota modes` and `rota fan` (text, JSON, files, exit codes).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "cli_support.hpp"
#include "rota/core/version.hpp"
#include "rota/input/case_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rota::test;

// A valid blade case with every form of station; the line numbers below refer to it.
const std::string kBlade = R"(rota: 1
units: SI
materials:
  alu: {E: 7.0e10, nu: 0.33, rho: 2700}
sections:
  bar: {type: rectangle, width: 0.1, height: 0.02, material: alu, mesh: {divisions: 4}}
rotor: {blades: 4, radius: 5.0, rpm: 400, root_offset: 0.5}
blade:
  elements: 8
  pretwist_deg: [[0.5, 0], [5.0, -8]]
  stations:
    - {r: 0.5, section: bar}
    - r: 2.0
      properties: {EA: 1.0e8, GJ: 2.0e4, EI_flap: 3.0e4, EI_lag: 4.0e5, mass: 10, k_m1: 0.01, k_m2: 0.05}
    - r: 5.0
      stiffness: [[1.0e8, 0, 0, 0, 0, 0], [0, 1.0e7, 0, 0, 0, 0], [0, 0, 1.0e7, 0, 0, 0], [0, 0, 0, 2.0e4, 0, 0], [0, 0, 0, 0, 3.0e4, 0], [0, 0, 0, 0, 0, 4.0e5]]
      mass_matrix: [[10, 0, 0, 0, 0, 0], [0, 10, 0, 0, 0, 0], [0, 0, 10, 0, 0, 0], [0, 0, 0, 0.026, 0, 0], [0, 0, 0, 0, 0.001, 0], [0, 0, 0, 0, 0, 0.025]]
  tip: {length: 0.3, sweep_deg: 20, anhedral_deg: 0, elements: 2}
  root: {flap_hinge: {offset: 0.5, spring: 1000, damper: 0}}
  options: {root_shear: exact, root_warping: restrained, tip_warping: continuous}
loads: {tip: {force: [0, 0, 10], moment: [0, 0, 0]}, distributed: {force: [0, 0, 1]}}
modes: {count: 6}
)";

// A valid uniform blade, without materials or sections.
const std::string kUniform = R"(rota: 1
units: SI
rotor: {radius: 4.91, rpm: 425, root_offset: 0.25}
blade:
  uniform: {flap_per_rev: 1.125, lag_per_rev: 0.732, torsion_per_rev: 3.17, mass_per_length: 6.46}
)";

struct Broken {
  std::string name;
  std::string text;
  int line;                   // expected error line
  std::string fragment = "";  // expected in the message
};

std::vector<Broken> broken_cases() {
  const std::string& b = kBlade;
  const std::string& u = kUniform;
  const std::string props = "{EA: 1, GJ: 1, EI_flap: 1, EI_lag: 1, mass: 1, k_m1: 0, k_m2: 0}";
  return {
      // rotor
      {"radius_not_above_root_offset", replace(b, "radius: 5.0,", "radius: 0.5,"), 7, "not greater than root_offset"},
      {"rpm_negative", replace(b, "rpm: 400", "rpm: -1"), 7, ">= 0"},
      {"blades_zero", replace(b, "blades: 4", "blades: 0"), 7, ">= 1"},
      {"rotor_unknown_key", replace(b, "rpm: 400,", "rpm: 400, omega: 3,"), 7, "unknown key `omega`"},
      {"precone_90", replace(b, "root_offset: 0.5}", "root_offset: 0.5, precone_deg: 90}"), 7, "less than 90"},
      {"rotor_missing", set_line(b, 7, ""), 1, "missing `rotor`"},
      {"rotor_without_blade", delete_lines(b, 8, 22), 7, "without a `blade`"},
      {"modes_without_blade", delete_lines(b, 7, 21), 7, "without a `blade`"},
      {"nothing_to_analyse", "rota: 1\nunits: SI\n", 1, "nothing to analyse"},
      // blade
      {"elements_zero", set_line(b, 9, "  elements: 0"), 9, ">= 1"},
      {"elements_huge", set_line(b, 9, "  elements: 100000"), 9, "at most 500"},
      {"elements_fraction", set_line(b, 9, "  elements: 2.5"), 9, "integer"},
      {"blade_unknown_key", insert_after(b, 9, "  stationz: []"), 10, "did you mean `stations`"},
      {"blade_not_a_map", set_line(delete_lines(b, 9, 20), 8, "blade: 5"), 8, "must be a map"},
      {"stations_and_uniform", insert_after(b, 20, "  uniform: {flap_per_rev: 1.1, lag_per_rev: 0.7, torsion_per_rev: 3, mass_per_length: 6}"), 21, "not both"},
      {"no_stations_no_uniform", delete_lines(b, 11, 17), 9, "missing `stations` or `uniform`"},
      // pretwist
      {"pretwist_r_outside", replace(b, "[5.0, -8]]", "[9.0, -8]]"), 10, "outside the blade"},
      {"pretwist_not_ascending", set_line(b, 10, "  pretwist_deg: [[3.0, 0], [1.0, -8]]"), 10, "strictly ascending"},
      {"pretwist_row_of_three", replace(b, "[5.0, -8]]", "[5.0, -8, 1]]"), 10, "two numbers"},
      {"pretwist_scalar", set_line(b, 10, "  pretwist_deg: -8"), 10, "must be pretwist ends or list of [r, deg]"},
      {"pretwist_empty", set_line(b, 10, "  pretwist_deg: []"), 10, "must not be empty"},
      {"pretwist_unknown_end", set_line(b, 10, "  pretwist_deg: {root: 0, tipp: -8}"), 10, "did you mean `tip`"},
      {"pretwist_string_angle", replace(b, "[5.0, -8]]", "[5.0, \"-8\"]]"), 10, "must be a number"},
      // stations
      {"stations_empty", set_line(delete_lines(b, 12, 17), 11, "  stations: []"), 11, "must not be empty"},
      {"station_before_root", replace(b, "{r: 0.5, section", "{r: 0.2, section"), 12, "outside the blade"},
      {"station_beyond_radius", set_line(b, 15, "    - r: 5.5"), 15, "outside the blade"},
      {"station_not_ascending", set_line(b, 13, "    - r: 0.5"), 13, "strictly ascending"},
      {"station_no_properties", replace(b, "{r: 0.5, section: bar}", "{r: 0.5}"), 12, "exactly one"},
      {"station_two_forms", replace(b, "{r: 0.5, section: bar}", "{r: 0.5, section: bar, properties: " + props + "}"), 12, "exactly one"},
      {"station_missing_r", replace(b, "{r: 0.5, section: bar}", "{section: bar}"), 12, "missing required key `r`"},
      {"station_undefined_section", replace(b, "section: bar}", "section: beam}"), 12, "undefined section `beam`; sections of this case: bar"},
      {"station_unknown_key", replace(b, "section: bar}", "section: bar, chord: 0.3}"), 12, "unknown key `chord`"},
      // matrices
      {"stiffness_without_mass_matrix", set_line(b, 17, ""), 16, "mass_matrix"},
      {"stiffness_five_rows", replace(b, ", [0, 0, 0, 0, 0, 4.0e5]]", "]"), 16, "6 lists of 6"},
      {"stiffness_short_row", replace(b, "[0, 0, 0, 0, 3.0e4, 0]", "[0, 0, 0, 0, 3.0e4]"), 16, "6 lists of 6"},
      {"stiffness_string_entry", replace(b, "[0, 0, 0, 2.0e4, 0, 0]", "[0, 0, 0, x, 0, 0]"), 16, "stiffness[4][4]: must be a number"},
      {"stiffness_nan", replace(b, "[0, 0, 0, 2.0e4, 0, 0]", "[0, 0, 0, .nan, 0, 0]"), 16, "finite"},
      {"stiffness_not_symmetric", replace(b, "[0, 1.0e7, 0, 0, 0, 0]", "[5.0e5, 1.0e7, 0, 0, 0, 0]"), 16, "symmetric"},
      {"stiffness_not_positive_definite", replace(b, "[0, 0, 0, 0, 3.0e4, 0], [0, 0, 0, 0, 0, 4.0e5]", "[0, 0, 0, 0, 3.0e4, 1.0e6], [0, 0, 0, 0, 1.0e6, 4.0e5]"), 16, "not positive definite"},
      {"stiffness_zero_diagonal", replace(b, "[0, 0, 0, 2.0e4, 0, 0]", "[0, 0, 0, 0, 0, 0]"), 16, "not positive definite"},
      {"stiffness_is_a_map", set_line(b, 16, "      stiffness: {EA: 1}"), 16, "must be a list"},
      {"mass_matrix_negative_mass", replace(b, "mass_matrix: [[10,", "mass_matrix: [[-10,"), 17, "mass per length must be positive"},
      {"mass_matrix_not_symmetric", replace(b, "[0, 0, 0, 0.026, 0, 0]", "[0, 0, 0, 0.026, 0, 0.5]"), 17, "symmetric"},
      // engineering properties
      {"properties_zero_EA", replace(b, "EA: 1.0e8", "EA: 0"), 14, "positive"},
      {"properties_missing_GJ", replace(b, "GJ: 2.0e4, ", ""), 14, "missing required key `GJ`"},
      {"properties_negative_k_m1", replace(b, "k_m1: 0.01", "k_m1: -0.01"), 14, ">= 0"},
      {"properties_unknown_key", replace(b, "k_m2: 0.05}", "k_m2: 0.05, EI_torsion: 3}"), 14, "unknown key `EI_torsion`"},
      {"properties_bad_centre", replace(b, "k_m2: 0.05}", "k_m2: 0.05, mass_centre: [0.1]}"), 14, "two numbers"},
      {"properties_negative_GA", replace(b, "k_m2: 0.05}", "k_m2: 0.05, GA_flap: -1}"), 14, ">= 0"},
      // tip
      {"tip_too_long", replace(b, "length: 0.3", "length: 4.5"), 18, "no straight part"},
      {"tip_negative_length", replace(b, "length: 0.3", "length: -0.3"), 18, ">= 0"},
      {"tip_sweep_90", replace(b, "sweep_deg: 20", "sweep_deg: 90"), 18, "less than 90"},
      {"tip_anhedral_minus_95", replace(b, "anhedral_deg: 0", "anhedral_deg: -95"), 18, "less than 90"},
      {"tip_elements_zero", replace(b, "elements: 2}", "elements: 0}"), 18, ">= 1"},
      // root
      {"hinge_offset_mismatch", replace(b, "offset: 0.5,", "offset: 0.3,"), 19, "the beam starts at the hinge"},
      {"hinge_negative_spring", replace(b, "spring: 1000", "spring: -1"), 19, ">= 0"},
      {"hinge_unknown_key", replace(b, "damper: 0}}", "damper: 0, stiffness: 3}}"), 19, "unknown key `stiffness`"},
      {"root_bad_word", set_line(b, 19, "  root: clamped"), 19, "must be hingeless, or a map (root hinges)"},
      {"root_unknown_hinge", set_line(b, 19, "  root: {pitch_hinge: {}}"), 19, "unknown key `pitch_hinge`"},
      // options, loads, modes
      {"options_bad_choice", replace(b, "root_shear: exact", "root_shear: approx"), 20, "exact or simple"},
      {"loads_force_of_two", replace(b, "force: [0, 0, 10]", "force: [0, 10]"), 21, "3 items"},
      {"loads_unknown_key", replace(b, "distributed: {force", "distributed: {torque"), 21, "unknown key `torque`"},
      {"loads_force_string", replace(b, "force: [0, 0, 10]", "force: [0, 0, ten]"), 21, "must be a number"},
      {"modes_count_zero", replace(b, "count: 6", "count: 0"), 22, ">= 1"},
      {"modes_count_huge", replace(b, "count: 6", "count: 5000"), 22, "at most 200"},
      {"modes_gyroscopic_word", replace(b, "count: 6", "count: 6, gyroscopic: yes"), 22, "true or false"},
      // uniform
      {"uniform_rpm_zero", replace(u, "rpm: 425", "rpm: 0"), 3, "needs rpm > 0"},
      {"uniform_missing_mass", replace(u, ", mass_per_length: 6.46", ""), 5, "missing required key `mass_per_length`"},
      {"uniform_negative_frequency", replace(u, "lag_per_rev: 0.732", "lag_per_rev: -0.732"), 5, "positive"},
      {"uniform_zero_radius_of_gyration", replace(u, "6.46}", "6.46, radius_of_gyration: 0}"), 5, "positive"},
      {"uniform_unknown_key", replace(u, "6.46}", "6.46, flap_hz: 3}"), 5, "unknown key `flap_hz`"},
  };
}

class BladeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rota_blade_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Output rota(const std::string& args) const { return run_rota(args, dir_); }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  static std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
  static std::string example(const char* name) { return quoted(fs::path(ROTA_EXAMPLES) / name); }

  fs::path dir_;
};

TEST_F(BladeCli, BaseCasesAreValid) {
  for (const auto& [name, text] : {std::pair{"blade.yaml", kBlade}, std::pair{"uniform.yaml", kUniform}}) {
    const Output o = rota("check " + quoted(write(name, text)));
    ASSERT_EQ(o.code, 0) << name << "\n" << o.err;
    const auto j = nlohmann::json::parse(o.out);
    for (const char* k : {"rotor", "blade", "loads", "modes"}) EXPECT_TRUE(j.contains(k)) << name << ": " << k;
  }
  const auto j = nlohmann::json::parse(rota("check " + quoted(write("blade.yaml", kBlade))).out);
  const auto& st = j["blade"]["stations"];
  ASSERT_EQ(st.size(), 3u);
  EXPECT_EQ(st[0]["section"], "bar");
  EXPECT_DOUBLE_EQ(st[1]["properties"]["GA_lag"].get<double>(), 0.0);  // default filled in
  EXPECT_EQ(st[2]["stiffness"].size(), 6u);
  EXPECT_EQ(st[2]["mass_matrix"][5].size(), 6u);
  EXPECT_DOUBLE_EQ(j["blade"]["root"]["flap_hinge"]["spring"].get<double>(), 1000);
  EXPECT_TRUE(j["blade"]["root"]["lag_hinge"].is_null());
  EXPECT_DOUBLE_EQ(j["loads"]["distributed"]["force"][2].get<double>(), 1.0);
}

TEST_F(BladeCli, EveryBrokenBladeGivesExitCode2AndItsLocation) {
  const auto cases = broken_cases();
  ASSERT_GE(cases.size(), 60u);
  for (const Broken& c : cases) {
    const fs::path file = write(c.name + ".yaml", c.text);
    for (const std::string command : {"check", "static --no-plots"}) {
      SCOPED_TRACE(c.name + " (" + command + ")");
      const Output r = rota(command + " " + quoted(file));
      EXPECT_EQ(r.code, 2) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
      const std::string prefix = "error: " + file.string() + ":";
      ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
      int line = 0, column = 0;
      char colon = 0;
      std::istringstream rest(r.err.substr(prefix.size()));
      rest >> line >> colon >> column;
      EXPECT_EQ(colon, ':') << r.err;
      EXPECT_EQ(line, c.line) << r.err;
      EXPECT_GT(column, 0) << r.err;
      EXPECT_NE(r.err.find(c.fragment), std::string::npos) << "expected '" << c.fragment << "' in " << r.err;
    }
  }
}

TEST_F(BladeCli, HingeOffsetErrorPointsAtTheOffset) {
  const fs::path file = write("hinge.yaml", replace(kBlade, "offset: 0.5,", "offset: 0.3,"));
  const Output r = rota("check " + quoted(file));
  EXPECT_EQ(r.code, 2);
  // line 19 `  root: {flap_hinge: {offset: 0.3, ...`: the value 0.3 is at column 31
  EXPECT_EQ(r.err.rfind("error: " + file.string() + ":19:31: blade.root.flap_hinge.offset: is 0.3 but "
                        "rotor.root_offset is 0.5; the beam starts at the hinge", 0), 0u) << r.err;
}

// Random byte and line mutations of the valid blade case: the reader either accepts the text or
// throws InputError with a location; never another exception, never a crash.
TEST(BladeCaseMutation, SeededMutationsOnlyEverThrowInputError) {
  const std::vector<std::string> tokens = {":", "- ", "{", "}", "[", "]", ",", "&a ", "*a", "~", "-1", "0",
                                           "1e999", ".nan", "'", "\"", "#", "? ", "|\n", "\xff", "[]", "{}"};
  std::mt19937 rng(20261212);
  int rejected = 0;
  for (int iteration = 0; iteration < 300; ++iteration) {
    std::string text = kBlade;
    const int edits = 1 + int(rng() % 3);
    // Mutate the blade part (after the sections) most of the time.
    const std::size_t from = text.find("rotor:");
    for (int e = 0; e < edits && text.size() > from + 1; ++e) {
      const std::size_t pos = from + rng() % (text.size() - from);
      switch (rng() % 5) {
        case 0: text[pos] = char(32 + rng() % 95); break;
        case 1: text.erase(pos, 1 + rng() % 8); break;
        case 2: text.insert(pos, tokens[rng() % tokens.size()]); break;
        case 3: {
          const std::size_t start = text.rfind('\n', pos) == std::string::npos ? 0 : text.rfind('\n', pos) + 1;
          const std::size_t end = text.find('\n', pos);
          if (end != std::string::npos) text.insert(start, text.substr(start, end - start + 1));
          break;
        }
        default: text.resize(pos); break;
      }
    }
    try {
      rota::input::parse_case(text, "mutant.yaml");
    } catch (const rota::InputError& err) {
      ++rejected;
      EXPECT_GT(err.where().line, 0) << "no line for: " << err.what() << "\n--- text ---\n" << text;
    } catch (const std::exception& err) {
      ADD_FAILURE() << "iteration " << iteration << ": not an InputError: " << err.what() << "\n--- text ---\n" << text;
    }
  }
  EXPECT_GT(rejected, 100);
}

// ---- end to end ----

const char* kSoft = "uniform_blade_soft_inplane.yaml";

void expect_deflection_keys(const nlohmann::json& d, bool position) {
  for (const char* k : {"u1", "u2", "u3", "twist", "slope_flap", "slope_lag"}) {
    EXPECT_TRUE(d.contains(k) && d[k].is_number()) << k;
  }
  if (position) {
    EXPECT_TRUE(d.contains("r") && d.contains("s"));
  }
}

void expect_header(const nlohmann::json& j, const char* command) {
  for (const char* k : {"rota_version", "command", "case", "input_sha256", "units", "wall_time_s", "rotor"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["rota_version"], rota::kVersion);
  EXPECT_EQ(j["command"], command);
  EXPECT_EQ(j["input_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(j["units"]["system"], "SI");
  EXPECT_EQ(j["units"]["length"], "m");
  EXPECT_GE(j["wall_time_s"].get<double>(), 0.0);
}

TEST_F(BladeCli, StaticJsonTextAndFiles) {
  Output o = rota("static " + example(kSoft) + " --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);  // stdout is exactly one JSON document
  expect_header(j, "static");
  for (const char* k : {"tip", "stations", "iterations", "residual_norm", "residual_history", "load_steps"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  expect_deflection_keys(j["tip"], false);
  ASSERT_EQ(j["stations"].size(), 11u);  // 10 elements: 11 nodes
  for (const auto& s : j["stations"]) expect_deflection_keys(s, true);
  EXPECT_DOUBLE_EQ(j["stations"][0]["r"].get<double>(), 0.25);
  EXPECT_NEAR(j["stations"][10]["r"].get<double>(), 4.91, 1e-9);
  EXPECT_GT(j["tip"]["u1"].get<double>(), 0.0);  // stretched by the centrifugal force
  EXPECT_GE(j["iterations"].get<int>(), 1);
  EXPECT_EQ(j["residual_history"].size(), std::size_t(j["iterations"].get<int>()));

  o = rota("static " + example(kSoft));
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* k : {"slope_flap", "slope_lag", "tip: u1 =", "Newton:", "Units SI"}) {
    EXPECT_NE(o.out.find(k), std::string::npos) << k << "\n" << o.out;
  }

  const fs::path out = dir_ / "static";
  o = rota("static " + example(kSoft) + " -o " + quoted(out));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(nlohmann::json::accept(slurp(out / "result.json")));
  EXPECT_EQ(slurp(out / "deflections.csv").rfind("node,r,s,tip_part,u1,u2,u3,twist,slope_flap,slope_lag\n", 0), 0u);
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "deflection.png")) << o.err;
  }
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left-over " << e.path();
  }
}

TEST_F(BladeCli, ModesJsonAndFiles) {
  Output o = rota("modes " + example(kSoft) + " --count 6 --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  expect_header(j, "modes");
  ASSERT_TRUE(j.contains("equilibrium"));
  expect_deflection_keys(j["equilibrium"]["tip"], false);
  ASSERT_EQ(j["modes"].size(), 6u);
  std::map<std::string, double> per_rev;
  for (const auto& m : j["modes"]) {
    for (const char* k : {"frequency_hz", "frequency_per_rev", "label", "participation", "shape"}) {
      EXPECT_TRUE(m.contains(k)) << k;
    }
    for (const char* k : {"flap", "lag", "torsion", "axial"}) EXPECT_TRUE(m["participation"].contains(k)) << k;
    EXPECT_EQ(m["shape"]["r"].size(), 11u);
    per_rev[m["label"].get<std::string>()] = m["frequency_per_rev"].get<double>();
  }
  // The uniform blade is tuned to the case's targets.
  EXPECT_NEAR(per_rev["1F"], 1.125, 1e-3);
  EXPECT_NEAR(per_rev["1L"], 0.732, 1e-3);
  EXPECT_NEAR(per_rev["1T"], 3.17, 1e-3);
  for (std::size_t i = 1; i < j["modes"].size(); ++i) {
    EXPECT_GE(j["modes"][i]["frequency_hz"].get<double>(), j["modes"][i - 1]["frequency_hz"].get<double>());
  }

  const fs::path out = dir_ / "modes";
  o = rota("modes " + example(kSoft) + " --count 4 --no-plots -o " + quoted(out));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("frequency_hz"), std::string::npos) << o.out;
  EXPECT_TRUE(nlohmann::json::accept(slurp(out / "result.json")));
  const std::string modes = slurp(out / "modes.csv");
  EXPECT_EQ(modes.rfind("index,label,frequency_hz,frequency_per_rev,flap,lag,torsion,axial\n", 0), 0u);
  EXPECT_EQ(std::count(modes.begin(), modes.end(), '\n'), 5);
  const std::string shapes = slurp(out / "mode_shapes.csv");
  EXPECT_EQ(shapes.rfind("mode,label,node,r,s,flap,lag,torsion,axial\n", 0), 0u);
  EXPECT_EQ(std::count(shapes.begin(), shapes.end(), '\n'), 1 + 4 * 11);
  EXPECT_FALSE(fs::exists(out / "mode_shapes.png"));  // --no-plots
}

TEST_F(BladeCli, FanJsonTableAndFiles) {
  const fs::path out = dir_ / "fan";
  Output o = rota("fan " + example(kSoft) + " --rpm 300:450:50 --count 4 --json -o " + quoted(out));
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  expect_header(j, "fan");
  EXPECT_EQ(j["rpm"], nlohmann::json::array({300.0, 350.0, 400.0, 450.0}));
  ASSERT_EQ(j["branches"].size(), 4u);
  for (const auto& b : j["branches"]) {
    EXPECT_TRUE(b["label"].is_string());
    EXPECT_EQ(b["frequency_hz"].size(), 4u);
    EXPECT_EQ(b["mac"].size(), 4u);
    ASSERT_EQ(b["mode_label"].size(), 4u);
    EXPECT_EQ(b["mode_label"][0], b["label"]);  // named by its mode at the first speed
  }
  EXPECT_NE(o.err.find("speed 4/4"), std::string::npos) << o.err;  // progress, not a terminal: log lines
  const std::string fan = slurp(out / "fan.csv");
  EXPECT_EQ(fan.rfind("branch,label,rpm,frequency_hz,frequency_per_rev,mac,mode_label\n", 0), 0u);
  EXPECT_EQ(std::count(fan.begin(), fan.end(), '\n'), 1 + 4 * 4);
  EXPECT_TRUE(nlohmann::json::accept(slurp(out / "result.json")));
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "fan.png")) << o.err;
  }

  o = rota("fan " + example(kSoft) + " --rpm 400:400:10 --count 3");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("1 speeds from 400 to 400 rpm"), std::string::npos) << o.out;
}

TEST_F(BladeCli, FanDefaultSpeedsFromTheCase) {
  const Output o = rota("fan " + example(kSoft) + " --count 3 --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["rpm"].size(), 26u);  // 0 to 1.2 rpm in 25 steps
  EXPECT_DOUBLE_EQ(j["rpm"][0].get<double>(), 0.0);
  EXPECT_NEAR(j["rpm"][25].get<double>(), 1.2 * 425, 1e-9);
}

TEST_F(BladeCli, BadCommandLinesExit2) {
  for (const char* rpm : {"5:1:1", "0:100:0", "0:100:-5", "-5:10:1", "abc", "0:100", "0:100:10:1", "0:1e9:0.001",
                          "0:x:10", "", "0:inf:1"}) {
    const Output o = rota("fan " + example(kSoft) + " --rpm '" + rpm + "'");
    EXPECT_EQ(o.code, 2) << rpm << "\n" << o.err;
    EXPECT_TRUE(o.out.empty()) << rpm;
    EXPECT_NE(o.err.find("--rpm"), std::string::npos) << rpm << "\n" << o.err;
  }
  EXPECT_EQ(rota("modes " + example(kSoft) + " --count 0").code, 2);
  EXPECT_EQ(rota("fan " + example(kSoft) + " --count -1").code, 2);
  EXPECT_EQ(rota("static").code, 2);
  EXPECT_EQ(rota("static " + example(kSoft) + " --count 3").code, 2);  // not an option of static
  EXPECT_EQ(rota("modes " + quoted(dir_ / "missing.yaml")).code, 2);
}

TEST_F(BladeCli, CaseWithoutBladeExits2) {
  const Output o = rota("static " + example("chandra_cus15.yaml"));
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("the case has no `blade`"), std::string::npos) << o.err;
  const fs::path zero = write("zero_rpm.yaml", replace(kBlade, "rpm: 400", "rpm: 0"));
  const Output f = rota("fan " + quoted(zero));
  EXPECT_EQ(f.code, 2);
  EXPECT_EQ(f.err.rfind("error: " + zero.string() + ":7:", 0), 0u) << f.err;
  EXPECT_NE(f.err.find("--rpm START:STOP:STEP"), std::string::npos) << f.err;
}

TEST_F(BladeCli, UnreachableTargetsExit3) {
  // A hingeless blade cannot flap below 1/rev: the tuning of the uniform blade does not converge.
  const fs::path file = write("unreachable.yaml", replace(kUniform, "flap_per_rev: 1.125", "flap_per_rev: 0.3"));
  const Output o = rota("modes " + quoted(file));
  EXPECT_EQ(o.code, 3) << o.err;
  EXPECT_EQ(o.err.rfind("error: ", 0), 0u) << o.err;
}

TEST_F(BladeCli, EveryStationFormRuns) {
  const fs::path file = write("blade.yaml", kBlade);
  const Output o = rota("modes " + quoted(file) + " --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["modes"].size(), 6u);  // modes.count of the case
  const Output s = rota("static " + quoted(file) + " --json");
  ASSERT_EQ(s.code, 0) << s.err;
  const auto js = nlohmann::json::parse(s.out);
  EXPECT_EQ(js["stations"].size(), 8u + 2u + 1u);  // 8 straight + 2 tip elements
  EXPECT_GT(js["tip"]["u3"].get<double>(), 0.0);   // pushed up by the loads
}

TEST_F(BladeCli, CaseReferenceIsUpToDate) {
  const Output o = rota("schema");
  ASSERT_EQ(o.code, 0);
  const fs::path doc = fs::path(ROTA_EXAMPLES).parent_path() / "docs" / "case-reference.md";
  EXPECT_EQ(o.out, slurp(doc)) << doc << " is stale: regenerate it with `make docs-ref`";
  for (const char* kind : {"## rotor", "## blade", "## station", "## section properties", "## uniform blade", "## loads", "## modes"}) {
    EXPECT_NE(o.out.find(kind), std::string::npos) << kind;
  }
}

TEST_F(BladeCli, EppsChandraExamplesRun) {
  for (const char* name : {"epps_chandra_sweep0.yaml", "epps_chandra_sweep45.yaml"}) {
    const Output o = rota(std::string("modes ") + example(name) + " --count 4 --json");
    ASSERT_EQ(o.code, 0) << name << "\n" << o.err;
    const auto j = nlohmann::json::parse(o.out);
    EXPECT_EQ(j["units"]["length"], "in");
    ASSERT_EQ(j["modes"].size(), 4u);
    EXPECT_EQ(j["modes"][0]["label"], "1F") << name;  // the thin strip flaps first
    EXPECT_EQ(j["modes"][0]["shape"]["r"].size(), 25u);  // 24 elements
  }
}

}  // namespace
