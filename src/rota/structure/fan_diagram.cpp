#include "rota/structure/fan_diagram.hpp"

#include <algorithm>
#include <future>
#include <thread>

#include "rota/numerics/mode_tracking.hpp"

namespace rota::structure {
namespace {

struct SpeedModes {
  std::vector<Mode> modes;
  Eigen::MatrixXd M;
};

SpeedModes modes_at(const beam::StructuralCase& c, double rpm, int count) {
  beam::StructuralCase ci = c;
  ci.rotor.rpm = rpm;
  const beam::BladeModel model(ci);
  const StaticResult eq = solve_static(model);
  const beam::Tangents t = model.tangents(eq.q);
  ModesOptions o;
  o.count = count;
  return {modes_from_tangents(model, t, o), t.M};
}

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::MatrixXd& M) {
  const double ab = a.dot(M * b);
  return ab * ab / (a.dot(M * a) * b.dot(M * b));
}

}  // namespace

int FanBranch::changed_from() const {
  // the field letters: a renumbering within one field (two flap modes passing) is no change
  auto field = [](const std::string& l) { return l.empty() ? '\0' : l.back(); };
  int k = int(mode_label.size());
  while (k > 0 && !mode_label[std::size_t(k - 1)].empty() && field(mode_label[std::size_t(k - 1)]) != field(label)) --k;
  return k < int(mode_label.size()) ? k : -1;
}

FanResult fan_diagram(const beam::StructuralCase& c, const std::vector<double>& rpm, int count,
                      const std::function<void(int, int)>& progress) {
  const int n = int(rpm.size());
  const int extra = count + 4;  // a few more than reported, so that crossing modes can be followed
  std::vector<SpeedModes> at(n);
  // the speeds are independent: solve them on the available cores, report in order
  const int workers = std::max(1u, std::thread::hardware_concurrency());
  int next = 0, done = 0;
  while (next < n) {
    std::vector<std::future<SpeedModes>> batch;
    const int start = next;
    for (; next < n && next - start < workers; ++next)
      batch.push_back(std::async(std::launch::async, modes_at, std::cref(c), rpm[next], extra));
    for (int i = 0; i < int(batch.size()); ++i) {
      at[start + i] = batch[i].get();
      if (progress) progress(++done, n);
    }
  }

  FanResult fan;
  fan.rpm = rpm;
  if (n == 0) return fan;
  std::vector<Eigen::VectorXd> last;
  for (int b = 0; b < count && b < int(at[0].modes.size()); ++b) {
    fan.branches.push_back({at[0].modes[b].label, {at[0].modes[b].frequency_hz}, {1.0}, {at[0].modes[b].label}});
    last.push_back(at[0].modes[b].shape);
  }
  for (int k = 1; k < n; ++k) {
    const auto& modes = at[k].modes;
    Eigen::MatrixXd correlation(Eigen::Index(fan.branches.size()), Eigen::Index(modes.size()));
    for (int b = 0; b < int(fan.branches.size()); ++b)
      for (int m = 0; m < int(modes.size()); ++m) correlation(b, m) = mac(last[b], modes[m].shape, at[k].M);
    const std::vector<int> assigned = numerics::assign_by_correlation(correlation);
    for (int b = 0; b < int(fan.branches.size()); ++b) {
      const int m = assigned[b];
      fan.branches[b].frequency_hz.push_back(m >= 0 ? modes[m].frequency_hz : std::nan(""));
      fan.branches[b].mac.push_back(m >= 0 ? correlation(b, m) : 0.0);
      fan.branches[b].mode_label.push_back(m >= 0 ? modes[m].label : std::string());
      if (m >= 0) last[b] = modes[m].shape;
    }
  }
  return fan;
}

}  // namespace rota::structure
