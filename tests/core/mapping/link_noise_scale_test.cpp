// The scan links' noise measured from their disagreement with the odometry (link_noise_scale.h).
#include "core/mapping/link_noise_scale.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace parkmap {
namespace {

// n steps whose odometry (std sigma_o per axis) and links (claimed std sigma_l, true std
// sigma_l x true_factor) measure the same motion, both errors drawn.
std::vector<MotionPair> pairs(int n, double sigma_o, double sigma_l, double true_factor,
                              unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<MotionPair> out;
  for (int i = 0; i < n; ++i) {
    MotionPair p;
    p.odometry_cov = Eigen::Matrix3d::Identity() * sigma_o * sigma_o;
    p.link_cov = Eigen::Matrix3d::Identity() * sigma_l * sigma_l;
    for (int a = 0; a < 3; ++a)
      p.difference(a) = sigma_o * n01(rng) - sigma_l * true_factor * n01(rng);
    out.push_back(p);
  }
  return out;
}

TEST(LinkNoiseScale, HonestLinksAreLeftAsTheySay) {
  EXPECT_EQ(link_noise_scale(pairs(2000, 0.01, 0.01, 0.8), 100.0), 1.0);
  EXPECT_EQ(link_noise_scale(pairs(2000, 0.01, 0.01, 0.5), 100.0, 0.9), 1.0);
}

TEST(LinkNoiseScale, RecoversTheVarianceFactorOfLinksNoisierThanTheySay) {
  // True link std 3x the claimed: variance factor 9, whichever quantile is matched (Gaussian).
  const std::vector<MotionPair> p = pairs(20000, 0.01, 0.01, 3.0);
  EXPECT_NEAR(link_noise_scale(p, 100.0), 9.0, 0.5);
  EXPECT_NEAR(link_noise_scale(p, 100.0, 0.9), 9.0, 0.5);
}

TEST(LinkNoiseScale, AQuantileAboveTheMedianWeighsAHeavyTail) {
  // 80 % of the links as good as they say, 20 % ten times worse.
  std::vector<MotionPair> p = pairs(8000, 0.01, 0.01, 1.0, 1);
  const std::vector<MotionPair> bad = pairs(2000, 0.01, 0.01, 10.0, 2);
  p.insert(p.end(), bad.begin(), bad.end());
  const double median = link_noise_scale(p, 1000.0, 0.5);
  const double q90 = link_noise_scale(p, 1000.0, 0.9);
  EXPECT_LT(median, 2.0);
  EXPECT_GT(q90, 10.0);
}

TEST(LinkNoiseScale, BoundedAndNeedsEnoughPairs) {
  EXPECT_EQ(link_noise_scale(pairs(2000, 0.01, 0.01, 30.0), 20.0), 20.0);
  EXPECT_EQ(link_noise_scale(pairs(10, 0.01, 0.01, 30.0), 100.0), 1.0);
  EXPECT_EQ(link_noise_scale({}, 100.0), 1.0);
}

TEST(CalibratedMotion, UndoesTheScaleErrorsAndTheDrift) {
  // 2 m measured 2 % long, a turn of 0.5 rad measured 1 % large plus 0.01 rad/m x 2 m of drift.
  const Eigen::Vector3d c(0.02, 0.01, 0.01);
  const Eigen::Vector3d m = calibrated_motion(Pose2(2.0 * 1.02, 0.0, 0.5 * 1.01 + 0.01 * 2.04), c);
  EXPECT_NEAR(m.x(), 2.0, 1e-12);
  EXPECT_NEAR(m.y(), 0.0, 1e-12);
  EXPECT_NEAR(m.z(), 0.5, 1e-12);
}

}  // namespace
}  // namespace parkmap
