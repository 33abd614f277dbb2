#include "core/detection/pose_histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/detection/pose_histogram_builder.h"
#include "core/detection/sensor_model.h"
#include "core/geometry/oriented_box.h"

namespace parkmap {
namespace {

Segment seg(Eigen::Vector2d a, Eigen::Vector2d b) {
  Segment s;
  s.a = a;
  s.b = b;
  return s;
}

// The two sides of `car` visible from the origin when the car is ahead-left with axis theta:
// computed from the corners nearest to the sensor.
std::vector<Segment> l_shape(const OrientedBox& car, double length_fraction = 1.0) {
  const auto c = car.corners();  // (+L/2,-W/2) (+L/2,+W/2) (-L/2,+W/2) (-L/2,-W/2)
  int nearest = 0;
  for (int i = 1; i < 4; ++i) {
    if (c[static_cast<size_t>(i)].norm() < c[static_cast<size_t>(nearest)].norm()) nearest = i;
  }
  const Eigen::Vector2d k = c[static_cast<size_t>(nearest)];
  const Eigen::Vector2d p = c[static_cast<size_t>((nearest + 1) % 4)];
  const Eigen::Vector2d q = c[static_cast<size_t>((nearest + 3) % 4)];
  // Side k-p and side k-q; the length side is shortened towards the corner by length_fraction.
  Segment s1 = seg(k, p), s2 = seg(k, q);
  Segment& len = s1.length() > s2.length() ? s1 : s2;
  len.b = len.a + length_fraction * (len.b - len.a);
  return {s1, s2};
}

HistogramOptions options() { return HistogramOptions{}; }

TEST(HistogramGrid, CellGeometryAndThetaWrap) {
  HistogramOptions o;
  o.range_m = 10.0;
  o.xy_resolution_m = 0.5;
  o.theta_resolution_rad = kPi / 90.0;
  const HistogramGrid g = HistogramGrid::from(o);
  EXPECT_EQ(g.nx, 40);
  EXPECT_EQ(g.ntheta, 90);
  EXPECT_DOUBLE_EQ(g.x(0), -9.75);
  EXPECT_EQ(g.ix_of(-9.75), 0);
  EXPECT_EQ(g.ix_of(9.99), 39);
  EXPECT_EQ(g.it_of(-kPi / 2 + 1e-9), 0);
  EXPECT_EQ(g.it_of(kPi / 2), 0);  // axis theta is modulo pi
  EXPECT_EQ(g.it_of(kPi / 2 - 1e-9), 89);
  EXPECT_EQ(g.it_of(0.3 + kPi), g.it_of(0.3));
  EXPECT_NEAR(g.theta(g.it_of(0.3)), 0.3, g.theta_resolution_rad / 2);
}

TEST(PoseHistogramBuilder, LShapedCarPeaksAtItsPose) {
  for (double theta : {0.0, -0.4, 1.2, 1.5}) {
    const OrientedBox car{Pose2(9.0 * std::cos(0.5), 9.0 * std::sin(0.5), theta), 4.5, 1.8};
    const auto segs = l_shape(car, 0.7);
    PoseHistogramBuilder b(VehicleModelOptions{}, options());
    const auto peaks = b.build(segs);
    ASSERT_FALSE(peaks.empty()) << theta;
    const HistogramPeak& best = peaks.front();
    EXPECT_LT((best.pose.translation() - car.pose.translation()).norm(), 0.1) << theta;
    EXPECT_LT(std::abs(axis_diff(best.pose.theta, theta)), 0.035) << theta;
    // Both sides fit perfectly at the true pose: the peak is the sum of the two log priors,
    // less what the cell quantisation costs.
    const double eps = options().negligible_probability;
    const double perfect = std::log(4.5 / 6.3 / eps) + std::log(1.8 / 6.3 / eps);
    EXPECT_LE(best.log_value, perfect + 1e-4);
    EXPECT_GT(best.log_value, perfect - 1.0);
    // A single side cannot reach that value: peaks are sorted and any other is lower.
    for (size_t i = 1; i < peaks.size(); ++i) EXPECT_LE(peaks[i].log_value, best.log_value);
  }
}

TEST(PoseHistogramBuilder, FilledCellsEqualTheBayesianProgramEverywhere) {
  // The fast slice-by-slice filling must equal sum_i log(max(P_i, eps)/eps) computed by the
  // reference sensor model, both where it filled cells and (sampled) where it did not.
  // Cars near 0 and near 90 degrees, so that slices are filled in both layouts (row-major and
  // transposed, whichever crosses the slice's regions in fewer rows).
  const OrientedBox car{Pose2(6.0, -4.0, 0.3), 4.5, 1.8};
  const OrientedBox upright{Pose2(-5.0, 6.0, 1.4), 4.5, 1.8};
  auto segs = l_shape(car, 0.6);
  for (const auto& s : l_shape(upright, 0.8)) segs.push_back(s);
  segs.push_back(seg({2.0, 5.0}, {5.0, 5.5}));  // a wall piece
  HistogramOptions o = options();
  o.range_m = 12.0;
  PoseHistogramBuilder b(VehicleModelOptions{}, o);
  std::shared_ptr<const PoseHistogram> h;
  b.build(segs, &h);
  ASSERT_TRUE(h);
  EXPECT_GT(h->stored_cells(), 1000u);
  const HistogramGrid& g = h->grid();
  auto reference = [&](int ix, int iy, int it) {
    const Pose2 z(g.x(ix), g.y(iy), g.theta(it));
    double sum = 0.0;
    for (const auto& s : segs) sum += log_factor(s, z, VehicleModelOptions{}, o);
    return sum;
  };
  std::mt19937 rng(3);
  int nonzero = 0;
  for (int k = 0; k < 200000; ++k) {
    // Half the samples near the objects (either car, or the wall), half anywhere.
    const bool near_upright = k % 4 == 0;
    const int ix = k % 2          ? static_cast<int>(rng() % g.nx)
                   : near_upright ? g.ix_of(-8.0 + (rng() % 1000) * 0.006)
                                  : g.ix_of(2.0 + (rng() % 1000) * 0.008);
    const int iy = k % 2          ? static_cast<int>(rng() % g.ny)
                   : near_upright ? g.iy_of(3.0 + (rng() % 1000) * 0.006)
                                  : g.iy_of(-8.0 + (rng() % 1000) * 0.015);
    const int it = static_cast<int>(rng() % g.ntheta);
    const double ref = reference(ix, iy, it);
    ASSERT_NEAR(h->value(ix, iy, it), ref, 1e-4) << ix << " " << iy << " " << it;
    nonzero += ref > 0.0;
  }
  EXPECT_GT(nonzero, 200);  // the check did meet filled cells
}

TEST(PoseHistogramBuilder, DetectionFindsTheSamePeaksAsTheWholeHistogram) {
  // Without a kept histogram the builder leaves out the regions whose cells cannot exceed the
  // peak threshold (skip_below_threshold); the peaks must be exactly those of the full fill.
  // A row of parked cars at several headings, with their neighbours' regions overlapping.
  std::vector<Segment> segs;
  for (int i = 0; i < 8; ++i) {
    const double theta = 1.35 + 0.04 * i, x = -9.0 + 2.6 * i;
    const OrientedBox car{Pose2(x, 5.0 + 0.1 * i, theta), 4.3 + 0.1 * (i % 3), 1.8};
    for (const auto& s : l_shape(car, 0.5 + 0.06 * i)) segs.push_back(s);
  }
  for (int i = 0; i < 5; ++i) {
    const OrientedBox car{Pose2(-6.0 + 5.0 * i, -4.5, 0.05 * i), 4.5, 1.8};
    for (const auto& s : l_shape(car, 0.7)) segs.push_back(s);
  }
  segs.push_back(seg({-12.0, -8.0}, {12.0, -8.2}));  // a wall
  // Every local maximum above the threshold, not only the best separated ones.
  HistogramOptions o = options();
  o.peak_separation_m = 0.0;
  o.max_hypotheses = 1000000;
  PoseHistogramBuilder fast(VehicleModelOptions{}, o), full(VehicleModelOptions{}, o);
  std::shared_ptr<const PoseHistogram> h;
  const auto a = fast.build(segs);
  const auto b = full.build(segs, &h);
  ASSERT_GE(a.size(), 200u);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].ix, b[i].ix) << i;
    EXPECT_EQ(a[i].iy, b[i].iy) << i;
    EXPECT_EQ(a[i].it, b[i].it) << i;
    EXPECT_EQ(a[i].log_value, b[i].log_value) << i;
    // And each peak is a local maximum of the full histogram above the threshold.
    const float v = h->value(a[i].ix, a[i].iy, a[i].it);
    EXPECT_EQ(v, static_cast<float>(a[i].log_value)) << i;
    EXPECT_GT(v, o.peak_threshold) << i;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        EXPECT_LE(h->value(a[i].ix + dx, a[i].iy + dy, a[i].it), v) << i;
      }
    }
  }
}

TEST(PoseHistogramBuilder, LongWallHasNoCompatiblePoseAndShortWallOnlyOneSided) {
  PoseHistogramBuilder b(VehicleModelOptions{}, options());
  EXPECT_TRUE(b.build({seg({5, -6}, {5, 6})}).empty());
  const auto peaks = b.build({seg({5, -1.5}, {5, 1.5})});
  ASSERT_FALSE(peaks.empty());
  const double eps = options().negligible_probability;
  for (const auto& p : peaks) {
    EXPECT_LE(p.log_value, std::log(4.5 / 6.3 / eps) + 1e-4);
    EXPECT_GT(p.pose.x, 5.0);  // the vehicle lies behind the wall as seen from the sensor
  }
}

TEST(PoseHistogramBuilder, PeaksAreSeparatedAndCapped) {
  HistogramOptions o = options();
  o.max_hypotheses = 3;
  PoseHistogramBuilder b(VehicleModelOptions{}, o);
  std::vector<Segment> segs;
  for (int i = 0; i < 6; ++i) segs.push_back(seg({4.0 + 3 * i, 2.0}, {5.5 + 3 * i, 2.0}));
  const auto peaks = b.build(segs);
  ASSERT_EQ(peaks.size(), 3u);
  for (size_t i = 0; i < peaks.size(); ++i) {
    for (size_t j = i + 1; j < peaks.size(); ++j) {
      EXPECT_GE((peaks[i].pose.translation() - peaks[j].pose.translation()).norm(),
                o.peak_separation_m);
    }
  }
}

TEST(PoseHistogram, SlicesAreMaxOverThetaAndOneTheta) {
  const OrientedBox car{Pose2(7.0, 3.0, 0.2), 4.5, 1.8};
  HistogramOptions o = options();
  o.range_m = 12.0;
  PoseHistogramBuilder b(VehicleModelOptions{}, o);
  std::shared_ptr<const PoseHistogram> h;
  const auto peaks = b.build(l_shape(car), &h);
  ASSERT_FALSE(peaks.empty());
  const HistogramGrid& g = h->grid();
  const HistogramSlice mx = h->max_over_theta();
  const HistogramSlice at = h->at_theta(0.2);
  const int it = g.it_of(0.2);
  for (int iy = g.iy_of(0.0); iy < g.iy_of(6.0); iy += 3) {
    for (int ix = g.ix_of(3.0); ix < g.ix_of(11.0); ix += 3) {
      float m = 0.0f;
      for (int t = 0; t < g.ntheta; ++t) m = std::max(m, h->value(ix, iy, t));
      ASSERT_FLOAT_EQ(mx.at(ix, iy), m);
      ASSERT_FLOAT_EQ(at.at(ix, iy), h->value(ix, iy, it));
    }
  }
  EXPECT_FLOAT_EQ(mx.max_value(), static_cast<float>(peaks.front().log_value));
  EXPECT_GT(h->value_at(car.pose), 0.0f);
}

}  // namespace
}  // namespace parkmap
