#include "rota/optimize/optimizer.hpp"

#include <stdexcept>

#include "rota/optimize/algorithms.hpp"

namespace rota::optimize {

namespace {

struct Entry {
  const char* name;
  std::unique_ptr<Optimizer> (*make)();
};

// An explicit list rather than self-registering objects: rota_lib is a static library, whose
// unreferenced objects (and their registrations) the linker would drop.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> list = {
      {"slsqp", &make_slsqp},
      {"mma", &make_mma},
      {"cobyla", &make_cobyla},
      {"move-limits", &make_move_limits},
  };
  return list;
}

}  // namespace

std::unique_ptr<Optimizer> make_optimizer(const std::string& name) {
  for (const auto& e : entries())
    if (name == e.name) return e.make();
  std::string known;
  for (const auto& n : algorithm_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown optimization algorithm '" + name + "' (known: " + known + ")");
}

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& e : entries()) v.emplace_back(e.name);
    return v;
  }();
  return names;
}

Result minimize(const Problem& problem, const Options& options) {
  return make_optimizer(options.algorithm)->minimize(problem, options);
}

}  // namespace rota::optimize
