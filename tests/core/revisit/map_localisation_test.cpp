// A later visit localised in a saved map (issue 20 item 1): two simulated visits of the garage
// (the same path on the same schedule; the second a revisit with churn 0.3 and its own scanner
// and odometry noise), the first run's surfaces as the saved structure. Known answers: the second
// run's path agrees with the first's at every scan (the saved frame), in any frame the saved map is
// moved to, and an unknown start is found, or refused where the map repeats.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/io/log_open.h"
#include "core/pipeline/pipeline.h"
#include "core/revisit/map_relocalisation.h"
#include "core/revisit/saved_map_structure.h"
#include "core/revisit/structure_points.h"
#include "core/sim/presets.h"
#include "core/sim/revisit.h"
#include "core/sim/simulated_log.h"
#include "core/sim/simulator.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

struct VisitRun {
  VehicleMap map;
  MapRefinement refinement;
  RefinementSteps steps;
};

VisitRun run(const std::string& log, std::shared_ptr<const SavedMapStructure> saved = nullptr) {
  Pipeline p{Params{}};
  if (saved) p.localise_in(saved);
  auto source = open_log(log);
  while (auto r = source->next()) p.step(r->scan, r->odometry);
  VisitRun out;
  out.map = p.build_map("", &out.refinement);
  out.steps = p.refinement_steps();
  return out;
}

// RMSE of the positions of two trajectories scan by scan (the same schedule), after moving `b`
// by `t`.
double rmse(const Trajectory& a, const Trajectory& b, const Pose2& t = Pose2()) {
  EXPECT_EQ(a.size(), b.size());
  double s = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    s += (a[i].pose.translation() - (t * b[i].pose).translation()).squaredNorm();
  return std::sqrt(s / double(std::max<size_t>(1, a.size())));
}

class MapLocalisationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::binary_dir() + "/map_localisation_test-" + std::to_string(::getpid());
    fs::create_directories(dir_);
    SimOptions o;
    o.scans = 500;
    const Layout layout = preset_layout("garage");
    const std::string truth1 = dir_ + "/v1.truth.json";
    write_simulated_log(layout, o, 1, log(1), truth1);
    const RevisitScene revisit = make_revisit(layout, Simulator::world_in_layout(layout, o),
                                              load_truth_file(truth1), {0.3, 1}, truth1);
    write_simulated_log(layout, o, 2, log(2), dir_ + "/v2.truth.json", "", &revisit);
    first_ = new VisitRun(run(log(1)));
    points_ = structure_points(first_->steps, first_->map.trajectory);
  }
  static void TearDownTestSuite() {
    delete first_;
    fs::remove_all(dir_);
  }
  static std::string log(int seed) { return dir_ + "/v" + std::to_string(seed) + ".log"; }
  static std::shared_ptr<const SavedMapStructure> saved(const std::optional<Pose2>& start,
                                                        const Pose2& moved = Pose2()) {
    std::vector<Eigen::Vector2d> p = points_;
    for (Eigen::Vector2d& q : p) q = moved.transform(q);
    return saved_map_structure(p, start, Params{}.scanmatch);
  }
  static inline std::string dir_;
  static inline VisitRun* first_ = nullptr;
  static inline std::vector<Eigen::Vector2d> points_;
};

TEST_F(MapLocalisationTest, TheSecondVisitFollowsTheSavedFrame) {
  ASSERT_GT(points_.size(), 1000u);
  const VisitRun alone = run(log(2));
  const VisitRun localised = run(log(2), saved(Pose2()));
  const MapRefinement& r = localised.refinement;
  ASSERT_TRUE(r.saved_map.has_value());
  ASSERT_TRUE(r.saved_map->transform.has_value());
  EXPECT_FALSE(r.saved_map->relocalised);
  EXPECT_GT(r.saved_map->localisation.priors.size(), 0.8 * r.saved_map->localisation.steps)
      << r.saved_map->localisation.priors.size();
  const double with = rmse(first_->map.trajectory, localised.map.trajectory);
  const double without = rmse(first_->map.trajectory, alone.map.trajectory);
  EXPECT_LT(with, 0.05) << "alone " << without;
  EXPECT_LT(with, without);
}

// The saved map moved to another frame: the run comes out in that frame, from the given start.
TEST_F(MapLocalisationTest, AGivenStartPlacesTheRunInAMovedMap) {
  const Pose2 moved(12.0, -7.5, 0.9);
  const VisitRun localised = run(log(2), saved(moved, moved));
  EXPECT_LT(rmse(localised.map.trajectory, first_->map.trajectory, moved), 0.05);
  // A start given 0.3 m and 3 deg off is pulled back by the matches.
  const Pose2 off = moved * Pose2(0.3, -0.2, 0.05);
  const VisitRun pulled = run(log(2), saved(off, moved));
  EXPECT_LT(rmse(pulled.map.trajectory, first_->map.trajectory, moved), 0.06);
}

TEST_F(MapLocalisationTest, AnUnknownStartIsFound) {
  const Pose2 moved(-20.0, 31.0, -2.2);
  const VisitRun found = run(log(2), saved(std::nullopt, moved));
  const MapRefinement& r = found.refinement;
  ASSERT_TRUE(r.saved_map.has_value());
  ASSERT_TRUE(r.saved_map->transform.has_value()) << r.saved_map->relocalisation.refused;
  EXPECT_TRUE(r.saved_map->relocalised);
  EXPECT_NEAR(r.saved_map->transform->x, moved.x, 0.1);
  EXPECT_NEAR(r.saved_map->transform->y, moved.y, 0.1);
  EXPECT_NEAR(angle_diff(r.saved_map->transform->theta, moved.theta), 0.0, 0.02);
  EXPECT_LT(rmse(found.map.trajectory, first_->map.trajectory, moved), 0.06);
}

// Two copies of the car park side by side: the start is in both, so it is refused, not guessed.
TEST_F(MapLocalisationTest, AnAmbiguousStartIsRefused) {
  std::vector<Eigen::Vector2d> twice = points_;
  for (const Eigen::Vector2d& q : points_) twice.push_back(q + Eigen::Vector2d(0.0, 60.0));
  const auto map = saved_map_structure(twice, std::nullopt, Params{}.scanmatch);
  Pipeline p{Params{}};
  p.localise_in(map);
  auto source = open_log(log(2));
  while (auto rec = source->next()) p.step(rec->scan, rec->odometry);
  MapRefinement r;
  p.build_map("", &r);
  ASSERT_TRUE(r.saved_map.has_value());
  EXPECT_FALSE(r.saved_map->transform.has_value());
  EXPECT_EQ(r.saved_map->relocalisation.refused, "ambiguous");
  EXPECT_GT(r.saved_map->relocalisation.alternative_score, 0.9 * r.saved_map->relocalisation.score);
}

TEST(SavedMapStructure, NeedsPoints) {
  EXPECT_THROW(saved_map_structure({}, Pose2(), ScanMatchOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace parkmap
