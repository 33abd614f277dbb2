#include "core/detection/edge_filter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace parkmap {
namespace {

// Liang-Barsky: the parameter interval [t0, t1] of p + t d (t in [0, 1]) inside the centred
// axis-aligned rectangle |x| <= hx, |y| <= hy. Returns false when empty.
bool clip_interval(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double hx, double hy,
                   double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double q[4] = {p.x() + hx, hx - p.x(), p.y() + hy, hy - p.y()};
  const double dd[4] = {-d.x(), d.x(), -d.y(), d.y()};
  for (int i = 0; i < 4; ++i) {
    if (dd[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / dd[i];
    if (dd[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  return t0 < t1;
}

// 0, 1 or 2 pieces, held in place (no allocation per segment and hypothesis).
struct Pieces {
  std::array<Segment, 2> piece;
  int n = 0;
  const Segment* begin() const { return piece.data(); }
  const Segment* end() const { return piece.data() + n; }
  bool empty() const { return n == 0; }
};

Pieces clip_pieces(const Segment& s, const PoseFrame& frame, const OrientedBox& inner,
                   const OrientedBox& outer) {
  Pieces out;
  const Eigen::Vector2d p = frame.inverse_transform(s.a);
  const Eigen::Vector2d d = frame.inverse_transform(s.b) - p;
  double t0, t1;
  if (!clip_interval(p, d, 0.5 * outer.length_m, 0.5 * outer.width_m, t0, t1)) return out;
  double u0, u1;
  const bool crosses_inner = clip_interval(p, d, 0.5 * inner.length_m, 0.5 * inner.width_m, u0, u1);
  auto emit = [&](double from, double to) {
    if (to - from <= 1e-9) return;
    Segment& piece = out.piece[static_cast<size_t>(out.n++)];
    piece = s;
    piece.a = s.a + from * (s.b - s.a);
    piece.b = s.a + to * (s.b - s.a);
  };
  if (!crosses_inner) {
    emit(t0, t1);
  } else {
    emit(t0, std::min(t1, u0));
    emit(std::max(t0, u1), t1);
  }
  return out;
}

}  // namespace

double mean_point_spacing(const Segment& s) {
  if (s.first_beam < 0 || s.last_beam < 0) return 0.0;
  return s.length() / std::max(1, s.last_beam - s.first_beam);
}

std::vector<Segment> clip_between_boxes(const Segment& s, const OrientedBox& inner,
                                        const OrientedBox& outer) {
  const Pieces pieces = clip_pieces(s, PoseFrame(outer.pose), inner, outer);
  return {pieces.begin(), pieces.end()};
}

FilteredEdges filter_edges(const std::vector<Segment>& segments, const OrientedBox& inner,
                           const OrientedBox& outer, const GatingOptions& options) {
  struct Candidate {
    int segment;
    Pieces pieces;
    bool kept = false;
  };
  // The outer box's cos/sin once per hypothesis, not once per segment (clip_between_boxes was
  // the largest single caller of sincos in the profile of session 6).
  const PoseFrame frame(outer.pose);
  std::vector<Candidate> cands;
  int seed = -1;
  double seed_range = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < segments.size(); ++i) {
    // A sparse segment is no evidence of a continuous side: at grazing incidence, hits metres
    // apart bridge the gap between two parked cars' fronts and read as one long side.
    if (options.max_point_spacing_m > 0.0 &&
        mean_point_spacing(segments[i]) > options.max_point_spacing_m) {
      continue;
    }
    const Pieces pieces = clip_pieces(segments[i], frame, inner, outer);
    if (pieces.empty()) continue;
    // A segment mostly outside the valid area belongs to something else (a wall running past,
    // the long side of a car hypothesised the other way round): it is not an edge of this
    // hypothesis, even if a part of it crosses the area.
    double inside = 0.0;
    for (const auto& p : pieces) inside += p.length();
    if (inside < options.min_inside_fraction * segments[i].length()) continue;
    for (const auto& p : pieces) {
      const double r = std::min(p.a.norm(), p.b.norm());
      if (r < seed_range) {
        seed_range = r;
        seed = static_cast<int>(cands.size());
      }
    }
    cands.push_back({static_cast<int>(i), pieces});
  }
  FilteredEdges out;
  if (seed < 0) return out;
  const double join2 = options.endpoint_join_m * options.endpoint_join_m;
  auto close = [&](const Candidate& a, const Candidate& b) {
    for (const auto& p : a.pieces) {
      for (const auto& q : b.pieces) {
        for (const auto* e : {&p.a, &p.b}) {
          if ((*e - q.a).squaredNorm() <= join2 || (*e - q.b).squaredNorm() <= join2) return true;
        }
      }
    }
    return false;
  };
  // Breadth-first growth from the seed: each kept segment is tried against every other.
  std::vector<int> order{seed};
  cands[static_cast<size_t>(seed)].kept = true;
  for (size_t k = 0; k < order.size(); ++k) {
    const Candidate& cur = cands[static_cast<size_t>(order[k])];
    for (size_t j = 0; j < cands.size(); ++j) {
      if (cands[j].kept || !close(cur, cands[j])) continue;
      cands[j].kept = true;
      order.push_back(static_cast<int>(j));
    }
  }
  for (const Candidate& c : cands) {
    if (c.kept) continue;
    for (const auto& p : c.pieces) out.unconnected_m += p.length();
  }
  for (int k : order) {
    const Candidate& c = cands[static_cast<size_t>(k)];
    out.segments.push_back(c.segment);
    out.pieces.insert(out.pieces.end(), c.pieces.begin(), c.pieces.end());
  }
  return out;
}

}  // namespace parkmap
