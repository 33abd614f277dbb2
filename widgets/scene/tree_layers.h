#pragma once
// Scene-layer builders for point landmarks (issue 10: tree trunks, Victoria Park) and for GPS
// fixes. World frame, metres.
#include <Eigen/Core>
#include <vector>

#include "core/detection/landmark_extractor.h"
#include "core/geometry/pose2.h"
#include "core/mapping/vehicle_map.h"
#include "widgets/scene/poly_builder.h"

namespace parkmap {

// Trunks narrower than this are drawn with this diameter, so that a 10 cm sapling stays visible
// at the zoom of a whole park.
inline constexpr double kMinDrawnTrunkDiameterM = 0.4;

// The trunks extracted from the current scan (`extraction.trees`, sensor frame): each one's
// fitted circle and the 2-sigma ellipse of its observation noise, placed in the world with
// `sensor_world`.
void add_trunks(PolyBuilder& out, const LandmarkExtraction& extraction, const Pose2& sensor_world,
                double z);

// The map's trees: each one's circle (largest diameter seen) and the 2-sigma ellipse of its
// position covariance, in the map colour.
void add_map_trees(PolyBuilder& out, const VehicleMap& map, double z);

// GPS fixes already placed in the world frame (gps_overlay.h): one point each.
void add_gps_fixes(PolyBuilder& out, const std::vector<Eigen::Vector2d>& fixes_world, double z);

}  // namespace parkmap
