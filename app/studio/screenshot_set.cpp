#include "app/studio/screenshot_set.h"

#include <QDir>
#include <algorithm>
#include <iostream>

#include "app/studio/frame_scene.h"
#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "widgets/histogram_view.h"
#include "widgets/histogram_volume_view.h"
#include "widgets/param_panel.h"
#include "widgets/scene/detection_layers.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"

namespace parkmap::studio {

namespace {

constexpr int kTimeoutMs = 120000;
constexpr int kCandidates = 24;

int accepted_of(const MainWindow& w) {
  const auto f = w.shown_frame();
  return f && f->detection ? f->detection->accepted_count() : 0;
}

// The world rectangle around a frame's hypotheses (outer boxes), or its scan when it has none.
void hypothesis_bounds(const StudioFrame& f, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  bool any = false;
  for (const auto& h : f.detection ? f.detection->hypotheses : std::vector<VehicleHypothesis>{}) {
    if (!h.accepted) continue;
    for (const auto& c : to_world(h.outer_box, f.sensor_world).corners()) {
      lo = any ? lo.cwiseMin(c) : c;
      hi = any ? hi.cwiseMax(c) : c;
      any = true;
    }
  }
  if (!any) scan_bounds(f, lo, hi);
}

}  // namespace

const std::vector<QString>& screenshot_set_names() {
  static const std::vector<QString> kNames = {
      "overview.png",      "gating.png",     "histogram.png",  "histogram_3d.png",
      "particles.png",     "scan_match.png", "online_map.png", "final_map.png",
      "loop_closures.png", "statistics.png", "parameters.png"};
  return kNames;
}

ScreenshotSet::ScreenshotSet(MainWindow& window, StudioOptions options)
    : w_(window), options_(std::move(options)) {}

ScreenshotSet::~ScreenshotSet() = default;

bool ScreenshotSet::show(int index, QString* error) {
  w_.seek(index);
  return wait_for_frame(w_, index, kTimeoutMs, error);
}

bool ScreenshotSet::choose_frame(QString* error) {
  if (!wait_for_frame(w_, 0, kTimeoutMs, error)) return false;
  scans_ = w_.shown_frame()->scan_count;
  if (options_.frame) {
    best_ = *options_.frame == kLastFrame ? scans_ - 1 : std::min(*options_.frame, scans_ - 1);
    return true;
  }
  // The busiest scan: most accepted vehicles among evenly spaced candidates (in increasing
  // order, so the pipeline only runs forward).
  int best_accepted = -1;
  for (int k = 1; k <= kCandidates; ++k) {
    const int i = static_cast<int>(static_cast<int64_t>(scans_ - 1) * k / (kCandidates + 1));
    if (!show(i, error)) return false;
    if (accepted_of(w_) > best_accepted) {
      best_accepted = accepted_of(w_);
      best_ = i;
    }
  }
  return true;
}

QWidget* ScreenshotSet::stage(const QString& name, QString* error) {
  if (name == "overview.png") {
    if (!show(best_, error)) return nullptr;
    w_.apply_layers(options_.layers ? *options_.layers : default_layers());
    w_.fit_to_frame();
    return &w_;
  }
  if (name == "gating.png") {
    w_.apply_layers({LayerId::kScan, LayerId::kSegments, LayerId::kHypotheses, LayerId::kAccepted,
                     LayerId::kRejected, LayerId::kRobot});
    Eigen::Vector2d lo, hi;
    hypothesis_bounds(*w_.shown_frame(), lo, hi);
    w_.scene_view()->fit_world_rect(lo, hi, 0.15);
    return w_.scene_view();
  }
  if (name == "histogram.png") {
    // A large rendering of the same histogram for the README.
    standalone_ = std::make_unique<HistogramView>();
    standalone_->resize(900, 700);
    standalone_->show();
    const auto& det = w_.shown_frame()->detection;
    std::vector<PeakMarker> peaks;
    if (det) {
      for (const auto& h : det->hypotheses) peaks.push_back({h.box.pose.translation(), h.accepted});
    }
    standalone_->set_histogram(det ? det->histogram : nullptr, peaks);
    return standalone_.get();
  }
  if (name == "histogram_3d.png") {
    if (standalone_) standalone_->hide();
    w_.show_histogram_tab(1);
    const auto& det = w_.shown_frame()->detection;
    w_.histogram_volume_view()->set_histogram(det ? det->histogram : nullptr);
    return w_.histogram_volume_view();
  }
  if (name == "particles.png") {
    w_.show_histogram_tab(0);
    w_.apply_layers({LayerId::kScan, LayerId::kParticles, LayerId::kMeanTrajectory,
                     LayerId::kBestTrajectory, LayerId::kLandmarks, LayerId::kRobot});
    const Eigen::Vector2d robot = w_.shown_frame()->robot_world.translation();
    w_.scene_view()->fit_world_rect(robot - Eigen::Vector2d(6.0, 6.0),
                                    robot + Eigen::Vector2d(6.0, 6.0), 0.0);
    return w_.scene_view();
  }
  if (name == "scan_match.png") {
    w_.apply_layers({LayerId::kScanMatch, LayerId::kMeanTrajectory, LayerId::kRobot});
    const auto& f = *w_.shown_frame();
    Eigen::Vector2d lo = f.robot_world.translation(), hi = lo;
    if (f.pipeline && f.pipeline->scan_link) {
      for (const auto& p : f.pipeline->scan_link->scan_world) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    w_.scene_view()->fit_world_rect(lo, hi, 0.08);
    return w_.scene_view();
  }
  if (name == "online_map.png") {
    // Two thirds into the log (the busy scan may come before the first solve): the pose graph
    // solved up to there, its map and grid, the corrected path over the filter's mean path
    // (the closures have their own picture: their submap origins would hide the path).
    if (!show(std::max(best_, scans_ * 2 / 3), error)) return nullptr;
    w_.apply_layers({LayerId::kGrid, LayerId::kMap, LayerId::kMeanTrajectory,
                     LayerId::kGraphTrajectory, LayerId::kScan, LayerId::kRobot});
    w_.fit_to_map();
    return &w_;
  }
  if (name == "loop_closures.png") {
    // After final_map.png: the last scan, whose frame has the refinement's closures. A loop
    // closes where it started, so the closures are short: zoomed on them, with 6 m around.
    w_.apply_layers({LayerId::kMap, LayerId::kMeanTrajectory, LayerId::kLoopClosures});
    const auto& f = *w_.shown_frame();
    const LoopClosureView* loops = f.pipeline ? f.pipeline->loop_closures.get() : nullptr;
    if (!loops || loops->links.empty()) {
      w_.fit_to_map();
      return w_.scene_view();
    }
    Eigen::Vector2d lo = loops->links.front().from.translation(), hi = lo;
    for (const auto& l : loops->links) {
      for (const Eigen::Vector2d& p : {l.from.translation(), l.to.translation()}) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    const Eigen::Vector2d margin(6.0, 6.0);
    w_.scene_view()->fit_world_rect(lo - margin, hi + margin, 0.0);
    return w_.scene_view();
  }
  if (name == "final_map.png") {
    if (!show(scans_ - 1, error)) return nullptr;
    // The static structure as the occupancy grid, not the decaying past scans.
    w_.apply_layers({LayerId::kGrid, LayerId::kMap, LayerId::kMeanTrajectory,
                     LayerId::kBestTrajectory, LayerId::kRobot});
    w_.fit_to_map();
    return &w_;
  }
  if (name == "statistics.png") return w_.stats_view();
  if (name == "parameters.png") return w_.param_panel();
  if (error) *error = QStringLiteral("unknown screenshot '%1'").arg(name);
  return nullptr;
}

int run_screenshot_set(MainWindow& w, const StudioOptions& options) {
  const QString dir = QString::fromStdString(options.screenshots_dir);
  QString error;
  auto fail = [&](int code) {
    std::cerr << "parkmap-studio: " << error.toStdString() << "\n";
    return code;
  };
  if (!QDir().mkpath(dir)) {
    error = dir + ": cannot create the folder";
    return fail(kExitIo);
  }
  ScreenshotSet set(w, options);
  if (!set.choose_frame(&error)) return fail(kExitBadInput);
  for (const QString& name : screenshot_set_names()) {
    QWidget* widget = set.stage(name, &error);
    if (!widget) return fail(kExitBadInput);
    if (!save_png(grab_widget(*widget), dir + "/" + name, &error)) return fail(kExitIo);
  }
  return kExitOk;
}

}  // namespace parkmap::studio
