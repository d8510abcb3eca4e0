#pragma once
// A bounded, thread-safe store of results by the digest of their inputs: what a sweep or an
// optimization computes again at every point although its inputs did not change (a section's
// properties, a uniform blade's tuning). The oldest entries go beyond `capacity`.
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace rota {

struct CacheStats {
  long hits = 0, misses = 0;
};

template <typename T>
class KeyedCache {
 public:
  explicit KeyedCache(std::size_t capacity) : capacity_(capacity) {}

  // The stored result for `key`, or make() stored and returned (made outside the lock: two threads
  // may make the same new entry at once; both get equal results). *cached tells which.
  T get(const std::string& key, const std::function<T()>& make, bool* cached = nullptr) {
    if (cached) *cached = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = entries_.find(key); it != entries_.end()) {
        ++stats_.hits;
        if (cached) *cached = true;
        return it->second;
      }
      ++stats_.misses;
    }
    T value = make();
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.emplace(key, value).second) {
      order_.push_back(key);
      if (order_.size() > capacity_) {
        entries_.erase(order_.front());
        order_.pop_front();
      }
    }
    return value;
  }

  CacheStats stats() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return stats_;
  }
  void clear() {
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
    order_.clear();
    stats_ = {};
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::map<std::string, T> entries_;
  std::deque<std::string> order_;  // oldest first
  CacheStats stats_;
};

}  // namespace rota
