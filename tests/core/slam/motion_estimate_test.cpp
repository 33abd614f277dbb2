// Relative motions with covariances (core/slam/motion_estimate.h): fusion of two estimates and
// chaining of two steps, on cases with known answers.
#include "core/slam/motion_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

TEST(MotionEstimate, FusingEqualCovariancesAveragesAndHalvesTheCovariance) {
  const Eigen::Matrix3d c = Eigen::Vector3d(0.04, 0.01, 0.001).asDiagonal();
  const MotionEstimate f = fuse_motions({Pose2(1.0, 0.0, 0.1), c}, {Pose2(1.2, 0.2, 0.3), c});
  EXPECT_NEAR(f.delta.x, 1.1, 1e-9);
  EXPECT_NEAR(f.delta.y, 0.1, 1e-9);
  EXPECT_NEAR(f.delta.theta, 0.2, 1e-9);
  EXPECT_TRUE(f.cov.isApprox(0.5 * c, 1e-9));
}

TEST(MotionEstimate, FusionWeighsByInformationPerDirectionAndWrapsHeadings) {
  // a is sure along x, b along y; headings either side of pi.
  const MotionEstimate a{Pose2(1.0, 5.0, 3.1), Eigen::Vector3d(1e-6, 1.0, 0.01).asDiagonal()};
  const MotionEstimate b{Pose2(3.0, 2.0, -3.1), Eigen::Vector3d(1.0, 1e-6, 0.01).asDiagonal()};
  const MotionEstimate f = fuse_motions(a, b);
  EXPECT_NEAR(f.delta.x, 1.0, 1e-5);
  EXPECT_NEAR(f.delta.y, 2.0, 1e-5);
  EXPECT_NEAR(std::abs(f.delta.theta), M_PI, 1e-9);
}

TEST(MotionEstimate, AZeroCovarianceWins) {
  const MotionEstimate a{Pose2(1.0, 0.0, 0.0), Eigen::Matrix3d::Zero()};
  const MotionEstimate b{Pose2(2.0, 1.0, 0.5), Eigen::Matrix3d::Identity()};
  const MotionEstimate f = fuse_motions(b, a);
  EXPECT_NEAR(f.delta.x, 1.0, 1e-9);
  EXPECT_NEAR(f.delta.theta, 0.0, 1e-9);
  EXPECT_LT(f.cov.norm(), 1e-9);
}

TEST(MotionEstimate, ComposingRotatesTheSecondStepsCovariance) {
  // A quarter turn, then 1 m forward uncertain only along its own x: the world sees it along y.
  const MotionEstimate turn{Pose2(0.0, 0.0, M_PI / 2), Eigen::Matrix3d::Zero()};
  const MotionEstimate fwd{Pose2(1.0, 0.0, 0.0), Eigen::Vector3d(0.01, 0.0, 0.0).asDiagonal()};
  const MotionEstimate c = compose_motion(turn, fwd);
  EXPECT_NEAR(c.delta.x, 0.0, 1e-12);
  EXPECT_NEAR(c.delta.y, 1.0, 1e-12);
  EXPECT_NEAR(c.cov(1, 1), 0.01, 1e-12);
  EXPECT_NEAR(c.cov(0, 0), 0.0, 1e-12);
  // A heading uncertainty of the first step swings the second step's end sideways.
  const MotionEstimate wobble{Pose2(), Eigen::Vector3d(0.0, 0.0, 0.01).asDiagonal()};
  const MotionEstimate s = compose_motion(wobble, {Pose2(2.0, 0.0, 0.0), Eigen::Matrix3d::Zero()});
  EXPECT_NEAR(s.cov(1, 1), 4.0 * 0.01, 1e-12);
  EXPECT_NEAR(s.cov(2, 2), 0.01, 1e-12);
}

}  // namespace
}  // namespace parkmap
