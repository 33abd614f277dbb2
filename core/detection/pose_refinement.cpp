#include "core/detection/pose_refinement.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace parkmap {
namespace {

// How the end of segment `s` at beam `end_beam` (first or last) looks in the scan.
struct SegmentEnd {
  // Where the surface ends rather than where something nearer hides it, where dark paint stops
  // returning, or where the clustering broke a side seen at grazing incidence: the first valid
  // beam outward, within kLookBeams, returns from at least `jump` farther and off the segment's
  // line (by more than `line_tolerance`).
  bool terminated = false;
  // Where the next beam outward (valid or not) crosses the segment's line, sensor frame: a true
  // end lies between the end point and there (the gap is wide at grazing incidence).
  // has_crossing is false when that ray is parallel to the line or meets it behind the sensor.
  bool has_crossing = false;
  Eigen::Vector2d crossing = Eigen::Vector2d::Zero();
};

SegmentEnd segment_end(const Segment& s, int end_beam, const LaserScan& scan, double jump,
                       double line_tolerance) {
  constexpr int kLookBeams = 2;
  SegmentEnd out;
  const int step = end_beam == s.first_beam ? -1 : 1;
  const Eigen::Vector2d dir = s.vector().normalized();
  const int next = end_beam + step;
  if (next >= 0 && next < scan.size()) {
    const Eigen::Vector2d u(std::cos(scan.angle(next)), std::sin(scan.angle(next)));
    const Eigen::Vector2d n(-dir.y(), dir.x());
    const double un = u.dot(n);
    const double lambda = std::abs(un) > 1e-9 ? s.a.dot(n) / un : -1.0;
    if (lambda > 0.0) {
      out.has_crossing = true;
      out.crossing = lambda * u;
    }
  }
  for (int k = 1; k <= kLookBeams; ++k) {
    const int i = end_beam + k * step;
    if (i < 0 || i >= scan.size()) return out;  // the field of view ends: unknown
    if (!scan.is_valid(i)) continue;
    const Eigen::Vector2d d = scan.point(i) - s.a;
    const double off_line = std::abs(dir.x() * d.y() - dir.y() * d.x());
    out.terminated =
        off_line > line_tolerance && scan.ranges_m[static_cast<size_t>(i)] >=
                                         scan.ranges_m[static_cast<size_t>(end_beam)] + jump;
    return out;
  }
  return out;  // only dropouts beyond: unknown
}

// The unseen gap beyond a true end is counted up to this (a ray nearly parallel to the side's
// line crosses it far away, where the end cannot be).
constexpr double kMaxEndGap_m = 1.0;

struct SideFit {
  double weight = 0.0;  // total length of the pieces of this side kind
  double offset = 0.0;  // their mean coordinate normal to their direction (box frame)
};

}  // namespace

OrientedBox refine_vehicle_pose(const VehicleHypothesis& h, const std::vector<Segment>& segments,
                                const LaserScan& scan, const VehicleModelOptions& vehicle,
                                const GatingOptions& options, std::pair<bool, bool>* to_end) {
  const Pose2& pose = h.box.pose;
  // 1. Axis: pieces within axis_tolerance_deg of the long axis or its normal vote with their
  //    length (pieces cut across a rounded corner are not evidence of the axis).
  const double axis_tolerance = options.axis_tolerance_deg * kPi / 180.0;
  double turn = 0.0, total = 0.0;
  for (const auto& p : h.filtered_pieces) {
    const double d = axis_diff(p.angle(), pose.theta);
    const double to_axis =
        std::abs(d) < 0.25 * kPi ? d : axis_diff(p.angle(), pose.theta + 0.5 * kPi);
    if (std::abs(to_axis) > axis_tolerance) continue;
    turn += p.length() * to_axis;
    total += p.length();
  }
  const double theta = total > 0.0 ? normalize_axis(pose.theta + turn / total) : pose.theta;
  const Pose2 frame(pose.x, pose.y, theta);
  // 2. In that frame, the seen long side (y = const) and short side (x = const).
  SideFit along_x, along_y;  // pieces parallel to the axis (long side) / normal to it (short side)
  for (const auto& p : h.filtered_pieces) {
    const Eigen::Vector2d a = frame.inverse_transform(p.a), b = frame.inverse_transform(p.b);
    const bool long_side = std::abs(b.y() - a.y()) < std::abs(b.x() - a.x());
    SideFit& f = long_side ? along_x : along_y;
    const double w = p.length();
    f.offset += w * (long_side ? 0.5 * (a.y() + b.y()) : 0.5 * (a.x() + b.x()));
    f.weight += w;
  }
  if (along_x.weight > 0.0) along_x.offset /= along_x.weight;
  if (along_y.weight > 0.0) along_y.offset /= along_y.weight;
  // 3. Each dimension from the side that bounds it: the short side bounds x, the long side y.
  //    `seen_at` is the side's coordinate, the vehicle extends from it towards the centre;
  //    the extent is measured on the pieces of the other side kind, and believed when the far
  //    end of its segment is a true end.
  auto dimension = [&](bool x_axis, const SideFit& bounding, double model, double max_measured,
                       double centre, double unseen_upper) {
    if (bounding.weight <= 0.0) return std::tuple{centre, model, false};
    const double seen_at = bounding.offset;
    const double dir = seen_at > 0.0 ? -1.0 : 1.0;  // from the seen side into the vehicle
    double extent = 0.0;
    bool terminated = false;
    double gap = 0.0;  // from the farthest end to where the next beam crosses its line, >= 0
    for (int idx : h.filtered_segments) {
      const Segment& s = segments[static_cast<size_t>(idx)];
      const Eigen::Vector2d a = frame.inverse_transform(s.a), b = frame.inverse_transform(s.b);
      const bool runs_along_x = std::abs(b.y() - a.y()) < std::abs(b.x() - a.x());
      if (runs_along_x != x_axis) continue;  // only the sides that run along this dimension
      for (const auto& [q, beam] : {std::pair{a, s.first_beam}, std::pair{b, s.last_beam}}) {
        const double e = dir * ((x_axis ? q.x() : q.y()) - seen_at);
        if (e > extent) {
          extent = e;
          const SegmentEnd end =
              segment_end(s, beam, scan, options.end_jump_m, options.end_line_tolerance_m);
          terminated = end.terminated;
          gap = 0.0;
          if (end.has_crossing) {
            const Eigen::Vector2d c = frame.inverse_transform(end.crossing);
            gap = std::clamp(dir * ((x_axis ? c.x() : c.y()) - seen_at) - e, 0.0, kMaxEndGap_m);
          }
        }
      }
    }
    // A segment fit stops where the body's corner starts to round off, and a true end lies in
    // the unseen gap before the next beam (end_gap_fraction of it: its mean for a uniform end;
    // lengths only, see gating_options.h).
    double size = terminated ? extent + (x_axis ? options.end_gap_fraction * gap : 0.0) +
                                   options.corner_allowance_m
                             : std::max(model, extent);
    // A measured size is bounded by the fleet's (max_measured), an unmeasured lower bound by the
    // outer gating box: only a side whose far end is seen may make the box longer than that.
    const double outer = options.outer_ratio * model;
    const double upper = terminated ? std::max(outer, max_measured) : unseen_upper;
    size = std::clamp(size, options.inner_ratio * model, upper);
    return std::tuple{seen_at + dir * 0.5 * size, size, terminated};
  };
  const auto [cy, width, width_to_end] =
      dimension(false, along_x, vehicle.width_m, options.max_measured_width_m, 0.0,
                options.outer_ratio * vehicle.width_m);
  // 4. A van-wide vehicle whose far end is hidden is as long as a van, not as the model: its
  //    centre lies half a van's length behind the seen short side (gating_options.h).
  const bool van_wide = width_to_end && options.van_width(width);
  const double outer_length = options.outer_ratio * vehicle.length_m;
  auto [cx, length, length_to_end] =
      dimension(true, along_y, vehicle.length_m, options.max_measured_length_m, 0.0, outer_length);
  if (van_wide && !length_to_end && options.van_length_m > vehicle.length_m) {
    // A lower bound still: at most what a measured length may be.
    std::tie(cx, length, length_to_end) =
        dimension(true, along_y, options.van_length_m, options.max_measured_length_m, 0.0,
                  std::max(outer_length, options.max_measured_length_m));
  }
  if (to_end) *to_end = {length_to_end, width_to_end};
  return OrientedBox{Pose2(frame.transform({cx, cy}).x(), frame.transform({cx, cy}).y(), theta),
                     length, width};
}

}  // namespace parkmap
