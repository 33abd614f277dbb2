#pragma once
// The pose graph solved while driving (issue 18 part 3). Every loop.online_every_steps new
// update steps the pipeline is copied (cheap: the particles' landmark trees and paths, the
// steps and their scan points are shared immutable data) and the copy's map is built on a
// background thread exactly as at the end of a run (Pipeline::build_map: loop-closure and
// long-link search, the pose graph, the map audit, duplicates), with its occupancy grid. The
// newest finished solve is what a live view shows; the pipeline goes on stepping meanwhile.
// One solve runs at a time, so a slow one (a long log) makes the solves rarer, never queued.
//
// Why a whole solve and not an incremental one: the closures of a later solve can move any
// step, and the solve already runs in the 0.1-2 s of a lap or a garage; the end-of-run result
// stays byte for byte what `parkmap run` writes.
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/mapping/vehicle_map.h"
#include "core/pipeline/loop_closure_view.h"
#include "core/slam/shared_path.h"

namespace parkmap {

class Pipeline;
struct GridMap;

// One finished solve. Immutable; shared between threads.
struct OnlineMap {
  int number = 0;     // 1 for the first solve since the refiner's last reset
  int64_t scans = 0;  // the copy had stepped scans 0 .. scans - 1
  int64_t steps = 0;  // its update steps (the graph's pose nodes before keyframing)
  // The refined map (its trajectory left empty, as a Frame's map: frame.h) and the refined
  // trajectory (one robot pose per scan 0 .. scans - 1).
  std::shared_ptr<const VehicleMap> map;
  std::shared_ptr<const Trajectory> trajectory;
  // What moves the filter's live path after the solve's last scan onto it: the refined pose of
  // that scan times the inverse of the filter's mean pose there.
  Pose2 correction;
  std::shared_ptr<const LoopClosureView> loop_closures;  // null when nothing was refined
  std::shared_ptr<const GridMap> grid;  // null with grid.enabled false or no kept surfaces
  double elapsed_ms = 0.0;              // wall time of the solve and the grid
};

// `pipeline`'s map built as at the end of a run (Pipeline::build_map, `source_log` naming the log
// in it) with its loop closures and occupancy grid: what an online solve computes, and the
// studio's final map at a log's last scan. `number` is left 0.
OnlineMap solve_map(const Pipeline& pipeline, const std::string& source_log = "");

// The corrected path up to the newest scan of `mean` (the filter's weighted-mean path, one pose
// per scan): the solve's refined poses for its scans, then the mean poses after them moved
// rigidly by online.correction. Empty when the solve has no trajectory or covers more scans
// than `mean` has.
Trajectory online_trajectory(const OnlineMap& online, const SharedPath& mean);

// Not copyable. offer, running, wait and reset on one thread (the pipeline's); latest() on any.
class OnlineRefiner {
 public:
  // `every_steps`: new update steps between two solves (0: never solves). On each solve's
  // thread, `on_solve_thread` (optional) runs first, e.g. to lower its priority (the studio: a
  // solve must not take the CPU from the pipeline and the UI), and `on_solved` (optional) last,
  // after latest() has the result (not for a solve dropped by a reset).
  explicit OnlineRefiner(int every_steps = 0, std::function<void()> on_solve_thread = {},
                         std::function<void()> on_solved = {})
      : every_steps_(every_steps),
        on_solve_thread_(std::move(on_solve_thread)),
        on_solved_(std::move(on_solved)) {}
  ~OnlineRefiner();
  OnlineRefiner(const OnlineRefiner&) = delete;
  OnlineRefiner& operator=(const OnlineRefiner&) = delete;

  // After a step of `pipeline`: starts solving a copy of it when no solve is running and it has
  // at least every_steps update steps more than the last solve's (with `now`: at least one
  // more step or scan, e.g. when playback pauses), or fewer scans than it (gone back to an
  // earlier state).
  // Never with every_steps 0, the refinement off
  // (mapping.refine_passes 0) or tree landmarks. True when a solve started.
  bool offer(const Pipeline& pipeline, bool now = false);
  // The newest finished solve (null before the first).
  std::shared_ptr<const OnlineMap> latest() const;
  bool running() const;
  // Blocks until the running solve (if any) has finished.
  void wait();
  // Forgets every result (a new run from the first scan). Does not wait: a solve still running
  // finishes in the background and its result is dropped.
  void reset(int every_steps);

 private:
  int every_steps_ = 0;
  std::function<void()> on_solve_thread_;
  std::function<void()> on_solved_;
  int64_t started_steps_ = 0;  // update steps of the copy last solved
  int64_t started_scans_ = 0;  // and its scans
  int solves_ = 0;
  std::future<void> job_;
  std::vector<std::future<void>> retired_;  // solves of runs reset since, still running
  mutable std::mutex mutex_;
  uint64_t generation_ = 0;  // under mutex_: +1 at each reset
  std::shared_ptr<const OnlineMap> latest_;
};

}  // namespace parkmap
