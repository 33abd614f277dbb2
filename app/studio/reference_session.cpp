#include "app/studio/reference_session.h"

#include <chrono>

#include "core/mapping/moved_map.h"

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
                                  std::shared_ptr<const GridMap> grid, SharedPath moved_along) {
  uint64_t generation = 0;
  {
    std::lock_guard lock(mutex_);
    map_ = std::move(map);
    grid_ = std::move(grid);
    moved_along_ = std::move(moved_along);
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
    const SharedPath moved_along = std::move(moved_along_);
    moved_along_ = SharedPath();
    map_ = nullptr;
    grid_ = nullptr;
    const uint64_t generation = generation_;
    lock.unlock();
    last = Clock::now();
    std::shared_ptr<ReferenceComparison> result;
    if (!moved_along.empty()) {
      // The live map in the reference frame: a copy (the frames share the original).
      result = std::make_shared<ReferenceComparison>(
          reference_->compare(moved_map_along(*map, moved_along.to_trajectory()), grid.get()));
      result->moved_by = moved_along.back().pose;
    } else {
      result = std::make_shared<ReferenceComparison>(reference_->compare(*map, grid.get()));
    }
    result->map_b = map.get();
    on_result_(std::move(result), generation);
    lock.lock();
  }
}

}  // namespace parkmap::studio
