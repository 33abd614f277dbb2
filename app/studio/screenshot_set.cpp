#include "app/studio/screenshot_set.h"

#include <QDir>
#include <algorithm>
#include <iostream>

#include "app/studio/frame_scene.h"
#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "widgets/histogram_view.h"
#include "widgets/histogram_volume_view.h"
#include "widgets/scene/detection_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {

namespace {

constexpr int kTimeoutMs = 120000;
constexpr int kCandidates = 24;

int accepted_of(const MainWindow& w) {
  const auto f = w.shown_frame();
  return f && f->detection ? f->detection->accepted_count() : 0;
}

bool show(MainWindow& w, int index, QString* error) {
  w.seek(index);
  return wait_for_frame(w, index, kTimeoutMs, error);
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
  static const std::vector<QString> kNames = {"overview.png",     "gating.png",    "histogram.png",
                                              "histogram_3d.png", "particles.png", "final_map.png"};
  return kNames;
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
  if (!wait_for_frame(w, 0, kTimeoutMs, &error)) return fail(kExitBadInput);
  const int scans = w.shown_frame()->scan_count;
  // The busiest scan: most accepted vehicles among evenly spaced candidates (in increasing
  // order, so the pipeline only runs forward).
  int best = 0, best_accepted = -1;
  if (options.frame) {
    best = *options.frame == kLastFrame ? scans - 1 : std::min(*options.frame, scans - 1);
  } else {
    for (int k = 1; k <= kCandidates; ++k) {
      const int i = static_cast<int>(static_cast<int64_t>(scans - 1) * k / (kCandidates + 1));
      if (!show(w, i, &error)) return fail(kExitBadInput);
      if (accepted_of(w) > best_accepted) {
        best_accepted = accepted_of(w);
        best = i;
      }
    }
  }
  auto save = [&](const QImage& img, const QString& name) {
    if (save_png(img, dir + "/" + name, &error)) return true;
    return false;
  };
  auto layers = [&](std::vector<LayerId> ids) { w.apply_layers(ids); };
  const std::vector<LayerId> all = [] {
    std::vector<LayerId> v;
    for (const auto& i : layer_infos()) v.push_back(i.id);
    return v;
  }();

  // overview, gating, histogram on the busiest scan.
  if (!show(w, best, &error)) return fail(kExitBadInput);
  layers(options.layers ? *options.layers : all);
  w.fit_to_frame();
  if (!save(grab_widget(w), "overview.png")) return fail(kExitIo);

  layers({LayerId::kScan, LayerId::kSegments, LayerId::kHypotheses, LayerId::kAccepted,
          LayerId::kRejected, LayerId::kRobot});
  Eigen::Vector2d lo, hi;
  hypothesis_bounds(*w.shown_frame(), lo, hi);
  w.scene_view()->fit_world_rect(lo, hi, 0.15);
  if (!save(grab_widget(*w.scene_view()), "gating.png")) return fail(kExitIo);

  HistogramView standalone;  // a large rendering of the same histogram for the README
  standalone.resize(900, 700);
  standalone.show();
  const auto& det = w.shown_frame()->detection;
  std::vector<PeakMarker> peaks;
  if (det) {
    for (const auto& h : det->hypotheses) peaks.push_back({h.box.pose.translation(), h.accepted});
  }
  standalone.set_histogram(det ? det->histogram : nullptr, peaks);
  if (!save(grab_widget(standalone), "histogram.png")) return fail(kExitIo);
  standalone.hide();

  w.show_histogram_tab(1);
  w.histogram_volume_view()->set_histogram(det ? det->histogram : nullptr);
  if (!save(grab_widget(*w.histogram_volume_view()), "histogram_3d.png")) return fail(kExitIo);
  w.show_histogram_tab(0);

  // particles around the robot.
  layers({LayerId::kScan, LayerId::kParticles, LayerId::kMeanTrajectory, LayerId::kBestTrajectory,
          LayerId::kLandmarks, LayerId::kRobot});
  const Eigen::Vector2d robot = w.shown_frame()->robot_world.translation();
  w.scene_view()->fit_world_rect(robot - Eigen::Vector2d(6.0, 6.0),
                                 robot + Eigen::Vector2d(6.0, 6.0), 0.0);
  if (!save(grab_widget(*w.scene_view()), "particles.png")) return fail(kExitIo);

  // The final map over the whole log.
  if (!show(w, scans - 1, &error)) return fail(kExitBadInput);
  layers({LayerId::kMap, LayerId::kMeanTrajectory, LayerId::kBestTrajectory, LayerId::kHistory,
          LayerId::kRobot});
  w.fit_to_map();
  if (!save(grab_widget(w), "final_map.png")) return fail(kExitIo);
  return kExitOk;
}

}  // namespace parkmap::studio
