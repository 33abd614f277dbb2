#include "core/detection/detection_eval.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/geometry/box_intersection.h"

namespace parkmap {
namespace {

struct Pair {
  double centre_err, axis_err;
  int hyp, veh;
};

// One-to-one matches between `boxes` and `vehicles` within the tolerances, nearest first.
std::vector<Pair> match(const std::vector<const OrientedBox*>& boxes,
                        const std::vector<OrientedBox>& vehicles,
                        const DetectionMatchOptions& options) {
  std::vector<Pair> pairs;
  for (size_t h = 0; h < boxes.size(); ++h) {
    for (size_t v = 0; v < vehicles.size(); ++v) {
      const double d = (boxes[h]->pose.translation() - vehicles[v].pose.translation()).norm();
      const double a = std::abs(axis_diff(boxes[h]->pose.theta, vehicles[v].pose.theta));
      if (d <= options.centre_tolerance_m && a <= options.axis_tolerance_rad) {
        pairs.push_back({d, a, static_cast<int>(h), static_cast<int>(v)});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& x, const Pair& y) { return x.centre_err < y.centre_err; });
  std::vector<bool> hyp_used(boxes.size()), veh_used(vehicles.size());
  std::vector<Pair> out;
  for (const Pair& p : pairs) {
    if (hyp_used[static_cast<size_t>(p.hyp)] || veh_used[static_cast<size_t>(p.veh)]) continue;
    hyp_used[static_cast<size_t>(p.hyp)] = veh_used[static_cast<size_t>(p.veh)] = true;
    out.push_back(p);
  }
  return out;
}

std::vector<Pair> add_stage(const std::vector<const OrientedBox*>& boxes,
                            const std::vector<OrientedBox>& vehicles, const std::vector<bool>& seen,
                            const DetectionMatchOptions& options, StageStats& s) {
  auto pairs = match(boxes, vehicles, options);
  s.hypotheses += static_cast<long>(boxes.size());
  s.matched += static_cast<long>(pairs.size());
  for (bool b : seen) s.seen += b ? 1 : 0;
  std::vector<bool> hyp_matched(boxes.size(), false);
  for (const Pair& p : pairs) {
    hyp_matched[static_cast<size_t>(p.hyp)] = true;
    s.seen_matched += seen[static_cast<size_t>(p.veh)] ? 1 : 0;
    s.sum_centre_err_m += p.centre_err;
    s.sum_axis_err_rad += p.axis_err;
  }
  for (size_t h = 0; h < boxes.size(); ++h) {
    if (hyp_matched[h]) continue;
    const OrientedBox& b = *boxes[h];
    const double diag = std::hypot(b.length_m, b.width_m);
    for (const OrientedBox& v : vehicles) {
      if (!may_overlap(b, diag, v, std::hypot(v.length_m, v.width_m))) continue;
      if (box_intersection_area(b, v) >= 0.5 * b.length_m * b.width_m) {
        ++s.on_vehicle;
        break;
      }
    }
  }
  return pairs;
}

}  // namespace

std::vector<OrientedBox> vehicles_in_sensor_frame(const std::vector<OrientedBox>& world_vehicles,
                                                  const Pose2& robot_pose,
                                                  const Pose2& sensor_in_robot) {
  const Pose2 to_sensor = (robot_pose * sensor_in_robot).inverse();
  std::vector<OrientedBox> out;
  out.reserve(world_vehicles.size());
  for (const auto& v : world_vehicles) {
    Pose2 p = to_sensor * v.pose;
    p.theta = normalize_axis(p.theta);
    out.push_back({p, v.length_m, v.width_m});
  }
  return out;
}

std::vector<bool> seen_vehicles(const LaserScan& scan, const std::vector<OrientedBox>& vehicles,
                                const DetectionMatchOptions& options) {
  // Per vehicle and side (0: y = -w/2, 1: x = +l/2, 2: y = +w/2, 3: x = -l/2), the positions of
  // the hits along the side.
  std::vector<std::array<std::vector<double>, 4>> hits(vehicles.size());
  const double tol = options.hit_tolerance_m;
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.is_valid(i)) continue;
    const Eigen::Vector2d p = scan.point(i);
    for (size_t v = 0; v < vehicles.size(); ++v) {
      const OrientedBox& b = vehicles[v];
      const Eigen::Vector2d q = b.pose.inverse_transform(p);
      const double hl = 0.5 * b.length_m, hw = 0.5 * b.width_m;
      if (std::abs(q.x()) > hl + tol || std::abs(q.y()) > hw + tol) continue;
      const double d_long = std::abs(std::abs(q.y()) - hw);   // to the nearer long side
      const double d_short = std::abs(std::abs(q.x()) - hl);  // to the nearer short side
      if (std::min(d_long, d_short) > tol) continue;          // inside, not on the outline
      const bool on_long = d_long <= d_short;
      const int side = on_long ? (q.y() < 0.0 ? 0 : 2) : (q.x() > 0.0 ? 1 : 3);
      hits[v][static_cast<size_t>(side)].push_back(on_long ? q.x() : q.y());
    }
  }
  auto covered = [&](std::vector<double>& along) {
    std::sort(along.begin(), along.end());
    double len = 0.0;
    for (size_t k = 1; k < along.size(); ++k) {
      const double gap = along[k] - along[k - 1];
      if (gap <= options.max_hit_spacing_m) len += gap;
    }
    return len;
  };
  std::vector<bool> seen(vehicles.size(), false);
  const double m = options.min_side_seen_m;
  for (size_t v = 0; v < vehicles.size(); ++v) {
    // In a rectangle every long side is adjacent to both short sides.
    const bool long_seen = covered(hits[v][0]) >= m || covered(hits[v][2]) >= m;
    const bool short_seen = covered(hits[v][1]) >= m || covered(hits[v][3]) >= m;
    seen[v] = long_seen && short_seen;
  }
  return seen;
}

void accumulate_detection(const LaserScan& scan, const Detection& detection,
                          const std::vector<OrientedBox>& vehicles,
                          const DetectionMatchOptions& options, DetectionEval& eval,
                          DetectionErrors* errors) {
  accumulate_detection(seen_vehicles(scan, vehicles, options), detection, vehicles, options, eval,
                       errors);
}

void accumulate_detection(const std::vector<bool>& seen, const Detection& detection,
                          const std::vector<OrientedBox>& vehicles,
                          const DetectionMatchOptions& options, DetectionEval& eval,
                          DetectionErrors* errors) {
  std::vector<const OrientedBox*> all, accepted;
  std::vector<int> accepted_index;
  std::vector<OrientedBox> peaks;  // stage 1 is judged on the histogram peak itself
  peaks.reserve(detection.hypotheses.size());
  for (const auto& h : detection.hypotheses)
    peaks.push_back({h.peak_pose, h.box.length_m, h.box.width_m});
  for (size_t i = 0; i < detection.hypotheses.size(); ++i) {
    all.push_back(&peaks[i]);
    if (!detection.hypotheses[i].accepted) continue;
    accepted.push_back(&detection.hypotheses[i].box);
    accepted_index.push_back(static_cast<int>(i));
  }
  ++eval.scans;
  add_stage(all, vehicles, seen, options, eval.stage1);
  const auto pairs = add_stage(accepted, vehicles, seen, options, eval.stage2);
  if (!errors) return;
  std::vector<bool> veh_matched(vehicles.size(), false), hyp_matched(accepted.size(), false);
  for (const Pair& p : pairs) {
    veh_matched[static_cast<size_t>(p.veh)] = true;
    hyp_matched[static_cast<size_t>(p.hyp)] = true;
    errors->matched.emplace_back(accepted_index[static_cast<size_t>(p.hyp)], p.veh);
  }
  for (size_t v = 0; v < vehicles.size(); ++v) {
    if (seen[v] && !veh_matched[v]) errors->missed.push_back(static_cast<int>(v));
  }
  for (size_t h = 0; h < accepted.size(); ++h) {
    if (!hyp_matched[h]) errors->false_accepted.push_back(accepted_index[h]);
  }
}

}  // namespace parkmap
