#include "core/mapping/map_rebuild.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/angle.h"
#include "core/mapping/map_builder.h"
#include "core/mapping/refinement_association.h"
#include "core/mapping/similarity.h"
#include "core/mapping/vehicle_size_estimate.h"

namespace parkmap {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Observations of one place that matched no map vehicle: their running mean (axes as doubled
// angles), sizes and sightings.
struct ObservationCluster {
  double x = 0.0, y = 0.0, c = 0.0, s = 0.0;
  int n = 0;
  int steps = 0;              // distinct steps among them
  int last_step = -1;         // the step of the latest (observations come in step order)
  SizeSamples length;         // the measured lengths
  Mat3 noise = Mat3::Zero();  // sum of the observations' noise, world frame
  double first_s = 0.0, last_s = 0.0;

  Pose2 mean() const {
    const double k = 1.0 / static_cast<double>(n);
    return Pose2(x * k, y * k, normalize_axis(0.5 * std::atan2(s, c)));
  }
  void add(const Pose2& w, const RefinementObservation& ob, const Mat3& world_noise, int step,
           double t_s) {
    x += w.x;
    y += w.y;
    c += std::cos(2.0 * w.theta);
    s += std::sin(2.0 * w.theta);
    if (n == 0) first_s = t_s;
    last_s = t_s;
    ++n;
    if (step != last_step) ++steps, last_step = step;
    if (ob.length_measured) length.add(ob.length_m);
    noise += world_noise;
  }
};

// A box of the model's shape at `pose`: the shape the filter's landmarks have, so that the
// same-place gate compares places, not the views' partial lengths.
OrientedBox model_box(const Pose2& pose, const VehicleModelOptions& model) {
  return {pose, model.length_m, model.width_m};
}

}  // namespace

MapRebuild rebuild_map(const RefinementSteps& steps, const std::vector<Pose2>& step_poses,
                       const std::vector<double>& step_times_s,
                       const std::vector<MapVehicle>& vehicles,
                       const std::vector<double>& vehicle_lengths, const MappingOptions& options,
                       const VehicleModelOptions& model) {
  MapRebuild out;
  if (steps.size() != step_poses.size() || steps.size() != step_times_s.size()) {
    out.vehicles = vehicles;
    for (size_t j = 0; j < vehicles.size(); ++j) out.from.push_back(static_cast<int>(j));
    return out;
  }
  std::vector<Pose2> places;
  places.reserve(vehicles.size());
  for (const MapVehicle& v : vehicles) places.push_back(v.pose);
  std::vector<int> support(vehicles.size(), 0);
  std::vector<ObservationCluster> clusters;
  const double diag = std::hypot(model.length_m, model.width_m);
  for (size_t i = 0; i < steps.size(); ++i) {
    const Pose2 sensor = step_poses[i] * steps[i]->sensor_in_robot;
    Mat3 rot = Mat3::Identity();
    rot.topLeftCorner<2, 2>() = sensor.rotation();
    for (const RefinementObservation& ob : steps[i]->observations) {
      // The association of the refinement (refinement_association.h).
      const int best_j =
          nearest_vehicle(sensor, ob, places, vehicle_lengths, options.refine_gate_chi2);
      if (best_j >= 0) {
        ++support[static_cast<size_t>(best_j)];
        continue;
      }
      ++out.unassociated;
      const Pose2 w = sensor * Pose2(ob.z.x(), ob.z.y(), ob.z.z());
      const OrientedBox box = model_box(w, model);
      double best_sim = options.similarity_threshold;
      ObservationCluster* into = nullptr;
      for (ObservationCluster& cl : clusters) {
        const OrientedBox other = model_box(cl.mean(), model);
        if (!may_overlap(box, diag, other, diag)) continue;
        const double sim = similarity(box, other);
        if (sim > best_sim) best_sim = sim, into = &cl;
      }
      if (!into) into = &clusters.emplace_back();
      into->add(w, ob, rot * ob.noise * rot.transpose(), static_cast<int>(i), step_times_s[i]);
    }
  }
  std::vector<OrientedBox> boxes;
  int next_id = 0;
  for (size_t j = 0; j < vehicles.size(); ++j) {
    next_id = std::max(next_id, vehicles[j].id + 1);
    if (support[j] == 0) {
      ++out.dropped;
      continue;
    }
    out.vehicles.push_back(vehicles[j]);
    out.from.push_back(static_cast<int>(j));
    boxes.push_back(model_box(vehicles[j].pose, model));
  }
  // The best seen first: of two conflicting clusters the one more steps saw stays.
  std::vector<const ObservationCluster*> order;
  for (const ObservationCluster& cl : clusters)
    if (cl.steps >= options.min_observations) order.push_back(&cl);
  std::stable_sort(
      order.begin(), order.end(),
      [](const ObservationCluster* a, const ObservationCluster* b) { return a->steps > b->steps; });
  for (const ObservationCluster* cl : order) {
    const Pose2 pose = cl->mean();
    const OrientedBox box = model_box(pose, model);
    const bool conflict = std::any_of(boxes.begin(), boxes.end(), [&](const OrientedBox& b) {
      return may_overlap(box, diag, b, diag) &&
             overlap_similarity(box, b) > options.conflict_overlap;
    });
    if (conflict) continue;
    boxes.push_back(box);
    MapVehicle v;
    v.id = next_id++;
    v.pose = pose;
    const VehicleSizeEstimate size = options.measured_size
                                         ? estimate_vehicle_size(cl->length, {}, model)
                                         : estimate_vehicle_size({}, {}, model);
    set_size(v, size);
    // The mean's covariance if the views were independent.
    v.cov = cl->noise / (static_cast<double>(cl->n) * static_cast<double>(cl->n));
    v.observations = cl->steps;
    v.first_seen_s = cl->first_s;
    v.last_seen_s = cl->last_s;
    out.vehicles.push_back(v);
    out.from.push_back(-1);
    ++out.added;
  }
  return out;
}

}  // namespace parkmap
