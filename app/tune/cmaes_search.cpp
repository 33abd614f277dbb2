#include "app/tune/cmaes_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>

namespace parkmap {
namespace {

// What the pagmo problem calls back into. pagmo copies the problem (and with it this pointer),
// so the state lives here and outlives the search.
struct SearchState {
  const std::function<double(const std::vector<double>&)>* objective;
  const std::function<void(const SearchTrial&)>* on_trial;
  const std::function<bool()>* stop;
  int budget = 0;
  int generation = 0;
  bool ended = false;  // the budget is spent or a stop was asked for
  SearchResult result;
};

// A pagmo user-defined problem: minimise -objective over the unit cube.
struct UnitCubeProblem {
  SearchState* state = nullptr;
  size_t dim = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    SearchState& s = *state;
    if (!s.ended && static_cast<int>(s.result.trials.size()) >= s.budget) s.ended = true;
    if (!s.ended && *s.stop && (*s.stop)()) {
      s.ended = true;
      s.result.stopped = true;
    }
    // pagmo finishes the generation it is in; the trials after the end are not evaluated. Their
    // value (the worst) only feeds a CMA update that is never used.
    if (s.ended) return {std::numeric_limits<double>::max()};
    SearchTrial t;
    t.index = static_cast<int>(s.result.trials.size());
    t.generation = s.generation;
    t.x.assign(x.begin(), x.end());
    t.value = (*s.objective)(t.x);
    // A stop asked for during the trial may have cut its evaluation short: not a result.
    if (*s.stop && (*s.stop)()) {
      s.ended = true;
      s.result.stopped = true;
      return {std::numeric_limits<double>::max()};
    }
    if (!std::isfinite(t.value)) t.value = -std::numeric_limits<double>::max();
    s.result.trials.push_back(t);
    if (t.value > s.result.trials[s.result.best].value) s.result.best = s.result.trials.size() - 1;
    if (*s.on_trial) (*s.on_trial)(t);
    return {-t.value};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dim, 0.0), pagmo::vector_double(dim, 1.0)};
  }
};

}  // namespace

SearchResult cmaes_maximise(const std::function<double(const std::vector<double>&)>& objective,
                            const std::vector<double>& start, const CmaesOptions& options,
                            const std::function<void(const SearchTrial&)>& on_trial,
                            const std::function<bool()>& stop) {
  if (start.empty()) throw std::invalid_argument("cmaes_maximise: empty start point");
  if (options.budget < 1) throw std::invalid_argument("cmaes_maximise: budget < 1");
  const size_t n = start.size();
  SearchState state{&objective, &on_trial, &stop, options.budget, 0, false, {}};
  UnitCubeProblem udp{&state, n};
  pagmo::problem problem{udp};

  std::vector<double> x0 = start;
  for (double& v : x0) v = std::clamp(v, 0.0, 1.0);
  const double f0 = udp.fitness(x0)[0];  // trial 0: the start as given
  if (state.ended) return state.result;

  // The initial population is the start point, repeated: pagmo's CMA-ES centres its first
  // generation on the population's best, so the search starts where the user is. Those copies
  // carry trial 0's value and are not evaluated again.
  const int lambda =
      options.population > 0
          ? std::max(5, options.population)
          : std::max(5, 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n)))));
  pagmo::population pop{problem, 0u, options.seed};
  for (int i = 0; i < lambda; ++i) pop.push_back(x0, {f0});
  // memory: each evolve() is one generation and the adapted mean, step size and covariance carry
  // over to the next. ftol = xtol = 0: pagmo would otherwise end at once on a population of
  // identical points (ours, at the start); the budget ends the search instead.
  pagmo::algorithm algo{
      pagmo::cmaes(1u, -1.0, -1.0, -1.0, -1.0, options.sigma0, 0.0, 0.0, true, true, options.seed)};
  while (!state.ended) {
    ++state.generation;
    pop = algo.evolve(pop);
  }
  return state.result;
}

}  // namespace parkmap
