#include "app/studio/pipeline_worker.h"

#include <sys/resource.h>
#include <unistd.h>

#include <QTimer>

#include "app/studio/refined_frame.h"

namespace parkmap::studio {

namespace {
// Playback tick: well above any log's scan rate (75 Hz) and display rate.
constexpr int kTickMs = 4;
// Longest stretch of work per tick when playing as fast as possible, so queued commands
// (pause, seek) are served promptly.
constexpr double kBudgetS = 0.015;
// While playing as fast as possible, the inspection detection (histogram) runs at most this
// often; otherwise on every published scan.
constexpr double kInspectPeriodS = 0.05;
// A catch-up longer than this many scans reports progress.
constexpr int kProgressMin = 64;
// While playing, online solves start at most this often: each new solve redraws the map, the
// grid and the closures on the UI thread, and a solve of a short log takes tens of ms.
constexpr double kOnlinePeriodS = 1.0;

// The online solves' threads run at the lowest priority (nice 19; Linux threads have their
// own): on a 2-core machine a solve would otherwise take its share from the pipeline and the
// UI threads, and playback and drawing must not wait for the corrected map.
void lower_priority() { setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 19); }
}  // namespace

PipelineWorker::PipelineWorker(std::shared_ptr<FrameMailbox> mailbox, QObject* parent)
    : QObject(parent),
      mailbox_(std::move(mailbox)),
      // A finished solve is shown from the worker's thread (queued: the worker may be busy).
      online_(0, lower_priority, [this] {
        QMetaObject::invokeMethod(
            this, [this] { poll_online(); }, Qt::QueuedConnection);
      }) {
  wall_.start();
  timer_ = new QTimer(this);
  timer_->setInterval(kTickMs);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &PipelineWorker::on_tick);
  rerun_timer_ = new QTimer(this);
  rerun_timer_->setSingleShot(true);
  rerun_timer_->setInterval(kRerunDelayMs);
  connect(rerun_timer_, &QTimer::timeout, this, &PipelineWorker::flush_params);
}

PipelineWorker::~PipelineWorker() = default;

void PipelineWorker::seek(int index) {
  if (log_.records.empty()) return;
  advance_to(std::clamp(index, 0, log_.size() - 1));
  if (playing_)
    clock_.anchor(log_.records[static_cast<size_t>(std::max(current_, 0))]->scan.t_s, wall_s());
}

void PipelineWorker::step(int delta) {
  pause();
  seek(current_ + delta);
}

void PipelineWorker::play() {
  if (log_.records.empty() || playing_) return;
  if (current_ >= log_.size() - 1 && !live_) advance_to(0);  // replay from the start
  playing_ = true;
  clock_.anchor(log_.records[static_cast<size_t>(std::max(current_, 0))]->scan.t_s, wall_s());
  timer_->start();
  emit playing_changed(true);
}

void PipelineWorker::pause() {
  if (!playing_) return;
  playing_ = false;
  timer_->stop();
  emit playing_changed(false);
  if (current_ >= 0) publish(current_, shown_frame_);  // with the histogram of the scan shown
  if (current_ >= 0 && shown_frame_ != refined_frame_.lock()) offer_online(current_, true);
}

void PipelineWorker::set_speed(double speed) {
  clock_.set_speed(speed, wall_s());
  // After "as fast as possible" the clock cannot know where playback got to: re-anchor.
  if (current_ >= 0) clock_.anchor(log_.records[static_cast<size_t>(current_)]->scan.t_s, wall_s());
}

void PipelineWorker::set_loop(bool loop) { loop_ = loop; }

void PipelineWorker::set_params(const Params& params, ParamEffect effect) {
  params_ = params;
  detector_.reset();  // rebuilt with the new options on next use
  rerun_pending_ = true;
  rerun_timer_->start();  // restarts: the re-run waits for the changes to settle
  // Detection changes show at once on the scan on screen.
  if (effect == ParamEffect::kRedetect && current_ >= 0) publish(current_, shown_frame_);
}

void PipelineWorker::flush_params() {
  rerun_timer_->stop();
  if (!rerun_pending_) return;
  rerun_pending_ = false;
  runner_.reset(pipeline_params());
  // The structure's distance field follows the scan-matching options.
  if (reference_points_) runner_.set_saved_map(reference_structure());
  restart_online();
  if (current_ >= 0) advance_to(current_);
}

VehicleMap PipelineWorker::build_map() {
  if (log_.records.empty()) {  // no log yet: an empty map with the current parameters
    VehicleMap empty;
    empty.params = params_;
    return empty;
  }
  return runner_.build_map(log_.name);
}

StateExportResult PipelineWorker::export_state(const StateExportRequest& request) {
  const VehicleMap map = build_map();
  std::vector<Eigen::Vector2d> points;
  if (request.scan_points) points = state_scan_points(log_, current_, map.trajectory);
  return parkmap::studio::export_state(map, points, request);
}

void PipelineWorker::on_tick() {
  if (!playing_ || log_.records.empty()) return;
  if (rerun_pending_) flush_params();
  const double start = wall_s();
  const double due = clock_.scan_time_at(start);
  const int last = log_.size() - 1;
  while (playing_ && current_ < last) {
    const int next = current_ + 1;
    if (log_.records[static_cast<size_t>(next)]->scan.t_s > due) break;
    if (!advance_to(next)) break;
    if (wall_s() - start > kBudgetS) break;  // serve queued commands; continue next tick
  }
  if (current_ >= last && !live_) {
    if (loop_) {
      advance_to(0);
      clock_.anchor(log_.records.front()->scan.t_s, wall_s());
    } else {
      pause();
    }
  }
}

bool PipelineWorker::advance_to(int index) {
  if (index < 0 || index >= log_.size()) return false;
  const uint64_t gen = generation_;
  const bool long_run = index < runner_.position() - 1 || index - runner_.position() > kProgressMin;
  QElapsedTimer since_progress;
  since_progress.start();
  auto keep_going = [&](int done, int total) {
    if (generation_ != gen) return false;
    if (long_run && since_progress.elapsed() > 100) {
      since_progress.restart();
      emit progress(done, total);
    }
    return true;
  };
  auto frame = runner_.frame_at(log_, index, keep_going);
  stepped_ = runner_.steps_total();
  if (long_run) emit progress(1, 1);
  if (!frame) return false;  // interrupted by a newer command
  // The log's last scan shows the final map: the merge refined by least squares over the whole
  // run (Pipeline::build_map, the map File > Export writes), not the live merge, and the loop
  // closures the refinement searched. A live log has no last scan.
  if (!live_ && index == log_.size() - 1 && runner_.position() == log_.size()) {
    FinalMap final_map = with_final_map(*frame, runner_, log_.name);
    refined_trajectory_ = std::move(final_map.trajectory);
    refined_frame_ = final_map.frame;
    frame = std::move(final_map.frame);
  } else {
    // A seek or a step while paused shows the solve of this very scan when one is due, so the
    // map on screen depends on the scan alone (screenshots, tests): a solve still running (of
    // an earlier scan) is waited for first. Playing, the solve runs in the background and
    // shows when done.
    if (!playing_) online_.wait();
    offer_online(index, false);
    if (!playing_) online_.wait();
  }
  current_ = index;
  publish(index, std::move(frame));
  return true;
}

void PipelineWorker::restart_online() {
  // With a reference map the live map is drawn in the run's frame, moved by the tracking; the
  // refinement's map would come out in the reference's.
  online_.reset(reference_points_ ? 0 : pipeline_params().loop.online_every_steps);
  shown_online_ = nullptr;
  online_started_s_ = -1e9;
}

void PipelineWorker::offer_online(int index, bool now) {
  // Only the pipeline's own state at this scan (not a kept frame after a step back).
  if (runner_.position() != index + 1) return;
  if (playing_ && wall_s() - online_started_s_ < kOnlinePeriodS) return;
  if (online_.offer(runner_.pipeline(), now)) online_started_s_ = wall_s();
}

void PipelineWorker::poll_online() {
  // Playing, the next frame shows it anyway.
  if (playing_ || current_ < 0 || log_.records.empty()) return;
  if (online_.latest() != shown_online_) publish(current_, shown_frame_);
}

Params PipelineWorker::pipeline_params() const {
  Params p = params_;
  if (p.pipeline.landmarks < 0)
    p.pipeline.landmarks = log_.suggested_landmarks == LandmarkKind::kTrees ? 1 : 0;
  return p;
}

std::shared_ptr<const Detection> PipelineWorker::inspect(const LaserScan& scan) {
  if (!detector_) {
    detector_ =
        std::make_unique<VehicleDetector>(params_.vehicle, params_.segmentation, params_.histogram,
                                          params_.gating, params_.structure);
    detector_->set_keep_histogram(true);
  }
  return std::make_shared<const Detection>(detector_->detect(scan));
}

void PipelineWorker::publish(int index, std::shared_ptr<const Frame> frame) {
  const auto i = static_cast<size_t>(index);
  auto f = std::make_shared<StudioFrame>();
  f->index = index;
  f->scan_count = log_.size();
  f->record = log_.records[i];
  f->t_s = f->record->scan.t_s;
  f->t0_s = log_.records.front()->scan.t_s;
  f->t_end_s = log_.records.back()->scan.t_s;
  f->pipeline = frame;
  shown_online_ = online_.latest();
  if (frame && frame == refined_frame_.lock()) {
    f->map_trajectory = refined_trajectory_;
  } else if (frame) {
    // The newest online solve, unless it is of later scans (a seek back since).
    if (shown_online_ && shown_online_->scans <= index + 1) {
      f->pipeline = with_online_map(*frame, *shown_online_);
      f->online = shown_online_;
    }
  }
  f->vehicle = runner_.params().vehicle;
  f->landmarks =
      runner_.params().pipeline.landmarks == 1 ? LandmarkKind::kTrees : LandmarkKind::kVehicles;
  f->gps = log_.gps;
  f->history = runner_.history();
  f->robot_world = frame ? frame->mean_pose : log_.odometry_world[i];
  // Drawn with the online solve's map: the scan where the corrected path puts it.
  if (f->online) f->robot_world = f->online->correction * f->robot_world;
  f->sensor_world =
      frame && !f->online ? frame->sensor_pose : f->robot_world * f->record->scan.sensor_in_robot;
  f->detection = frame ? frame->detection : nullptr;
  f->detect_ms = frame ? frame->timings.detect_ms : 0.0;
  // The histogram for the views comes from a detection with the current options (the same
  // detection as the pipeline's when its options are current: detection is deterministic).
  const bool fast = playing_ && clock_.as_fast_as_possible();
  const double now = wall_s();
  // With tree landmarks the vehicle detector is not part of the pipeline: nothing to inspect.
  const bool vehicles = runner_.params().pipeline.landmarks != 1;
  if (vehicles && (!fast || rerun_pending_ || now - last_inspect_s_ > kInspectPeriodS)) {
    last_inspect_s_ = now;
    f->detection = inspect(f->record->scan);
    f->detection_is_current = !rerun_pending_;
  }
  f->truth = truth_;
  if (truth_ && vehicles && f->detection) {
    // The boxes drawn, scored: with the current options at once after a slider change.
    if (auto s = score_scan(*truth_, f->record->scan, *f->detection))
      f->score = std::make_shared<const ScanScore>(std::move(*s));
  }
  shown_frame_ = std::move(frame);
  mailbox_->publish(std::move(f));
  emit frame_published(index);
}

}  // namespace parkmap::studio
