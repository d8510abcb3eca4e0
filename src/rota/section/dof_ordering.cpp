#include "rota/section/dof_ordering.hpp"

#include <cholmod.h>

#include <mutex>

namespace rota::section {

std::mutex& metis_lock() {
  static std::mutex m;
  return m;
}

std::vector<int> node_blocked_ordering(const NodeGraph& graph) {
  const int nodes = graph.nodes();
  if (nodes <= 0) return {};
  cholmod_sparse A{};
  A.nrow = A.ncol = size_t(nodes);
  A.nzmax = graph.adjacent.size();
  A.p = const_cast<int*>(graph.start.data());
  A.i = const_cast<int*>(graph.adjacent.data());
  A.stype = 1;  // symmetric, upper part used
  A.itype = CHOLMOD_INT;
  A.xtype = CHOLMOD_PATTERN;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  // A private workspace: this may run on a thread of its own.
  cholmod_common common;
  cholmod_start(&common);
  std::vector<int> node_perm(nodes);
  bool ok = false;
  {
    const std::lock_guard<std::mutex> lock(metis_lock());
    ok = cholmod_metis(&A, nullptr, 0, 1, node_perm.data(), &common);
  }
  cholmod_finish(&common);
  if (!ok) return {};
  std::vector<int> dof_perm(3 * size_t(nodes));
  for (int k = 0; k < nodes; ++k)
    for (int c = 0; c < 3; ++c) dof_perm[3 * k + c] = 3 * node_perm[k] + c;
  return dof_perm;
}

}  // namespace rota::section
