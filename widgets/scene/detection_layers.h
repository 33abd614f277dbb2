#pragma once
// Scene-layer builders for a Detection (paper section 3): segments, stage-1 hypotheses and
// the inner/outer gating boxes of accepted and rejected hypotheses, placed in the world by the
// sensor's world pose; plus hover picking of the hypothesis under the cursor.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/detection/detection.h"
#include "core/geometry/pose2.h"
#include "widgets/scene/poly_builder.h"

namespace parkmap {

// A box given in the sensor frame, in the world frame.
OrientedBox to_world(const OrientedBox& box, const Pose2& sensor_world);

void add_segments(PolyBuilder& out, const Detection& d, const Pose2& sensor_world, double z);
// Stage-1 hypotheses: each hypothesised vehicle box with a tick along its long axis.
void add_hypotheses(PolyBuilder& out, const Detection& d, const Pose2& sensor_world, double z);
// Stage 2 for the hypotheses with accepted == `accepted`: the vehicle box and its inner and
// outer gating boxes (3.2).
void add_gating_boxes(PolyBuilder& out, const Detection& d, const Pose2& sensor_world,
                      bool accepted, double z);

// The hypothesis whose outer box contains the world point `p` (the smallest one if several),
// or nullopt.
std::optional<int> hypothesis_at(const Detection& d, const Pose2& sensor_world,
                                 const Eigen::Vector2d& p);
// One line for a tooltip: "accepted, support 0.83, score -1.2" or
// "rejected: support below threshold, support 0.12, score -2.3".
std::string describe_hypothesis(const VehicleHypothesis& h);

}  // namespace parkmap
