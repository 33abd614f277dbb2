#pragma once
// Scene-layer builders for the SLAM side of a Frame (paper sections 2 and 4): particles (pose
// arrows, opacity by weight), trajectories, the best particle's landmarks with their 2-sigma
// ellipses, and the merged map (vehicle rectangles with ids). World frame.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/mapping/vehicle_map.h"
#include "core/pipeline/frame.h"
#include "widgets/scene/poly_builder.h"

namespace parkmap {

// A text label at a world position (map vehicle ids).
struct SceneLabel {
  Eigen::Vector2d at{0.0, 0.0};
  std::string text;
  QColor color;  // invalid (the default): the layer's colour
};

// Arrows of `arrow_m` at each particle; alpha from ~10 % (lightest) to 100 % (heaviest).
void add_particles(PolyBuilder& out, const std::vector<ParticleView>& particles, double arrow_m,
                   double z);
// The path as one polyline, thinned to at most `max_points` vertices (long logs).
void add_path(PolyBuilder& out, const SharedPath& path, const QColor& color, double z,
              size_t max_points = 4000);
void add_path(PolyBuilder& out, const Trajectory& path, const QColor& color, double z,
              size_t max_points = 4000);
// Each landmark: its 2-sigma position ellipse, a centre cross and, for vehicles (dim 3), the
// vehicle outline of `length_m` x `width_m` at its mean pose.
void add_landmarks(PolyBuilder& out, const LandmarkMap& landmarks, double length_m, double width_m,
                   double z);
// Each map vehicle's rectangle of its own length_m x width_m with a tick along its long axis;
// its label (map_vehicle_label) is appended to `labels` (at the vehicle centre). Cars and
// vehicles of unknown class in palette::map_vehicle(); vans in palette::map_van() with a second
// outline kVanInset_m inside the first (so they differ without colour too).
inline constexpr double kVanInset_m = 0.2;
void add_map(PolyBuilder& out, const VehicleMap& map, double z, std::vector<SceneLabel>* labels);
// "12\nvan 5.9 m" (the id over the class and length: narrow enough for a row of parked cars)
// for a car or a van; "12" for a vehicle of unknown class (its length is the model's).
std::string map_vehicle_label(const MapVehicle& v);

// The map vehicle whose rectangle contains `p`, or nullopt.
std::optional<int> map_vehicle_at(const VehicleMap& map, const Eigen::Vector2d& p);
// "vehicle 7 (van, 5.90 x 2.10 m): support 0.83, 14 observations, seen 12.0-40.2 s"
std::string describe_map_vehicle(const MapVehicle& v);

}  // namespace parkmap
