#pragma once
// Resuming an interrupted optimization by replay. Every algorithm is deterministic, so a run
// started again from the initial design with the same problem and options asks for the same
// designs in the same order: an EvaluationLog records each evaluation (x, need_gradient, result)
// and, built from the log of an interrupted run, answers the requests from it as long as they
// match bit for bit, then goes on calling the analysis. The resumed run thus retraces the
// interrupted one without any analysis, and ends where an uninterrupted run would have ended.
#include <nlohmann/json_fwd.hpp>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "rota/optimize/problem.hpp"

namespace rota::optimize {

struct LoggedEvaluation {
  Eigen::VectorXd x;
  bool need_gradient = false;
  Evaluation evaluation;
};

// A resumed run asked for another design than the log holds: the log comes from another problem
// or other options (or another version of the analysis).
class CheckpointMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EvaluationLog {
 public:
  EvaluationLog() = default;                               // a new run: records only
  explicit EvaluationLog(std::vector<LoggedEvaluation> saved);  // a resumed run: replays `saved` first

  // `problem` with its evaluate routed through this log, which must outlive every use of the
  // returned problem; one run per log. Throws CheckpointMismatch (from evaluate) when a request
  // differs from the saved one.
  Problem wrap(const Problem& problem);

  // Everything so far, replayed then new, in order: the checkpoint to save (again).
  const std::vector<LoggedEvaluation>& entries() const { return entries_; }
  int replayed() const { return int(next_ < saved_ ? next_ : saved_); }
  int computed() const { return computed_; }  // calls of the wrapped evaluate
  bool replay_finished() const { return next_ >= saved_; }

 private:
  Evaluation evaluate(const std::function<Evaluation(const Eigen::VectorXd&, bool)>& analysis,
                      const Eigen::VectorXd& x, bool need_gradient);

  std::vector<LoggedEvaluation> entries_;
  std::size_t saved_ = 0, next_ = 0;
  int computed_ = 0;
};

// JSON: {"format": "rota-optimization-evaluations", "version": 1, "evaluations": [...]}.
// Doubles are written in the shortest form that reads back to the same bits; non-finite values
// as the strings "nan", "inf", "-inf" (JSON has no numbers for them).
nlohmann::json evaluation_log_to_json(const std::vector<LoggedEvaluation>& entries);
// std::invalid_argument when the JSON is not such a log.
std::vector<LoggedEvaluation> evaluation_log_from_json(const nlohmann::json& j);

void to_json(nlohmann::json& j, const Evaluation& e);
void from_json(const nlohmann::json& j, Evaluation& e);
void to_json(nlohmann::json& j, const LoggedEvaluation& e);
void from_json(const nlohmann::json& j, LoggedEvaluation& e);

}  // namespace rota::optimize
