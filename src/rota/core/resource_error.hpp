#pragma once
// A problem too large for the machine (memory), found while solving: exit code 1 (`other`, see
// core/error.hpp). Its message says what did not fit, in the program's terms.
#include <stdexcept>

namespace rota {

class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rota
