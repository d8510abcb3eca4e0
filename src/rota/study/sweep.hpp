#pragma once
// Parameter sweeps: one analysis repeated over values of a parameter, the points solved in
// parallel and independently (a point that does not converge is recorded, the others go on), and
// the eigenvalues of the points followed across the sweep as branches by eigenvector correlation.
// No I/O here: the caller says how to solve one point (apps/rota/cmd_sweep.cpp edits and re-reads
// the case file) and writes the result (output/sweep_output.hpp).
#include <Eigen/Dense>
#include <any>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace rota::study {

// One eigenvalue of a point, per rev: s / Omega = real + i imag; damping_ratio = -real / |s|.
struct SweepEigen {
  std::string label;  // e.g. "1F"; names the branch when this is at the first converged point
  double real_per_rev = 0.0;
  double imag_per_rev = 0.0;
  double damping_ratio = 0.0;
  Eigen::VectorXcd vector;  // eigenvector (mode shape) in the model's dofs; only for tracking
};

struct SweepPoint {
  double value = 0.0;  // of the swept parameter
  bool ok = false;     // set by run_sweep: false when the point failed, `error` says why
  std::string error;
  std::vector<std::pair<std::string, double>> scalars;  // named results, e.g. {"tip_u3", 0.12}
  std::vector<SweepEigen> eigen;                        // empty for analyses without eigenvalues
};

// One eigenvalue followed across the sweep; every vector has one entry per point, NaN at the
// points that failed or where the branch found no match.
struct SweepBranch {
  std::string label;  // at the first converged point (made unique across branches)
  std::vector<double> real_per_rev, imag_per_rev, damping_ratio;
  std::vector<double> mac;  // correlation with the branch at the previous converged point (1 at the first)
  // the label of the eigenvalue the branch follows at each point ("" where it has none): where
  // it differs from `label` the branch has changed character (modes that veer and exchange
  // their shapes), and the plots name the branch by both
  std::vector<std::string> mode_label;
};

// Solves point(values[k]) for every k on `threads` threads (<= 0: the hardware concurrency) and
// returns the points in the order of `values`, each with its value and `ok` set (a point function
// reports failure by throwing, never through `ok`). A point that throws
// rota::ConvergenceError or rota::InputError is recorded as failed (ok = false, error = what())
// and the sweep goes on; any other exception stops handing out points and is rethrown once the
// running ones end. progress(done, total) is called after every point, from the worker threads
// but never two at once. `point` must be safe to call concurrently.
std::vector<SweepPoint> run_sweep(const std::vector<double>& values, const std::function<SweepPoint(double)>& point,
                                  int threads = 0, const std::function<void(int done, int total)>& progress = {});

// What a point hands on to the next point of its run in a sweep by continuation (a converged
// equilibrium to start from); empty at a run's first point and after a failed point.
using SweepState = std::any;
using ContinuedPoint = std::function<SweepPoint(double value, SweepState& state)>;

// run_sweep by continuation: each thread solves a chain of neighbouring values (segments worked
// from both ends, continuation_schedule.hpp), point(value, state) reading its predecessor's
// state and leaving its own. Failures and
// exceptions as run_sweep. The results depend on the thread count only as far as the point's
// solution depends on its start (to its solver's tolerance).
std::vector<SweepPoint> run_sweep_continued(const std::vector<double>& values, const ContinuedPoint& point,
                                            int threads = 0, const std::function<void(int done, int total)>& progress = {});

// The names of the scalars of the converged points, in order of first appearance.
std::vector<std::string> scalar_names(const std::vector<SweepPoint>& points);
// The scalar `name` of a point, NaN when the point does not have it.
double scalar(const SweepPoint& point, const std::string& name);

// The eigenvalues of the converged points followed as branches: one branch per eigenvalue of the
// first converged point, matched at each next converged point by the MAC with the branch's
// vector at the previous converged point (numerics/mode_tracking.hpp).
//
// follow_labels: a branch first takes the eigenvalue of the next point that has its label at the
// previous point, when exactly one has it (the analysis names each mode once, as Floquet does:
// its labels come from the averaged system's modes, smoother than the monodromy's vectors); the
// others are matched by MAC among the rest. Off (hover, modes), only the MAC: there the labels
// name the dominant coordinate, which changes along a sweep while the branch goes on.
std::vector<SweepBranch> track_modes(const std::vector<SweepPoint>& points, bool follow_labels = false);

}  // namespace rota::study
