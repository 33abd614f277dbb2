#include "core/scan/split_and_merge.h"

#include <span>

#include "core/geometry/angle.h"
#include "core/scan/beam_endpoints.h"
#include "core/scan/line_fit.h"

namespace parkmap {
namespace {

struct Piece {
  int first = 0;  // indices into the cluster's point array, inclusive
  int last = 0;
};

std::span<const Eigen::Vector2d> span_of(const std::vector<Eigen::Vector2d>& pts, const Piece& p) {
  return {pts.data() + p.first, static_cast<size_t>(p.last - p.first + 1)};
}

// Split step: depth first, left piece before right piece, so pieces come out in beam order.
void split(const std::vector<Eigen::Vector2d>& pts, Piece piece, double split_distance_m,
           std::vector<Piece>& out) {
  if (piece.last - piece.first >= 2) {
    const ChordDeviation dev = max_chord_deviation(pts, piece.first, piece.last);
    if (dev.distance_m > split_distance_m) {
      split(pts, {piece.first, dev.index}, split_distance_m, out);
      split(pts, {dev.index, piece.last}, split_distance_m, out);
      return;
    }
  }
  out.push_back(piece);
}

// Merge step: joins neighbours (sharing their split point) while the joint fit stays straight.
void merge(const std::vector<Eigen::Vector2d>& pts, const SegmentationOptions& options,
           std::vector<Piece>& pieces) {
  bool merged = true;
  while (merged && pieces.size() > 1) {
    merged = false;
    for (size_t i = 0; i + 1 < pieces.size(); ++i) {
      const Piece& p = pieces[i];
      const Piece& q = pieces[i + 1];
      if (p.last != q.first) continue;  // not adjacent
      // The direction of a piece shorter than min_points is noise (a step across a bump, a
      // mixed pixel): such pieces are judged by the joint residual alone.
      const bool directions_known =
          p.last - p.first + 1 >= options.min_points && q.last - q.first + 1 >= options.min_points;
      if (directions_known) {
        const LineFit fp = fit_line(span_of(pts, p));
        const LineFit fq = fit_line(span_of(pts, q));
        const double dir_p = std::atan2(fp.direction.y(), fp.direction.x());
        const double dir_q = std::atan2(fq.direction.y(), fq.direction.x());
        if (std::abs(axis_diff(dir_p, dir_q)) >= options.merge_angle_rad) continue;
      }
      const Piece joint{p.first, q.last};
      if (fit_line(span_of(pts, joint)).max_residual_m > options.merge_distance_m) continue;
      pieces[i] = joint;
      pieces.erase(pieces.begin() + static_cast<long>(i) + 1);
      merged = true;
    }
  }
}

}  // namespace

std::vector<Segment> split_and_merge(const LaserScan& scan, const std::vector<Cluster>& clusters,
                                     const SegmentationOptions& options) {
  BeamEndpoints endpoints;
  return split_and_merge(scan, endpoints.of(scan), clusters, options);
}

std::vector<Segment> split_and_merge(const LaserScan& scan,
                                     const std::vector<Eigen::Vector2d>& points,
                                     const std::vector<Cluster>& clusters,
                                     const SegmentationOptions& options) {
  std::vector<Segment> segments;
  std::vector<Eigen::Vector2d> pts;
  std::vector<int> beams;
  std::vector<Piece> pieces;
  for (size_t c = 0; c < clusters.size(); ++c) {
    pts.clear();
    beams.clear();
    for (int i = clusters[c].first_beam; i <= clusters[c].last_beam; ++i) {
      if (!scan.is_valid(i)) continue;
      pts.push_back(points[static_cast<size_t>(i)]);
      beams.push_back(i);
    }
    if (static_cast<int>(pts.size()) < std::max(2, options.min_points)) continue;
    pieces.clear();
    split(pts, {0, static_cast<int>(pts.size()) - 1}, options.split_distance_m, pieces);
    merge(pts, options, pieces);
    for (const Piece& p : pieces) {
      if (p.last - p.first + 1 < options.min_points) continue;
      const LineFit fit = fit_line(span_of(pts, p));
      Segment s;
      s.a = fit.project(pts[static_cast<size_t>(p.first)]);
      s.b = fit.project(pts[static_cast<size_t>(p.last)]);
      if (s.length() < options.min_length_m) continue;
      s.first_beam = beams[static_cast<size_t>(p.first)];
      s.last_beam = beams[static_cast<size_t>(p.last)];
      s.cluster = static_cast<int>(c);
      segments.push_back(s);
    }
  }
  return segments;
}

}  // namespace parkmap
