#include "app/studio/reference_session.h"

#include <chrono>

namespace parkmap::studio {

ReferenceSession::ReferenceSession(std::shared_ptr<const ReferenceMap> reference,
                                   ResultFn on_result, double min_period_s)
    : reference_(std::move(reference)),
      on_result_(std::move(on_result)),
      min_period_s_(min_period_s),
      thread_([this] { run(); }) {}

ReferenceSession::~ReferenceSession() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

uint64_t ReferenceSession::submit(std::shared_ptr<const VehicleMap> map,
                                  std::shared_ptr<const GridMap> grid) {
  uint64_t generation = 0;
  {
    std::lock_guard lock(mutex_);
    map_ = std::move(map);
    grid_ = std::move(grid);
    generation = ++generation_;
  }
  wake_.notify_all();
  return generation;
}

void ReferenceSession::run() {
  using Clock = std::chrono::steady_clock;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(min_period_s_));
  Clock::time_point last = Clock::now() - period;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || map_ != nullptr; });
    if (stop_) return;
    // The period between the starts of two comparisons; a newer submission arriving meanwhile
    // replaces the pending one.
    if (wake_.wait_until(lock, last + period, [this] { return stop_; })) return;
    auto map = std::move(map_);
    auto grid = std::move(grid_);
    map_ = nullptr;
    grid_ = nullptr;
    const uint64_t generation = generation_;
    lock.unlock();
    last = Clock::now();
    auto result = std::make_shared<ReferenceComparison>(reference_->compare(*map, grid.get()));
    result->map_b = map.get();
    on_result_(std::move(result), generation);
    lock.lock();
  }
}

}  // namespace parkmap::studio
