#include "rota/beam/band_ordering.hpp"

#include <algorithm>
#include <climits>
#include <numeric>
#include <tuple>

#include "rota/beam/blade_element.hpp"

namespace rota::beam {

std::vector<int> element_band_ordering(const BladeModel& model) {
  const int n = model.dofs();
  const auto& to_free = model.dof_map().to_free;
  // first and last element holding each free dof: the inboard node of element e sorts as
  // (e - 1, e), its mid node as (e, e), its outboard node as (e, e + 1)
  std::vector<int> lo(n, INT_MAX), hi(n, -1);
  const auto& elements = model.elements();
  for (int e = 0; e < int(elements.size()); ++e)
    for (int f : elements[e].full)
      if (f >= 0 && f < int(to_free.size()))
        for (const auto& [a, c] : to_free[f]) {
          (void)c;
          lo[a] = std::min(lo[a], e);
          hi[a] = std::max(hi[a], e);
        }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::tie(lo[a], hi[a]) < std::tie(lo[b], hi[b]); });
  return order;
}

}  // namespace rota::beam
