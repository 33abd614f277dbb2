#include "tests/app/studio/studio_test_helpers.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

#include "core/io/carmen_writer.h"

namespace parkmap::test {

namespace {
// Distance from `p` (inside the room) along direction `a` to the first wall.
double ray_to_walls(const Eigen::Vector2d& p, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = std::numeric_limits<double>::infinity();
  if (dx > 1e-12) t = std::min(t, (kRoomX1 - p.x()) / dx);
  if (dx < -1e-12) t = std::min(t, (kRoomX0 - p.x()) / dx);
  if (dy > 1e-12) t = std::min(t, (kRoomY1 - p.y()) / dy);
  if (dy < -1e-12) t = std::min(t, (kRoomY0 - p.y()) / dy);
  return t;
}
}  // namespace

ScanRecord room_record(int i) {
  ScanRecord r;
  const Pose2 robot(0.5 * i, 0.0, 0.02 * i);
  LaserScan& s = r.scan;
  s.t_s = 100.0 + 0.1 * i;
  s.angle_min_rad = -0.5 * kPi;
  s.angle_increment_rad = kPi / 180.0;
  s.max_range_m = 30.0;
  for (int b = 0; b <= 180; ++b) {
    const double a = robot.theta + s.angle_min_rad + s.angle_increment_rad * b;
    s.ranges_m.push_back(static_cast<float>(ray_to_walls(robot.translation(), a)));
  }
  s.mark_valid_by_range();
  r.odometry = Odometry{s.t_s, robot};
  return r;
}

void write_room_log(const std::string& path, int scans, const std::vector<int>& blank) {
  std::ofstream out(path);
  CarmenWriter w(out);
  w.comment("parkmap studio test: a robot driving through a rectangular room");
  for (int i = 0; i < scans; ++i) {
    ScanRecord r = room_record(i);
    if (std::find(blank.begin(), blank.end(), i) != blank.end()) {
      std::fill(r.scan.ranges_m.begin(), r.scan.ranges_m.end(),
                static_cast<float>(r.scan.max_range_m));
      r.scan.mark_valid_by_range();
    }
    w.write(r);
  }
  out.flush();
  w.check(path);
}

std::string temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  // The process id keeps apart the tests ctest runs at once (each test is its own process): a
  // suite's tests that share a name would otherwise empty each other's folder.
  const fs::path dir = fs::temp_directory_path() /
                       ("parkmap_studio_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace parkmap::test
