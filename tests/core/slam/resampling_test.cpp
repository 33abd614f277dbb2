#include "core/slam/resampling.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

TEST(Resampling, NormalisesLogWeightsOfAnyMagnitude) {
  std::vector<double> w = {-1000.0, -1000.0 + std::log(3.0)};
  normalize_log_weights(w);
  EXPECT_NEAR(std::exp(w[0]), 0.25, 1e-12);
  EXPECT_NEAR(std::exp(w[1]), 0.75, 1e-12);
  std::vector<double> dead = {-INFINITY, -INFINITY};
  normalize_log_weights(dead);
  EXPECT_NEAR(std::exp(dead[0]), 0.5, 1e-12);
}

TEST(Resampling, EffectiveSampleSize) {
  std::vector<double> equal(10, std::log(0.1));
  EXPECT_NEAR(effective_sample_size(equal), 10.0, 1e-9);
  std::vector<double> one = {0.0, -INFINITY, -INFINITY};
  EXPECT_NEAR(effective_sample_size(one), 1.0, 1e-12);
  std::vector<double> two = {std::log(0.5), std::log(0.5), -INFINITY, -INFINITY};
  EXPECT_NEAR(effective_sample_size(two), 2.0, 1e-12);
}

TEST(Resampling, LowVarianceDrawsFloorOrCeilOfNTimesEachWeight) {
  const std::vector<double> w = {std::log(0.5), std::log(0.3), std::log(0.15), std::log(0.05)};
  for (double u : {0.0, 0.25, 0.5, 0.99}) {
    const std::vector<int> a = low_variance_resample(w, u);
    ASSERT_EQ(a.size(), 4u);
    int count[4] = {0, 0, 0, 0};
    for (int i : a) ++count[i];
    EXPECT_EQ(count[0], 2);                            // 4 * 0.5 = 2 exactly
    EXPECT_TRUE(count[1] == 1 || count[1] == 2) << u;  // 1.2
    EXPECT_LE(count[2], 1);                            // 0.6
    EXPECT_LE(count[3], 1);                            // 0.2
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  }
  // N = 1000 and weights 0.6/0.4: within one of 600/400 whatever u.
  std::vector<double> big(1000, -INFINITY);
  big[0] = std::log(0.6);
  big[999] = std::log(0.4);
  const auto a = low_variance_resample(big, 0.37);
  const auto n0 = std::count(a.begin(), a.end(), 0);
  EXPECT_NEAR(static_cast<double>(n0), 600.0, 1.0);
  EXPECT_EQ(std::count(a.begin(), a.end(), 999), 1000 - n0);
}

}  // namespace
}  // namespace parkmap
