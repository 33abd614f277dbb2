#include "app/studio/pipeline_worker.h"

#include <QFileInfo>
#include <algorithm>
#include <cstring>
#include <exception>

#include "core/io/gps.h"
#include "core/io/log_open.h"

// PipelineWorker's sources: a log, a live feed, a truth, a reference map (pipeline_worker.cpp:
// playback, the pipeline and publishing).
namespace parkmap::studio {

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
    // Victoria Park carries GPS fixes (GPS.txt beside LASER.txt): the scene overlays them. A
    // missing or unreadable GPS file only means no overlay.
    if (log.suggested_landmarks == LandmarkKind::kTrees) {
      try {
        log.gps = std::make_shared<const std::vector<GpsFix>>(read_victoria_gps(log.path));
      } catch (const std::exception&) {
        log.gps = nullptr;
      }
    }
    log_ = std::move(log);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  live_ = false;
  current_ = -1;
  runner_.reset(pipeline_params());
  truth_ = nullptr;
  truth_name_.clear();
  runner_.set_truth(nullptr);
  restart_online();
  rerun_pending_ = false;
  QString summary =
      QStringLiteral("%1 scans, %2 s").arg(log_.size()).arg(log_.duration_s(), 0, 'f', 1);
  if (log_.stats.skipped > 0)
    summary += QStringLiteral(", %1 malformed lines skipped").arg(log_.stats.skipped);
  emit log_opened(QString::fromStdString(log_.name), log_.size(), log_.duration_s(), summary);
  const QString truth = truth_beside(path);
  if (!truth.isEmpty()) {
    load_truth(truth);  // shows scan 0
  } else {
    advance_to(0);
  }
}

void PipelineWorker::load_truth(const QString& path) {
  try {
    truth_ = std::make_shared<const Truth>(load_truth_file(path.toStdString()));
  } catch (const std::exception& e) {
    // Not `failed`: the log itself is fine and plays on without scores.
    emit truth_failed(QString::fromStdString(e.what()));
    if (current_ < 0 && !log_.records.empty()) advance_to(0);
    return;
  }
  truth_name_ = QFileInfo(path).fileName();
  runner_.set_truth(truth_);
  restart_online();
  emit truth_loaded(QFileInfo(path).fileName(), static_cast<int>(truth_->vehicles.size()));
  if (!log_.records.empty()) advance_to(std::max(current_, 0));
}

QString truth_beside(const QString& log_path) {
  QString stem = log_path;
  for (const char* ext : {".gz", ".log"}) {
    if (stem.endsWith(QLatin1String(ext), Qt::CaseInsensitive)) stem.chop(int(std::strlen(ext)));
  }
  const QString truth = stem + QStringLiteral(".truth.json");
  return QFileInfo::exists(truth) ? truth : QString();
}

void PipelineWorker::open_live(const QString& name) {
  pause();
  log_ = LoadedLog{};
  log_.name = name.toStdString();
  live_ = true;
  current_ = -1;
  truth_ = nullptr;
  truth_name_.clear();
  runner_.set_truth(nullptr);
  runner_.reset(pipeline_params());
  restart_online();
  emit log_opened(name, 0, 0.0, QStringLiteral("live"));
}

void PipelineWorker::push_record(ScanRecord record) {
  append_record(log_, std::move(record));
  // Live: keep up with the newest scan while playing; paused, just extend the log.
  if (live_ && (playing_ || current_ < 0)) advance_to(log_.size() - 1);
}

void PipelineWorker::set_reference(std::shared_ptr<const std::vector<Eigen::Vector2d>> structure) {
  reference_points_ = std::move(structure);
  runner_.set_saved_map(reference_structure());
  restart_online();
  if (!log_.records.empty()) advance_to(std::max(current_, 0));
}

std::shared_ptr<const SavedMapStructure> PipelineWorker::reference_structure() const {
  if (!reference_points_ || reference_points_->empty()) return nullptr;
  // The reference's origin is the start, as `parkmap run --map` without --initial-pose.
  return saved_map_structure(*reference_points_, Pose2(), pipeline_params().scanmatch);
}

}  // namespace parkmap::studio
