#pragma once
// An append-only trajectory whose copies share history: full chunks of poses are frozen into an
// immutable linked list, only the last partial chunk is owned. Copying costs at most one chunk
// (for a particle at resampling, or a Frame taking a snapshot), never the whole path, and
// resampled particles share their common ancestry. Frozen chunks are never mutated, so copies
// may be read on other threads (shared_ptr counts are atomic).
#include <cstddef>
#include <memory>
#include <vector>

#include "core/geometry/timed_pose.h"

namespace parkmap {

class SharedPath {
 public:
  static constexpr size_t kChunk = 64;

  void push_back(const TimedPose& p) {
    head_.push_back(p);
    if (head_.size() == kChunk) {
      const size_t before = frozen_ ? frozen_->count_before + kChunk : 0;
      frozen_ = std::make_shared<const Chunk>(Chunk{std::move(head_), frozen_, before});
      head_ = {};
      head_.reserve(kChunk);
    }
  }

  size_t size() const { return (frozen_ ? frozen_->count_before + kChunk : 0) + head_.size(); }
  bool empty() const { return size() == 0; }
  const TimedPose& back() const { return head_.empty() ? frozen_->poses.back() : head_.back(); }

  // Calls f(const TimedPose&) oldest first.
  template <class F>
  void for_each(F&& f) const {
    std::vector<const Chunk*> chunks;
    for (const Chunk* c = frozen_.get(); c; c = c->prev.get()) chunks.push_back(c);
    for (auto it = chunks.rbegin(); it != chunks.rend(); ++it) {
      for (const auto& p : (*it)->poses) f(p);
    }
    for (const auto& p : head_) f(p);
  }

  Trajectory to_trajectory() const {
    Trajectory t;
    t.reserve(size());
    for_each([&](const TimedPose& p) { t.push_back(p); });
    return t;
  }

 private:
  struct Chunk {
    std::vector<TimedPose> poses;  // exactly kChunk
    std::shared_ptr<const Chunk> prev;
    size_t count_before = 0;  // poses in all older chunks
  };
  std::shared_ptr<const Chunk> frozen_;
  std::vector<TimedPose> head_;
};

}  // namespace parkmap
