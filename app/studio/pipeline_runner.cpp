#include "app/studio/pipeline_runner.h"

#include <type_traits>

#include "app/studio/truth_score.h"

namespace parkmap::studio {

namespace {
// Poll keep_going every this many scans during a catch-up (a few ms of work).
constexpr int kPollEvery = 8;
constexpr bool kCanCheckpoint = std::is_copy_constructible_v<Pipeline>;
}  // namespace

void PipelineRunner::reset(const Params& params) {
  params_ = params;
  fresh_pipeline();
  checkpoints_.clear();
  recent_.clear();
  history_->reset();
  scorer_.reset();
}

void PipelineRunner::fresh_pipeline() {
  pipeline_.emplace(params_);
  if (saved_) pipeline_->localise_in(saved_, true);
}

void PipelineRunner::set_saved_map(std::shared_ptr<const SavedMapStructure> saved) {
  saved_ = std::move(saved);
  reset(params_);
}

void PipelineRunner::set_truth(std::shared_ptr<const Truth> truth) {
  truth_ = std::move(truth);
  reset(params_);
}

std::shared_ptr<const Frame> PipelineRunner::recent(int index) const {
  for (const auto& f : recent_) {
    if (f->index == index) return f;
  }
  return nullptr;
}

void PipelineRunner::restore_before(int index) {
  if constexpr (kCanCheckpoint) {
    auto it = checkpoints_.upper_bound(index);  // first checkpoint after index
    if (it != checkpoints_.begin()) {
      --it;
      pipeline_.emplace(it->second);
      return;
    }
  }
  fresh_pipeline();
}

std::shared_ptr<const Frame> PipelineRunner::frame_at(
    const LoadedLog& log, int index, const std::function<bool(int, int)>& keep_going) {
  if (index < 0 || index >= log.size()) return nullptr;
  if (auto f = recent(index)) return f;
  if (index < position()) restore_before(index);
  const int start = static_cast<int>(position());
  std::shared_ptr<const Frame> last;
  while (position() <= index) {
    const int64_t i = position();
    if constexpr (kCanCheckpoint) {
      if (i % kCheckpointEvery == 0 && !checkpoints_.count(i)) checkpoints_.emplace(i, *pipeline_);
    }
    const ScanRecord& r = *log.records[static_cast<size_t>(i)];
    last = pipeline_->step(r.scan, r.odometry);
    ++steps_total_;
    RunSample sample = run_sample(*last, log.records.front()->scan.t_s);
    if (truth_) sample.path_error_m = position_error_m(*truth_, {last->t_s, last->mean_pose});
    if (truth_ && params_.pipeline.landmarks != 1) {
      if (!scorer_) {
        scorer_ =
            std::make_unique<VehicleDetector>(params_.vehicle, params_.segmentation,
                                              params_.histogram, params_.gating, params_.structure);
      }
      if (const auto s = score_scan(*truth_, r.scan, scorer_->detect(r.scan))) {
        sample.scored = true;
        sample.stage1 = s->eval.stage1;
        sample.stage2 = s->eval.stage2;
      }
    }
    history_->set(i, sample);
    recent_.push_back(last);
    if (recent_.size() > kRecentFrames) recent_.pop_front();
    const int done = static_cast<int>(i) + 1 - start;
    if (keep_going && done % kPollEvery == 0 && position() <= index &&
        !keep_going(done, index + 1 - start)) {
      return nullptr;
    }
  }
  return last;
}

}  // namespace parkmap::studio
