// Bad input and faults through the `parkmap` command line, one test per row of
// docs/reliability.md: the message (on stderr, naming file and line or byte offset) and the
// exit code (0 ok, 2 bad input, 3 I/O). Exports into a full or read-only folder run in a child
// process with its own mount namespace and a tiny tmpfs, so the failure is real (ENOSPC,
// EROFS) even for root, and nothing leaks onto the machine.
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/map_json.h"
#include "tests/app/cli/cli_test_helpers.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::string flaser(int n, double range, double t) {
  std::string s = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) s += " " + std::to_string(range);
  return s + " 0 0 0 0 0 0 " + std::to_string(t) + " host " + std::to_string(t) + "\n";
}

class BadInputCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("parkmap-bad-input-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  std::string write_gzip(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    gzFile g = gzopen(p.c_str(), "wb");
    gzwrite(g, text.data(), static_cast<unsigned>(text.size()));
    gzclose(g);
    return p;
  }
  fs::path dir_;
};

TEST_F(BadInputCli, TruncatedGzipLogExits2NamingFileAndLine) {
  std::string text;
  for (int i = 0; i < 300; ++i) text += flaser(180, 2.0 + 0.01 * (i % 7), i);
  const std::string gz = file_bytes(write_gzip("full.log.gz", text));
  const std::string cut = write("cut.log.gz", gz.substr(0, gz.size() * 2 / 3));
  const CliResult r = run_captured({"info", cut});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_TRUE(contains(r.err, "parkmap info: " + cut + ":")) << r.err;
  EXPECT_TRUE(contains(r.err, "gzip data ends unexpectedly (truncated file)")) << r.err;
}

TEST_F(BadInputCli, TruncatedPlainLogReportsTheCutLineAndExits0) {
  const std::string text = flaser(180, 2, 1) + flaser(180, 2, 2) + flaser(180, 2, 3);
  const std::string log = write("cut.log", text.substr(0, text.size() - 300));
  const CliResult r = run_captured({"info", log});
  EXPECT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_TRUE(contains(r.out, "scans:                  2\n")) << r.out;
  EXPECT_TRUE(contains(r.err, "skipped 1 malformed record(s)")) << r.err;
  EXPECT_TRUE(contains(r.err, log + ":3: FLASER with 180 beams: expected 191 fields")) << r.err;
}

TEST_F(BadInputCli, BinaryGarbageAndEmptyFilesExit2) {
  std::string garbage;
  for (int i = 0; i < 10000; ++i) garbage += static_cast<char>((i * 31 + 7) % 256);
  const std::string bin = write("garbage.bin", garbage);
  CliResult r = run_captured({"info", bin});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_TRUE(contains(r.err, bin + ":")) << r.err;
  EXPECT_TRUE(contains(r.err, "unknown log format")) << r.err;
  const std::string empty = write("empty.log", "");
  r = run_captured({"info", empty});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_TRUE(contains(r.err, empty)) << r.err;
}

TEST_F(BadInputCli, MissingFileExits3AndAFolderThatIsNoDataSetExits2) {
  CliResult r = run_captured({"info", (dir_ / "absent.log").string()});
  EXPECT_EQ(r.rc, kExitIo);
  EXPECT_TRUE(contains(r.err, (dir_ / "absent.log").string())) << r.err;
  // A folder can be a log (the extracted Victoria Park data set): this one is not.
  fs::create_directories(dir_ / "folder");
  r = run_captured({"info", (dir_ / "folder").string()});
  EXPECT_EQ(r.rc, kExitBadInput) << r.err;
  EXPECT_TRUE(
      contains(r.err, (dir_ / "folder").string() + ": folder is not the Victoria Park data set"))
      << r.err;
}

TEST_F(BadInputCli, NanRangesAndGarbageLinesAreSkippedWithTheirLines) {
  std::string nan_line = flaser(180, 2, 2);
  nan_line.replace(nan_line.find("2.000000"), 8, "nan");
  const std::string log =
      write("nan.log", flaser(180, 2, 1) + nan_line + "\x01\x02\xff\xfe\n" + flaser(180, 2, 3));
  const CliResult r = run_captured({"info", log});
  EXPECT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_TRUE(contains(r.out, "scans:                  2\n")) << r.out;
  EXPECT_TRUE(contains(r.err, log + ":2: range 1 of 180 is 'nan', expected a number")) << r.err;
  EXPECT_TRUE(contains(r.err, log + ":3: expected a CARMEN message")) << r.err;
}

TEST_F(BadInputCli, BeamCountChangesAndBackwardTimesAreReportedInTheSummary) {
  const std::string log = write("mixed.log", flaser(180, 2, 10) + flaser(361, 2, 11) +
                                                 flaser(180, 2, 10.5) + flaser(180, 2, 12));
  const CliResult r = run_captured({"info", log});
  EXPECT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_TRUE(contains(r.out, "beams:                  180..361 (changes)\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "synthesized timestamps: 1\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "skipped lines:          0\n")) << r.out;
}

TEST_F(BadInputCli, ParamsOfTheWrongTypeOutOfRangeOrNotJsonExit2) {
  const std::string p =
      write("p.json", R"({"slam": {"particles": "many"}, "vehicle": {"width_m": 99}})");
  CliResult r = run_captured({"params", "--check", p});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_TRUE(contains(r.err, p + ": invalid parameters:")) << r.err;
  EXPECT_TRUE(contains(r.err, "slam.particles: expected an integer, got string \"many\"")) << r.err;
  EXPECT_TRUE(contains(r.err, "vehicle.width_m: 99 is out of range")) << r.err;
  // A number no double holds (found by fuzzing: escaped as an undocumented exception).
  const std::string big = write("big.json", R"({"vehicle": {"length_m": -1e400}})");
  r = run_captured({"params", "--check", big});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_TRUE(contains(r.err, big + " @byte ")) << r.err;
  EXPECT_TRUE(contains(r.err, "number overflow")) << r.err;
  const std::string broken = write("broken.json", "{\"vehicle\": [");
  r = run_captured({"params", "--check", broken});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_TRUE(contains(r.err, broken + " @byte ")) << r.err;
}

// ---- exports into a full or read-only folder -----------------------------------------------

// Runs `body` in a child process that has its own mount namespace with a tmpfs of `size` at
// `mountpoint`; `body` returns "" on success or what went wrong. Returns the child's verdict,
// or nullopt when this machine does not allow the namespace (not root, or no CAP_SYS_ADMIN).
std::optional<std::string> in_private_tmpfs(const fs::path& mountpoint, const std::string& size,
                                            const std::function<std::string()>& body) {
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) return "pipe failed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipe_fd[0]);
    std::string verdict;
    int code = 0;
    if (::unshare(CLONE_NEWNS) != 0 ||
        ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("tmpfs", mountpoint.c_str(), "tmpfs", 0, ("size=" + size).c_str()) != 0) {
      code = 77;
    } else {
      verdict = body();
    }
    if (::write(pipe_fd[1], verdict.data(), verdict.size()) < 0) code = 1;
    ::_exit(code);  // no atexit handlers, no test-framework teardown in the child
  }
  ::close(pipe_fd[1]);
  std::string verdict;
  char buf[512];
  for (ssize_t n; (n = ::read(pipe_fd[0], buf, sizeof buf)) > 0;)
    verdict.append(buf, static_cast<size_t>(n));
  ::close(pipe_fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 77) return std::nullopt;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "child died: " + verdict;
  return verdict;
}

VehicleMap two_vehicles(double shift_m) {
  VehicleMap map;
  MapVehicle a, b;
  a.id = 1;
  a.pose = Pose2(5.0 + shift_m, 4.0, 0.0);
  b.id = 2;
  b.pose = Pose2(12.0 + shift_m, -4.0, 1.0);
  map.vehicles = {a, b};
  map.source_log = "unit.log";
  return map;
}

// Exports an old map into `out`, breaks the folder with `spoil`, exports a new map: the export
// must fail with exit 3 naming a file, and leave every old file intact and no temporary file.
std::string export_over_a_spoiled_folder(const fs::path& root,
                                         const std::function<std::string()>& spoil) {
  const fs::path out = root / "out";
  save_map_file((root / "old.json").string(), two_vehicles(0.0));
  if (run_captured({"export", (root / "old.json").string(), "--out", out.string()}).rc != kExitOk)
    return "the first export failed";
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(out))
    before[e.path().filename()] = file_bytes(e.path());
  if (before.size() != 5) return "expected 5 exported files, got " + std::to_string(before.size());
  save_map_file((root / "new.json").string(), two_vehicles(3.0));
  if (const std::string why = spoil(); !why.empty()) return why;
  const CliResult r = run_captured({"export", (root / "new.json").string(), "--out", out.string()});
  if (r.rc != kExitIo) return "expected exit 3, got " + std::to_string(r.rc) + ": " + r.err;
  if (!contains(r.err, "cannot write " + out.string() + "/")) return "no file named: " + r.err;
  std::map<std::string, std::string> after;
  for (const auto& e : fs::directory_iterator(out))
    after[e.path().filename()] = file_bytes(e.path());
  if (after != before) return "the old files changed or a temporary file was left: " + r.err;
  return "";
}

TEST_F(BadInputCli, ExportToAFullDiskFailsWith3AndKeepsTheOldFiles) {
  const fs::path mnt = dir_ / "mnt";
  fs::create_directories(mnt);
  const auto verdict = in_private_tmpfs(mnt, "1m", [&] {
    return export_over_a_spoiled_folder(mnt, [&]() -> std::string {
      // Fill the file system to the last byte.
      std::ofstream fill(mnt / "filler", std::ios::binary);
      const std::string block(4096, 'x');
      for (int i = 0; i < 1000 && fill; ++i) fill.write(block.data(), block.size());
      fill.flush();
      return fill ? "the tmpfs did not fill up" : "";
    });
  });
  if (!verdict) GTEST_SKIP() << "needs a private mount namespace (root with CAP_SYS_ADMIN)";
  EXPECT_EQ(*verdict, "");
}

TEST_F(BadInputCli, ExportToAReadOnlyFolderFailsWith3AndKeepsTheOldFiles) {
  const fs::path mnt = dir_ / "mnt";
  fs::create_directories(mnt);
  const auto verdict = in_private_tmpfs(mnt, "4m", [&] {
    return export_over_a_spoiled_folder(mnt, [&]() -> std::string {
      // Read-only even for root: the file system itself, not permission bits.
      if (::mount(nullptr, mnt.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) != 0)
        return std::string("remount read-only failed: ") + std::strerror(errno);
      return "";
    });
  });
  if (!verdict) GTEST_SKIP() << "needs a private mount namespace (root with CAP_SYS_ADMIN)";
  EXPECT_EQ(*verdict, "");
}

}  // namespace
}  // namespace parkmap::cli
