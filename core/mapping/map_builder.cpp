#include "core/mapping/map_builder.h"

#include <algorithm>
#include <cmath>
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
MergedLandmark combine(const std::vector<Member>& group) {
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
                                                      const MappingOptions& options) {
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
  // Step 1: group by landmark id.
  std::unordered_map<int, std::vector<Member>> groups;
  for (const auto& [w, map] : ordered) {
    map->for_each([&](const LandmarkKey&, const Landmark& lm) {
      groups[lm.id].push_back({w, &lm});
    });
  }
  std::vector<MergedLandmark> candidates;
  candidates.reserve(groups.size());
  for (const auto& [id, group] : groups) {
    MergedLandmark m = combine(group);
    if (m.weight >= options.min_group_weight && m.observations >= options.min_observations) {
      candidates.push_back(m);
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
  for (const MergedLandmark& m : candidates) {
    const OrientedBox box = box_of(m, shape);
    bool conflict = false;
    for (size_t k = 0; k < kept.size() && !conflict; ++k) {
      conflict = overlap_similarity(box, kept_boxes[k]) > options.conflict_overlap;
    }
    if (conflict) continue;
    kept.push_back(m);
    kept_boxes.push_back(box);
  }
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return kept;
}

std::vector<MapVehicle> to_map_vehicles(const std::vector<MergedLandmark>& merged,
                                        const VehicleModelOptions& vehicle) {
  std::vector<MapVehicle> out;
  out.reserve(merged.size());
  for (const MergedLandmark& m : merged) {
    MapVehicle v;
    v.id = m.id;
    v.pose = Pose2(m.mean.x(), m.mean.y(), 0.0);
    v.pose.theta = normalize_axis(m.mean.z());
    v.length_m = vehicle.length_m;
    v.width_m = vehicle.width_m;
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
