#include "core/detection/recent_sizes.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/detection/context_length.h"
#include "core/geometry/angle.h"

namespace parkmap {
namespace {

// Far above the vehicles the context radius holds: a bound on memory only.
constexpr size_t kMaxBoxes = 1024;
constexpr double kAxisTolerance_rad = 0.1745;  // 10 degrees
// Values kept per remembered box: the median of the last few views of it.
constexpr size_t kMaxValues = 100;

void keep_last(std::vector<double>& values, double v) {
  values.push_back(v);
  if (values.size() > kMaxValues) values.erase(values.begin());
}

}  // namespace

void RecentSizes::add(const Detection& d, const Pose2& sensor_pose, double min_length_m) {
  if (options_.recent_size_end_m <= 0.0) return;
  for (const auto& h : d.hypotheses) {
    constexpr double kAboveClamp_m = 0.01;
    const bool length = h.length_to_end && h.box.length_m > min_length_m + kAboveClamp_m;
    if (!h.accepted || !(length || h.width_to_end)) continue;
    const OrientedBox world{sensor_pose * h.box.pose, h.box.length_m, h.box.width_m};
    // The same box measured again (a vehicle in view is measured scan after scan) adds its
    // values to the one remembered: memory and lookups grow with the vehicles, not the scans.
    auto same = std::find_if(boxes_.begin(), boxes_.end(), [&](const Remembered& r) {
      return std::abs(axis_diff(r.box.pose.theta, world.pose.theta)) <= kAxisTolerance_rad &&
             (r.box.pose.translation() - world.pose.translation()).norm() <=
                 options_.recent_size_end_m;
    });
    if (same == boxes_.end()) same = boxes_.insert(boxes_.end(), Remembered{});
    same->box = world;
    if (length) keep_last(same->lengths, world.length_m);
    if (h.width_to_end) keep_last(same->widths, world.width_m);
  }
  const double r2 = options_.context_radius_m * options_.context_radius_m;
  std::erase_if(boxes_, [&](const Remembered& r) {
    return (r.box.pose.translation() - sensor_pose.translation()).squaredNorm() > r2;
  });
  while (boxes_.size() > kMaxBoxes) boxes_.pop_front();
}

RecentSizes::Sizes RecentSizes::sizes_of(const OrientedBox& box, const Pose2& sensor_pose) const {
  if (options_.recent_size_end_m <= 0.0 || boxes_.empty()) return {};
  const Facing f = facing(box);
  if (f.end == 0 || f.side == 0) return {};
  // Everything in the frame of `box`: its seen end at x = end_x, its seen side at y = side_y.
  const Pose2 world = sensor_pose * box.pose;
  const PoseFrame frame(world);
  const double end_x = 0.5 * box.length_m * f.end, side_y = 0.5 * box.width_m * f.side;
  std::vector<double> lengths, widths;
  for (const auto& [b, its_lengths, its_widths] : boxes_) {
    const double turn = axis_diff(b.pose.theta, world.theta);
    if (std::abs(turn) > kAxisTolerance_rad) continue;
    const Eigen::Vector2d c = frame.inverse_transform(b.pose.translation());
    // Its axis may point the other way: its ends and sides lie at +-half around its centre
    // either way (the small turn neglected over a few metres).
    const double its_end = c.x() + 0.5 * b.length_m * f.end;
    const double its_side = c.y() + 0.5 * b.width_m * f.side;
    if (std::abs(its_end - end_x) <= options_.recent_size_end_m &&
        std::abs(its_side - side_y) <= options_.recent_size_side_m) {
      lengths.insert(lengths.end(), its_lengths.begin(), its_lengths.end());
      widths.insert(widths.end(), its_widths.begin(), its_widths.end());
    }
  }
  const auto median = [](std::vector<double>& v) -> std::optional<double> {
    if (v.empty()) return std::nullopt;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
  };
  return {median(lengths), median(widths)};
}

}  // namespace parkmap
