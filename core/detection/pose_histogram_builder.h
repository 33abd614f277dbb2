#pragma once
// Stage 1 of vehicle detection (paper section 3.1): the Bayesian program of figs. 2-3 evaluated
// on a histogram over vehicle poses Z = (x, y, theta), then its local maxima above a threshold
// are the vehicle hypotheses.
#include <memory>
#include <vector>

#include "core/detection/histogram_options.h"
#include "core/detection/histogram_side_term.h"
#include "core/detection/pose_histogram.h"
#include "core/detection/vehicle_model_options.h"
#include "core/geometry/pose2.h"
#include "core/geometry/segment.h"

namespace parkmap {

struct HistogramPeak {
  Pose2 pose;              // cell centre: vehicle centre and long axis (theta in (-pi/2, pi/2])
  double log_value = 0.0;  // H(Z) of the cell (pose_histogram.h)
  int ix = 0, iy = 0, it = 0;
};

// Reuses its buffers from scan to scan (no allocation per scan once warm). Not thread-safe: use
// one builder per thread.
class PoseHistogramBuilder {
 public:
  PoseHistogramBuilder(const VehicleModelOptions& vehicle, const HistogramOptions& options);

  // Fills H(Z) = sum_i log(max(P([M_i = 1] | [V = 1] Z S_i), eps) / eps) (the log of the
  // question of fig. 2 up to a constant; sensor_model.h gives each factor) for the segments (sensor
  // frame), one theta slice at a time and only where a segment is compatible (its factor is
  // positive), then returns the local maxima above peak_threshold: cells not smaller than their 8
  // neighbours in the slice, best first, no two closer than peak_separation_m, at most
  // max_hypotheses. When `keep` is non-null it receives the whole filled histogram.
  std::vector<HistogramPeak> build(const std::vector<Segment>& segments,
                                   std::shared_ptr<const PoseHistogram>* keep = nullptr);

  const HistogramGrid& grid() const { return grid_; }

 private:
  struct Rect {  // axis-aligned in the frame of the slice's vehicle axes (w = R(-theta) z)
    double wx0, wx1, wy0, wy1;
  };
  struct Candidate {
    float value;
    int ix, iy, it;
  };
  struct Job {  // one region of a slice: one term, or (exact) the union of a segment's terms
    histogram_fill::SideTerm terms[4];
    int n = 0;
    Rect rect{};
    bool exact = false;
    double top = 0.0;   // the largest value its terms can add to a cell: c0, or for exact
                        // jobs log(sum exp c0) (log units)
    bool skip = false;  // no cell of it can be a peak (skip_below_threshold)
  };
  struct SliceTerm {  // a segment compatible with one side kind in one theta slice
    int segment;
    bool length;
    double c0;  // log(P(C) / eps) - dtheta^2 / (2 sigma_theta^2) > 0
  };

  void bucket_terms(const std::vector<Segment>& segments);
  void fill_slice(int it, const std::vector<Segment>& segments);
  template <class RowFn>
  void rasterize(const Rect& r, RowFn&& row);
  void skip_below_threshold();
  void merge_spans();  // spans_ sorted and merged into disjoint runs, row by row
  void collect_peaks(int it);
  void store_tiles(int it, PoseHistogram& keep);
  void clear_slice();
  size_t index(int ix, int iy) const {
    return static_cast<size_t>(iy + 1) * stride_ + static_cast<size_t>(ix + 1);
  }

  VehicleModelOptions vehicle_;
  HistogramOptions options_;
  HistogramGrid grid_;
  int tiles_x_ = 0, tiles_y_ = 0;
  size_t stride_ = 0;
  double log_prior_[2] = {0.0, 0.0};  // log(P(C) / eps) for width, length
  std::vector<float> slice_;          // one theta slice, zero outside touched tiles, 1-cell border
  struct Span {                       // cells ix0..ix1 of row iy written in the current slice
    int iy, ix0, ix1;
  };
  std::vector<Span> spans_;
  bool keep_ = false;  // also mark tiles, for the kept histogram
  std::vector<uint8_t> tile_marked_;
  std::vector<int> touched_;                   // tiles written in the current slice (when keep_)
  std::vector<std::vector<SliceTerm>> terms_;  // per theta slice, grouped by segment
  std::vector<Candidate> candidates_;
  std::vector<Job> jobs_;  // the current slice's regions
  // The current slice's layout: row-major (buffer x, y = sensor x, y) or transposed (buffer
  // x, y = sensor y, x), and map_ = M with w = M (buffer x, y), w in the slice's vehicle axes.
  bool transposed_ = false;
  double map_[4] = {1.0, 0.0, 0.0, 1.0};
};

}  // namespace parkmap
