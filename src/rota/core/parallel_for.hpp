#pragma once
// f(i) for i = 0 .. n-1 on up to `threads` threads, thread t taking i = t, t + T, ...; the first
// exception (by thread) is rethrown after all have joined. The results do not depend on the
// thread count as long as f(i) depends on i alone.
#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace rota {

template <typename F>
void parallel_for(int n, int threads, F&& f) {
  const int T = std::clamp(threads, 1, std::max(1, n));
  std::vector<std::exception_ptr> errors(T);
  auto run = [&](int t) {
    try {
      for (int i = t; i < n; i += T) f(i);
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < T; ++t) pool.emplace_back(run, t);
  run(0);
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace rota
