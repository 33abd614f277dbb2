#pragma once
// PipelineWorker: lives on one worker thread; owns the open log and the pipeline
// (PipelineRunner), runs it scan by scan and publishes each result as an immutable StudioFrame
// into the FrameMailbox. It also owns the playback clock, so playing at any speed (or as fast
// as possible) never involves the UI thread, which only draws the newest frame at display rate.
//
// Parameters: a detection change re-detects the scan on screen at once (a detector with the new
// options); after a short pause in the changes (slider released or still) the log is re-run
// from the start to that scan with the new parameters, with progress, interruptible. SLAM and
// map changes only do the re-run.
//
// Use from the UI thread only through post() (queued into the worker's thread) and the signals
// (delivered queued to the UI). interrupt() is the one direct, thread-safe call: it makes a
// long computation (re-running the log to a scrub position) stop early.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>

#include "app/studio/frame_mailbox.h"
#include "app/studio/loaded_log.h"
#include "app/studio/pipeline_runner.h"
#include "app/studio/playback_clock.h"
#include "app/studio/state_export.h"
#include "core/detection/vehicle_detector.h"
#include "core/pipeline/online_refiner.h"
#include "core/pipeline/params.h"
#include "widgets/param_model.h"

class QTimer;

namespace parkmap::studio {

class PipelineWorker : public QObject {
  Q_OBJECT

 public:
  // Quiet time after the last parameter change before the log is re-run.
  static constexpr int kRerunDelayMs = 300;

  explicit PipelineWorker(std::shared_ptr<FrameMailbox> mailbox, QObject* parent = nullptr);
  ~PipelineWorker() override;

  // Runs `f` in the worker's thread (queued).
  template <class F>
  void post(F&& f) {
    QMetaObject::invokeMethod(this, std::forward<F>(f), Qt::QueuedConnection);
  }
  // Thread-safe: abandons the computation in progress at its next few scans.
  void interrupt() { ++generation_; }
  // Thread-safe: pipeline steps taken so far (re-runs included), for rates and tests.
  int64_t scans_stepped() const { return stepped_; }

  // --- worker-thread API (call through post) ---
  // Opens and reads a log (CARMEN, Victoria Park, DP-SLAM, native: core/io/log_open.h), then
  // shows scan 0.
  void open_log(const QString& path);
  // Starts an empty live log (e.g. a serial scanner) fed by push_record(); it follows the
  // newest scan while playing.
  void open_live(const QString& name);
  // Scores the open log's detections against a truth file (core/sim/truth.h) from now on and
  // re-runs the log to the scan on screen; open_log() loads NAME.truth.json beside NAME.log
  // (or NAME.log.gz) by itself. Emits truth_loaded, or truth_failed naming the file.
  void load_truth(const QString& path);
  void push_record(ScanRecord record);
  // File > Open reference map (issue 20): tracks every run from now on in the reference map's
  // structure (world frame of the reference; null: stop tracking), from its origin as
  // `parkmap run --map` does, and re-runs the log to the scan on screen. The structure is built
  // with the current scan-matching options (again after each parameter re-run).
  void set_reference(std::shared_ptr<const std::vector<Eigen::Vector2d>> structure);

  void seek(int index);
  void step(int delta);
  void play();
  void pause();
  void set_speed(double speed);  // multiple of real time; 0 = as fast as possible
  void set_loop(bool loop);
  void set_params(const Params& params, ParamEffect effect);
  // Runs a pending parameter re-run now (tests; normally a timer does it).
  void flush_params();
  // The merged map of the scans the pipeline has stepped (for File > Export): the log up to the
  // scan on screen, or a few scans past it after stepping back (those frames come from a cache).
  VehicleMap build_map();
  // Blocks until the running online solve (if any) has finished (tests).
  void wait_online() { online_.wait(); }
  // File > Export: writes build_map() (and the scans up to the one on screen when asked).
  StateExportResult export_state(const StateExportRequest& request);

  // Worker-thread state, for tests that run a worker without a thread.
  int current_index() const { return current_; }
  int scan_count() const { return log_.size(); }
  bool playing() const { return playing_; }
  const Params& params() const { return params_; }
  bool rerun_pending() const { return rerun_pending_; }
  // The open log and its truth (null: none) with the truth file's name, for a tune's snapshot
  // (Tools > Tune: copies taken in the worker's thread).
  const LoadedLog& log() const { return log_; }
  const std::shared_ptr<const Truth>& truth() const { return truth_; }
  const QString& truth_name() const { return truth_name_; }

 signals:
  void log_loading(QString name);
  void log_opened(QString name, int scans, double duration_s, QString summary);
  void truth_loaded(QString name, int vehicles);
  void truth_failed(QString message);
  void failed(QString message);
  void playing_changed(bool playing);
  // A long computation (catching up to a scrub position) has done `done` of `total` scans.
  void progress(int done, int total);
  void frame_published(int index);

 private:
  void on_tick();
  // Runs the pipeline to scan `index` and publishes it; false when interrupted.
  bool advance_to(int index);
  void publish(int index, std::shared_ptr<const Frame> frame);
  std::shared_ptr<const Detection> inspect(const LaserScan& scan);
  // params_ with pipeline.landmarks = -1 ("what the source suggests") resolved for log_.
  Params pipeline_params() const;
  // The reference's structure for the pipeline (null without one, or when it has no points).
  std::shared_ptr<const SavedMapStructure> reference_structure() const;
  double wall_s() const { return static_cast<double>(wall_.nsecsElapsed()) * 1e-9; }
  // A new run from the first scan (new log, parameters, truth or reference): the online solves
  // start again.
  void restart_online();
  // Offers the pipeline at scan `index` to the online solver (`now`: whatever is new).
  void offer_online(int index, bool now);
  // After a solve finished: shows it when paused (republishes the scan on screen).
  void poll_online();

  std::shared_ptr<FrameMailbox> mailbox_;
  LoadedLog log_;
  PipelineRunner runner_;
  bool live_ = false;
  int current_ = -1;
  bool playing_ = false;
  bool loop_ = false;
  PlaybackClock clock_;
  QElapsedTimer wall_;
  QTimer* timer_ = nullptr;
  QTimer* rerun_timer_ = nullptr;
  std::atomic<uint64_t> generation_{0};
  std::atomic<int64_t> stepped_{0};
  Params params_;
  bool rerun_pending_ = false;
  std::unique_ptr<VehicleDetector> detector_;  // the inspection detector (keeps the histogram)
  double last_inspect_s_ = -1.0;
  std::shared_ptr<const Frame> shown_frame_;
  // The trajectory the refined map of the last scan was made along, and that frame.
  std::weak_ptr<const Frame> refined_frame_;
  std::shared_ptr<const Trajectory> refined_trajectory_;
  // The pose graph solved in the background while the log plays (issue 18; not with a reference
  // map open: its live map is the filter's moved by the tracking, in the run's frame).
  OnlineRefiner online_;
  std::shared_ptr<const OnlineMap> shown_online_;
  double online_started_s_ = -1e9;  // wall_s() when the last solve started
  std::shared_ptr<const Truth> truth_;
  QString truth_name_;
  std::shared_ptr<const std::vector<Eigen::Vector2d>> reference_points_;
};

// NAME.truth.json beside NAME.log, NAME.log.gz or NAME.gz (empty when there is none).
QString truth_beside(const QString& log_path);

}  // namespace parkmap::studio
