#include "rota/study/composite_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <future>
#include <limits>
#include <ostream>
#include <thread>

#include "rota/beam/blade_model.hpp"
#include "rota/beam/section_link.hpp"
#include "rota/core/error.hpp"
#include "rota/numerics/mode_tracking.hpp"
#include "rota/section/section_mesh.hpp"
#include "rota/section/section_solver.hpp"
#include "rota/structure/static_equilibrium.hpp"

namespace rota::study {
namespace {

struct Solved {
  std::vector<structure::Mode> modes;
  Eigen::MatrixXd M;  // mass matrix at the equilibrium, for the correlation
};

Solved solve_at(const CaseBuilder& build, double value, int count, bool gyroscopic) {
  const beam::BladeModel model(build(value));
  const structure::StaticResult eq = structure::solve_static(model);
  const beam::Tangents t = model.tangents(eq.q);
  structure::ModesOptions o;
  o.count = count;
  o.gyroscopic = gyroscopic;
  return {structure::modes_from_tangents(model, t, o), t.M};
}

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::MatrixXd& M) {
  const double ab = a.dot(M * b);
  return ab * ab / (a.dot(M * a) * b.dot(M * b));
}

}  // namespace

double StudyBranch::range() const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double f : per_rev)
    if (std::isfinite(f)) lo = std::min(lo, f), hi = std::max(hi, f);
  return hi >= lo ? hi - lo : std::nan("");
}

const StudyBranch* ParametricStudy::branch(const std::string& label) const {
  for (const StudyBranch& b : branches)
    if (b.label == label) return &b;
  return nullptr;
}

double ParametricStudy::min_mac() const {
  double m = 1.0;
  for (const StudyBranch& b : branches)
    for (double v : b.mac) m = std::min(m, v);
  return m;
}

ParametricStudy run_parametric_study(const std::string& parameter, const std::vector<double>& values,
                                     const CaseBuilder& build, const StudyOptions& o) {
  ParametricStudy study;
  study.parameter = parameter;
  study.values = values;
  const int n = int(values.size());
  if (n == 0) return study;
  const int extra = o.modes + 4;  // a few more than reported, so that crossing modes can be followed

  std::vector<Solved> at(n);
  const int workers = o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  for (int next = 0; next < n;) {
    std::vector<std::future<Solved>> batch;
    const int start = next;
    for (; next < n && next - start < workers; ++next)
      batch.push_back(std::async(std::launch::async, solve_at, std::cref(build), values[next], extra, o.gyroscopic));
    std::exception_ptr failure;
    for (int i = 0; i < int(batch.size()); ++i) {
      try {
        at[start + i] = batch[i].get();
      } catch (...) {
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
  }
  for (int k = 0; k < n; ++k) {
    if (at[k].M.rows() != at[0].M.rows())
      throw std::invalid_argument("parametric study " + parameter +
                                  ": the blade's mesh changes with the parameter (dofs differ)");
    StudyPoint p;
    p.value = values[k];
    p.modes = at[k].modes;
    study.points.push_back(std::move(p));
  }

  int ref = 0;
  for (int k = 1; k < n; ++k)
    if (std::abs(values[k] - o.reference) < std::abs(values[ref] - o.reference)) ref = k;
  study.reference_index = ref;

  const int nb = std::min<int>(o.modes, int(at[ref].modes.size()));
  const double nan = std::nan("");
  std::vector<int> chosen(std::size_t(nb) * n, -1);  // mode index of branch b at value k
  for (int b = 0; b < nb; ++b) chosen[std::size_t(b) * n + ref] = b;
  std::vector<double> corr(std::size_t(nb) * n, 1.0);

  // Follow outward from the reference: each value is matched against its neighbour toward it.
  auto follow = [&](int k, int from) {
    const auto& modes = at[k].modes;
    Eigen::MatrixXd c = Eigen::MatrixXd::Constant(nb, int(modes.size()), nan);  // NaN: no previous shape
    for (int b = 0; b < nb; ++b) {
      const int prev = chosen[std::size_t(b) * n + from];
      if (prev < 0) continue;
      for (int m = 0; m < int(modes.size()); ++m) c(b, m) = mac(at[from].modes[prev].shape, modes[m].shape, at[k].M);
    }
    const std::vector<int> match = numerics::assign_by_correlation(c);
    for (int b = 0; b < nb; ++b) {
      if (match[b] < 0) continue;
      chosen[std::size_t(b) * n + k] = match[b];
      corr[std::size_t(b) * n + k] = c(b, match[b]);
    }
  };
  for (int k = ref + 1; k < n; ++k) follow(k, k - 1);
  for (int k = ref - 1; k >= 0; --k) follow(k, k + 1);

  for (int b = 0; b < nb; ++b) {
    StudyBranch br;
    br.label = at[ref].modes[b].label;
    for (int k = 0; k < n; ++k) {
      const int m = chosen[std::size_t(b) * n + k];
      br.per_rev.push_back(m >= 0 ? at[k].modes[m].frequency_per_rev : nan);
      br.hz.push_back(m >= 0 ? at[k].modes[m].frequency_hz : nan);
      br.labels.push_back(m >= 0 ? at[k].modes[m].label : "");
      br.mac.push_back(m >= 0 ? corr[std::size_t(b) * n + k] : 0.0);
    }
    study.branches.push_back(std::move(br));
  }
  return study;
}

void write_study_csv(const ParametricStudy& s, std::ostream& out) {
  out << s.parameter;
  for (const StudyBranch& b : s.branches) out << ',' << b.label;
  for (const StudyBranch& b : s.branches) out << ',' << b.label << "_mode";
  out << '\n';
  char buf[64];
  for (std::size_t k = 0; k < s.values.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%g", s.values[k]);
    out << buf;
    for (const StudyBranch& b : s.branches) {
      if (std::isfinite(b.per_rev[k])) {
        std::snprintf(buf, sizeof buf, "%.6f", b.per_rev[k]);
        out << ',' << buf;
      } else {
        out << ',';
      }
    }
    for (const StudyBranch& b : s.branches) out << ',' << b.labels[k];
    out << '\n';
  }
}

// ---- composite box blades ----

section::BoxSpec with_wall_angles(const section::BoxSpec& box, std::optional<double> lambda_h,
                                  std::optional<double> lambda_v) {
  section::BoxSpec b = box;
  auto set = [](section::Layup& l, double angle) {
    for (section::Ply& p : l) p.angle_deg = angle;
  };
  if (lambda_h) {
    set(b.top, *lambda_h);
    set(b.bottom, -*lambda_h);
  }
  if (lambda_v) {
    set(b.right, *lambda_v);
    set(b.left, -*lambda_v);
    for (section::Web& w : b.webs) set(w.plies, *lambda_v);
  }
  return b;
}

beam::BeamSection analyse_section(const section::SectionSpec& spec, const section::MaterialTable& materials) {
  // thread-safe: the section solver serializes its BLAS calls itself (sparse_cholesky.cpp)
  return beam::from_section_result(section::analyze_section(section::build_section_mesh(spec, materials)));
}

beam::StructuralCase uniform_blade_case(const BladeLayout& layout, const beam::BeamSection& section,
                                        const std::string& label) {
  beam::StructuralCase c;
  c.rotor = layout.rotor;
  c.blade.elements = layout.elements;
  c.blade.tip = layout.tip;
  c.blade.pretwist = {{layout.rotor.root_offset, 0.0}, {layout.rotor.radius, 0.0}};
  c.blade.stations = {{layout.rotor.root_offset, section, label}, {layout.rotor.radius, section, label}};
  return c;
}

BladeLayout blade_layout(const beam::StructuralCase& c) {
  BladeLayout l;
  l.rotor = c.rotor;
  l.elements = c.blade.elements;
  l.tip = c.blade.tip;
  return l;
}

}  // namespace rota::study
