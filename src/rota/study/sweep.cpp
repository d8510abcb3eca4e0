#include "rota/study/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <numeric>
#include <set>
#include <thread>

#include "rota/core/error.hpp"
#include "rota/numerics/continuation_schedule.hpp"
#include "rota/numerics/mode_tracking.hpp"

namespace rota::study {
namespace {

SweepPoint failed_point(const char* why) {
  SweepPoint p;
  p.error = why;
  return p;
}

// Only the failures that belong to one point are caught: a bug or a lack of memory is not a
// property of the parameter value and must stop the sweep.
SweepPoint solve_point(const std::function<SweepPoint(double)>& point, double value) {
  SweepPoint p;
  try {
    p = point(value);
    p.ok = true;
    p.error.clear();
  } catch (const ConvergenceError& e) {
    p = failed_point(e.what());
  } catch (const InputError& e) {
    p = failed_point(e.what());
  }
  p.value = value;
  return p;
}

int worker_count(int threads, int points) {
  const int available = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(threads > 0 ? threads : available, 1, std::max(1, points));
}

}  // namespace

namespace {

// Solves the points handed out by next(w) (the index of worker w's next point, -1 when it has no
// more) on `workers` threads, the calling thread one of them, solve(k, w) each; progress after
// every point, never two at once. The first exception that is not a point's own failure stops
// the handing out and is rethrown once the running points end.
void drive(int n, int workers, const std::function<int(int)>& next, const std::function<void(int, int)>& solve,
           const std::function<void(int, int)>& progress) {
  std::mutex report;  // guards `done`, `fatal` and the progress calls
  std::atomic<bool> stop{false};
  int done = 0;
  std::exception_ptr fatal;
  auto work = [&](int w) {
    for (int k; !stop && (k = next(w)) >= 0;) {
      try {
        solve(k, w);
      } catch (...) {
        const std::lock_guard lock(report);
        if (!fatal) fatal = std::current_exception();
        stop = true;
        return;
      }
      const std::lock_guard lock(report);
      ++done;
      if (progress) progress(done, n);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  if (fatal) std::rethrow_exception(fatal);
}

}  // namespace

std::vector<SweepPoint> run_sweep(const std::vector<double>& values, const std::function<SweepPoint(double)>& point,
                                  int threads, const std::function<void(int, int)>& progress) {
  const int n = int(values.size());
  std::vector<SweepPoint> out(values.size());
  // Each worker takes the next unsolved point, so that slow points do not hold up a batch.
  std::atomic<int> next{0};
  drive(
      n, worker_count(threads, n), [&](int) { const int k = next++; return k < n ? k : -1; },
      [&](int k, int) { out[std::size_t(k)] = solve_point(point, values[std::size_t(k)]); }, progress);
  return out;
}

std::vector<SweepPoint> run_sweep_continued(const std::vector<double>& values, const ContinuedPoint& point,
                                            int threads, const std::function<void(int, int)>& progress) {
  const int n = int(values.size()), workers = worker_count(threads, n);
  std::vector<SweepPoint> out(values.size());
  // each worker's points a chain of neighbours (continuation_schedule.hpp), each handed its
  // predecessor's state
  numerics::ContinuationSchedule schedule(n, workers);
  std::vector<SweepState> state(std::size_t(workers), SweepState{});
  auto next = [&](int w) { return schedule.next(w); };
  auto solve = [&](int k, int w) {
    SweepState& s = state[std::size_t(w)];
    out[std::size_t(k)] = solve_point([&](double v) { return point(v, s); }, values[std::size_t(k)]);
    if (!out[std::size_t(k)].ok) s.reset();  // the next point starts afresh
  };
  drive(n, workers, next, solve, progress);
  return out;
}

std::vector<std::string> scalar_names(const std::vector<SweepPoint>& points) {
  std::vector<std::string> names;
  for (const SweepPoint& p : points) {
    for (const auto& [name, value] : p.scalars) {
      if (p.ok && std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

double scalar(const SweepPoint& point, const std::string& name) {
  for (const auto& [key, value] : point.scalars)
    if (key == name) return value;
  return std::nan("");
}

namespace {

// Branch labels become column names: an empty or repeated label gets a suffix.
std::vector<std::string> unique_labels(const std::vector<SweepEigen>& eigen) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (std::size_t b = 0; b < eigen.size(); ++b) {
    const std::string base = eigen[b].label.empty() ? "mode" + std::to_string(b + 1) : eigen[b].label;
    std::string label = base;
    for (int copy = 2; used.count(label); ++copy) label = base + "_" + std::to_string(copy);
    used.insert(label);
    out.push_back(label);
  }
  return out;
}

struct Match {
  int candidate = -1;
  double mac = std::nan("");
};

// Correlation needs every vector of the same, non-zero length. When the model's dofs change along
// the sweep (a sweep over the element count) or the analysis gives no vectors, the vectors of two
// points cannot be compared, and the branches keep their order by imaginary part instead.
bool comparable(const std::vector<const SweepEigen*>& last, const std::vector<SweepEigen>& next) {
  const Eigen::Index size = last.empty() ? 0 : last.front()->vector.size();
  if (size == 0) return false;
  for (const SweepEigen* e : last)
    if (e->vector.size() != size) return false;
  for (const SweepEigen& e : next)
    if (e.vector.size() != size) return false;
  return true;
}

std::vector<Match> match_by_correlation(const std::vector<const SweepEigen*>& last, const std::vector<SweepEigen>& next) {
  Eigen::MatrixXd correlation(Eigen::Index(last.size()), Eigen::Index(next.size()));
  for (std::size_t b = 0; b < last.size(); ++b)
    for (std::size_t m = 0; m < next.size(); ++m)
      correlation(Eigen::Index(b), Eigen::Index(m)) = numerics::complex_mac(last[b]->vector, next[m].vector);
  const std::vector<int> assigned = numerics::assign_by_correlation(correlation);
  std::vector<Match> out(last.size());
  for (std::size_t b = 0; b < last.size(); ++b) {
    if (assigned[b] >= 0) out[b] = {assigned[b], correlation(Eigen::Index(b), assigned[b])};
  }
  return out;
}

// The fallback: the k-th lowest branch (by its last imaginary part) takes the k-th lowest candidate.
std::vector<Match> match_by_order(const std::vector<const SweepEigen*>& last, const std::vector<SweepEigen>& next) {
  auto by_imag = [](auto imag, std::size_t n) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return imag(a) < imag(b); });
    return order;
  };
  const auto branches = by_imag([&](std::size_t b) { return last[b]->imag_per_rev; }, last.size());
  const auto candidates = by_imag([&](std::size_t m) { return next[m].imag_per_rev; }, next.size());
  std::vector<Match> out(last.size());
  for (std::size_t rank = 0; rank < branches.size() && rank < candidates.size(); ++rank)
    out[branches[rank]].candidate = int(candidates[rank]);
  return out;
}

void record(SweepBranch& branch, std::size_t k, const SweepEigen& e, double mac) {
  branch.real_per_rev[k] = e.real_per_rev;
  branch.imag_per_rev[k] = e.imag_per_rev;
  branch.damping_ratio[k] = e.damping_ratio;
  branch.mac[k] = mac;
  branch.mode_label[k] = e.label;
}

// follow_labels: each branch whose previous label is carried by exactly one eigenvalue of the next
// point takes it; the rest are matched as before among the eigenvalues left.
std::vector<Match> match(const std::vector<const SweepEigen*>& last, const std::vector<SweepEigen>& next,
                         bool follow_labels) {
  std::vector<Match> out(last.size());
  std::vector<bool> taken(next.size(), false);
  std::vector<std::size_t> rest_branches;
  for (std::size_t b = 0; b < last.size(); ++b) {
    int found = -1, count = 0;
    for (std::size_t m = 0; m < next.size() && follow_labels; ++m)
      if (next[m].label == last[b]->label) found = int(m), ++count;
    if (count == 1 && !taken[std::size_t(found)]) {
      const bool vectors = last[b]->vector.size() > 0 && last[b]->vector.size() == next[std::size_t(found)].vector.size();
      out[b] = {found, vectors ? numerics::complex_mac(last[b]->vector, next[std::size_t(found)].vector) : std::nan("")};
      taken[std::size_t(found)] = true;
    } else {
      rest_branches.push_back(b);
    }
  }
  if (rest_branches.empty()) return out;
  std::vector<const SweepEigen*> rest_last;
  std::vector<SweepEigen> rest_next;
  std::vector<int> index;
  for (std::size_t b : rest_branches) rest_last.push_back(last[b]);
  for (std::size_t m = 0; m < next.size(); ++m)
    if (!taken[m]) rest_next.push_back(next[m]), index.push_back(int(m));
  const std::vector<Match> rest = comparable(rest_last, rest_next) ? match_by_correlation(rest_last, rest_next)
                                                                   : match_by_order(rest_last, rest_next);
  for (std::size_t i = 0; i < rest_branches.size(); ++i)
    if (rest[i].candidate >= 0) out[rest_branches[i]] = {index[std::size_t(rest[i].candidate)], rest[i].mac};
  return out;
}

}  // namespace

std::vector<SweepBranch> track_modes(const std::vector<SweepPoint>& points, bool follow_labels) {
  const auto first = std::find_if(points.begin(), points.end(), [](const SweepPoint& p) { return p.ok; });
  if (first == points.end()) return {};
  const std::size_t n = points.size(), start = std::size_t(first - points.begin());
  const double nan = std::nan("");
  std::vector<SweepBranch> branches;
  std::vector<const SweepEigen*> last;  // each branch's eigenvalue at the latest point it was found
  for (const std::string& label : unique_labels(first->eigen)) {
    branches.push_back({label, std::vector<double>(n, nan), std::vector<double>(n, nan),
                        std::vector<double>(n, nan), std::vector<double>(n, nan), std::vector<std::string>(n)});
  }
  for (std::size_t b = 0; b < branches.size(); ++b) {
    record(branches[b], start, first->eigen[b], 1.0);
    last.push_back(&first->eigen[b]);
  }
  for (std::size_t k = start + 1; k < n; ++k) {
    const std::vector<SweepEigen>& next = points[k].eigen;
    if (!points[k].ok || branches.empty()) continue;
    const std::vector<Match> matches = match(last, next, follow_labels);
    for (std::size_t b = 0; b < branches.size(); ++b) {
      const Match& m = matches[b];
      if (m.candidate < 0) continue;
      record(branches[b], k, next[std::size_t(m.candidate)], m.mac);
      last[b] = &next[std::size_t(m.candidate)];
    }
  }
  return branches;
}

}  // namespace rota::study
