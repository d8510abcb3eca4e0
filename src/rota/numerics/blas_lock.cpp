#include "rota/numerics/blas_lock.hpp"

namespace rota::numerics {

std::mutex& blas_lock() {
  static std::mutex m;
  return m;
}

}  // namespace rota::numerics
