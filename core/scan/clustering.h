#pragma once
// Clustering of laser beams by a distance criterion (paper section 3, stage 1.1): consecutive
// valid beam endpoints belong to the same cluster while their distance stays below a
// range-adaptive gap, cluster_gap_base_m + cluster_gap_per_m * range.
#include <vector>

#include "core/detection/detection.h"
#include "core/scan/laser_scan.h"
#include "core/scan/segmentation_options.h"

namespace parkmap {

struct BeamClusters {
  std::vector<Cluster> clusters;  // in beam order; first/last beam are valid beams
  std::vector<int> beam_cluster;  // per beam: index into clusters, -1 for invalid beams
};

// Invalid beams (no return) are skipped: they neither join nor break a cluster, so a dark-paint
// dropout inside a car keeps the car in one cluster when its neighbours are close. The gap uses
// the smaller range of the two beams. Pure function.
BeamClusters cluster_beams(const LaserScan& scan, const SegmentationOptions& options);
// The same with the beams' endpoints given (points[i] == scan.point(i), see BeamEndpoints).
BeamClusters cluster_beams(const LaserScan& scan, const std::vector<Eigen::Vector2d>& points,
                           const SegmentationOptions& options);

}  // namespace parkmap
