#pragma once
// tune.png (issue 21): the objective of every trial of a tune, with the best so far as a line
// and the start's value as a dashed level, so one sees at a glance whether the search helped and
// when it stopped improving.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace parkmap {

struct TunePlotSeries {
  std::vector<double> values;  // objective per trial, trial 0 = the start
  std::string y_label = "objective";
  std::string title = "parkmap tune";
};

// A 900 x 520 BGR image. Values that are not finite are left out. An empty series gives the axes
// alone.
cv::Mat render_tune_plot(const TunePlotSeries& series);

// Renders and writes the plot atomically; throws IoError.
void save_tune_plot(const std::string& path, const TunePlotSeries& series);

}  // namespace parkmap
