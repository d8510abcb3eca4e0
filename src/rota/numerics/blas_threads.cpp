#include "rota/numerics/blas_threads.hpp"

#include <dlfcn.h>

#include <mutex>

namespace rota::numerics {

void single_threaded_blas() {
  static std::once_flag once;
  std::call_once(once, [] {
    using Setter = void (*)(int);
    if (void* f = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) reinterpret_cast<Setter>(f)(1);
  });
}

}  // namespace rota::numerics
