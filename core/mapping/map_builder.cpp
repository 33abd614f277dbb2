#include "core/mapping/map_builder.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <unordered_map>

#include "core/geometry/angle.h"
#include "core/mapping/similarity.h"

namespace parkmap {
namespace {

struct Member {
  double weight;
  const Landmark* lm;
};

// Step 2: one landmark out of the group's estimates.
MergedLandmark combine(std::span<const Member> group) {
  MergedLandmark m;
  const Landmark& first = *group.front().lm;
  m.id = first.id;
  m.dim = first.dim;
  m.first_seen_s = first.first_seen_s;
  m.last_seen_s = first.last_seen_s;
  double w_total = 0.0, x = 0.0, y = 0.0, s2 = 0.0, c2 = 0.0, best_w = -1.0;
  // Map versions share unchanged landmarks (the same node), and consecutive versions mostly
  // hold the same one: its doubled angle's sin/cos is computed once per run of members (this
  // sincos was the largest caller of sincos in a long run, session 6 of tests/bench/profile.md).
  const Landmark* trig_of = nullptr;
  double sin2 = 0.0, cos2 = 0.0;
  for (const Member& e : group) {
    w_total += e.weight;
    x += e.weight * e.lm->mean.x();
    y += e.weight * e.lm->mean.y();
    // Axes are directions modulo pi: average the doubled angle on the circle.
    if (e.lm != trig_of) {
      trig_of = e.lm;
      sin2 = std::sin(2.0 * e.lm->mean.z());
      cos2 = std::cos(2.0 * e.lm->mean.z());
    }
    s2 += e.weight * sin2;
    c2 += e.weight * cos2;
    m.support = std::max(m.support, e.lm->support);
    m.first_seen_s = std::min(m.first_seen_s, e.lm->first_seen_s);
    m.last_seen_s = std::max(m.last_seen_s, e.lm->last_seen_s);
    if (e.weight > best_w) {
      best_w = e.weight;
      m.observations = e.lm->observations;
      m.log_odds = e.lm->log_odds;
      m.length = {e.lm->length_m, e.lm->length_m2, e.lm->length_samples};
      m.width = {e.lm->width_m, e.lm->width_m2, e.lm->width_samples};
    }
  }
  m.weight = w_total;
  m.particles = static_cast<int>(group.size());
  const double inv = w_total > 0.0 ? 1.0 / w_total : 0.0;
  m.mean = {x * inv, y * inv, m.dim == 3 ? normalize_axis(0.5 * std::atan2(s2, c2)) : 0.0};
  for (const Member& e : group) {
    Eigen::Vector3d d(e.lm->mean.x() - m.mean.x(), e.lm->mean.y() - m.mean.y(),
                      m.dim == 3 ? axis_diff(e.lm->mean.z(), m.mean.z()) : 0.0);
    m.cov += e.weight * inv * (e.lm->cov + d * d.transpose());
  }
  return m;
}

OrientedBox box_of(const MergedLandmark& m, const LandmarkShape& shape) {
  return {Pose2(m.mean.x(), m.mean.y(), m.dim == 3 ? m.mean.z() : 0.0), shape.length_m,
          shape.width_m};
}

}  // namespace

std::vector<MergedLandmark> merge_particle_hypotheses(const std::vector<Particle>& particles,
                                                      const LandmarkShape& shape,
                                                      const MappingOptions& options,
                                                      const Confirmations* confirmed) {
  // Particles sharing a map version (copies from resampling not yet updated) count once, with
  // their summed weight; versions are kept in the order of their first particle, so that the
  // groups' member order (and hence every floating-point sum) is reproducible.
  std::unordered_map<const void*, size_t> index_of;
  std::vector<std::pair<double, const LandmarkMap*>> ordered;
  for (const auto& p : particles) {
    auto [it, inserted] = index_of.emplace(p.landmarks.version_id(), ordered.size());
    if (inserted) ordered.push_back({0.0, &p.landmarks});
    ordered[it->second].first += std::exp(p.log_weight);
  }
  // Step 1: group by landmark id, each group's members in version order (the order of its
  // sums). A stable counting sort by id instead of a hash map of vectors: the same groups
  // without an allocation per group (session 6 of tests/bench/profile.md); the order of the
  // groups does not matter, the candidates are sorted by a total order below.
  // Scratch kept per thread: a fresh ~0.5 MB list per merge is mmap'd and page-faulted anew.
  thread_local std::vector<std::pair<int, Member>> visited;
  thread_local std::vector<Member> members;
  thread_local std::vector<size_t> start, next;
  visited.clear();
  for (const auto& [w, map] : ordered) {
    map->for_each([&](const LandmarkKey&, const Landmark& lm) {
      visited.push_back({lm.id, {w, &lm}});
    });
  }
  std::vector<MergedLandmark> candidates;
  if (!visited.empty()) {
    const auto [lo, hi] =
        std::minmax_element(visited.begin(), visited.end(),
                            [](const auto& a, const auto& b) { return a.first < b.first; });
    const int id0 = lo->first;
    start.assign(static_cast<size_t>(hi->first - id0) + 2, 0);
    for (const auto& v : visited) ++start[static_cast<size_t>(v.first - id0) + 1];
    for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    members.resize(visited.size());
    next.assign(start.begin(), start.end() - 1);
    for (const auto& v : visited) members[next[static_cast<size_t>(v.first - id0)]++] = v.second;
    for (size_t g = 0; g + 1 < start.size(); ++g) {
      if (start[g + 1] == start[g]) continue;
      MergedLandmark m =
          combine(std::span<const Member>(members).subspan(start[g], start[g + 1] - start[g]));
      const int seen =
          m.observations + (confirmed && options.confirmations_per_observation > 0
                                ? confirmed->of(m.id) / options.confirmations_per_observation
                                : 0);
      if (m.weight >= options.min_group_weight && seen >= options.min_observations) {
        candidates.push_back(m);
      }
    }
  }
  // Step 3: the most likely of conflicting groups wins.
  std::sort(candidates.begin(), candidates.end(),
            [](const MergedLandmark& a, const MergedLandmark& b) {
              if (a.weight != b.weight) return a.weight > b.weight;
              if (a.observations != b.observations) return a.observations > b.observations;
              return a.id < b.id;
            });
  std::vector<MergedLandmark> kept;
  std::vector<OrientedBox> kept_boxes;
  // Every box has the landmark shape: its diagonal once for the cheap reach test (may_overlap),
  // which decides most pairs of this quadratic loop (f = 0 cannot exceed a threshold >= 0).
  const double diag = std::hypot(shape.length_m, shape.width_m);
  for (const MergedLandmark& m : candidates) {
    const OrientedBox box = box_of(m, shape);
    bool conflict = false;
    for (size_t k = 0; k < kept.size() && !conflict; ++k) {
      if (options.conflict_overlap >= 0.0 && !may_overlap(box, diag, kept_boxes[k], diag)) continue;
      conflict = overlap_similarity(box, kept_boxes[k]) > options.conflict_overlap;
    }
    if (conflict) continue;
    kept.push_back(m);
    kept_boxes.push_back(box);
  }
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return kept;
}

void set_size(MapVehicle& v, const VehicleSizeEstimate& size) {
  v.length_m = size.length_m;
  v.width_m = size.width_m;
  v.length_std_m = size.length_std_m;
  v.width_std_m = size.width_std_m;
  v.length_measured = size.length_measured;
  v.width_measured = size.width_measured;
  v.size_class = size.size_class;
}

std::vector<MapVehicle> to_map_vehicles(const std::vector<MergedLandmark>& merged,
                                        const VehicleModelOptions& vehicle, bool measured_size,
                                        const VanPrior& van) {
  std::vector<MapVehicle> out;
  out.reserve(merged.size());
  for (const MergedLandmark& m : merged) {
    MapVehicle v;
    v.id = m.id;
    v.pose = Pose2(m.mean.x(), m.mean.y(), 0.0);
    v.pose.theta = normalize_axis(m.mean.z());
    // Its own size where it was measured (issue 19 part 2), the model's otherwise.
    const VehicleSizeEstimate size = measured_size
                                         ? estimate_vehicle_size(m.length, m.width, vehicle, van)
                                         : estimate_vehicle_size({}, {}, vehicle);
    set_size(v, size);
    v.cov = m.cov;
    v.support = m.support;
    v.observations = m.observations;
    v.first_seen_s = m.first_seen_s;
    v.last_seen_s = m.last_seen_s;
    out.push_back(v);
  }
  return out;
}

}  // namespace parkmap
