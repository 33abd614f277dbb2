#include "app/studio/pipeline_worker.h"

#include <QFileInfo>
#include <QTimer>
#include <exception>

#include "core/io/log_open.h"

namespace parkmap::studio {

namespace {
// Playback tick: well above any log's scan rate (75 Hz) and display rate.
constexpr int kTickMs = 4;
// Longest stretch of work per tick when playing as fast as possible, so queued commands
// (pause, seek) are served promptly.
constexpr double kBudgetS = 0.015;
}  // namespace

PipelineWorker::PipelineWorker(std::shared_ptr<FrameMailbox> mailbox, QObject* parent)
    : QObject(parent), mailbox_(std::move(mailbox)) {
  wall_.start();
  timer_ = new QTimer(this);
  timer_->setInterval(kTickMs);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &PipelineWorker::on_tick);
}

PipelineWorker::~PipelineWorker() = default;

void PipelineWorker::open_log(const QString& path) {
  pause();
  emit log_loading(QFileInfo(path).fileName());
  const uint64_t gen = generation_;
  try {
    auto source = parkmap::open_log(path.toStdString());
    LoadedLog log = load_all(*source, [&](int) { return generation_ == gen; });
    log.path = path.toStdString();
    if (log.records.empty()) {
      emit failed(QStringLiteral("%1: no scans in this log").arg(path));
      return;
    }
    log_ = std::move(log);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  live_ = false;
  current_ = -1;
  QString summary =
      QStringLiteral("%1 scans, %2 s").arg(log_.size()).arg(log_.duration_s(), 0, 'f', 1);
  if (log_.stats.skipped > 0)
    summary += QStringLiteral(", %1 malformed lines skipped").arg(log_.stats.skipped);
  emit log_opened(QString::fromStdString(log_.name), log_.size(), log_.duration_s(), summary);
  advance_to(0);
}

void PipelineWorker::open_live(const QString& name) {
  pause();
  log_ = LoadedLog{};
  log_.name = name.toStdString();
  live_ = true;
  current_ = -1;
  emit log_opened(name, 0, 0.0, QStringLiteral("live"));
}

void PipelineWorker::push_record(ScanRecord record) {
  append_record(log_, std::move(record));
  // Live: keep up with the newest scan while playing; paused, just extend the log.
  if (live_ && (playing_ || current_ < 0)) advance_to(log_.size() - 1);
}

void PipelineWorker::seek(int index) {
  if (log_.records.empty()) return;
  advance_to(std::clamp(index, 0, log_.size() - 1));
  if (playing_) clock_.anchor(log_.records[static_cast<size_t>(current_)]->scan.t_s, wall_s());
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
}

void PipelineWorker::set_speed(double speed) {
  clock_.set_speed(speed, wall_s());
  // After "as fast as possible" the clock cannot know where playback got to: re-anchor.
  if (current_ >= 0) clock_.anchor(log_.records[static_cast<size_t>(current_)]->scan.t_s, wall_s());
}
void PipelineWorker::set_loop(bool loop) { loop_ = loop; }

void PipelineWorker::on_tick() {
  if (!playing_ || log_.records.empty()) return;
  const double start = wall_s();
  const double due = clock_.scan_time_at(start);
  int target = current_;
  const int last = log_.size() - 1;
  while (target < last && log_.records[static_cast<size_t>(target) + 1]->scan.t_s <= due) {
    ++target;
    if (clock_.as_fast_as_possible() && wall_s() - start > kBudgetS) break;
    if (!clock_.as_fast_as_possible() && target - current_ > 64) break;  // catch up gradually
  }
  if (target > current_) advance_to(target);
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
  current_ = index;
  publish(index);
  return true;
}

void PipelineWorker::publish(int index) {
  const auto i = static_cast<size_t>(index);
  auto f = std::make_shared<StudioFrame>();
  f->index = index;
  f->scan_count = log_.size();
  f->record = log_.records[i];
  f->t_s = f->record->scan.t_s;
  f->t0_s = log_.records.front()->scan.t_s;
  f->t_end_s = log_.records.back()->scan.t_s;
  f->robot_world = log_.odometry_world[i];
  f->sensor_world = f->robot_world * f->record->scan.sensor_in_robot;
  mailbox_->publish(std::move(f));
  emit frame_published(index);
}

}  // namespace parkmap::studio
