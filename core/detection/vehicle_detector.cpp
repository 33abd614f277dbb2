#include "core/detection/vehicle_detector.h"

#include "core/detection/attached_structure.h"
#include "core/detection/hidden_end.h"
#include "core/detection/overlap_resolution.h"
#include "core/detection/side_continuation.h"
#include "core/detection/vehicle_support.h"
#include "core/scan/clustering.h"
#include "core/scan/split_and_merge.h"

namespace parkmap {
namespace {

// Rejects `h` (accepted by stage 2) when the scan continues one of its segments' lines beyond
// the outer box by more than side_continuation_m (side_continuation.h), or when its segments run
// on into a long surface (attached_structure.h), or when a side's unseen rest is hidden by a
// surface touching it (hidden_end.h); records the first two measures.
void reject_structure_sides(VehicleHypothesis& h, const LaserScan& scan, const BeamEndpoints& beams,
                            const std::vector<Segment>& segments, const GatingOptions& gating,
                            const StructureOptions& structure) {
  const OrientedBox outer = h.box.scaled(gating.outer_ratio);
  reject_continued_sides(h, segments, structure, [&](const Segment& s) {
    return side_continuation_m(s, scan, beams, outer, structure);
  });
  if (!h.accepted) return;
  if (structure.attach_min_length_m > 0.0) {
    const Attachment a = attachment(h, segments, structure);
    h.attached_m = a.length_m;
    h.attached_segment = a.segment;
    h.attached_behind = a.behind;
    reject_attached(h, structure);
    if (!h.accepted) return;
  }
  reject_hidden_ends(h, segments, scan, beams, structure);
}

}  // namespace

VehicleDetector::VehicleDetector(const VehicleModelOptions& vehicle,
                                 const SegmentationOptions& segmentation,
                                 const HistogramOptions& histogram, const GatingOptions& gating,
                                 const StructureOptions& structure)
    : vehicle_(vehicle),
      segmentation_(segmentation),
      gating_(gating),
      structure_(structure),
      histogram_(vehicle, histogram) {}

Detection VehicleDetector::detect(const LaserScan& scan) {
  Detection d;
  d.t_s = scan.t_s;
  // Stage 1.1: clusters by the distance criterion, then split-and-merge segments.
  const std::vector<Eigen::Vector2d>& points = endpoints_.of(scan);
  BeamClusters clusters = cluster_beams(scan, points, segmentation_);
  d.clusters = std::move(clusters.clusters);
  d.beam_cluster = std::move(clusters.beam_cluster);
  d.segments = split_and_merge(scan, points, d.clusters, segmentation_);
  // Stage 1.2: the Bayesian pose histogram; its peaks are the hypotheses (3.1).
  const auto peaks = histogram_.build(d.segments, keep_histogram_ ? &d.histogram : nullptr);
  d.hypotheses.reserve(peaks.size());
  for (const auto& peak : peaks) {
    VehicleHypothesis h;
    h.box = OrientedBox{peak.pose, vehicle_.length_m, vehicle_.width_m};
    h.peak_pose = peak.pose;
    h.score = peak.log_value;
    // Stage 2: edge filtering and vehicle support (3.2, 3.3).
    gate_hypothesis(h, scan, d.segments, vehicle_, gating_);
    // Beyond the paper (issue 19): a side the scan continues past the box is structure.
    if (h.accepted) reject_structure_sides(h, scan, endpoints_, d.segments, gating_, structure_);
    d.hypotheses.push_back(std::move(h));
  }
  reject_overlapping(d.hypotheses, gating_);
  return d;
}

}  // namespace parkmap
