// No input can crash `rota`: many broken case files, each must give exit code 2 and
// `error: FILE:LINE:COL: ...` on stderr, pointing at the offending line. Plus a seeded random
// mutation test of a valid case through load_case (succeeds or throws InputError, nothing else).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cli_support.hpp"
#include "rota/input/case_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rota::test;

// A valid case touching every object kind; the line numbers below refer to it.
const std::string kBase = R"(rota: 1
units: SI
materials:
  steel: {E: 2.0e11, nu: 0.3, rho: 7800}
  cf:
    E1: 1.4e11
    E2: 1.0e10
    G12: 5.0e9
    G23: 3.5e9
    nu12: 0.3
    rho: 1600
sections:
  box:
    type: box
    width: 0.2
    height: 0.1
    walls:
      all:
        - {material: cf, thickness: 0.002, angle: 15, repeat: 3}
    webs:
      - {x2: 0.0, plies: [{material: cf, thickness: 0.003}]}
    mesh: {order: 2, elements_per_ply: 1}
  bar: {type: rectangle, width: 0.1, height: 0.05, material: steel}
  pipe:
    type: tube
    outer_radius: 0.05
    plies: [{material: steel, thickness: 0.005}]
  cee:
    type: contour
    segments:
      - line: {from: [0.05, -0.05], to: [0.0, -0.05]}
        plies: [{material: steel, thickness: 0.002}]
      - arc: {center: [0.0, 0.0], radius: 0.05, from_deg: 270, to_deg: 90}
        plies: [{material: steel, thickness: 0.002}]
  quad:
    type: mesh
    nodes: [[0, 0], [0.1, 0], [0.1, 0.1], [0, 0.1]]
    elements:
      - {nodes: [1, 2, 3, 4], material: steel}
)";

std::string delete_line(const std::string& s, int line) { return set_line(s, line, ""); }
std::string garbage(unsigned seed, bool with_nul) {
  std::mt19937 rng(seed);
  std::string s;
  for (int i = 0; i < 4000; ++i) {
    char c = char(rng() % 256);
    if (!with_nul && c == 0) c = 'x';
    s += c;
  }
  return s;
}

struct Broken {
  std::string name;
  std::string text;
  int line;  // expected error line; 0: any line
  std::string fragment = "";  // expected in the message
};

std::vector<Broken> broken_cases() {
  const std::string& b = kBase;
  return {
      {"unknown_root_key", b + "colour: red\n", 40, "unknown key `colour`"},
      {"unknown_material_key", replace(b, "nu: 0.3, rho", "nu: 0.3, nuu: 0.2, rho"), 4, "unknown key"},
      {"unknown_section_key", set_line(b, 15, "    widht: 0.2"), 15, "did you mean `width`"},
      {"unknown_walls_key", set_line(b, 18, "      al:"), 18, "unknown key `al`"},
      {"unknown_ply_key", replace(b, "angle: 15, repeat", "angel: 15, repeat"), 19, "unknown key `angel`"},
      {"unknown_web_key", replace(b, "{x2: 0.0,", "{x2: 0.0, y2: 1,"), 21, "unknown key `y2`"},
      {"unknown_density_key", replace(b, "elements_per_ply: 1}", "elements_per_ply: 1, foo: 2}"), 22, "foo"},
      {"unknown_line_key", replace(b, "to: [0.0, -0.05]}", "to: [0.0, -0.05], via: [1, 1]}"), 31, "via"},
      {"unknown_element_key", replace(b, "4], material: steel}", "4], material: steel, color: 1}"), 39, "color"},
      {"missing_rota", delete_line(b, 1), 1, "rota: 1"},
      {"wrong_rota_version", set_line(b, 1, "rota: 2"), 1, "version"},
      {"quoted_rota_version", set_line(b, 1, "rota: \"1\""), 1, "integer"},
      {"bad_units", set_line(b, 2, "units: metric"), 2, "SI or US"},
      {"missing_units", delete_line(b, 2), 1, "units"},
      {"missing_width", delete_line(b, 15), 14, "missing required key `width`"},
      {"missing_E2", delete_line(b, 7), 6, "`E2`"},
      {"missing_G23_and_nu23", delete_line(b, 9), 6, "G23"},
      {"missing_thickness", replace(b, "thickness: 0.002, angle: 15, ", ""), 19, "thickness"},
      {"missing_type", delete_line(b, 25), 25, "type"},
      {"unknown_type", set_line(b, 14, "    type: boxx"), 14, "box, rectangle"},
      {"width_not_a_number", set_line(b, 15, "    width: abc"), 15, "must be a number"},
      {"width_quoted_string", set_line(b, 15, "    width: \"0.2\""), 15, "string"},
      {"width_empty", set_line(b, 15, "    width:"), 15, "nothing"},
      {"width_list", set_line(b, 15, "    width: [0.2]"), 15, "list"},
      {"width_huge", set_line(b, 15, "    width: 1e999"), 15, "out of range"},
      {"width_nan", set_line(b, 15, "    width: .nan"), 15, "finite"},
      {"E_inf", replace(b, "E: 2.0e11", "E: .inf"), 4, "finite"},
      {"negative_thickness", replace(b, "thickness: 0.002, angle: 15", "thickness: -0.002, angle: 15"), 19, "positive"},
      {"zero_thickness", replace(b, "thickness: 0.002, angle: 15", "thickness: 0, angle: 15"), 19, "positive"},
      {"zero_modulus", set_line(b, 7, "    E2: 0"), 7, "positive"},
      {"negative_modulus", replace(b, "E: 2.0e11", "E: -2.0e11"), 4, "positive"},
      {"not_positive_definite", set_line(b, 10, "    nu12: 5"), 10, "positive definite"},
      {"isotropic_nu_out_of_range", replace(b, "nu: 0.3", "nu: 0.7"), 4, "Poisson"},
      {"isotropic_nu_and_G", replace(b, "nu: 0.3,", "nu: 0.3, G: 8e10,"), 4, "not both"},
      {"material_kind_unknown", replace(b, "{E: 2.0e11,", "{Ex: 2.0e11,"), 4, "isotropic"},
      {"materials_is_a_list", insert_after(delete_line(delete_line(delete_line(delete_line(delete_line(
           delete_line(delete_line(delete_line(delete_line(b, 11), 10), 9), 8), 7), 6), 5), 4), 3), 2,
           "materials: [steel]"), 0, "materials"},
      {"undefined_ply_material", replace(b, "material: cf, thickness: 0.002", "material: cfx, thickness: 0.002"), 19, "undefined material `cfx`"},
      {"undefined_rectangle_material", replace(b, "material: steel}\n  pipe", "material: iron}\n  pipe"), 23, "undefined material"},
      {"repeat_zero", replace(b, "repeat: 3", "repeat: 0"), 19, ">= 1"},
      {"repeat_fraction", replace(b, "repeat: 3", "repeat: 2.5"), 19, "integer"},
      {"repeat_huge", replace(b, "repeat: 3", "repeat: 2000000000"), 19, "plies"},
      {"order_3", replace(b, "order: 2", "order: 3"), 22, "1 or 2"},
      {"element_size_tiny", replace(b, "elements_per_ply: 1}", "elements_per_ply: 1, element_size: 1e-9}"), 22, "too many elements"},
      {"rectangle_divisions_huge", replace(b, "material: steel}\n  pipe", "material: steel, mesh: {divisions: 100000}}\n  pipe"), 23, "at most 1000"},
      {"web_x2_list", replace(b, "x2: 0.0", "x2: [1, 2]"), 21, "number"},
      {"web_outside_box", replace(b, "x2: 0.0", "x2: 0.2"), 21, "outside the inner box"},
      {"web_in_side_wall", replace(b, "x2: 0.0", "x2: -0.096"), 21, "outside the inner box"},
      {"box_plies_too_thick", replace(b, "thickness: 0.002, angle: 15", "thickness: 0.02, angle: 15"), 19, "no room"},
      {"walls_all_and_top", insert_after(b, 19, "      top: [{material: cf, thickness: 0.001}]"), 20, "cannot be combined"},
      {"walls_missing_bottom", set_line(delete_line(b, 19), 18, "      top: [{material: cf, thickness: 0.001}]"), 18, "bottom"},
      {"tube_plies_too_thick", replace(b, "thickness: 0.005", "thickness: 0.06"), 27, "outer radius"},
      {"zero_length_line", replace(b, "to: [0.0, -0.05]", "to: [0.05, -0.05]"), 31, "zero-length"},
      {"segments_not_joined", replace(b, "to: [0.0, -0.05]", "to: [0.0, -0.04]"), 33, "join end to end"},
      {"arc_zero_radius", replace(b, "radius: 0.05, from", "radius: 0, from"), 33, "positive"},
      {"arc_negative_radius", replace(b, "radius: 0.05, from", "radius: -1, from"), 33, "positive"},
      {"arc_zero_sweep", replace(b, "to_deg: 90", "to_deg: 270"), 33, "zero sweep"},
      {"segment_line_and_arc", replace(b, "      - arc: {center", "      - line: {from: [0, 0], to: [1, 1]}\n        arc: {center"), 33, "exactly one"},
      {"point_of_three", replace(b, "from: [0.05, -0.05]", "from: [0.05, -0.05, 1]"), 31, "two numbers"},
      {"node_quoted_coordinate", replace(b, "[0.1, 0.1]", "[0.1, \"0.1\"]"), 37, "string"},
      {"element_three_nodes", replace(b, "nodes: [1, 2, 3, 4]", "nodes: [1, 2, 3]"), 39, "4 or 8"},
      {"element_node_out_of_range", replace(b, "nodes: [1, 2, 3, 4]", "nodes: [1, 2, 3, 9]"), 39, "out of range"},
      {"element_node_zero", replace(b, "nodes: [1, 2, 3, 4]", "nodes: [0, 2, 3, 4]"), 39, ">= 1"},
      {"element_node_twice", replace(b, "nodes: [1, 2, 3, 4]", "nodes: [1, 2, 2, 4]"), 39, "twice"},
      {"duplicate_material", insert_after(b, 4, "  steel: {E: 1.0e11, nu: 0.3}"), 5, "duplicate material name"},
      {"duplicate_section", replace(b, "  bar: {", "  box: {"), 23, "duplicate section name"},
      {"duplicate_key", replace(b, "nu: 0.3, rho", "nu: 0.3, nu: 0.2, rho"), 4, "duplicate key"},
      {"section_name_with_slash", replace(b, "  bar: {", "  ../bar: {"), 23, "file names"},
      {"yaml_unclosed_flow", replace(b, "material: steel}\n  pipe", "material: steel\n  pipe"), 0, "YAML"},
      {"yaml_bad_indent", set_line(b, 15, "      width: 0.2"), 0, "YAML"},
      {"yaml_undefined_alias", set_line(b, 15, "    width: *nowhere"), 0, ""},
      {"yaml_tab_indent", set_line(b, 15, "\twidth: 0.2"), 0, ""},
      {"empty_file", "", 1, "empty"},
      {"only_comments", "# nothing here\n\n", 1, "empty"},
      {"root_is_a_list", "- rota\n- 1\n", 1, "map"},
      {"root_is_a_scalar", "rota\n", 1, "map"},
      {"binary_garbage_with_nul", garbage(1, true), 0, ""},
      {"binary_garbage", garbage(2, false), 0, ""},
      {"deeply_nested_junk", b + "title: " + std::string(20000, '[') + std::string(20000, ']') + "\n", 40, ""},
      {"deeply_nested_maps", b + "junk: " + [] { std::string s; for (int i = 0; i < 3000; ++i) s += "{a: "; return s + "1" + std::string(3000, '}'); }() + "\n", 40, ""},
  };
}

class BrokenInputs : public CliTest {
 protected:
  BrokenInputs() : CliTest("broken") {}
};

TEST_F(BrokenInputs, BaseCaseIsValid) {
  const fs::path file = dir_ / "base.yaml";
  std::ofstream(file) << kBase;
  const Output r = run_rota("check '" + file.string() + "'", dir_);
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(BrokenInputs, EveryBrokenFileGivesExitCode2AndItsLocation) {
  const auto cases = broken_cases();
  ASSERT_GE(cases.size(), 40u);
  for (const Broken& c : cases) {
    const fs::path file = dir_ / (c.name + ".yaml");
    std::ofstream(file, std::ios::binary) << c.text;
    // The geometric ones must also stop `rota section` before any meshing.
    const bool geometric = c.name.find("web_") == 0 || c.name.find("box_") == 0 || c.name.find("tube_") == 0 ||
                           c.name.find("arc_") == 0 || c.name.find("segment") != std::string::npos ||
                           c.name.find("element_") == 0 || c.name.find("zero_length") == 0;
    std::vector<std::string> commands = {"check"};
    if (geometric) commands.push_back("section --no-plots");
    for (const std::string& command : commands) {
      SCOPED_TRACE(c.name + " (" + command + ")");
      const Output r = run_rota(command + " '" + file.string() + "'", dir_);
      EXPECT_EQ(r.code, 2) << r.err;
      const std::string prefix = "error: " + file.string() + ":";
      ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
      int line = 0, column = 0;
      char colon = 0;
      std::istringstream rest(r.err.substr(prefix.size()));
      rest >> line >> colon >> column;
      EXPECT_EQ(colon, ':') << r.err;
      EXPECT_GT(line, 0) << r.err;
      EXPECT_GT(column, 0) << r.err;
      if (c.line > 0) {
        EXPECT_EQ(line, c.line) << r.err;
      }
      EXPECT_NE(r.err.find(c.fragment), std::string::npos) << "expected '" << c.fragment << "' in " << r.err;
    }
  }
}

TEST_F(BrokenInputs, MissingFileAndDirectory) {
  Output r = run_rota("check '" + (dir_ / "nope.yaml").string() + "'", dir_);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("error: " + (dir_ / "nope.yaml").string() + ":", 0), 0u) << r.err;
  r = run_rota("check '" + dir_.string() + "'", dir_);
  EXPECT_EQ(r.code, 2) << r.err;
}

// Random byte and line mutations of the valid case: the reader must either accept the text or
// throw InputError with a location; never another exception, never a crash.
TEST(BrokenInputsMutation, SeededMutationsOnlyEverThrowInputError) {
  const std::vector<std::string> tokens = {":", "- ", "{", "}", "[", "]", ",", "&a ", "*a", "!!int ",
                                           "~", "-1", "0", "1e999", ".nan", "\t", "'", "\"", "#", "? ",
                                           "|\n", ">\n", "%YAML 1.2\n", "---\n", "...\n", "\xff\xfe", "@"};
  std::mt19937 rng(20240611);
  int accepted = 0, rejected = 0;
  for (int iteration = 0; iteration < 400; ++iteration) {
    std::string text = kBase;
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t pos = rng() % text.size();
      switch (rng() % 6) {
        case 0: text[pos] = char(32 + rng() % 95); break;                  // printable byte
        case 1: text[pos] = char(rng() % 256); break;                      // any byte
        case 2: text.erase(pos, 1 + rng() % 8); break;                     // delete a few bytes
        case 3: text.insert(pos, tokens[rng() % tokens.size()]); break;    // YAML punctuation
        case 4: {                                                          // duplicate a line
          const std::size_t start = text.rfind('\n', pos) == std::string::npos ? 0 : text.rfind('\n', pos) + 1;
          const std::size_t end = text.find('\n', pos);
          if (end != std::string::npos) text.insert(start, text.substr(start, end - start + 1));
          break;
        }
        default: text.resize(pos); break;                                   // truncate
      }
    }
    try {
      rota::input::parse_case(text, "mutant.yaml");
      ++accepted;
    } catch (const rota::InputError& err) {
      ++rejected;
      EXPECT_GT(err.where().line, 0) << "no line for: " << err.what() << "\n--- text ---\n" << text;
    } catch (const std::exception& err) {
      ADD_FAILURE() << "iteration " << iteration << ": not an InputError: " << err.what() << "\n--- text ---\n" << text;
    }
  }
  EXPECT_GT(rejected, 100);  // the mutations really do break files
  RecordProperty("accepted", accepted);
}

}  // namespace
