#include "core/mapping/link_noise_scale.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

// The cumulative distribution of a chi2 with 3 degrees of freedom.
double chi2_3_cdf(double x) {
  if (x <= 0.0) return 0.0;
  return std::erf(std::sqrt(0.5 * x)) - std::sqrt(2.0 * x / std::numbers::pi) * std::exp(-0.5 * x);
}

// Its quantile q in (0, 1), by bisection (the cdf rises monotonically).
double chi2_3_quantile(double q) {
  double lo = 0.0, hi = 100.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi2_3_cdf(mid) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The q-quantile of the pairs' chi2 with the links' covariance times k.
double quantile_chi2(const std::vector<MotionPair>& pairs, double k, double q) {
  std::vector<double> chi2;
  chi2.reserve(pairs.size());
  for (const MotionPair& p : pairs) {
    const Eigen::Matrix3d c = p.odometry_cov + k * p.link_cov;
    chi2.push_back(p.difference.dot(c.inverse() * p.difference));
  }
  const auto mid = chi2.begin() + static_cast<std::ptrdiff_t>(
                                      std::min(chi2.size() - 1, size_t(q * double(chi2.size()))));
  std::nth_element(chi2.begin(), mid, chi2.end());
  return *mid;
}

}  // namespace

Eigen::Vector3d calibrated_motion(const Pose2& m, const Eigen::Vector3d& c) {
  const double s = 1.0 + c(0);
  const double turn = (m.theta - c(2) * std::hypot(m.x, m.y)) / (1.0 + c(1));
  return {m.x / s, m.y / s, turn};
}

double link_noise_scale(const std::vector<MotionPair>& pairs, double max_scale, double quantile,
                        size_t min_pairs) {
  if (pairs.size() < std::max<size_t>(min_pairs, 1) || max_scale <= 1.0) return 1.0;
  const double q = std::clamp(quantile, 0.01, 0.99);
  const double target = chi2_3_quantile(q);
  if (quantile_chi2(pairs, 1.0, q) <= target) return 1.0;
  if (quantile_chi2(pairs, max_scale, q) >= target) return max_scale;
  // The quantile falls as k grows: bisection on log k.
  double lo = 0.0, hi = std::log(max_scale);
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (quantile_chi2(pairs, std::exp(mid), q) > target ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

}  // namespace parkmap
