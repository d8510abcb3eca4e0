// `rota section`: the cross-section analysis of the sections of a case file.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cmd_common.hpp"
#include "rota/core/version.hpp"
#include "rota/input/case_file.hpp"
#include "rota/input/json_text.hpp"
#include "rota/input/reference.hpp"
#include "rota/output/finite_check.hpp"
#include "rota/output/plots.hpp"
#include "rota/output/section_output.hpp"
#include "rota/section/section_mesh.hpp"
#include "rota/section/section_solver.hpp"

namespace rota::app {
namespace {

using section::kComponentNames;

const char* type_name(const section::SectionSpec& s) {
  static const char* names[] = {"box", "rectangle", "tube", "contour", "mesh"};
  return names[s.geometry.index()];
}

template <typename M>
void print_matrix(const M& m, const std::vector<std::string>& labels) {
  std::cout << fmt::format("{:>12}", "");
  for (const auto& l : labels) std::cout << fmt::format(" {:>13}", l);
  std::cout << "\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::cout << fmt::format("{:>12}", labels[i]);
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::cout << fmt::format(" {:>13.6e}", m(i, j));
    std::cout << "\n";
  }
}

// E.g. "shear_center [0.012, -0.003] m; principal axes at 12.5 deg from x2 toward x3".
std::string reference_text(const input::Reference& requested, const input::ResolvedReference& ref,
                           const std::string& length) {
  const std::string axes = requested.axes == "section"     ? "section axes"
                           : requested.axes == "principal" ? "principal axes"
                                                           : "axes";
  return fmt::format("{} [{:.6g}, {:.6g}] {}; {} at {:.6g} deg from x2 toward x3", ref.name, ref.point.x(),
                     ref.point.y(), length, axes, ref.axes_deg);
}

void print_section(const section::SectionSpec& spec, const section::SectionMesh& mesh,
                   const section::SectionResult& r, const input::Reference& requested,
                   const input::MatricesAbout& about, const std::string& units) {
  const output::UnitLabels u = output::unit_labels(units);
  std::cout << fmt::format("Section {} ({}: {} nodes, {} elements of order {})\n", spec.name,
                           type_name(spec), mesh.nodes.size(), mesh.elements.size(),
                           mesh.nodes_per_element() == 8 ? 2 : 1);
  std::cout << fmt::format("Units {}: force {}, length {}, mass {}.\n", units, u.force, u.length, u.mass);
  std::cout << fmt::format("Reference point {}.\n", reference_text(requested, about.reference, u.length));
  std::cout << "The matrices are about this point and axes; the centres are in section coordinates.\n";
  std::cout << "\n6x6 Timoshenko stiffness [strains: gamma11 gamma12 gamma13 kappa1 kappa2 kappa3]\n";
  print_matrix(about.stiffness, std::vector<std::string>(kComponentNames.begin(), kComponentNames.end()));
  std::cout << "\n4x4 classical stiffness\n";
  print_matrix(about.stiffness_4x4, {"extension", "torsion", "bending_x2", "bending_x3"});
  auto pt = [](const Eigen::Vector2d& p) { return fmt::format("[{:.6g}, {:.6g}]", p.x(), p.y()); };
  std::cout << fmt::format("\nshear centre        {} {}\n", pt(r.shear_center), u.length);
  std::cout << fmt::format("tension centre      {} {}\n", pt(r.tension_center), u.length);
  std::cout << fmt::format("mass centre         {} {}\n", pt(r.mass_center), u.length);
  std::cout << fmt::format("mass per length     {:.6g} {} per {}\n", r.mass_per_length, u.mass, u.length);
  std::cout << fmt::format("area                {:.6g} {}^2\n", r.area, u.length);
  std::cout << fmt::format("principal axis      {:.6g} deg (from x2 toward x3)\n\n", r.principal_axis_deg);
}

// One section of the run, solved.
struct Analysed {
  section::SectionSpec spec;
  section::SectionMesh mesh;
  section::SectionResult result;
  input::Reference requested;
  input::MatricesAbout about;
};

// --about X2,X3 far from the section is refused (input::far_reference_point); a point of the
// case file was checked when the file was read.
void check_about(const SectionOptions& o, const Analysed& a) {
  if (o.about.empty() || a.mesh.nodes.empty()) return;
  Eigen::Vector2d lo = a.mesh.nodes.front(), hi = lo;
  for (const Eigen::Vector2d& p : a.mesh.nodes) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (const auto why = input::far_reference_point(a.requested, lo, hi))
    throw UsageError(fmt::format("--about {}: {}", o.about, *why));
}

}  // namespace

int run_section(const SectionOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string text = read_file(o.case_file);
  const input::Case c = input::load_case(o.case_file);

  std::vector<section::SectionSpec> selected;
  if (!o.section.empty()) {
    const section::SectionSpec* s = c.find_section(o.section);
    if (!s) {
      std::string names;
      for (const auto& x : c.sections) names += (names.empty() ? "" : ", ") + x.name;
      throw InputError({o.case_file, 0, 0},
                       fmt::format("no section named `{}`; the case has: {}", o.section, names));
    }
    selected.push_back(*s);
  } else {
    selected = c.sections;
  }
  if (o.order) {
    for (auto& s : selected) {
      if (std::holds_alternative<section::MeshSpec>(s.geometry)) {
        if (s.mesh.order != *o.order) spdlog::warn("section {}: --order ignored, a user mesh keeps its elements", s.name);
      } else {
        s.mesh.order = *o.order;
      }
    }
  }
  std::optional<output::OutputSet> out = open_outputs(o.out_dir);

  // every section solved and its result checked before anything is printed
  std::vector<Analysed> analysed;
  input::Json sections = input::Json::object();
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const section::SectionSpec& spec = selected[i];
    if (selected.size() > 1) spdlog::info("section {}/{}: {}", i + 1, selected.size(), spec.name);
    Analysed a{spec, section::build_section_mesh(spec, c.materials), {}, c.reference(spec.name), {}};
    if (!o.about.empty()) input::set_point(a.requested, o.about);  // checked by the command line
    if (!o.axes.empty()) input::set_axes(a.requested, o.axes);
    check_about(o, a);
    a.result = section::analyze_section(a.mesh);
    a.about = input::matrices_about(a.result, input::resolve(a.requested, a.result));
    sections[spec.name] = output::section_result_json(a.mesh, a.result, a.about, c.units);
    output::require_finite(sections[spec.name], "sections." + spec.name);
    analysed.push_back(std::move(a));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const input::Json doc = {{"rota_version", kVersion},
                        {"command", "section"},
                        {"case", o.case_file},
                        {"input_sha256", sha256_hex(text)},
                        {"units", c.units},
                        {"wall_time_s", wall},
                        {"sections", sections}};
  output::require_finite(doc);
  if (!o.json) {
    for (const Analysed& a : analysed) print_section(a.spec, a.mesh, a.result, a.requested, a.about, c.units);
  }
  if (out) {
    for (const Analysed& a : analysed) output::write_section_csvs(out->path(), a.spec.name, a.mesh, a.result, a.about);
    output::write_file_atomic(out->path() / "result.json", input::json_text(doc) + "\n");
    if (o.plots) {
      for (const Analysed& a : analysed) output::draw_section_plots(out->path(), a.spec.name);
    }
  }
  if (o.json) std::cout << input::json_text(doc) << "\n";
  commit_outputs(out);
  return 0;
}

}  // namespace rota::app
