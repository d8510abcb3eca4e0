#include "rota/numerics/continuation_schedule.hpp"

#include <algorithm>
#include <cstdint>

namespace rota::numerics {

ContinuationSchedule::ContinuationSchedule(int points, int workers) {
  const int w = std::max(1, workers), s = (w + 1) / 2;
  for (int k = 0; k < s; ++k)
    segments_.push_back({int(std::int64_t(points) * k / s), int(std::int64_t(points) * (k + 1) / s)});
}

int ContinuationSchedule::next(int worker) {
  const std::lock_guard lock(mutex_);
  Segment& s = segments_[std::size_t(worker / 2) % segments_.size()];
  if (s.low >= s.high) return -1;
  return downwards(worker) ? --s.high : s.low++;
}

}  // namespace rota::numerics
