#pragma once
// The reference map's comparisons off the GUI thread (issue 20 item 4): the UI submits the
// current map (and grid) whenever the frame on screen carries a new one; a thread of its own
// compares the newest submitted with the reference map (ReferenceMap::compare), at most once
// per min_period_s (a map rebuilt every few scans while playing fast would otherwise queue
// comparisons), and hands each result to `on_result` on that thread. Submissions made while a
// comparison runs are coalesced: only the newest is compared. A live map tracked in the
// reference (Frame::saved_transforms) is moved into the reference's frame here, off the GUI
// thread. No Qt.
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "app/studio/reference_map.h"
#include "core/slam/shared_path.h"

namespace parkmap::studio {

class ReferenceSession {
 public:
  using ResultFn = std::function<void(std::shared_ptr<const ReferenceComparison>, uint64_t)>;
  // `on_result(result, generation)` runs on the session's thread; `generation` is the one
  // submit() returned for the map compared.
  ReferenceSession(std::shared_ptr<const ReferenceMap> reference, ResultFn on_result,
                   double min_period_s = 0.5);
  ~ReferenceSession();  // waits for a comparison in progress
  ReferenceSession(const ReferenceSession&) = delete;
  ReferenceSession& operator=(const ReferenceSession&) = delete;

  const ReferenceMap& reference() const { return *reference_; }
  // Queues `map` (and `grid`, may be null) for comparison, replacing one not yet started. With
  // `moved_along` (the live tracking's run->reference transforms, Frame::saved_transforms) the
  // vehicles are moved into the reference's frame first, each by the transform of its time
  // (moved_map_along; the grid is then null or already in the reference frame); empty: compared
  // as given. Thread-safe. Returns its generation (increasing from 1).
  uint64_t submit(std::shared_ptr<const VehicleMap> map, std::shared_ptr<const GridMap> grid,
                  SharedPath moved_along = {});

 private:
  void run();

  std::shared_ptr<const ReferenceMap> reference_;
  ResultFn on_result_;
  double min_period_s_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::shared_ptr<const VehicleMap> map_;  // the pending submission (null: none)
  std::shared_ptr<const GridMap> grid_;
  SharedPath moved_along_;
  uint64_t generation_ = 0;
  bool stop_ = false;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace parkmap::studio
