// The peak search of the pose histogram builder (pose_histogram_builder.h): the spans of a
// slice's rows that can hold a peak, and the local maxima above histogram.peak_threshold among
// them (the hypotheses of section 3, stage 1).
#include <algorithm>
#include <cstdint>
#include <cstring>

#include "core/detection/pose_histogram_builder.h"

using parkmap::histogram_fill::kBlock;

namespace parkmap {

void PoseHistogramBuilder::skip_below_threshold() {
  // A job's cells hold at most the sum of the largest values of the jobs whose regions meet its
  // own (all regions of a slice are rectangles in the same vehicle axes). When that bound is not
  // above peak_threshold, none of its cells can be a peak, and leaving them out changes no peak:
  // a cell above the threshold gets every term it had (each of its jobs' bounds exceeds its
  // value), and a neighbour left lower than its value stays below the threshold, hence below
  // the candidate it is compared with. So the detection's peaks are those of the whole
  // histogram; only the kept histogram (the studio's view) needs every job.
  const double thr = options_.peak_threshold;
  for (Job& a : jobs_) {
    double bound = a.top;
    for (const Job& b : jobs_) {
      if (&a == &b) continue;
      const bool meet = a.rect.wx0 <= b.rect.wx1 && b.rect.wx0 <= a.rect.wx1 &&
                        a.rect.wy0 <= b.rect.wy1 && b.rect.wy0 <= a.rect.wy1;
      if (meet) bound += b.top;
    }
    a.skip = !(bound > thr);
  }
}

void PoseHistogramBuilder::merge_spans() {
  // The regions of a slice overlap (both signs of a side, neighbouring segments): a third of
  // the cells of their rows were scanned twice or more. Cells outside every span are 0, so the
  // union holds every cell that can be a peak; the peaks are ordered by value and cell in
  // build(), whatever the order they were found in.
  std::sort(spans_.begin(), spans_.end(), [](const Span& a, const Span& b) {
    return a.iy != b.iy ? a.iy < b.iy : a.ix0 < b.ix0;
  });
  size_t n = 0;
  for (const Span& sp : spans_) {
    if (n > 0 && spans_[n - 1].iy == sp.iy && sp.ix0 <= spans_[n - 1].ix1 + 1) {
      spans_[n - 1].ix1 = std::max(spans_[n - 1].ix1, sp.ix1);
    } else {
      spans_[n++] = sp;
    }
  }
  spans_.resize(n);
}

void PoseHistogramBuilder::collect_peaks(int it) {
  merge_spans();
  const float thr = static_cast<float>(std::max(0.0, options_.peak_threshold));
  const long st = static_cast<long>(stride_);
  // Neighbour offsets in the buffer of the sensor cells (ix -+ 1, iy) and (ix, iy -+ 1).
  const long left = transposed_ ? -st : -1, right = -left;
  const long below = transposed_ ? -1 : -st, above = -below;
  for (const Span& sp : spans_) {
    const float* row = slice_.data() + index(0, sp.iy);
    // Blocks of kBlock cells, each comparison of each cell computed and combined without
    // branches, so that a block is straight vector code (a branch per cell mispredicts wherever
    // the values cross the threshold, and a loop over ~9 cells would not vectorise). A block may
    // reach past the span (into the slice's padding): a cell it reports is a local maximum of
    // the slice all the same, and outside the grid the slice is 0. Plateau ties go to the first
    // cell in the sensor grid's row-major order, in either layout.
    for (int ix0 = sp.ix0; ix0 <= sp.ix1; ix0 += kBlock) {
      const float* p = row + ix0;
      uint8_t is_peak[kBlock];
      for (int j = 0; j < kBlock; ++j) {
        const float v = p[j];
        is_peak[j] = (v > thr) & (p[j + left] < v) & (p[j + right] <= v) &
                     (p[j + below + left] < v) & (p[j + below] < v) & (p[j + below + right] < v) &
                     (p[j + above + left] <= v) & (p[j + above] <= v) & (p[j + above + right] <= v);
      }
      uint64_t any;
      static_assert(sizeof(any) == sizeof(is_peak));
      std::memcpy(&any, is_peak, sizeof(any));
      if (!any) continue;
      // (A block reaching into the next span of the row may report a cell twice; build()
      // drops the duplicates.)
      for (int j = 0; j < kBlock; ++j) {
        if (!is_peak[j]) continue;
        const int ix = ix0 + j;
        if (transposed_) {
          candidates_.push_back({p[j], sp.iy, ix, it});
        } else {
          candidates_.push_back({p[j], ix, sp.iy, it});
        }
      }
    }
  }
}

}  // namespace parkmap
