#include "rota/section/quad_points.hpp"

#include "rota/numerics/quadrature.hpp"
#include "rota/section/shape_functions.hpp"

namespace rota::section {

template <int K>
const ReferenceQuad<K>& ReferenceQuad<K>::get() {
  static const ReferenceQuad<K> ref = [] {
    ReferenceQuad<K> r;
    const numerics::GaussRule& g = numerics::gauss_legendre(K == 4 ? 2 : 3);
    int k = 0;
    for (size_t a = 0; a < g.points.size(); ++a)
      for (size_t b = 0; b < g.points.size(); ++b, ++k) {
        const ShapeValues sv = quad_shape(K, g.points[a], g.points[b]);
        r.N[k] = sv.N;
        r.dN[k] = sv.dN;
        r.w[k] = g.weights[a] * g.weights[b];
      }
    return r;
  }();
  return ref;
}

template struct ReferenceQuad<4>;
template struct ReferenceQuad<8>;

}  // namespace rota::section
