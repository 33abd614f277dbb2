#include "core/slam/resampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkmap {

double normalize_log_weights(std::vector<double>& log_weights) {
  if (log_weights.empty()) return 0.0;
  const double top = *std::max_element(log_weights.begin(), log_weights.end());
  if (!std::isfinite(top)) {  // every weight zero (or broken): fall back to equal weights
    const double equal = -std::log(static_cast<double>(log_weights.size()));
    std::fill(log_weights.begin(), log_weights.end(), equal);
    return -std::numeric_limits<double>::infinity();
  }
  double sum = 0.0;
  for (double w : log_weights) sum += std::exp(w - top);
  const double log_total = top + std::log(sum);
  for (double& w : log_weights) w -= log_total;
  return log_total;
}

double effective_sample_size(const std::vector<double>& log_weights) {
  double sum_sq = 0.0;
  for (double w : log_weights) sum_sq += std::exp(2.0 * w);
  return sum_sq > 0.0 ? 1.0 / sum_sq : 0.0;
}

std::vector<int> low_variance_resample(const std::vector<double>& log_weights, double u) {
  const int n = static_cast<int>(log_weights.size());
  std::vector<int> out;
  out.reserve(static_cast<size_t>(n));
  if (n == 0) return out;
  const double step = 1.0 / n;
  double r = u * step;
  double c = std::exp(log_weights[0]);
  int i = 0;
  for (int m = 0; m < n; ++m) {
    const double target = r + m * step;
    // Intervals [c_{i-1}, c_i): zero-weight particles are never drawn. Rounding can leave the
    // cumulative sum a hair below 1: never run past the last particle.
    while (target >= c && i + 1 < n) c += std::exp(log_weights[static_cast<size_t>(++i)]);
    out.push_back(i);
  }
  return out;
}

}  // namespace parkmap
