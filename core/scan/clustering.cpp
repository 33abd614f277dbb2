#include "core/scan/clustering.h"

#include <algorithm>

#include "core/scan/beam_endpoints.h"

namespace parkmap {

BeamClusters cluster_beams(const LaserScan& scan, const SegmentationOptions& options) {
  BeamEndpoints endpoints;
  return cluster_beams(scan, endpoints.of(scan), options);
}

BeamClusters cluster_beams(const LaserScan& scan, const std::vector<Eigen::Vector2d>& points,
                           const SegmentationOptions& options) {
  BeamClusters out;
  const int n = scan.size();
  out.beam_cluster.assign(static_cast<size_t>(n), -1);
  int prev = -1;  // previous valid beam
  Eigen::Vector2d prev_point;
  for (int i = 0; i < n; ++i) {
    if (!scan.is_valid(i)) continue;
    const Eigen::Vector2d& p = points[static_cast<size_t>(i)];
    bool join = false;
    if (prev >= 0) {
      const double r =
          std::min(scan.ranges_m[static_cast<size_t>(prev)], scan.ranges_m[static_cast<size_t>(i)]);
      join = (p - prev_point).norm() <= options.cluster_gap_base_m + options.cluster_gap_per_m * r;
    }
    if (join) {
      out.clusters.back().last_beam = i;
    } else {
      out.clusters.push_back({i, i});
    }
    out.beam_cluster[static_cast<size_t>(i)] = static_cast<int>(out.clusters.size()) - 1;
    prev = i;
    prev_point = p;
  }
  return out;
}

}  // namespace parkmap
