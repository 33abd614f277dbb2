#pragma once
// FrameMailbox: the hand-over point between the pipeline worker and the UI. The worker
// publishes immutable frames; the UI takes the newest one when it redraws (at display rate) and
// never waits for the worker. Thread-safe; publish() and latest() only swap a shared_ptr.
#include <cstdint>
#include <memory>
#include <mutex>

#include "app/studio/studio_frame.h"

namespace parkmap::studio {

class FrameMailbox {
 public:
  void publish(std::shared_ptr<const StudioFrame> frame) {
    std::lock_guard lock(mutex_);
    frame_ = std::move(frame);
    ++sequence_;
  }
  // The newest frame and its sequence number (0 = nothing published yet).
  std::pair<std::shared_ptr<const StudioFrame>, uint64_t> latest() const {
    std::lock_guard lock(mutex_);
    return {frame_, sequence_};
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const StudioFrame> frame_;
  uint64_t sequence_ = 0;
};

}  // namespace parkmap::studio
