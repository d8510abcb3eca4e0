#include "rota/core/blas_lock.hpp"

namespace rota {

std::mutex& blas_lock() {
  static std::mutex m;
  return m;
}

}  // namespace rota
