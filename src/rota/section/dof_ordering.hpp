#pragma once
// Fill-reducing ordering of the warping DOFs for the sparse Cholesky factorization.
#include <mutex>
#include <vector>

#include "rota/section/node_graph.hpp"

namespace rota::section {

// Nested dissection (METIS, through CHOLMOD) of the node graph, each node's three DOFs kept
// together: order[k] is the DOF placed k-th. Ordering the node graph is about ten times cheaper
// than letting CHOLMOD order the DOF matrix, and as good. Depends on the connectivity only, so it
// can run while the operators are integrated. Empty on failure (CHOLMOD then orders by itself).
std::vector<int> node_blocked_ordering(const NodeGraph& graph);

// Held around every call that may run METIS (this ordering; CHOLMOD's own when it orders): METIS
// draws from one random-number state for the whole process (GKlib's, seeded at each call), so two
// orderings at once interleave their draws and each gets another permutation, and a section's
// round-off would depend on what ran beside it (a sweep's points differed run to run at 1e-12).
std::mutex& metis_lock();

}  // namespace rota::section
