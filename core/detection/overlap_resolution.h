#pragma once
// Two vehicles cannot overlap. A car corner seen from outside gives two stage-1 readings built
// from the very same segments (the right one, and the one with its front taken as a long side);
// both can pass stage 2 with the same support. (An addition to the paper's gating.)
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/gating_options.h"

namespace parkmap {

// Overlap of two boxes by the similarity f of eq. 2: 2 area(P n Q) / (area(P) + area(Q)).
double box_overlap(const OrientedBox& p, const OrientedBox& q);

// Resolves conflicts between accepted hypotheses whose boxes overlap by more than max_overlap:
//  1. free space decides first: of two conflicting hypotheses, one with at least
//     no_return_margin more no-return beams within its free-space box loses (the wrong reading of
//     a corner spans the empty bay beside the car);
//  2. among the rest, the set with the largest total support, no two conflicting (a maximum-weight
//     independent set, exact on connected groups of up to 16, greedy beyond): the wrong reading
//     usually also overlaps the neighbour's right reading, so keeping both right readings wins;
//  3. a kept hypothesis that beat a rejected one only by a support margin below ambiguity_margin
//     (and that one conflicts with no other kept hypothesis) is ambiguous: in a dense row a
//     corner whose long side is seen over less than a car width reads either way, and the
//     conservative answer is neither.
// Losers get RejectReason::kOverlapsBetter, ambiguous winners kAmbiguous.
void reject_overlapping(std::vector<VehicleHypothesis>& hypotheses, const GatingOptions& options);

}  // namespace parkmap
