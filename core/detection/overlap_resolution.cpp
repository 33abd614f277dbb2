#include "core/detection/overlap_resolution.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/geometry/box_intersection.h"

namespace parkmap {

double box_overlap(const OrientedBox& p, const OrientedBox& q) {
  if (!may_overlap(p, std::hypot(p.length_m, p.width_m), q, std::hypot(q.length_m, q.width_m)))
    return 0.0;
  const double inter = box_intersection_area(p, q);
  return 2.0 * inter / (p.area() + q.area());
}

namespace {

using Graph = std::vector<std::vector<size_t>>;

bool in_conflict(const Graph& g, size_t a, size_t b) {
  return std::find(g[a].begin(), g[a].end(), b) != g[a].end();
}

// Maximum-weight independent set of `members` in `g`: exact for up to 16 members, greedy in the
// given order beyond. `members` come in preference order; among equal totals the set holding the
// earliest member that the other lacks wins.
std::vector<bool> best_independent_set(const std::vector<size_t>& members,
                                       const std::vector<double>& weight, const Graph& g) {
  const size_t m = members.size();
  std::vector<bool> chosen(m, false);
  if (m > 16) {
    for (size_t i = 0; i < m; ++i) {
      chosen[i] = true;
      for (size_t j = 0; j < i; ++j) {
        if (chosen[j] && in_conflict(g, members[i], members[j])) chosen[i] = false;
      }
    }
    return chosen;
  }
  double best = -1.0;
  uint32_t best_set = 0;
  for (uint32_t set = 1; set < (1u << m); ++set) {
    double total = 0.0;
    bool ok = true;
    for (size_t i = 0; i < m && ok; ++i) {
      if (!(set >> i & 1u)) continue;
      total += weight[members[i]];
      for (size_t j = i + 1; j < m && ok; ++j) {
        ok = !((set >> j & 1u) && in_conflict(g, members[i], members[j]));
      }
    }
    if (!ok) continue;
    bool take = total > best + 1e-12;
    if (!take && total > best - 1e-12) {
      const uint32_t diff = set ^ best_set;
      take = (set & diff & (~diff + 1u)) != 0;  // lowest differing member is in `set`
    }
    if (take) {
      best = total;
      best_set = set;
    }
  }
  for (size_t i = 0; i < m; ++i) chosen[i] = best_set >> i & 1u;
  return chosen;
}

}  // namespace

void reject_overlapping(std::vector<VehicleHypothesis>& hypotheses, const GatingOptions& options) {
  std::vector<size_t> acc;
  for (size_t i = 0; i < hypotheses.size(); ++i) {
    if (hypotheses[i].accepted) acc.push_back(i);
  }
  const size_t n = acc.size();
  auto H = [&](size_t a) -> VehicleHypothesis& { return hypotheses[acc[a]]; };
  Graph conflicts(n);
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = a + 1; b < n; ++b) {
      if (box_overlap(H(a).box, H(b).box) > options.max_overlap) {
        conflicts[a].push_back(b);
        conflicts[b].push_back(a);
      }
    }
  }
  // 1. Free space.
  std::vector<bool> out(n, false);
  for (size_t a = 0; a < n; ++a) {
    for (size_t b : conflicts[a]) {
      out[a] = out[a] || H(a).no_return_beams >= H(b).no_return_beams + options.no_return_margin;
      out[a] =
          out[a] || (options.prefer_centre_in_view && !H(a).centre_in_view && H(b).centre_in_view);
    }
  }
  Graph live(n);  // conflicts among the hypotheses still in
  for (size_t a = 0; a < n; ++a) {
    if (out[a]) continue;
    for (size_t b : conflicts[a]) {
      if (!out[b]) live[a].push_back(b);
    }
  }
  // 2. Maximum total support on each connected group.
  std::vector<double> weight(n);
  for (size_t a = 0; a < n; ++a) weight[a] = H(a).support;
  std::vector<bool> keep(n, true), visited(n, false);
  for (size_t start = 0; start < n; ++start) {
    if (visited[start] || out[start] || live[start].empty()) continue;
    std::vector<size_t> members{start};
    visited[start] = true;
    for (size_t k = 0; k < members.size(); ++k) {
      for (size_t o : live[members[k]]) {
        if (!visited[o]) {
          visited[o] = true;
          members.push_back(o);
        }
      }
    }
    std::sort(members.begin(), members.end(), [&](size_t a, size_t b) {
      if (H(a).support != H(b).support) return H(a).support > H(b).support;
      return H(a).score > H(b).score;
    });
    const std::vector<bool> chosen = best_independent_set(members, weight, live);
    for (size_t i = 0; i < members.size(); ++i) keep[members[i]] = chosen[i];
  }
  // 3. Ambiguity: a loser that only one kept hypothesis beat, and barely.
  std::vector<bool> ambiguous(n, false);
  for (size_t r = 0; r < n; ++r) {
    if (out[r] || keep[r]) continue;
    size_t winners = 0, w = 0;
    for (size_t b : live[r]) {
      if (keep[b]) ++winners, w = b;
    }
    if (winners == 1 && H(r).support >= (1.0 - options.ambiguity_margin) * H(w).support) {
      ambiguous[w] = true;
    }
  }
  for (size_t a = 0; a < n; ++a) {
    if (out[a] || !keep[a]) {
      H(a).accepted = false;
      H(a).reason = RejectReason::kOverlapsBetter;
    } else if (ambiguous[a]) {
      H(a).accepted = false;
      H(a).reason = RejectReason::kAmbiguous;
    }
  }
}

}  // namespace parkmap
