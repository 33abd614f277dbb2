#include "core/detection/tree_extractor.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace parkmap {
namespace {

double range_at(const LaserScan& scan, int i) {
  return static_cast<double>(scan.ranges_m[static_cast<size_t>(i)]);
}

// Gauss-Newton on sum_k (|p_k - c| - r)^2 over c (and r when fit_radius). Returns false when
// the normal equations degenerate (the estimate is then left as it was).
bool refine_circle(const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& c, double& r,
                   bool fit_radius) {
  for (int iter = 0; iter < 8; ++iter) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const auto& p : pts) {
      const Eigen::Vector2d d = c - p;
      const double n = d.norm();
      if (n < 1e-9) return false;
      const Eigen::Vector3d j(d.x() / n, d.y() / n, -1.0);
      const double res = n - r;
      jtj += j * j.transpose();
      jtr += j * res;
    }
    Eigen::Vector3d step;
    if (fit_radius) {
      if (std::abs(jtj.determinant()) < 1e-12) return false;
      step = -jtj.ldlt().solve(jtr);
    } else {
      const Eigen::Matrix2d a = jtj.topLeftCorner<2, 2>();
      if (std::abs(a.determinant()) < 1e-12) return false;
      step.head<2>() = -a.ldlt().solve(jtr.head<2>());
      step.z() = 0.0;
    }
    c += step.head<2>();
    r += step.z();
    if (step.norm() < 1e-6) break;
  }
  return std::isfinite(c.x()) && std::isfinite(c.y()) && std::isfinite(r);
}

double rms_distance(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& c, double r) {
  double s = 0.0;
  for (const auto& p : pts) s += std::pow((p - c).norm() - r, 2);
  return std::sqrt(s / static_cast<double>(pts.size()));
}

// Step 2's neighbour test: beam i (beside the cluster, whose edge return is at edge_m) has no
// return or lies at least step_m farther.
bool farther_or_empty(const LaserScan& scan, int i, double edge_m, double step_m) {
  return !scan.is_valid(i) || range_at(scan, i) >= edge_m + step_m;
}

}  // namespace

TreeTrunk fit_trunk_circle(const LaserScan& scan, int first, int last) {
  std::vector<Eigen::Vector2d> pts;
  double near = 1e300;
  for (int i = first; i <= last; ++i) {
    pts.push_back(scan.point(i));
    near = std::min(near, range_at(scan, i));
  }
  TreeTrunk t;
  t.first_beam = first;
  t.last_beam = last;
  // Diameter from the angular width: the chord of the outer returns plus one beam spacing at
  // the trunk's range (Guivant & Nebot estimate it from the subtended angle the same way).
  const double chord = (pts.back() - pts.front()).norm();
  double r = 0.5 * (chord + near * std::abs(scan.angle_increment_rad));
  // Start behind the arc: on the middle bearing, the nearest return plus the radius.
  const double mid = 0.5 * (scan.angle(first) + scan.angle(last));
  Eigen::Vector2d c = (near + r) * Eigen::Vector2d(std::cos(mid), std::sin(mid));
  refine_circle(pts, c, r, false);
  if (pts.size() >= 6) {
    // Enough returns to see the curvature: the radius is fitted too, so that a flat (huge
    // radius) or concave (centre in front) cluster shows as such and fails the bounds.
    Eigen::Vector2d c2 = c;
    double r2 = r;
    if (refine_circle(pts, c2, r2, true) && r2 > 0.0) {
      c = c2;
      r = r2;
    }
  }
  t.centre = c;
  t.diameter_m = 2.0 * r;
  t.range_m = c.norm();
  t.bearing_rad = std::atan2(c.y(), c.x());
  t.fit_rms_m = rms_distance(pts, c, r);
  return t;
}

std::vector<TreeTrunk> extract_tree_trunks(const LaserScan& scan, const TreeOptions& o) {
  std::vector<TreeTrunk> out;
  const int n = scan.size();
  int i = 0;
  while (i < n) {
    if (!scan.is_valid(i)) {
      ++i;
      continue;
    }
    // 1. The cluster starting at beam i.
    int j = i;
    while (j + 1 < n && scan.is_valid(j + 1) &&
           std::abs(range_at(scan, j + 1) - range_at(scan, j)) <=
               o.cluster_gap_m + o.cluster_gap_per_m * range_at(scan, j)) {
      ++j;
    }
    const int first = i, last = j;
    i = j + 1;
    // 2. Small, in range, inside the field of view, in front of both neighbours.
    const int beams = last - first + 1;
    if (beams < o.min_beams || beams > o.max_beams || first == 0 || last == n - 1) continue;
    double near = 1e300;
    for (int k = first; k <= last; ++k) near = std::min(near, range_at(scan, k));
    if (near < o.min_range_m || near > o.max_range_m) continue;
    if (!farther_or_empty(scan, first - 1, range_at(scan, first), o.min_depth_step_m) ||
        !farther_or_empty(scan, last + 1, range_at(scan, last), o.min_depth_step_m)) {
      continue;
    }
    // 3. The circle.
    TreeTrunk t = fit_trunk_circle(scan, first, last);
    if (t.fit_rms_m > o.max_fit_rms_m || t.diameter_m < o.min_diameter_m ||
        t.diameter_m > o.max_diameter_m || t.range_m <= near) {
      continue;
    }
    // 4. Polar noise turned into the sensor frame.
    const double sr = o.sigma_range_m + o.sigma_range_per_m * t.range_m;
    const double sb = t.range_m * o.sigma_bearing_rad;
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(t.bearing_rad).toRotationMatrix();
    t.cov = rot * Eigen::Vector2d(sr * sr, sb * sb).asDiagonal() * rot.transpose();
    out.push_back(t);
  }
  return out;
}

LandmarkExtraction TreeExtractor::extract(const LaserScan& scan) {
  LandmarkExtraction e;
  e.kind = LandmarkKind::kTrees;
  e.trees = extract_tree_trunks(scan, options_);
  e.observations.reserve(e.trees.size());
  for (size_t k = 0; k < e.trees.size(); ++k) {
    const TreeTrunk& t = e.trees[k];
    LandmarkObservation ob;
    ob.z = {t.centre.x(), t.centre.y(), 0.0};
    ob.noise = Eigen::Matrix3d::Identity();
    ob.noise.topLeftCorner<2, 2>() = t.cov;
    ob.support = t.diameter_m;
    ob.source = static_cast<int>(k);
    e.observations.push_back(ob);
  }
  return e;
}

}  // namespace parkmap
