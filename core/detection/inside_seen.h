#pragma once
// Inside seen (issue 19, beyond the paper): the laser never sees into a vehicle, from anywhere.
// A bench, a planter, a fence or a hedge gives one scan a car's L, but a scan from its other
// side returns from just behind the face this one saw: points where the car's inside would be.
#include <vector>

#include <Eigen/Core>

#include "core/detection/context_points.h"
#include "core/detection/detection.h"
#include "core/detection/structure_options.h"

namespace parkmap {

// Counts the points of `context` (accumulated from recent scans, in this scan's sensor frame,
// sensor at the origin) in the part of `box` that only a vehicle's inside can occupy: from
// 0.15 m behind its sides facing the sensor to inside_margin_length_m / inside_margin_width_m
// before the far ones, so that a registration error, or a car shorter or narrower than the box,
// puts no point of the car's own far sides in it. Pure.
int points_inside(const OrientedBox& box, const std::vector<Eigen::Vector2d>& context,
                  const StructureOptions& options);
// The same on indexed points (the same count): for several boxes against one context.
int points_inside(const OrientedBox& box, const ContextPoints& context,
                  const StructureOptions& options);

// The structure checks on accumulated points: rejects accepted hypotheses of `d` with more than
// max_points_inside such points (RejectReason::kInsideSeen; off when max_points_inside < 0), or
// a segment whose line the points continue more than side_continuation_m beyond the box scaled
// by `outer_ratio` (kSideContinues, side_continuation.h; off when side_continuation_m is 0), or
// whose attached surface (attached_segment) the points make at least attach_min_length_m long
// (kAttached, attached_structure.h). Records points_inside, side_continuation_m and attached_m
// in the accepted ones. `outer_ratio`: gating.outer_ratio.
void reject_by_context(Detection& d, const std::vector<Eigen::Vector2d>& context,
                       double outer_ratio, const StructureOptions& options);
// The same on indexed points.
void reject_by_context(Detection& d, const ContextPoints& context, double outer_ratio,
                       const StructureOptions& options);

}  // namespace parkmap
