#include "core/pipeline/online_refiner.h"

#include <chrono>

#include "core/grid/grid_builder.h"
#include "core/mapping/map_refinement.h"
#include "core/pipeline/pipeline.h"

namespace parkmap {

OnlineMap solve_map(const Pipeline& copy, const std::string& source_log) {
  const auto t0 = std::chrono::steady_clock::now();
  OnlineMap out;
  out.scans = copy.scans();
  out.steps = static_cast<int64_t>(copy.refinement_steps().size());
  MapRefinement refinement;
  VehicleMap map = copy.build_map(source_log, &refinement);
  if (!refinement.step_poses.empty()) out.loop_closures = make_loop_closure_view(refinement);
  const GridOptions& grid = copy.params().grid;
  if (grid.enabled) {
    if (auto g = grid_from_steps(copy.refinement_steps(), map.trajectory, map.vehicles, grid))
      out.grid = std::make_shared<const GridMap>(std::move(*g));
  }
  if (!map.trajectory.empty() && !copy.mean_trajectory().empty())
    out.correction = map.trajectory.back().pose * copy.mean_trajectory().back().pose.inverse();
  out.trajectory = std::make_shared<const Trajectory>(std::move(map.trajectory));
  map.trajectory.clear();
  out.map = std::make_shared<const VehicleMap>(std::move(map));
  out.elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

Trajectory online_trajectory(const OnlineMap& online, const SharedPath& mean) {
  if (!online.trajectory || online.trajectory->empty()) return {};
  const Trajectory& refined = *online.trajectory;
  if (refined.size() > mean.size()) return {};
  Trajectory out = refined;
  out.reserve(mean.size());
  size_t i = 0;
  mean.for_each([&](const TimedPose& p) {
    if (i++ >= refined.size()) out.push_back({p.t_s, online.correction * p.pose});
  });
  return out;
}

OnlineRefiner::~OnlineRefiner() {
  wait();
  for (auto& job : retired_) job.wait();
}

bool OnlineRefiner::offer(const Pipeline& pipeline, bool now) {
  const Params& p = pipeline.params();
  if (every_steps_ <= 0 || p.mapping.refine_passes <= 0 || p.pipeline.landmarks == 1) return false;
  if (running()) return false;
  const auto steps = static_cast<int64_t>(pipeline.refinement_steps().size());
  // A pipeline gone back to before the last solve's scans (the studio restored an earlier
  // state) needs one of its own: that solve does not apply to it.
  const bool went_back = pipeline.scans() < started_scans_;
  // Asked now (playback paused, the log's end), any scan since the last solve counts: the
  // solve's trajectory then reaches the newest scan even when no update step came after it.
  const bool enough = now ? steps > started_steps_ || pipeline.scans() > started_scans_
                          : steps - started_steps_ >= every_steps_;
  if (!went_back && !enough) return false;
  if (job_.valid()) job_.get();  // finished: rethrows what the solve threw
  started_steps_ = steps;
  started_scans_ = pipeline.scans();
  const int number = ++solves_;
  uint64_t generation = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    generation = generation_;
  }
  // The copy is made here, on the pipeline's thread: the background thread reads only it.
  job_ = std::async(std::launch::async, [this, copy = pipeline, number, generation] {
    if (on_solve_thread_) on_solve_thread_();
    OnlineMap solved = solve_map(copy);
    solved.number = number;
    auto result = std::make_shared<const OnlineMap>(std::move(solved));
    bool kept = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      kept = generation == generation_;
      if (kept) latest_ = std::move(result);
    }
    if (kept && on_solved_) on_solved_();
  });
  return true;
}

std::shared_ptr<const OnlineMap> OnlineRefiner::latest() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

bool OnlineRefiner::running() const {
  return job_.valid() && job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
}

void OnlineRefiner::wait() {
  if (job_.valid()) job_.wait();
}

void OnlineRefiner::reset(int every_steps) {
  std::erase_if(retired_, [](const std::future<void>& job) {
    return job.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  });
  if (job_.valid()) retired_.push_back(std::move(job_));
  job_ = {};
  every_steps_ = every_steps;
  started_steps_ = 0;
  started_scans_ = 0;
  solves_ = 0;
  const std::lock_guard<std::mutex> lock(mutex_);
  ++generation_;
  latest_ = nullptr;
}

}  // namespace parkmap
