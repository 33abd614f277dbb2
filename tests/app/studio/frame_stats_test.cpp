// The statistics panel's trajectory line scores the path on screen: with a pose graph solve
// shown, the robot where the solve puts it (graph_path_error_m), beside the filter's mean path.
#include "app/studio/frame_stats.h"

#include <gtest/gtest.h>

#include <memory>

namespace parkmap::studio {
namespace {

StudioFrame frame_at(double t_s, const Pose2& robot) {
  StudioFrame f;
  auto truth = std::make_shared<Truth>();
  truth->trajectory = {{10.0, Pose2(0.0, 0.0, 0.0)}, {11.0, Pose2(2.0, 0.0, 0.0)}};
  f.truth = truth;
  f.t_s = t_s;
  f.robot_world = robot;
  return f;
}

TEST(FrameStatsGraphPath, TheCorrectedRobotPoseAgainstTheTruth) {
  // Halfway the truth is at (1, 0): the corrected robot at (1, 0.25) is 0.25 m off.
  StudioFrame f = frame_at(10.5, Pose2(1.0, 0.25, 0.0));
  EXPECT_EQ(graph_path_error_m(f), -1.0);  // the filter's own merge on screen: no graph path
  f.online = std::make_shared<OnlineMap>();
  EXPECT_NEAR(graph_path_error_m(f), 0.25, 1e-12);
  f.t_s = 30.0;  // no truth pose then
  EXPECT_EQ(graph_path_error_m(f), -1.0);
  f.truth = nullptr;
  EXPECT_EQ(graph_path_error_m(f), -1.0);
}

TEST(FrameStatsGraphPath, TheFinalMapsPathAtTheLastScan) {
  StudioFrame f = frame_at(11.0, Pose2(5.0, 5.0, 0.0));  // the filter's mean pose, far off
  f.map_trajectory = std::make_shared<Trajectory>(Trajectory{{11.0, Pose2(2.0, 0.4, 0.0)}});
  EXPECT_NEAR(graph_path_error_m(f), 0.4, 1e-12);
}

}  // namespace
}  // namespace parkmap::studio
