// parkmap record / convert against the parkmap-lms-sim executable on a pseudo-terminal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/carmen_reader.h"
#include "core/io/grid_files.h"
#include "core/io/native_log_reader.h"
#include "tests/test_paths.h"

extern char** environ;

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

// parkmap-lms-sim as a child process; its "pty: /dev/pts/N" line gives the port.
class SimProcess {
 public:
  explicit SimProcess(std::vector<std::string> args) {
    const std::string exe = test::binary_dir() + "/app/lms_sim/parkmap-lms-sim";
    if (!fs::exists(exe)) throw std::runtime_error("not built: " + exe);
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    args.insert(args.begin(), exe);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, exe.c_str(), &fa, nullptr, argv.data(), environ) != 0) {
      throw std::runtime_error("cannot start " + exe);
    }
    posix_spawn_file_actions_destroy(&fa);
    close(out[1]);
    std::string text;
    char c;
    while (text.find("scans: ") == std::string::npos || text.back() != '\n') {
      if (read(out[0], &c, 1) != 1) break;
      text.push_back(c);
    }
    close(out[0]);
    const auto at = text.find("pty: ");
    if (at == std::string::npos)
      throw std::runtime_error("no pty line from the simulator: " + text);
    port_ = text.substr(at + 5, text.find('\n', at) - at - 5);
  }
  ~SimProcess() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  const std::string& port() const { return port_; }

 private:
  pid_t pid_ = -1;
  std::string port_;
};

class RecordTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("parkmap_record_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  int run(const Argv& argv, std::string* out = nullptr, std::string* err = nullptr) {
    std::ostringstream o, e;
    const int rc = run_cli(argv, o, e);
    if (out) *out = o.str();
    if (err) *err = e.str();
    return rc;
  }
  fs::path dir_;
};

int count_scans(ScanSource& s) {
  int n = 0;
  while (s.next()) ++n;
  return n;
}

TEST_F(RecordTest, RecordsForADurationAndReplays) {
  SimProcess sim({"--variant", "180x1", "--preset", "street", "--scans", "200"});
  std::string out, err;
  ASSERT_EQ(run({"record", "--port", sim.port(), "--baud", "38400", "--variant", "180x1", "--out",
                 path("rec.lms"), "--duration", "1.0"},
                &out, &err),
            kExitOk)
      << err;
  EXPECT_NE(out.find("recorded "), std::string::npos) << out;
  EXPECT_NE(err.find("streaming 180x1 in cm at 38400 baud"), std::string::npos) << err;
  ASSERT_TRUE(fs::exists(path("rec.lms")));
  EXPECT_FALSE(fs::exists(path("rec.lms.part")));
  NativeLogReader replay(path("rec.lms"));
  const int scans = count_scans(replay);
  // 181 values at 38400 baud: about 10 scans/s.
  EXPECT_GE(scans, 6);
  EXPECT_NE(out.find("recorded " + std::to_string(scans) + " scans"), std::string::npos) << out;
  EXPECT_EQ(replay.stats().skipped, 0);
  EXPECT_EQ(replay.session().baud, 38400);

  // The recording converts to a CARMEN log with the same scans.
  ASSERT_EQ(run({"convert", path("rec.lms"), "--out", path("rec.log")}, &out, &err), kExitOk)
      << err;
  EXPECT_NE(out.find("converted " + std::to_string(scans) + " scans"), std::string::npos);
  CarmenReader carmen(path("rec.log"));
  NativeLogReader again(path("rec.lms"));
  int n = 0;
  while (auto a = carmen.next()) {
    const auto b = again.next();
    ASSERT_TRUE(b);
    ASSERT_EQ(a->scan.size(), b->scan.size());
    for (int i = 0; i < a->scan.size(); ++i) {
      ASSERT_EQ(a->scan.is_valid(i), b->scan.is_valid(i)) << n << " " << i;
      if (b->scan.is_valid(i)) {
        ASSERT_NEAR(a->scan.ranges_m[i], b->scan.ranges_m[i], 0.0011);
      }
    }
    ++n;
  }
  EXPECT_EQ(n, scans);
}

TEST_F(RecordTest, SigintStopsTheRecordingAndKeepsIt) {
  SimProcess sim({"--variant", "180x1", "--scans", "100"});
  int rc = -1;
  std::string out, err;
  std::thread rec([&] {
    rc = run({"record", "--port", sim.port(), "--baud", "500000", "--variant", "180x1", "--out",
              path("int.lms")},
             &out, &err);
  });
  // Wait until scans are being written, then interrupt as Ctrl-C would.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    if (fs::file_size(path("int.lms.part"), ec) > 5000 && !ec) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(getpid(), SIGINT);
  rec.join();
  EXPECT_EQ(rc, kExitOk) << err;
  ASSERT_TRUE(fs::exists(path("int.lms")));
  NativeLogReader replay(path("int.lms"));
  EXPECT_GE(count_scans(replay), 1);
}

// A live run has no log to read again: its occupancy grid comes from the surfaces the update
// steps keep for loop closure (core/grid/grid_builder.h).
TEST_F(RecordTest, ALiveRunWritesTheGridFromTheStepsSurfaces) {
  SimProcess sim({"--variant", "180x1", "--preset", "street", "--scans", "400"});
  std::string out, err;
  ASSERT_EQ(run({"run", "--port", sim.port(), "--baud", "500000", "--variant", "180x1",
                 "--duration", "3", "--particles", "20", "--out", path("live")},
                &out, &err),
            kExitOk)
      << err;
  std::ifstream in(path("live/stats.json"));
  const auto stats = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  ASSERT_TRUE(stats.contains("grid")) << err;
  EXPECT_EQ(stats.at("grid").at("from").get<std::string>(), "steps");
  const GridMap g = load_grid_files(path("live/grid.yaml"));
  EXPECT_GT(g.count(GridMap::kOccupied), 20);
  EXPECT_GT(g.count(GridMap::kFree), g.count(GridMap::kOccupied));
}

TEST_F(RecordTest, MissingPortIsAnIoErrorAndLeavesNoFile) {
  std::string err;
  EXPECT_EQ(
      run({"record", "--port", "/dev/parkmap-no-such-port", "--out", path("x.lms")}, nullptr, &err),
      kExitIo);
  EXPECT_NE(err.find("no such port /dev/parkmap-no-such-port"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(path("x.lms")));
  EXPECT_FALSE(fs::exists(path("x.lms.part")));
}

TEST_F(RecordTest, UsageErrors) {
  std::string err;
  EXPECT_EQ(run({"record", "--out", path("x.lms")}, nullptr, &err), kExitUsage);
  EXPECT_NE(err.find("--port"), std::string::npos);
  EXPECT_EQ(run({"record", "--port", "/dev/null", "--out", path("x.lms"), "--baud", "115200"},
                nullptr, &err),
            kExitUsage);
  EXPECT_NE(err.find("9600, 19200, 38400 or 500000"), std::string::npos);
  EXPECT_EQ(run({"convert", "--out", path("y.log")}, nullptr, &err), kExitUsage);
  EXPECT_EQ(run({"convert", path("missing.lms"), "--out", path("y.log")}, nullptr, &err), kExitIo);
}

}  // namespace
}  // namespace parkmap::cli
