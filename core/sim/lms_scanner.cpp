#include "core/sim/lms_scanner.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

[[noreturn]] void bad(const std::string& field, const std::string& msg) {
  throw InputError("simulator option " + field + ": " + msg);
}

Pose2 interpolate(const Pose2& a, const Pose2& b, double f) {
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * angle_diff(b.theta, a.theta)};
}

}  // namespace

LmsScanner::LmsScanner(const SimOptions& o) : options_(o) {
  const double res = o.resolution_deg;
  if (std::abs(res - 1.0) < 1e-9) {
    revolutions_ = 1;
  } else if (std::abs(res - 0.5) < 1e-9) {
    revolutions_ = 2;
  } else if (std::abs(res - 0.25) < 1e-9) {
    revolutions_ = 4;
  } else {
    bad("resolution_deg",
        "expected 0.25, 0.5 or 1 (the LMS 2xx steps), got " + std::to_string(res));
  }
  if (!(o.fov_deg > 0.0) || o.fov_deg > 180.0 + 1e-9) {
    bad("fov_deg", "expected a field of view in (0, 180] degrees");
  }
  if (revolutions_ == 4 && o.fov_deg > 100.0 + 1e-9) {
    bad("fov_deg", "0.25 deg resolution is only available with a field of view of 100 deg");
  }
  const double steps = o.fov_deg / res;
  if (std::abs(steps - std::round(steps)) > 1e-6) {
    bad("fov_deg", "expected a multiple of the resolution");
  }
  if (!(o.mirror_rate_hz > 0.0)) bad("mirror_rate_hz", "expected > 0");
  if (!(o.max_range_m > 0.0)) bad("max_range_m", "expected > 0");
  beams_ = static_cast<int>(std::round(steps)) + 1;
  increment_ = deg2rad(res);
  angle_min_ = -0.5 * deg2rad(o.fov_deg);
  // Beam i is measured in revolution i mod R, when the mirror passes its bearing; the field
  // of view is the front half of the mirror's 360 deg turn.
  offsets_.resize(static_cast<size_t>(beams_));
  double sum = 0.0;
  for (int i = 0; i < beams_; ++i) {
    const double phase = (i * increment_) / (2.0 * kPi);
    offsets_[static_cast<size_t>(i)] = ((i % revolutions_) + phase) / o.mirror_rate_hz;
    sum += offsets_[static_cast<size_t>(i)];
  }
  mean_offset_ = sum / beams_;
}

LaserScan LmsScanner::scan(const RayCaster& world, const Pose2& sensor_at_start,
                           const Pose2& sensor_at_end, double t_s,
                           const std::vector<uint8_t>* kerb_visible, SimRandom& rng) const {
  const SimOptions& o = options_;
  const double period = scan_period_s();
  std::vector<RayHit> hits(static_cast<size_t>(beams_));
  std::vector<Pose2> poses(static_cast<size_t>(beams_));
  for (int i = 0; i < beams_; ++i) {
    const double f = o.motion_during_scan ? offsets_[static_cast<size_t>(i)] / period : 0.5;
    const Pose2 p = interpolate(sensor_at_start, sensor_at_end, f);
    const double a = p.theta + angle_min_ + i * increment_;
    poses[static_cast<size_t>(i)] = p;
    hits[static_cast<size_t>(i)] =
        world.cast(p.translation(), {std::cos(a), std::sin(a)}, o.max_range_m, kerb_visible);
  }

  LaserScan scan;
  scan.t_s = t_s;
  scan.angle_min_rad = angle_min_;
  scan.angle_increment_rad = increment_;
  scan.max_range_m = o.max_range_m;
  scan.sensor_in_robot = sensor_in_robot();
  scan.ranges_m.resize(static_cast<size_t>(beams_));
  scan.valid.resize(static_cast<size_t>(beams_));
  const double half_beam = 0.5 * deg2rad(o.beam_width_deg);
  for (int i = 0; i < beams_; ++i) {
    const RayHit& h = hits[static_cast<size_t>(i)];
    double r = h.range_m;
    bool ok = h.hit();
    const Pose2& p = poses[static_cast<size_t>(i)];
    const double a = p.theta + angle_min_ + i * increment_;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    if (ok && o.mixed_pixel_prob > 0.0 && half_beam > 0.0) {
      // Only beams next to a depth jump can straddle an edge; for those the footprint's two
      // borders are cast, and a foreground/background split gives a range in between.
      auto edge = [&](const RayHit& u, const RayHit& v) {
        // A depth edge is two different objects at clearly different ranges; one oblique
        // surface changes range quickly too but is continuous.
        return u.hit() && v.hit() && (u.kind != v.kind || u.index != v.index) &&
               std::abs(u.range_m - v.range_m) > o.mixed_pixel_min_gap_m;
      };
      auto jump = [&](int j) {
        return j >= 0 && j < beams_ && edge(h, hits[static_cast<size_t>(j)]);
      };
      if (jump(i - 1) || jump(i + 1)) {
        const RayHit lo =
            world.cast(p.translation(), {std::cos(a - half_beam), std::sin(a - half_beam)},
                       o.max_range_m, kerb_visible);
        const RayHit hi =
            world.cast(p.translation(), {std::cos(a + half_beam), std::sin(a + half_beam)},
                       o.max_range_m, kerb_visible);
        if (edge(lo, hi) && rng.bernoulli(o.mixed_pixel_prob)) {
          const double near = std::min(lo.range_m, hi.range_m),
                       far = std::max(lo.range_m, hi.range_m);
          r = near + rng.uniform(0.1, 0.9) * (far - near);
        }
      }
    }
    if (ok && h.kind == SurfaceKind::kCar && world.is_dark_car(h.index)) {
      // Dark glossy paint: little diffuse light comes back, less the more oblique the beam.
      const double cos_inc = std::abs(h.normal.dot(dir));
      const double p_drop = o.dark_dropout_normal +
                            (o.dark_dropout_grazing - o.dark_dropout_normal) * (1.0 - cos_inc);
      if (rng.bernoulli(p_drop)) ok = false;
    }
    if (ok && rng.bernoulli(o.random_dropout)) ok = false;
    if (ok) {
      r = rng.normal(r, o.range_noise_sigma_m);
      if (o.range_resolution_m > 0.0)
        r = std::round(r / o.range_resolution_m) * o.range_resolution_m;
      ok = r > 0.0 && r < o.max_range_m;
    }
    scan.ranges_m[static_cast<size_t>(i)] =
        ok ? static_cast<float>(r) : static_cast<float>(o.max_range_m);
    scan.valid[static_cast<size_t>(i)] = ok ? 1 : 0;
  }
  return scan;
}

}  // namespace parkmap
