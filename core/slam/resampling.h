#pragma once
// Particle weights in the log domain, the effective sample size and low-variance resampling
// (Thrun, Burgard, Fox, "Probabilistic Robotics", table 4.4), as FastSLAM uses them.
#include <vector>

namespace parkmap {

// Shifts log weights so that they are the logs of weights summing to 1 (log-sum-exp, stable
// for any magnitudes). Returns the log of the previous total (the step's evidence).
double normalize_log_weights(std::vector<double>& log_weights);

// Neff = 1 / sum w_i^2 for normalised log weights; N for equal weights, 1 for a single one.
double effective_sample_size(const std::vector<double>& log_weights);

// Low-variance (systematic) resampling of normalised log weights: `u` in [0, 1) is the single
// random offset. Returns N ancestor indices in increasing order; particle i is drawn
// floor(N w_i) or ceil(N w_i) times.
std::vector<int> low_variance_resample(const std::vector<double>& log_weights, double u);

}  // namespace parkmap
