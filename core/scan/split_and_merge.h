#pragma once
// Classical split-and-merge line extraction with a least-squares refit (paper section 3,
// stage 1.1), run on each cluster of beams.
#include <vector>

#include "core/detection/detection.h"
#include "core/geometry/segment.h"
#include "core/scan/laser_scan.h"
#include "core/scan/segmentation_options.h"

namespace parkmap {

// Splits each cluster recursively at the point farthest from the chord while that distance
// exceeds split_distance_m (the split point ends one piece and starts the next, so an L-shaped
// car corner gives two segments meeting at the corner beam); then merges neighbouring pieces
// whose directions differ by less than merge_angle_rad (not checked when a piece has fewer
// than min_points points: its direction is noise) and whose joint total-least-squares fit
// keeps every point within merge_distance_m; then refits each piece by total least squares and
// takes the projections of its first and last points as endpoints. Pieces with fewer than
// min_points points or shorter than min_length_m are dropped. Segments are in the sensor frame,
// in beam order, with beam range and cluster index set. Pure function.
std::vector<Segment> split_and_merge(const LaserScan& scan, const std::vector<Cluster>& clusters,
                                     const SegmentationOptions& options);
// The same with the beams' endpoints given (points[i] == scan.point(i), see BeamEndpoints).
std::vector<Segment> split_and_merge(const LaserScan& scan,
                                     const std::vector<Eigen::Vector2d>& points,
                                     const std::vector<Cluster>& clusters,
                                     const SegmentationOptions& options);

}  // namespace parkmap
