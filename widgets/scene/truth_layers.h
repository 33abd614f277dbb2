#pragma once
// Scene-layer builder for a detection scored against a ground truth (core/detection/
// detection_eval.h, the studio's truth_score.h): the accepted boxes that match a truth vehicle
// (palette::truth_matched), those that match none (truth_false, with a cross), and the truth
// vehicles the scan sees that no accepted box matches, dashed (truth_missed). Boxes and truth
// vehicles in the sensor frame, placed in the world by the sensor's world pose.
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/detection_eval.h"
#include "core/geometry/oriented_box.h"
#include "widgets/scene/poly_builder.h"

namespace parkmap {

void add_truth_scores(PolyBuilder& out, const Detection& d,
                      const std::vector<OrientedBox>& truth_vehicles, const DetectionErrors& errors,
                      const Pose2& sensor_world, double z);

// A path (world frame) coloured by its error against a truth: each segment in palette::heat of
// its end's error over `full_scale_m` (dark: none, bright: full scale or more); segments
// ending where the error is unknown (negative) are left out.
void add_error_path(PolyBuilder& out, const std::vector<Eigen::Vector2d>& points,
                    const std::vector<double>& error_m, double full_scale_m, double z);

// A box outline (world frame) as dashes of `dash_m` with gaps of the same length.
void add_dashed_box(PolyBuilder& out, const OrientedBox& box, const QColor& color, double dash_m,
                    double z);

}  // namespace parkmap
