#include "app/studio/frame_scene.h"

#include "app/studio/gps_overlay.h"
#include "app/studio/refined_frame.h"
#include "widgets/palette.h"
#include "widgets/scene/detection_layers.h"
#include "widgets/scene/grid_layer.h"
#include "widgets/scene/match_layers.h"
#include "widgets/scene/slam_layers.h"
#include "widgets/scene/tree_layers.h"
#include "widgets/scene/truth_layers.h"

namespace parkmap::studio {

namespace {
// The trajectory error at which the truth path's colour saturates (the legend says 0-1 m).
constexpr double kPathErrorScale_m = 1.0;
constexpr size_t kPathErrorPoints = 2000;

double z_of(LayerId id) { return layer_info(id).z_m; }

template <class F>
void set_layer(SceneView& view, LayerId id, F&& fill) {
  PolyBuilder b;
  fill(b, z_of(id));
  view.set_layer_data(id, b.build());
}
}  // namespace

void FrameScene::show(SceneView& view, const StudioFrame& frame) {
  const LaserScan& scan = frame.record->scan;
  const Pose2& sensor = frame.sensor_world;
  const Detection* det = frame.detection.get();
  static const std::vector<int> kNoClusters;
  set_layer(view, LayerId::kScan, [&](PolyBuilder& b, double z) {
    add_scan_points(b, scan, sensor, det ? det->beam_cluster : kNoClusters, z);
  });
  history_.add(frame.index, scan_points_world(scan, sensor));
  {
    Eigen::Vector2d lo, hi;
    scan_bounds(frame, lo, hi);
    grow_extent(lo, hi);
  }
  set_layer(view, LayerId::kHistory, [&](PolyBuilder& b, double z) { history_.build(b, z); });
  set_layer(view, LayerId::kRobot, [&](PolyBuilder& b, double z) {
    b.add_arrow(frame.robot_world, 1.5, palette::robot(), z);
    b.add_box(OrientedBox{frame.robot_world, 1.2, 0.8}, palette::robot(), z);
  });
  show_slam(view, frame);
  set_layer(view, LayerId::kTrunks, [&](PolyBuilder& b, double z) {
    if (frame.pipeline && frame.pipeline->landmarks)
      add_trunks(b, *frame.pipeline->landmarks, sensor, z);
  });
  if (!det) return;
  set_layer(view, LayerId::kSegments,
            [&](PolyBuilder& b, double z) { add_segments(b, *det, sensor, z); });
  set_layer(view, LayerId::kHypotheses,
            [&](PolyBuilder& b, double z) { add_hypotheses(b, *det, sensor, z); });
  set_layer(view, LayerId::kAccepted,
            [&](PolyBuilder& b, double z) { add_gating_boxes(b, *det, sensor, true, z); });
  set_layer(view, LayerId::kRejected,
            [&](PolyBuilder& b, double z) { add_gating_boxes(b, *det, sensor, false, z); });
  set_layer(view, LayerId::kTruth, [&](PolyBuilder& b, double z) {
    if (frame.score)
      add_truth_scores(b, *det, frame.score->vehicles, frame.score->errors, sensor, z);
  });
}

void FrameScene::show_slam(SceneView& view, const StudioFrame& frame) {
  const Frame* f = frame.pipeline.get();
  if (!f) return;
  set_layer(view, LayerId::kParticles,
            [&](PolyBuilder& b, double z) { add_particles(b, f->particles, 0.8, z); });
  set_layer(view, LayerId::kMeanTrajectory, [&](PolyBuilder& b, double z) {
    add_path(b, f->mean_trajectory, palette::mean_trajectory(), z);
  });
  set_layer(view, LayerId::kTruthPath, [&](PolyBuilder& b, double z) {
    if (!frame.truth) return;
    // Rebuilt every frame like the trajectory: at most kPathErrorPoints poses (a stride),
    // always ending at the newest.
    const size_t n = f->mean_trajectory.size();
    const size_t stride = std::max<size_t>(1, (n + kPathErrorPoints - 1) / kPathErrorPoints);
    std::vector<Eigen::Vector2d> points;
    std::vector<double> errors;
    points.reserve(n / stride + 2);
    errors.reserve(n / stride + 2);
    size_t i = 0;
    f->mean_trajectory.for_each([&](const TimedPose& p) {
      if (i++ % stride != 0 && i != n) return;
      points.push_back(p.pose.translation());
      errors.push_back(position_error_m(*frame.truth, p));
    });
    add_error_path(b, points, errors, kPathErrorScale_m, z);
  });
  set_layer(view, LayerId::kBestTrajectory, [&](PolyBuilder& b, double z) {
    add_path(b, f->best_trajectory, palette::best_trajectory(), z);
  });
  set_layer(view, LayerId::kGraphTrajectory, [&](PolyBuilder& b, double z) {
    add_path(b, corrected_trajectory(frame), palette::graph_trajectory(), z);
  });
  set_layer(view, LayerId::kLandmarks, [&](PolyBuilder& b, double z) {
    add_landmarks(b, f->best_landmarks, frame.vehicle.length_m, frame.vehicle.width_m, z);
  });
  for (const auto& p : f->particles) grow_extent(p.pose.translation(), p.pose.translation());
  // The scan link changes at update steps only, the closures once (the refined map).
  if (f->scan_link.get() != shown_link_) {
    shown_link_ = f->scan_link.get();
    set_layer(view, LayerId::kScanMatch, [&](PolyBuilder& b, double z) {
      if (f->scan_link) add_scan_link(b, *f->scan_link, z);
    });
  }
  if (f->grid.get() != shown_grid_) {
    shown_grid_ = f->grid.get();
    set_layer(view, LayerId::kGrid, [&](PolyBuilder& b, double z) {
      if (f->grid) add_grid(b, *f->grid, z);
    });
  }
  if (f->loop_closures.get() != shown_loops_) {
    shown_loops_ = f->loop_closures.get();
    set_layer(view, LayerId::kLoopClosures, [&](PolyBuilder& b, double z) {
      if (f->loop_closures) add_loop_closures(b, *f->loop_closures, z);
    });
  }
  // The map changes only every few scans: rebuild it (and its labels) when it does.
  if (f->map.get() != shown_map_) {
    shown_map_ = f->map.get();
    std::vector<SceneLabel> labels;
    set_layer(view, LayerId::kMap, [&](PolyBuilder& b, double z) {
      if (!f->map) return;
      add_map(b, *f->map, z, &labels);
      add_map_trees(b, *f->map, z);
    });
    view.set_layer_labels(LayerId::kMap, labels);
    if (f->map) {
      for (const auto& v : f->map->vehicles) {
        for (const auto& c : v.box().corners()) grow_extent(c, c);
      }
      for (const auto& t : f->map->trees) grow_extent(t.position, t.position);
    }
    show_gps(view, frame);
  }
}

void FrameScene::show_gps(SceneView& view, const StudioFrame& frame) {
  // Re-aligned with the map (every few scans): the fit over a growing trajectory drifts slowly,
  // and matching thousands of fixes on every frame would cost more than the frame.
  GpsOverlay overlay;
  if (frame.gps && frame.pipeline) {
    overlay = align_gps(frame.pipeline->mean_trajectory, *frame.gps,
                        frame.record->scan.sensor_in_robot.translation());
  }
  set_layer(view, LayerId::kGps,
            [&](PolyBuilder& b, double z) { add_gps_fixes(b, overlay.fixes_world, z); });
}

void FrameScene::grow_extent(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  extent_lo_ = has_extent_ ? extent_lo_.cwiseMin(lo) : lo;
  extent_hi_ = has_extent_ ? extent_hi_.cwiseMax(hi) : hi;
  has_extent_ = true;
}

bool FrameScene::extent(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const {
  lo = extent_lo_;
  hi = extent_hi_;
  return has_extent_;
}

void scan_bounds(const StudioFrame& frame, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = hi = frame.robot_world.translation();
  for (const auto& p : scan_points_world(frame.record->scan, frame.sensor_world)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

}  // namespace parkmap::studio
