#include "core/pipeline/vehicle_slam_observation.h"

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {

VisibleSides visible_sides(const VehicleHypothesis& h, const VehicleModelOptions& vehicle) {
  constexpr double kTolerance = 0.35;  // 20 deg
  VisibleSides v;
  const Pose2 frame(h.box.pose.x, h.box.pose.y, normalize_axis(h.box.pose.theta));
  double x_sum = 0.0, y_sum = 0.0;  // length-weighted box-frame offsets of the seen sides
  for (const Segment& p : h.filtered_pieces) {
    const double d = std::abs(axis_diff(p.angle(), h.box.pose.theta));
    const Eigen::Vector2d m = frame.inverse_transform(p.midpoint());
    if (d < kTolerance) {
      v.long_side_m += p.length();
      y_sum += p.length() * m.y();
    } else if (d > 0.5 * kPi - kTolerance) {
      v.short_side_m += p.length();
      x_sum += p.length() * m.x();
    }
  }
  v.anchor_x = x_sum > 0.0 ? 1 : (x_sum < 0.0 ? -1 : 0);
  v.anchor_y = y_sum > 0.0 ? 1 : (y_sum < 0.0 ? -1 : 0);
  v.length_measured = std::abs(h.box.length_m - vehicle.length_m) > 1e-6;
  v.width_measured = std::abs(h.box.width_m - vehicle.width_m) > 1e-6;
  return v;
}

ObservationView observation_view(const VisibleSides& seen) {
  constexpr double kMinLongSide = 1.5, kMinShortSide = 0.5;
  ObservationView v;
  v.long_side = seen.long_side_m >= kMinLongSide;
  v.short_side = seen.short_side_m >= kMinShortSide;
  v.along = !v.short_side          ? AlongFix::kNoShortSide
            : seen.length_measured ? AlongFix::kLengthMeasured
                                   : AlongFix::kModelLength;
  return v;
}

LandmarkObservation vehicle_slam_observation(const VehicleHypothesis& h, int source, double scale,
                                             const SlamOptions& o,
                                             const VehicleModelOptions& vehicle) {
  const VisibleSides seen = visible_sides(h, vehicle);
  const ObservationView view = observation_view(seen);
  LandmarkObservation ob;
  ob.z = {h.box.pose.x, h.box.pose.y, normalize_axis(h.box.pose.theta)};
  // The centre of a partly seen box is less certain the farther it is (beam spacing).
  const double sxy =
      scale * (o.obs_sigma_xy_m + o.obs_sigma_xy_per_m * h.box.pose.translation().norm());
  const double along = view.along == AlongFix::kNoShortSide      ? o.obs_sigma_along_unseen_m
                       : view.along == AlongFix::kLengthMeasured ? o.obs_sigma_along_measured_m
                                                                 : o.obs_sigma_along_m;
  const Eigen::Matrix2d r = h.box.pose.rotation();
  // The axis is measured well along a seen long side, poorly from an end alone (measured on
  // simulated car parks: 0.5 deg against 1.3-2 deg rms).
  const double st = view.long_side ? o.obs_sigma_theta_rad : o.obs_sigma_theta_end_only_rad;
  auto noise = [&](double along_m) {
    const double sa = scale * along_m;
    Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
    n.topLeftCorner<2, 2>() =
        sxy * sxy * Eigen::Matrix2d::Identity() + sa * sa * r.col(0) * r.col(0).transpose();
    n(2, 2) = std::pow(scale * st, 2);
    return n;
  };
  ob.noise = noise(along);
  // The sizes this view measured: the landmark averages them for the map (vehicle_size.h);
  // with use_landmark_size the filter also re-centres views with them.
  ob.anchor_x = view.short_side ? seen.anchor_x : 0;
  ob.anchor_y = view.long_side ? seen.anchor_y : 0;
  ob.length_m = h.box.length_m;
  ob.width_m = h.box.width_m;
  // Only a size measured up to a true far end: a longer-than-model lower bound (the far end not
  // seen) would pull the landmark's mean short (herringbone vans measured 5.2 m for 5.7-6.1 m).
  // The noise above still takes any refined size as measured.
  ob.length_measured = seen.length_measured && h.length_to_end;
  ob.width_measured = seen.width_measured && h.width_to_end;
  ob.recentre = o.use_landmark_size;
  if (o.use_landmark_size && view.along == AlongFix::kModelLength)
    ob.noise_sized = noise(o.obs_sigma_along_measured_m);
  ob.support = h.support;
  ob.source = source;
  return ob;
}

}  // namespace parkmap
