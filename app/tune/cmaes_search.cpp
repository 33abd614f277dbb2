#include "app/tune/cmaes_search.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace parkmap {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

// The strategy parameters of Hansen's tutorial ("The CMA Evolution Strategy: A Tutorial",
// 2016, table 1): recombination weights, step-size control and covariance learning rates.
struct Strategy {
  int n = 0, lambda = 0, mu = 0;
  Vec w;  // positive recombination weights, sum 1
  double mu_eff = 0, c_sigma = 0, d_sigma = 0, c_c = 0, c_1 = 0, c_mu = 0, chi_n = 0;

  Strategy(int dim, int population) : n(dim), lambda(population), mu(population / 2) {
    w.resize(mu);
    for (int i = 0; i < mu; ++i) w(i) = std::log(mu + 0.5) - std::log(i + 1.0);
    w /= w.sum();
    mu_eff = 1.0 / w.squaredNorm();
    const double nd = n;
    c_sigma = (mu_eff + 2.0) / (nd + mu_eff + 5.0);
    d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff - 1.0) / (nd + 1.0)) - 1.0) + c_sigma;
    c_c = (4.0 + mu_eff / nd) / (nd + 4.0 + 2.0 * mu_eff / nd);
    c_1 = 2.0 / ((nd + 1.3) * (nd + 1.3) + mu_eff);
    c_mu = std::min(1.0 - c_1,
                    2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((nd + 2.0) * (nd + 2.0) + mu_eff));
    chi_n = std::sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));  // E||N(0, I)||
  }
};

}  // namespace

SearchResult cmaes_maximise(const std::function<double(const std::vector<double>&)>& objective,
                            const std::vector<double>& start, const CmaesOptions& options,
                            const std::function<void(const SearchTrial&)>& on_trial,
                            const std::function<bool()>& stop) {
  if (start.empty()) throw std::invalid_argument("cmaes_maximise: empty start point");
  if (options.budget < 1) throw std::invalid_argument("cmaes_maximise: budget < 1");
  const int n = static_cast<int>(start.size());
  const int lambda =
      options.population > 0
          ? std::max(5, options.population)
          : std::max(5, 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n)))));
  const Strategy s(n, lambda);
  SearchResult result;
  // One trial: evaluated unless a stop is asked for before it, dropped when one comes during it
  // (its evaluation may have been cut short). False: the search ends.
  auto trial = [&](const Vec& x, int generation, double* value) {
    if (stop && stop()) {
      result.stopped = true;
      return false;
    }
    SearchTrial t;
    t.index = static_cast<int>(result.trials.size());
    t.generation = generation;
    t.x.assign(x.data(), x.data() + n);
    t.value = objective(t.x);
    if (stop && stop()) {
      result.stopped = true;
      return false;
    }
    if (!std::isfinite(t.value)) t.value = -std::numeric_limits<double>::max();
    result.trials.push_back(t);
    if (t.value > result.trials[result.best].value) result.best = result.trials.size() - 1;
    if (on_trial) on_trial(t);
    *value = t.value;
    return true;
  };

  Vec mean(n);
  for (int i = 0; i < n; ++i) mean(i) = std::clamp(start[static_cast<size_t>(i)], 0.0, 1.0);
  double f0 = 0.0;
  if (!trial(mean, 0, &f0)) return result;  // trial 0: the start as given
  double sigma = options.sigma0;
  Mat C = Mat::Identity(n, n), B = Mat::Identity(n, n);
  Vec D = Vec::Ones(n), p_sigma = Vec::Zero(n), p_c = Vec::Zero(n);
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Vec> xs(static_cast<size_t>(lambda)), ys(static_cast<size_t>(lambda));
  std::vector<double> values(static_cast<size_t>(lambda));
  std::vector<int> order(static_cast<size_t>(lambda));
  for (int g = 1; static_cast<int>(result.trials.size()) < options.budget; ++g) {
    // Sample: x = m + sigma B D z, each kept in the cube by clipping; the step used for the
    // update is the clipped one (so the update learns from the points actually evaluated).
    const int count = std::min(lambda, options.budget - static_cast<int>(result.trials.size()));
    for (int k = 0; k < count; ++k) {
      Vec z(n);
      for (int i = 0; i < n; ++i) z(i) = normal(rng);
      Vec x = mean + sigma * (B * D.cwiseProduct(z));
      x = x.cwiseMax(0.0).cwiseMin(1.0);
      xs[static_cast<size_t>(k)] = x;
      ys[static_cast<size_t>(k)] = (x - mean) / sigma;
      if (!trial(x, g, &values[static_cast<size_t>(k)])) return result;
    }
    if (count < lambda) break;  // the budget ended mid-generation: no update to make
    // Selection and recombination (maximising: the highest values first).
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return values[static_cast<size_t>(a)] > values[static_cast<size_t>(b)];
    });
    Vec y_w = Vec::Zero(n);
    for (int i = 0; i < s.mu; ++i)
      y_w += s.w(i) * ys[static_cast<size_t>(order[static_cast<size_t>(i)])];
    mean = (mean + sigma * y_w).cwiseMax(0.0).cwiseMin(1.0);
    // Step-size control (cumulative step-size adaptation) and the rank-one path.
    const Mat C_inv_sqrt = B * D.cwiseInverse().asDiagonal() * B.transpose();
    p_sigma = (1.0 - s.c_sigma) * p_sigma +
              std::sqrt(s.c_sigma * (2.0 - s.c_sigma) * s.mu_eff) * (C_inv_sqrt * y_w);
    const double ps_norm = p_sigma.norm();
    const bool h_sigma = ps_norm / std::sqrt(1.0 - std::pow(1.0 - s.c_sigma, 2.0 * g)) <
                         (1.4 + 2.0 / (n + 1.0)) * s.chi_n;
    p_c = (1.0 - s.c_c) * p_c + (h_sigma ? std::sqrt(s.c_c * (2.0 - s.c_c) * s.mu_eff) : 0.0) * y_w;
    // Covariance: rank-one and rank-mu updates.
    Mat rank_mu = Mat::Zero(n, n);
    for (int i = 0; i < s.mu; ++i) {
      const Vec& y = ys[static_cast<size_t>(order[static_cast<size_t>(i)])];
      rank_mu += s.w(i) * y * y.transpose();
    }
    const double lost = h_sigma ? 0.0 : s.c_c * (2.0 - s.c_c);
    C = (1.0 - s.c_1 - s.c_mu) * C + s.c_1 * (p_c * p_c.transpose() + lost * C) + s.c_mu * rank_mu;
    sigma *= std::exp((s.c_sigma / s.d_sigma) * (ps_norm / s.chi_n - 1.0));
    sigma = std::min(sigma, 1.0);  // the cube's width: larger steps only clip
    // C = B diag(D^2) B'.
    C = 0.5 * (C + C.transpose());
    const Eigen::SelfAdjointEigenSolver<Mat> eig(C);
    B = eig.eigenvectors();
    D = eig.eigenvalues().cwiseMax(1e-20).cwiseSqrt();
  }
  return result;
}

}  // namespace parkmap
