#include "core/scanmatch/correlative_search.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

namespace parkmap {

namespace {

struct Node {
  int angle = 0;  // index into the heading list
  int dx = 0;     // lowest fine-cell offset of the node's translation block
  int dy = 0;
  float bound = 0;  // optimistic mean score of every lattice pose in the block
};

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

class Search {
 public:
  Search(const DistanceGrid& grid, const std::vector<Eigen::Vector2d>& points, const Pose2& guess,
         const ScanMatchOptions& o)
      : grid_(grid),
        guess_(guess),
        n_(static_cast<int>(points.size())),
        best_(o.search_floor_score > 0.0 ? o.search_floor_score : -1.0) {
    const double res = grid.resolution_m();
    w_ = static_cast<int>(std::floor(o.linear_search_window_m / res + 1e-9));
    const int na = o.angular_search_step_rad > 0.0
                       ? static_cast<int>(std::floor(
                             o.angular_search_window_rad / o.angular_search_step_rad + 1e-9))
                       : 0;
    const double inv2s2 = 1.0 / (2.0 * o.kernel_sigma_m * o.kernel_sigma_m);
    for (int q = 0; q < 255; ++q) {
      const double d = q * grid.max_distance_m() / 254.0;
      lut_[static_cast<size_t>(q)] = static_cast<float>(std::exp(-d * d * inv2s2));
    }
    lut_[DistanceGrid::kFar] = 0.0f;
    // Ties are broken by a penalty far below any score difference that matters (1e-3 of a point
    // per window); it never raises a score, so the bounds stay bounds.
    tie_linear_ = 1e-3 / std::max(1, w_ * w_);
    tie_angular_ = 1e-3 / std::max(1, na * na);
    const Eigen::Vector2d o0 = grid.origin_m();
    const int levels = grid.levels();
    // Every node of level l has offsets dx, dy congruent to -w_ modulo that level's factor f
    // (the roots start at -w_ in steps of the top factor, children in steps of the next one,
    // and each factor divides the one above). So with r the residue of -w_, a point's cell at a
    // node, floor((c + dx) / f), is floor((c + r) / f) + (dx - r) / f: the division is done
    // once per point here, not once per point and node.
    for (int l = 0; l < levels; ++l) {
      const int f = grid.level_factor(l);
      residue_.push_back(((-w_ % f) + f) % f);
    }
    levels_ = levels;
    const size_t n = points.size();
    cells_.resize(static_cast<size_t>(2 * na + 1) * static_cast<size_t>(levels) * n);
    for (int k = -na; k <= na; ++k) {
      const double th = guess.theta + k * o.angular_search_step_rad;
      angles_.push_back(k);
      thetas_.push_back(th);
      const double c = std::cos(th), s = std::sin(th);
      Eigen::Vector2i* fine = &cells_[cell_index(k + na, 0)];
      for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& p = points[i];
        const double x = guess.x + c * p.x() - s * p.y() - o0.x();
        const double y = guess.y + s * p.x() + c * p.y() - o0.y();
        fine[i] = Eigen::Vector2i(static_cast<int>(std::floor(x / res)),
                                  static_cast<int>(std::floor(y / res)));
      }
      for (int l = 1; l < levels; ++l) {
        const int f = grid.level_factor(l), r = residue_[static_cast<size_t>(l)];
        Eigen::Vector2i* cells = &cells_[cell_index(k + na, l)];
        // A power of two (the default factors) divides by an arithmetic shift: floor division
        // for negative values too (C++20), without an integer division per coordinate.
        const int shift = std::countr_zero(static_cast<unsigned>(f));
        if ((1 << shift) == f) {
          for (size_t i = 0; i < n; ++i)
            cells[i] = Eigen::Vector2i((fine[i].x() + r) >> shift, (fine[i].y() + r) >> shift);
        } else {
          for (size_t i = 0; i < n; ++i)
            cells[i] =
                Eigen::Vector2i(floor_div(fine[i].x() + r, f), floor_div(fine[i].y() + r, f));
        }
      }
    }
    children_.resize(static_cast<size_t>(levels));
  }

  void exclude(const Eigen::Vector2d& center, double radius_m) {
    exclude_center_ = center;
    exclude_radius_m_ = radius_m;
  }
  // The search ends at the first lattice pose found above the floor (not the best one).
  void stop_at_first() {
    stop_at_first_ = true;
    // The floor in points, less a margin far above the float sums' rounding (100 points: < 1e-3).
    cutoff_ = static_cast<float>(best_ * n_ - 0.01);
  }

  SearchResult run() {
    SearchResult out;
    out.pose = guess_;
    if (n_ == 0 || grid_.empty()) return out;
    const int top = grid_.levels() - 1;
    std::vector<Node> roots;
    const int f = grid_.level_factor(top);
    for (int a = 0; a < static_cast<int>(angles_.size()); ++a)
      for (int dy = -w_; dy <= w_; dy += f)
        for (int dx = -w_; dx <= w_; dx += f) roots.push_back(scored(a, dx, dy, top));
    descend(roots, top);
    if (best_angle_ >= 0) {
      const double res = grid_.resolution_m();
      out.pose = Pose2(guess_.x + best_dx_ * res, guess_.y + best_dy_ * res, thetas_[best_angle_]);
      out.score = best_raw_;
    }
    out.nodes = nodes_;
    return out;
  }

 private:
  Node scored(int a, int dx, int dy, int level) {
    ++nodes_;
    const Eigen::Vector2i* cells = &cells_[cell_index(a, level)];
    // The same sum in the same order as cell by cell with floor_div: bit-identical bounds.
    float sum = 0.0f;
    const size_t n = static_cast<size_t>(n_);
    const int f = grid_.level_factor(level), r = residue_[static_cast<size_t>(level)];
    const int qx = level == 0 ? dx : (dx - r) / f;  // exact: dx, dy = r modulo f
    const int qy = level == 0 ? dy : (dy - r) / f;
    for (size_t k0 = 0; k0 < n; k0 += kChunk) {
      const size_t end = std::min(n, k0 + kChunk);
      if (level == 0) {
        for (size_t k = k0; k < end; ++k)
          sum += lut_[grid_.value(cells[k].x() + qx, cells[k].y() + qy)];
      } else {
        for (size_t k = k0; k < end; ++k)
          sum += lut_[grid_.level_value(level, cells[k].x() + qx, cells[k].y() + qy)];
      }
      // Looking for any pose above the floor, a node that cannot reach it even if every point
      // left scored 1 is pruned here (its order among the pruned does not matter then).
      if (stop_at_first_ && sum + static_cast<float>(n - end) < cutoff_) return {a, dx, dy, -1.0f};
    }
    return {a, dx, dy, sum / static_cast<float>(n_)};
  }

  bool excluded(const Node& n) const {
    if (exclude_radius_m_ <= 0.0) return false;
    const double res = grid_.resolution_m();
    const Eigen::Vector2d t(guess_.x + n.dx * res, guess_.y + n.dy * res);
    return (t - exclude_center_).squaredNorm() < exclude_radius_m_ * exclude_radius_m_;
  }

  double penalty(const Node& n) const {
    const double k = angles_[static_cast<size_t>(n.angle)];
    return tie_linear_ * (n.dx * n.dx + n.dy * n.dy) + tie_angular_ * k * k;
  }

  // Depth-first, best child first, so a good solution is found early and prunes the rest.
  void descend(std::vector<Node>& nodes, int level) {
    std::sort(nodes.begin(), nodes.end(),
              [](const Node& a, const Node& b) { return a.bound > b.bound; });
    for (const Node& n : nodes) {
      if (n.bound <= best_ || (stop_at_first_ && best_angle_ >= 0)) return;
      if (level == 0) {
        if (excluded(n)) continue;
        const double v = n.bound - penalty(n);
        if (v > best_) {
          best_ = v;
          best_raw_ = n.bound;
          best_angle_ = n.angle;
          best_dx_ = n.dx;
          best_dy_ = n.dy;
        }
        continue;
      }
      const int f = grid_.level_factor(level - 1);
      const int span = grid_.level_factor(level);
      // One buffer per level, reused: the recursion below uses only the lower levels' ones.
      std::vector<Node>& children = children_[static_cast<size_t>(level - 1)];
      children.clear();
      for (int dy = n.dy; dy < n.dy + span && dy <= w_; dy += f)
        for (int dx = n.dx; dx < n.dx + span && dx <= w_; dx += f)
          children.push_back(scored(n.angle, dx, dy, level - 1));
      descend(children, level - 1);
    }
  }

  const DistanceGrid& grid_;
  Pose2 guess_;
  int n_;
  int w_ = 0;
  std::array<float, 256> lut_{};
  double tie_linear_ = 0.0, tie_angular_ = 0.0;
  std::vector<int> angles_;
  std::vector<double> thetas_;
  std::vector<int> residue_;  // per level: -w_ modulo its factor, in [0, factor)
  // Per heading, per level: the points' cells at offset (residue, residue) of that level, in
  // one buffer (cell_index).
  std::vector<Eigen::Vector2i> cells_;
  int levels_ = 1;
  size_t cell_index(int angle, int level) const {
    return (static_cast<size_t>(angle) * static_cast<size_t>(levels_) +
            static_cast<size_t>(level)) *
           static_cast<size_t>(n_);
  }
  std::vector<std::vector<Node>> children_;  // per level: the buffer of descend's children
  double best_, best_raw_ = 0.0;  // best_ starts at the floor: only better poses are searched
  int best_angle_ = -1, best_dx_ = 0, best_dy_ = 0;
  int nodes_ = 0;
  Eigen::Vector2d exclude_center_ = Eigen::Vector2d::Zero();
  double exclude_radius_m_ = 0.0;
  bool stop_at_first_ = false;
  float cutoff_ = 0.0f;  // stop_at_first: nodes whose sum cannot exceed this are pruned
  static constexpr size_t kChunk = 16;  // points scored between two checks against cutoff_
};

}  // namespace

SearchResult correlative_search(const DistanceGrid& grid,
                                const std::vector<Eigen::Vector2d>& points_robot,
                                const Pose2& guess, const ScanMatchOptions& options) {
  return Search(grid, points_robot, guess, options).run();
}

SearchResult correlative_search_away(const DistanceGrid& grid,
                                     const std::vector<Eigen::Vector2d>& points_robot,
                                     const Pose2& guess, const ScanMatchOptions& options,
                                     const Eigen::Vector2d& away_from, double min_distance_m,
                                     bool first_above_floor) {
  Search search(grid, points_robot, guess, options);
  search.exclude(away_from, min_distance_m);
  if (first_above_floor) search.stop_at_first();
  return search.run();
}

}  // namespace parkmap
