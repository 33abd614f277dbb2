#pragma once
// Derivative-free maximisation over the unit cube by CMA-ES (Hansen's covariance matrix
// adaptation evolution strategy, (mu/mu_w, lambda) with cumulative step-size adaptation and
// rank-one and rank-mu covariance updates, as in his 2016 tutorial): the search `parkmap tune`
// and the studio's Tools > Tune run (issue 21). A small implementation over Eigen rather than
// Debian's pagmo2: pagmo's prebuilt library allocates its Eigen members with plain malloc while
// Eigen under AddressSanitizer frees with its own aligned scheme, so the sanitizer tree crashed
// in pagmo::cmaes's destructor (heap-buffer-overflow), and the search is ~100 lines.
#include <functional>
#include <vector>

namespace parkmap {

struct CmaesOptions {
  int budget = 200;     // trials at most, the start point included
  double sigma0 = 0.2;  // initial step size, in unit-cube units (each axis spans 1)
  int population = 0;   // trials per generation (lambda); 0: the default 4 + 3 ln n (at least 5)
  unsigned seed = 1;    // the search is deterministic for a seed and a deterministic objective
};

struct SearchTrial {
  int index = 0;       // 0 = the start point
  int generation = 0;  // 0 = the start point, then 1, 2, ...
  std::vector<double> x;
  double value = 0.0;
};

struct SearchResult {
  std::vector<SearchTrial> trials;  // in the order evaluated
  size_t best = 0;                  // index into trials of the highest value (the first on ties)
  bool stopped = false;             // ended by `stop` before the budget
};

// Maximises `objective` over [0, 1]^n from `start` (n = start.size() >= 1, clamped into the
// cube); every trial point lies in the cube. `objective` is called once per trial, in order, on
// the calling thread (it may use threads inside); `on_trial` (optional) after each, with the
// trial. `stop` (optional) is polled before and after each trial: true ends the search, keeping
// what was evaluated before (the trial it interrupted is dropped). Throws std::invalid_argument for
// an empty start or a budget < 1.
SearchResult cmaes_maximise(const std::function<double(const std::vector<double>&)>& objective,
                            const std::vector<double>& start, const CmaesOptions& options,
                            const std::function<void(const SearchTrial&)>& on_trial = {},
                            const std::function<bool()>& stop = {});

}  // namespace parkmap
