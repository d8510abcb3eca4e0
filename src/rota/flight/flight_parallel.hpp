#pragma once
// The blade evaluations of forward flight on several threads: the
// azimuths of one harmonic-balance evaluation, Floquet's coefficient samples. ModalBlade::evaluate
// sets the blade's pitch and inflow, so every thread works on its own copy of the blade; the
// calling thread on the blade given. Each index is done by exactly one thread with the same
// arithmetic as on one thread: the results do not depend on the thread count.
#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

#include "rota/flight/modal_blade.hpp"

namespace rota::flight {

// f(blade, i) for i = 0 .. n-1; the first exception (by thread) is rethrown after all have joined.
template <typename F>
void parallel_blade_loop(ModalBlade& blade, int n, int threads, F&& f) {
  const int T = std::min(threads, n);
  if (T <= 1) {
    for (int i = 0; i < n; ++i) f(blade, i);
    return;
  }
  std::vector<ModalBlade> copies(T - 1, blade);
  std::vector<std::exception_ptr> errors(T);
  auto run = [&](ModalBlade& b, int t) {
    try {
      for (int i = t; i < n; i += T) f(b, i);
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < T; ++t) pool.emplace_back([&, t] { run(copies[t - 1], t); });
  run(blade, 0);
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace rota::flight
