#include "core/mapping/gps_eval.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

TEST(GpsEvalTest, RigidFitRecoversAKnownTransform) {
  const Pose2 truth(12.0, -7.5, 0.7);
  std::vector<Eigen::Vector2d> from = {{0, 0}, {10, 0}, {10, 5}, {3, 8}, {-4, 2}};
  std::vector<Eigen::Vector2d> to;
  for (const auto& p : from) to.push_back(truth.transform(p));
  const Pose2 fit = fit_rigid_2d(from, to);
  EXPECT_NEAR(fit.x, truth.x, 1e-9);
  EXPECT_NEAR(fit.y, truth.y, 1e-9);
  EXPECT_NEAR(angle_diff(fit.theta, truth.theta), 0.0, 1e-9);
}

TEST(GpsEvalTest, RigidFitNeverMirrors) {
  // A mirror image (y -> -y) is best matched by a reflection; the fit must stay a rotation,
  // so some error remains.
  std::vector<Eigen::Vector2d> from = {{0, 0}, {4, 0}, {4, 3}, {1, 5}};
  std::vector<Eigen::Vector2d> to;
  for (const auto& p : from) to.push_back({p.x(), -p.y()});
  const Pose2 fit = fit_rigid_2d(from, to);
  double sum = 0.0;
  for (size_t i = 0; i < from.size(); ++i) sum += (fit.transform(from[i]) - to[i]).squaredNorm();
  EXPECT_GT(sum, 1.0);
}

TEST(GpsEvalTest, MatchesFixesByInterpolationInsideTheSpanOnly) {
  // 1 m/s along x, heading 0, a pose every 0.2 s from t = 10 to 12, then a 3 s gap to 15.
  Trajectory t;
  for (int i = 0; i <= 10; ++i) t.push_back({10.0 + 0.2 * i, Pose2(0.2 * i, 0.0, 0.0)});
  t.push_back({15.0, Pose2(5.0, 0.0, 0.0)});
  const std::vector<GpsFix> fixes = {
      {9.0, 0, 0}, {10.5, 100, 200}, {11.9, 0, 0}, {13.0, 0, 0}, {16.0, 0, 0}};
  const auto pairs = match_gps(t, fixes, 1.0);
  ASSERT_EQ(pairs.size(), 2u);  // 9 and 16 outside, 13 in the 3 s gap
  EXPECT_DOUBLE_EQ(pairs[0].t_s, 10.5);
  EXPECT_NEAR(pairs[0].estimate.x(), 0.5, 1e-12);
  EXPECT_NEAR(pairs[0].estimate.y(), 0.0, 1e-12);
  EXPECT_EQ(pairs[0].gps, Eigen::Vector2d(100, 200));
  EXPECT_NEAR(pairs[1].estimate.x(), 1.9, 1e-12);
  // A larger allowed gap lets the fix at 13 s through.
  EXPECT_EQ(match_gps(t, fixes, 5.0).size(), 3u);
}

TEST(GpsEvalTest, AntennaOffsetTurnsWithTheHeading) {
  const Trajectory t = {{0.0, Pose2(1.0, 1.0, kPi / 2.0)}, {1.0, Pose2(1.0, 1.0, kPi / 2.0)}};
  const auto pairs = match_gps(t, {{0.5, 0, 0}}, 2.0, {3.0, 0.5});
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_NEAR(pairs[0].estimate.x(), 0.5, 1e-12);
  EXPECT_NEAR(pairs[0].estimate.y(), 4.0, 1e-12);
}

TEST(GpsEvalTest, ErrorsAfterTheFit) {
  const Pose2 frame(50.0, 20.0, -1.1);
  std::vector<GpsPair> pairs;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector2d p(std::cos(0.3 * i) * 20.0, std::sin(0.2 * i) * 15.0);
    pairs.push_back({static_cast<double>(i), p, frame.transform(p)});
  }
  GpsErrors e = gps_errors(pairs);
  EXPECT_EQ(e.pairs, 40);
  EXPECT_LT(e.rmse_m, 1e-9);
  EXPECT_NEAR(e.transform.x, frame.x, 1e-9);
  // One fix off by 10 m: a least-squares fit spreads it, so the max is below 10 m and the RMSE
  // just below 10 / sqrt(40) (the translation takes 1/40 of the offset).
  pairs[7].gps += Eigen::Vector2d(10.0, 0.0);
  e = gps_errors(pairs);
  EXPECT_LT(e.max_m, 10.0);
  EXPECT_GT(e.max_m, 9.0);
  EXPECT_LE(e.rmse_m, 10.0 / std::sqrt(40.0) + 1e-9);
  EXPECT_GT(e.rmse_m, 0.9 * 10.0 / std::sqrt(40.0));
  EXPECT_EQ(e.error_m.size(), 40u);
}

}  // namespace
}  // namespace parkmap
