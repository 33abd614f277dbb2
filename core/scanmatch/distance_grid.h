#pragma once
// A truncated distance field to line segments on a regular grid, with coarse levels for a
// branch-and-bound search: the representation of one local submap (core/scanmatch/local_submap.h).
//
// Each fine cell holds the distance from its centre to the nearest inserted segment, quantised to
// one byte (kFar beyond max_distance_m), and the index of that segment, so the refinement can
// measure exact point-to-line distances (Censi 2008) without a nearest-neighbour search. Coarse
// level l (factor f = coarse_factor^l) holds, per coarse cell c, the minimum fine value over the
// fine cells [c f, c f + 2 f) in x and in y: an optimistic bound on the fine score of every
// translation of a point within one coarse step, which is what branch-and-bound needs (Hess et al.
// 2016, sec. V-B; the doubled window lets it be updated cell by cell as segments are inserted).
// Not thread-safe for writes; const methods may be called concurrently.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/geometry/segment.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

class DistanceGrid {
 public:
  static constexpr uint8_t kFar = 255;  // no segment within max_distance_m

  // resolution_m > 0, max_distance_m > 0, coarse_factor >= 2, coarse_levels >= 0;
  // known_tolerance_m: see insert.
  DistanceGrid(double resolution_m, double max_distance_m, int coarse_factor, int coarse_levels,
               double known_tolerance_m = 0.0);
  // Copyable (the studio keeps copies of a Pipeline as checkpoints): a copy duplicates the
  // cells. Moves are cheap.
  DistanceGrid(const DistanceGrid& other);
  DistanceGrid& operator=(const DistanceGrid& other);
  DistanceGrid(DistanceGrid&&) noexcept = default;
  DistanceGrid& operator=(DistanceGrid&&) noexcept = default;
  ~DistanceGrid() = default;

  // Adds the outline (robot frame) of a scan taken at `pose` (robot in the world frame): each
  // polyline edge becomes a segment, a lone vertex a zero-length one. The grid grows to hold them.
  // Edges are stamped in pieces of at most 1 m; a piece whose ends and quarter-metre samples all
  // lie within known_tolerance_m of segments already inserted is skipped: it re-observes a mapped
  // surface, and stamping it would only cost time (the field keeps the nearest surface, it does not
  // average).
  void insert(const std::vector<SurfacePolyline>& outline, const Pose2& pose);
  // Grows the grid once to hold everything within [lo, hi] (world frame) that insert would
  // stamp, so that inserting scans known in advance does not grow it (and copy it) scan by scan.
  void reserve(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
  void clear();
  bool empty() const { return segments_.empty(); }

  double resolution_m() const { return resolution_m_; }
  double max_distance_m() const { return max_distance_m_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // World position (metres) of the lower corner of cell (0, 0); cell (ix, iy) spans
  // origin + [ix, ix + 1) * resolution in x and likewise in y.
  Eigen::Vector2d origin_m() const { return Eigen::Vector2d(ox_, oy_) * resolution_m_; }
  // Cell containing world point p (any integers: outside cells read as kFar).
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const;

  // Quantised distance of cell (ix, iy): kFar, or d = value * max_distance_m / 254.
  uint8_t value(int ix, int iy) const { return inside(ix, iy) ? fine_[index(ix, iy)] : kFar; }
  double distance_m(int ix, int iy) const;
  // Index into segments() of the segment nearest to the cell's centre, -1 when kFar.
  int nearest_segment(int ix, int iy) const {
    return value(ix, iy) == kFar ? -1 : nearest_[index(ix, iy)];
  }
  const std::vector<Segment>& segments() const { return segments_; }

  // Levels: 0 is the fine grid, 1..coarse_levels the bounds described above.
  int levels() const { return static_cast<int>(coarse_.size()) + 1; }
  int level_factor(int level) const { return factors_[static_cast<size_t>(level)]; }
  // Bound of coarse cell (cx, cy) at `level` >= 1; kFar outside.
  uint8_t level_value(int level, int cx, int cy) const {
    const Level& l = coarse_[static_cast<size_t>(level - 1)];
    if (static_cast<unsigned>(cx) >= static_cast<unsigned>(l.width) ||
        static_cast<unsigned>(cy) >= static_cast<unsigned>(l.height))
      return kFar;
    return l
        .cells[static_cast<size_t>(cy) * static_cast<size_t>(l.width) + static_cast<size_t>(cx)];
  }

 private:
  struct Level {
    int width = 0, height = 0;
    std::vector<uint8_t> cells;
  };
  bool inside(int ix, int iy) const {
    return static_cast<unsigned>(ix) < static_cast<unsigned>(width_) &&
           static_cast<unsigned>(iy) < static_cast<unsigned>(height_);
  }
  size_t index(int ix, int iy) const {
    return static_cast<size_t>(iy) * static_cast<size_t>(width_) + static_cast<size_t>(ix);
  }
  // Grows the grid to hold global cells [gx0, gx1] x [gy0, gy1].
  void cover(int64_t gx0, int64_t gy0, int64_t gx1, int64_t gy1);
  bool known(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double tolerance_m) const;
  void stamp(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int id);
  // Lowers the coarse cells whose windows hold fine cells [x0, x1] of row iy to their values.
  void lower_coarse_row(int iy, int x0, int x1);

  double resolution_m_, max_distance_m_, known_tolerance_m_, scale_;
  std::vector<int> factors_;  // factors_[l] = coarse_factor^l
  int64_t ox_ = 0, oy_ = 0;   // global index of cell (0, 0); multiples of the top factor
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> fine_;
  // Left uninitialised (no page-touching fill of 4 bytes a cell): read only where fine_ != kFar.
  std::unique_ptr<int32_t[]> nearest_;
  size_t nearest_cells_ = 0;   // nearest_'s length (at least width_ x height_)
  std::vector<Level> coarse_;  // coarse_[l - 1] is level l
  // The buffers a growth or clear() let go, kept for the next growth: a submap's grid grows
  // and is started again every few scans, and fresh megabytes cost a page fault every 4 KiB
  // (half of the growth's time in the laser odometry). They hold nothing that is read.
  std::vector<uint8_t> spare_fine_;
  std::unique_ptr<int32_t[]> spare_nearest_;
  size_t spare_nearest_cells_ = 0;
  // Keeps the larger of the spare buffers and fine_ / nearest_ (which are left empty).
  void keep_spare();
  std::vector<Segment> segments_;
};

}  // namespace parkmap
