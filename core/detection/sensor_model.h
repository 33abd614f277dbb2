#pragma once
// The sensor sub-model of the Bayesian program (paper section 3.1, fig. 3):
//   P([M_i = 1] | [V = 1] Z S_i pi_f) = sum over C_i of P(C_i | pi_f) P([M_i = 1] | C_i [V = 1] Z
//   S_i pi_f)
// with P(M_i = 1 | C_i ...) = G(S_c, s_i), a pseudo-gaussian of the distance and the orientation
// difference between the segment s_i and the side S_c of the hypothesised vehicle at Z.
// All geometry is in the sensor frame (sensor at the origin, x forward, y left).
#include "core/detection/histogram_options.h"
#include "core/detection/vehicle_model_options.h"
#include "core/geometry/pose2.h"
#include "core/geometry/segment.h"

namespace parkmap {

// C_i: which side of the vehicle a segment is (paper: 1 = width, 2 = length).
enum class SideKind { kWidth = 1, kLength = 2 };

// P(C_i | pi_f). The paper prints P(C=1) = L/(l+L), P(C=2) = l/(l+L), but the sentence under it
// says the prior is "the simple ratio of the side in question against the sum of the two", i.e.
// P(C=1, width) = l/(l+L) and P(C=2, length) = L/(l+L). The sentence is the default (a random
// point of a vehicle's outline is more likely on a long side); printed_formula selects the other.
double side_prior(SideKind kind, const VehicleModelOptions& vehicle, bool printed_formula);

// How segment s_i departs from the side S_c of the vehicle at `pose` that faces the sensor,
// as means over s_i's two endpoints (sensor frame): `offset_sq` is the squared distance normal to
// the side, `overhang_sq` the squared distance beyond the side's ends along it. A segment lying
// on the side costs nothing wherever it sits along it (the centre "slides along the side where
// the segment is shorter than it"); a segment longer than the side overhangs. Not `visible`
// when the sensor does not lie strictly outside the side's line, i.e. when the vehicle is not
// behind the segment as seen from the sensor.
struct SideMismatch {
  bool visible = false;
  double offset_sq = 0.0;
  double overhang_sq = 0.0;
};
SideMismatch side_mismatch(const Segment& s, const Pose2& pose, SideKind kind,
                           const VehicleModelOptions& vehicle);

// Orientation difference between s_i and the side S_c (modulo pi), radians in (-pi/2, pi/2].
double side_angle_diff(const Segment& s, double pose_theta_rad, SideKind kind);
// The same from the segment's direction s.angle(), for callers that test one segment against
// many poses (the histogram's slices).
double side_angle_diff(double segment_angle_rad, double pose_theta_rad, SideKind kind);

// G(S_c, s_i) = exp(-offset^2 / (2 sigma_d^2) - overhang^2 / (2 sigma_o^2)
//                   - dtheta^2 / (2 sigma_theta^2)), 0 when the side is not visible. The offset
// spread is the measurement's (it sets how sharply the histogram locates the vehicle); the
// overhang spread allows for vehicles longer or wider than the model.
double pseudo_gaussian(const Segment& s, const Pose2& pose, SideKind kind,
                       const VehicleModelOptions& vehicle, const HistogramOptions& options);

// P([M_i = 1] | [V = 1] Z S_i pi_f): the sum over C_i above. The reference (slow, exact)
// evaluation of one histogram factor, used by tests to check the fast filling.
double segment_compatibility(const Segment& s, const Pose2& pose,
                             const VehicleModelOptions& vehicle, const HistogramOptions& options);

// One segment's term of the log histogram: log(max(P, eps) / eps), eps =
// options.negligible_probability. It is 0 for poses not compatible with the segment, which is
// why the histogram only needs filling where it is positive.
double log_factor(const Segment& s, const Pose2& pose, const VehicleModelOptions& vehicle,
                  const HistogramOptions& options);

}  // namespace parkmap
