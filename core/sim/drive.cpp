#include "core/sim/drive.h"

#include <algorithm>
#include <cmath>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

struct Corner {
  double tangent_m = 0.0;  // distance from the waypoint to where the arc starts and ends
  double curvature = 0.0;  // signed 1/m, 0 when straight
  double turn_rad = 0.0;   // signed heading change
};

struct Knot {
  double s = 0.0, v = 0.0;
};

}  // namespace

void Drive::add_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double len = (b - a).norm();
  if (len < 1e-9) return;
  pieces_.push_back({a, std::atan2(b.y() - a.y(), b.x() - a.x()), len, 0.0, length_m_});
  length_m_ += len;
}

void Drive::add_arc(const Eigen::Vector2d& a, double heading, double length, double curvature) {
  if (length < 1e-9) return;
  pieces_.push_back({a, heading, length, curvature, length_m_});
  length_m_ += length;
}

Drive::Drive(const DrivePath& path) : loop_(path.loop) {
  const auto& w = path.waypoints;
  const size_t n = w.size();
  auto fail = [](const std::string& msg) { throw InputError("path." + msg); };
  if (n < 2) fail("waypoints: expected at least 2 waypoints");
  for (size_t i = 0; i + 1 < n + (loop_ ? 1 : 0); ++i) {
    if ((w[(i + 1) % n].position - w[i].position).norm() < 0.1) {
      fail("waypoints[" + std::to_string((i + 1) % n) + "]: closer than 0.1 m to the previous");
    }
  }
  if (loop_ && n < 3) fail("waypoints: a loop needs at least 3 waypoints");
  auto dir = [&](size_t from, size_t to) -> Eigen::Vector2d {
    return (w[to % n].position - w[from % n].position).normalized();
  };
  auto seg_len = [&](size_t from, size_t to) {
    return (w[to % n].position - w[from % n].position).norm();
  };
  // Fillet arcs at the corners (every waypoint of a loop, the inner ones of an open path).
  std::vector<Corner> corners(n);
  for (size_t i = 0; i < n; ++i) {
    if (!loop_ && (i == 0 || i + 1 == n)) continue;
    const size_t prev = (i + n - 1) % n, next = (i + 1) % n;
    const Eigen::Vector2d din = dir(prev, i), dout = dir(i, next);
    const double turn = std::atan2(din.x() * dout.y() - din.y() * dout.x(), din.dot(dout));
    if (std::abs(turn) > deg2rad(170.0)) {
      fail("waypoints[" + std::to_string(i) + "]: turn sharper than 170 degrees");
    }
    if (std::abs(turn) < 1e-6) continue;
    const double half_tan = std::tan(0.5 * std::abs(turn));
    const double tangent =
        std::min(path.turn_radius_m * half_tan, 0.5 * std::min(seg_len(prev, i), seg_len(i, next)));
    corners[i] = {tangent, (turn > 0 ? 1.0 : -1.0) * half_tan / tangent, turn};
  }
  // Pieces, and the arc length at which each waypoint's speed applies.
  std::vector<Knot> knots;
  auto add_corner = [&](size_t i) {
    const Corner& c = corners[i];
    const Eigen::Vector2d in = dir((i + n - 1) % n, i);
    const Eigen::Vector2d p = w[i].position - c.tangent_m * in;
    const double arc_len = c.curvature != 0.0 ? c.turn_rad / c.curvature : 0.0;
    knots.push_back({length_m_ + 0.5 * arc_len, w[i].speed_mps});
    add_arc(p, std::atan2(in.y(), in.x()), arc_len, c.curvature);
  };
  auto exit_point = [&](size_t i) -> Eigen::Vector2d {
    return w[i % n].position + corners[i % n].tangent_m * dir(i, i + 1);
  };
  auto entry_point = [&](size_t i) -> Eigen::Vector2d {
    return w[i % n].position - corners[i % n].tangent_m * dir(i + n - 1, i);
  };
  if (loop_) {
    // Starts where the arc around the first waypoint ends; ends by driving that arc.
    for (size_t i = 1; i <= n; ++i) {
      add_line(exit_point(i - 1), entry_point(i));
      add_corner(i % n);
    }
  } else {
    knots.push_back({0.0, w[0].speed_mps});
    Eigen::Vector2d at = w[0].position;
    for (size_t i = 1; i + 1 < n; ++i) {
      add_line(at, entry_point(i));
      add_corner(i);
      at = exit_point(i);
    }
    add_line(at, w[n - 1].position);
    knots.push_back({length_m_, w[n - 1].speed_mps});
  }
  if (loop_) {  // the first waypoint's knot also governs the start of the lap
    const Knot last = knots.back();
    knots.insert(knots.begin(), {last.s - length_m_, last.v});
    knots.push_back({knots[1].s + length_m_, knots[1].v});
  }

  // Speed table: waypoint speeds interpolated linearly in s, capped in arcs by
  // v <= sqrt(a_lat / |curvature|), then forward/backward passes so that |dv/dt| <= a_long.
  const int cells = std::max(1, static_cast<int>(std::ceil(length_m_ / grid_m_)));
  grid_m_ = length_m_ / cells;
  v_.assign(static_cast<size_t>(cells) + 1, 0.0);
  size_t k = 0, piece = 0;
  for (int i = 0; i <= cells; ++i) {
    const double s = i * grid_m_;
    while (k + 2 < knots.size() && knots[k + 1].s < s) ++k;
    const double span = knots[k + 1].s - knots[k].s;
    const double f = span > 0.0 ? std::clamp((s - knots[k].s) / span, 0.0, 1.0) : 0.0;
    double v = knots[k].v + f * (knots[k + 1].v - knots[k].v);
    while (piece + 1 < pieces_.size() && pieces_[piece + 1].s0 <= s) ++piece;
    const double kappa = std::abs(pieces_[piece].curvature);
    if (kappa > 0.0) v = std::min(v, std::sqrt(path.max_lateral_accel_mps2 / kappa));
    v_[static_cast<size_t>(i)] = v;
  }
  const double a2ds = 2.0 * kMaxLongitudinalAccel_mps2 * grid_m_;
  const int passes = loop_ ? 2 : 1;  // a loop's limits propagate across the start
  for (int p = 0; p < passes; ++p) {
    for (int i = 1; i <= cells; ++i) {
      v_[i] = std::min(v_[i], std::sqrt(v_[i - 1] * v_[i - 1] + a2ds));
    }
    if (loop_) v_[0] = v_[static_cast<size_t>(cells)];
    for (int i = cells - 1; i >= 0; --i) {
      v_[i] = std::min(v_[i], std::sqrt(v_[i + 1] * v_[i + 1] + a2ds));
    }
    if (loop_) v_[static_cast<size_t>(cells)] = v_[0];
  }
  t_.assign(v_.size(), 0.0);
  for (size_t i = 1; i < v_.size(); ++i) t_[i] = t_[i - 1] + 2.0 * grid_m_ / (v_[i - 1] + v_[i]);
  lap_s_ = t_.back();
}

double Drive::wrap(double s_m) const {
  if (loop_) {
    const double r = std::fmod(s_m, length_m_);
    return r < 0.0 ? r + length_m_ : r;
  }
  return std::clamp(s_m, 0.0, length_m_);
}

Pose2 Drive::pose_at_distance(double s_m) const {
  const double s = wrap(s_m);
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double v, const Piece& p) { return v < p.s0; });
  const Piece& p = it == pieces_.begin() ? pieces_.front() : *(it - 1);
  const double d = std::clamp(s - p.s0, 0.0, p.length);
  if (p.curvature == 0.0) {
    return {p.start.x() + d * std::cos(p.heading), p.start.y() + d * std::sin(p.heading),
            p.heading};
  }
  // Exact arc: chord of angle k d from the start along the mean heading.
  const double dtheta = p.curvature * d;
  const double chord = std::abs(dtheta) > 1e-12 ? 2.0 * std::sin(0.5 * dtheta) / p.curvature : d;
  const double mid = p.heading + 0.5 * dtheta;
  return {p.start.x() + chord * std::cos(mid), p.start.y() + chord * std::sin(mid),
          p.heading + dtheta};
}

double Drive::distance_at_time(double t_s) const {
  double laps = 0.0, t = std::max(0.0, t_s);
  if (loop_) {
    laps = std::floor(t / lap_s_);
    t -= laps * lap_s_;
  } else if (t >= lap_s_) {
    return length_m_;
  }
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const size_t i = std::min(static_cast<size_t>(std::max<std::ptrdiff_t>(it - t_.begin(), 1)) - 1,
                            t_.size() - 2);
  // Constant acceleration within a cell: solve s from t exactly.
  const double v0 = v_[i], v1 = v_[i + 1], dt = t - t_[i];
  const double a = (v1 * v1 - v0 * v0) / (2.0 * grid_m_);
  double ds = std::abs(a) > 1e-12 ? v0 * dt + 0.5 * a * dt * dt : v0 * dt;
  ds = std::clamp(ds, 0.0, grid_m_);
  return laps * length_m_ + i * grid_m_ + ds;
}

double Drive::speed_at_distance(double s_m) const {
  const double s = wrap(s_m) / grid_m_;
  const size_t i = std::min(static_cast<size_t>(s), v_.size() - 2);
  const double f = s - static_cast<double>(i);
  return v_[i] + f * (v_[i + 1] - v_[i]);
}

}  // namespace parkmap
