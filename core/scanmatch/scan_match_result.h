#pragma once
// The outcome of matching one scan against a local submap.
#include <Eigen/Core>

#include "core/geometry/pose2.h"

namespace parkmap {

enum class ScanMatchStatus {
  kAccepted,
  kTooFewPoints,  // fewer than min_points usable returns (empty, all max range, too far)
  kEmptySubmap,   // nothing to match against yet (the first scan)
  kLowScore,      // the best pose explains too few points (score < min_score)
  kDegenerate,    // the geometry leaves a direction unconstrained (corridor, single wall)
};

// "accepted", "too_few_points", "empty_submap", "low_score", "degenerate".
const char* to_string(ScanMatchStatus status);

struct ScanMatchResult {
  ScanMatchStatus status = ScanMatchStatus::kTooFewPoints;
  Pose2 initial_guess;  // robot pose in the world (submap) frame the match started from
  Pose2 pose;           // matched robot pose, world frame; the guess when there was nothing to do
  // Covariance of pose (x, y, theta), world frame, m^2 and rad^2. Its unconstrained directions
  // are about the search window's size; identity-scaled window when nothing was matched.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  double score = 0.0;         // refined match score in [0, 1]: share of points explained
  double search_score = 0.0;  // the correlative search's best score, [0, 1]
  int points = 0;             // scan points matched (after decimation)
  // For kDegenerate: unit direction (world frame) along which the translation is unconstrained,
  // or zero when it is the heading that is unconstrained. Zero otherwise.
  Eigen::Vector2d unconstrained_direction = Eigen::Vector2d::Zero();
  double min_translation_constraint = 0.0;  // see Refinement
  double rotation_constraint = 0.0;

  bool accepted() const { return status == ScanMatchStatus::kAccepted; }
  // The correction applied to the guess, in the guess's frame: pose = initial_guess * correction.
  Pose2 correction() const { return initial_guess.between(pose); }
  // Relative motion from a previous robot pose (world frame) to the matched pose, in that
  // pose's frame, and the covariance of that motion taking `from` as exact.
  Pose2 motion_from(const Pose2& from) const { return from.between(pose); }
  Eigen::Matrix3d motion_covariance(const Pose2& from) const;
};

}  // namespace parkmap
