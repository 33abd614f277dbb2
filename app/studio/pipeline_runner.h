#pragma once
// PipelineRunner: the pipeline over a LoadedLog with random access. Stepping forward runs
// Pipeline::step scan by scan; going back restores the nearest checkpoint (a copy of the
// pipeline state every kCheckpointEvery scans; copies share the particles' landmark trees and
// paths) and steps from there; the last frames are kept for instant stepping back. Pure C++
// (no Qt): the worker thread owns one. Not thread-safe.
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "app/studio/loaded_log.h"
#include "app/studio/run_history.h"
#include "core/detection/vehicle_detector.h"
#include "core/pipeline/pipeline.h"
#include "core/sim/truth.h"

namespace parkmap::studio {

class PipelineRunner {
 public:
  static constexpr int64_t kCheckpointEvery = 200;
  static constexpr size_t kRecentFrames = 64;

  explicit PipelineRunner(const Params& params = Params{}) { reset(params); }

  // A fresh pipeline with `params` (drops checkpoints and kept frames).
  void reset(const Params& params);
  const Params& params() const { return params_; }
  // Scores every scan stepped from now on against `truth` (null: none) into the history: the
  // vehicle detector alone with params().vehicle .. structure on the scan, as
  // `parkmap eval-detect` runs it (the pipeline's own detection also rejects by the structure
  // of earlier scans). Not on tree logs. Starts a fresh run like reset().
  void set_truth(std::shared_ptr<const Truth> truth);
  const std::shared_ptr<const Truth>& truth() const { return truth_; }
  // A reference map's structure (issue 20; null: none) that every pipeline from now on tracks
  // its update steps in (Pipeline::localise_in with live tracking, from the reference's origin:
  // the known start of `parkmap run --map`; an unknown start is not searched here), so each
  // frame carries the run->reference transform and the last scan's refined map comes out in
  // the reference frame. Starts a fresh run like reset().
  void set_saved_map(std::shared_ptr<const SavedMapStructure> saved);
  const std::shared_ptr<const SavedMapStructure>& saved_map() const { return saved_; }

  // The frame of scan `index` of `log`. `keep_going(done, total)` is called every few scans of
  // a long catch-up; returning false stops it (then nullptr is returned; the state stays
  // consistent and a later call continues from where it stopped).
  std::shared_ptr<const Frame> frame_at(const LoadedLog& log, int index,
                                        const std::function<bool(int, int)>& keep_going = {});

  // Scans the pipeline has stepped (its next scan index).
  int64_t position() const { return pipeline_ ? pipeline_->scans() : 0; }
  // Pipeline steps taken since construction (every reset and re-run included).
  int64_t steps_total() const { return steps_total_; }
  const Pipeline& pipeline() const { return *pipeline_; }
  // A sample per scan stepped since the last reset (shared with the UI thread: thread-safe).
  std::shared_ptr<const RunHistory> history() const { return history_; }
  // The merged map of the scans stepped so far (section 4), with the mean trajectory;
  // `refinement` (optional) receives the refinement's report (Pipeline::build_map).
  VehicleMap build_map(const std::string& source_log, MapRefinement* refinement = nullptr) const {
    return pipeline_->build_map(source_log, refinement);
  }

 private:
  std::shared_ptr<const Frame> recent(int index) const;
  void fresh_pipeline();  // a new pipeline with params_ (and saved_)
  void restore_before(int index);

  Params params_;
  std::optional<Pipeline> pipeline_;
  std::map<int64_t, Pipeline> checkpoints_;  // position -> state before stepping that scan
  std::deque<std::shared_ptr<const Frame>> recent_;
  int64_t steps_total_ = 0;
  std::shared_ptr<RunHistory> history_ = std::make_shared<RunHistory>();
  std::shared_ptr<const Truth> truth_;
  std::shared_ptr<const SavedMapStructure> saved_;
  std::unique_ptr<VehicleDetector> scorer_;  // built on first use with params_
};

}  // namespace parkmap::studio
