#include "widgets/scene/slam_layers.h"

#include <algorithm>
#include <cstdio>

#include "widgets/palette.h"

namespace parkmap {

void add_particles(PolyBuilder& out, const std::vector<ParticleView>& particles, double arrow_m,
                   double z) {
  double wmax = 0.0;
  for (const auto& p : particles) wmax = std::max(wmax, p.weight);
  QColor c = palette::particles();
  for (const auto& p : particles) {
    const double u = wmax > 0.0 ? p.weight / wmax : 1.0;
    c.setAlphaF(static_cast<float>(0.1 + 0.9 * u));
    out.add_arrow(p.pose, arrow_m, c, z);
  }
}

namespace {
template <class F>
void each_pose(const SharedPath& path, F&& f) {
  path.for_each(f);
}
template <class F>
void each_pose(const Trajectory& path, F&& f) {
  for (const TimedPose& p : path) f(p);
}

template <class Path>
void add_thinned_path(PolyBuilder& out, const Path& path, const QColor& color, double z,
                      size_t max_points) {
  if (path.size() < 2) return;
  const size_t stride = std::max<size_t>(1, (path.size() + max_points - 1) / max_points);
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(path.size() / stride + 2);
  size_t i = 0;
  each_pose(path, [&](const TimedPose& p) {
    if (i++ % stride == 0) pts.push_back(p.pose.translation());
  });
  pts.push_back(path.back().pose.translation());  // always end at the newest pose
  out.add_polyline(pts, color, false, z);
}
}  // namespace

void add_path(PolyBuilder& out, const SharedPath& path, const QColor& color, double z,
              size_t max_points) {
  add_thinned_path(out, path, color, z, max_points);
}

void add_path(PolyBuilder& out, const Trajectory& path, const QColor& color, double z,
              size_t max_points) {
  add_thinned_path(out, path, color, z, max_points);
}

void add_landmarks(PolyBuilder& out, const LandmarkMap& landmarks, double length_m, double width_m,
                   double z) {
  const QColor c = palette::landmarks();
  landmarks.for_each([&](const LandmarkKey&, const Landmark& l) {
    const Eigen::Vector2d m = l.mean.head<2>();
    out.add_ellipse(m, l.cov.topLeftCorner<2, 2>(), 2.0, c, z, 24);
    out.add_line(m + Eigen::Vector2d(-0.15, 0.0), m + Eigen::Vector2d(0.15, 0.0), c, z);
    out.add_line(m + Eigen::Vector2d(0.0, -0.15), m + Eigen::Vector2d(0.0, 0.15), c, z);
    if (l.dim == 3)
      out.add_box(OrientedBox{Pose2(m.x(), m.y(), l.mean.z()), length_m, width_m}, c, z);
  });
}

void add_map(PolyBuilder& out, const VehicleMap& map, double z, std::vector<SceneLabel>* labels) {
  for (const MapVehicle& v : map.vehicles) {
    const bool van = v.size_class == SizeClass::kVan;
    const QColor c = van ? palette::map_van() : palette::map_vehicle();
    const OrientedBox b = v.box();
    out.add_box(b, c, z);
    if (van && b.length_m > 2.0 * kVanInset_m && b.width_m > 2.0 * kVanInset_m) {
      out.add_box(
          OrientedBox{b.pose, b.length_m - 2.0 * kVanInset_m, b.width_m - 2.0 * kVanInset_m}, c, z);
    }
    out.add_line(b.pose.transform({0.5 * b.length_m - 0.6, 0.0}),
                 b.pose.transform({0.5 * b.length_m, 0.0}), c, z);
    if (labels) labels->push_back({b.pose.translation(), map_vehicle_label(v), c});
  }
}

std::string map_vehicle_label(const MapVehicle& v) {
  if (v.size_class == SizeClass::kUnknown) return std::to_string(v.id);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d\n%s %.1f m", v.id, to_string(v.size_class), v.length_m);
  return buf;
}

std::optional<int> map_vehicle_at(const VehicleMap& map, const Eigen::Vector2d& p) {
  for (size_t i = 0; i < map.vehicles.size(); ++i) {
    if (map.vehicles[i].box().contains(p)) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::string describe_map_vehicle(const MapVehicle& v) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "vehicle %d (%s, %.2f x %.2f m): support %.2f, %d observations, seen %.1f-%.1f s",
                v.id, to_string(v.size_class), v.length_m, v.width_m, v.support, v.observations,
                v.first_seen_s, v.last_seen_s);
  return buf;
}

}  // namespace parkmap
