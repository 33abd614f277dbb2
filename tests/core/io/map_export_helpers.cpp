#include "tests/core/io/map_export_helpers.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <sstream>

#include "core/io/diagnostic.h"

namespace parkmap::test {

VehicleMap sample_map() {
  VehicleMap map;
  auto vehicle = [](int id, double x, double y, double theta, double l, double w) {
    MapVehicle v;
    v.id = id;
    v.pose = Pose2(x, y, theta);
    v.length_m = l;
    v.width_m = w;
    v.cov << 0.04, 0.001, 0.0005, 0.001, 0.09, -0.002, 0.0005, -0.002, 0.0025;
    v.support = 0.5 + 0.01 * id;
    v.observations = 2 * id;
    v.first_seen_s = 0.25 * id;
    v.last_seen_s = 1.5 * id + 0.1;
    return v;
  };
  map.vehicles = {vehicle(3, 10.0, 5.0, 0.0, 4.5, 1.8), vehicle(8, -5.0, -8.0, kPi / 2.0, 4.5, 1.8),
                  vehicle(12, 4.0, -3.0, kPi / 4.0, 4.0, 2.0)};
  int k = 0;
  for (int i = 0; i <= 15; ++i) map.trajectory.push_back({0.5 * k++, Pose2(i, 0.0, 0.0)});
  for (int j = 1; j <= 8; ++j) map.trajectory.push_back({0.5 * k++, Pose2(15.0, j, kPi / 2.0)});
  map.source_log = "sample & <test>.log";
  map.source_scans = 25;
  return map;
}

VehicleMap sample_tree_map() {
  VehicleMap map;
  auto tree = [](int id, double x, double y, double diameter, Eigen::Matrix2d cov) {
    MapTree t;
    t.id = id;
    t.position = {x, y};
    t.diameter_m = diameter;
    t.cov = cov;
    t.observations = id + 8;
    t.first_seen_s = 0.5 * id;
    t.last_seen_s = 2.0 * id + 0.25;
    return t;
  };
  Eigen::Matrix2d c1, c4, c7;
  c1 << 0.04, 0.0, 0.0, 0.01;
  c4 << 0.09, 0.03, 0.03, 0.05;
  c7 = 0.0025 * Eigen::Matrix2d::Identity();
  map.trees = {tree(1, 2.0, 3.0, 0.6, c1), tree(4, -6.0, -2.0, 0.1, c4),
               tree(7, 12.5, 7.0, 1.2, c7)};
  for (int i = 0; i <= 10; ++i) map.trajectory.push_back({double(i), Pose2(i, 0.0, 0.0)});
  map.params.pipeline.landmarks = 1;
  map.source_log = "park.log";
  map.source_scans = 11;
  return map;
}

ScratchDir::ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name =
      std::string("parkmap-") + (info ? info->name() : "test") + "-" + std::to_string(::getpid());
  path_ = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::vector<std::string> ScratchDir::entries() const {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(path_)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

namespace {

// Limits the size of any file this process writes (EFBIG instead of SIGXFSZ) while alive.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

}  // namespace

void expect_atomic_write_failures(const std::function<void(const std::string&)>& export_to,
                                  const std::string& file_name) {
  ScratchDir dir;
  // 1. The parent of the target is a regular file: even root cannot create it.
  const std::string blocker = dir.file("not-a-folder");
  write_text_file(blocker, "x");
  const std::string impossible = blocker + "/" + file_name;
  try {
    export_to(impossible);
    ADD_FAILURE() << "writing " << impossible << " should fail";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(impossible), std::string::npos) << e.what();
  }
  // 2. The write itself fails half-way over an existing file.
  const std::string target = dir.file(file_name);
  const std::string old_content = "old content that must survive\n";
  write_text_file(target, old_content);
  try {
    FileSizeLimit limit(16);
    export_to(target);
    ADD_FAILURE() << "writing " << target << " with a 16-byte file size limit should fail";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(target), old_content);
  std::vector<std::string> expected = {file_name, "not-a-folder"};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(dir.entries(), expected);
}

}  // namespace parkmap::test
