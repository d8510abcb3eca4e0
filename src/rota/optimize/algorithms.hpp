#pragma once
// The algorithms behind make_optimizer (optimizer.cpp lists them by name). A new algorithm is one
// file defining its make_ function, declared here and added to that list.
#include <memory>

#include "rota/optimize/optimizer.hpp"

namespace rota::optimize {

std::unique_ptr<Optimizer> make_slsqp();        // nlopt_optimizer.cpp
std::unique_ptr<Optimizer> make_mma();          // nlopt_optimizer.cpp
std::unique_ptr<Optimizer> make_cobyla();       // nlopt_optimizer.cpp
std::unique_ptr<Optimizer> make_move_limits();  // move_limits.cpp

}  // namespace rota::optimize
