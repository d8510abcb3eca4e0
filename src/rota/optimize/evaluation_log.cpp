#include "rota/optimize/evaluation_log.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

namespace rota::optimize {

namespace {

constexpr const char* kFormat = "rota-optimization-evaluations";
constexpr int kVersion = 1;

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * std::size_t(a.size())) == 0;
}

std::string show(const Eigen::VectorXd& x) {
  std::string s = "(";
  char buf[32];
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", x(i));
    s += buf;
  }
  return s + ")";
}

nlohmann::json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

double number(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  throw std::invalid_argument("evaluation log: not a number: " + j.dump());
}

nlohmann::json vector(const Eigen::VectorXd& v) {
  auto j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(number(v(i)));
  return j;
}

Eigen::VectorXd vector(const nlohmann::json& j) {
  if (!j.is_array()) throw std::invalid_argument("evaluation log: not an array: " + j.dump());
  Eigen::VectorXd v(Eigen::Index(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v(Eigen::Index(i)) = number(j[i]);
  return v;
}

const nlohmann::json& field(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key))
    throw std::invalid_argument(std::string("evaluation log: missing '") + key + "'");
  return j.at(key);
}

}  // namespace

EvaluationLog::EvaluationLog(std::vector<LoggedEvaluation> saved)
    : entries_(std::move(saved)), saved_(entries_.size()) {}

Problem EvaluationLog::wrap(const Problem& problem) {
  Problem p = problem;
  p.evaluate = [this, analysis = problem.evaluate](const Eigen::VectorXd& x, bool need_gradient) {
    return evaluate(analysis, x, need_gradient);
  };
  return p;
}

Evaluation EvaluationLog::evaluate(const std::function<Evaluation(const Eigen::VectorXd&, bool)>& analysis,
                                   const Eigen::VectorXd& x, bool need_gradient) {
  if (next_ < saved_) {
    const LoggedEvaluation& saved = entries_[next_];
    if (!same_bits(saved.x, x) || saved.need_gradient != need_gradient)
      throw CheckpointMismatch("the checkpoint does not belong to this case/options: its evaluation " +
                               std::to_string(next_ + 1) + " of " + std::to_string(saved_) + " was at x = " +
                               show(saved.x) + (saved.need_gradient ? " with" : " without") +
                               " gradient, this run asks for x = " + show(x) +
                               (need_gradient ? " with" : " without") + " gradient");
    ++next_;
    return saved.evaluation;
  }
  Evaluation e = analysis(x, need_gradient);
  ++computed_;
  entries_.push_back({x, need_gradient, e});
  next_ = entries_.size();
  return e;
}

void to_json(nlohmann::json& j, const Evaluation& e) {
  j = nlohmann::json{{"ok", e.ok},
                     {"failure", e.failure},
                     {"objective", number(e.objective)},
                     {"constraints", vector(e.constraints)},
                     {"has_gradient", e.has_gradient}};
  if (e.has_gradient) {
    j["objective_gradient"] = vector(e.objective_gradient);
    auto rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < e.constraint_jacobian.rows(); ++i)
      rows.push_back(vector(Eigen::VectorXd(e.constraint_jacobian.row(i).transpose())));
    j["constraint_jacobian"] = rows;
  }
}

void from_json(const nlohmann::json& j, Evaluation& e) {
  e = Evaluation{};
  e.ok = field(j, "ok").get<bool>();
  e.failure = field(j, "failure").get<std::string>();
  e.objective = number(field(j, "objective"));
  e.constraints = vector(field(j, "constraints"));
  e.has_gradient = field(j, "has_gradient").get<bool>();
  if (e.has_gradient) {
    e.objective_gradient = vector(field(j, "objective_gradient"));
    const auto& rows = field(j, "constraint_jacobian");
    if (!rows.is_array()) throw std::invalid_argument("evaluation log: constraint_jacobian is not an array");
    e.constraint_jacobian.resize(Eigen::Index(rows.size()), e.objective_gradient.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Eigen::VectorXd row = vector(rows[i]);
      if (row.size() != e.objective_gradient.size())
        throw std::invalid_argument("evaluation log: a constraint_jacobian row of the wrong size");
      e.constraint_jacobian.row(Eigen::Index(i)) = row;
    }
  }
}

void to_json(nlohmann::json& j, const LoggedEvaluation& e) {
  j = nlohmann::json{{"x", vector(e.x)}, {"need_gradient", e.need_gradient}, {"evaluation", e.evaluation}};
}

void from_json(const nlohmann::json& j, LoggedEvaluation& e) {
  e.x = vector(field(j, "x"));
  e.need_gradient = field(j, "need_gradient").get<bool>();
  from_json(field(j, "evaluation"), e.evaluation);
}

nlohmann::json evaluation_log_to_json(const std::vector<LoggedEvaluation>& entries) {
  return nlohmann::json{{"format", kFormat}, {"version", kVersion}, {"evaluations", entries}};
}

std::vector<LoggedEvaluation> evaluation_log_from_json(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("format") || j.at("format") != kFormat)
    throw std::invalid_argument("evaluation log: not a rota optimization log");
  try {
    if (field(j, "version").get<int>() != kVersion)
      throw std::invalid_argument("evaluation log: unsupported version " + field(j, "version").dump());
    const auto& list = field(j, "evaluations");
    if (!list.is_array()) throw std::invalid_argument("evaluation log: 'evaluations' is not an array");
    std::vector<LoggedEvaluation> entries;
    entries.reserve(list.size());
    for (const auto& item : list) entries.push_back(item.get<LoggedEvaluation>());
    return entries;
  } catch (const nlohmann::json::exception& e) {  // a field of the wrong type
    throw std::invalid_argument(std::string("evaluation log: ") + e.what());
  }
}

}  // namespace rota::optimize
