// write_file_atomically (core/io/atomic_file.h) under faults: a writer that throws half-way, a
// disk that fills up half-way (injected with RLIMIT_FSIZE, which makes write() fail with EFBIG
// past a size as ENOSPC would on a full disk, for any user; a real full tmpfs is
// BadInputCli.ExportToAFullDisk...), a missing folder, a target that cannot be replaced, a
// read-only folder. In every case: IoError (or the writer's own
// exception) naming the path, the old file intact byte for byte, no temporary file left.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/diagnostic.h"
#include "tests/core/io/log_test_helpers.h"
#include "tests/core/io/map_export_helpers.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;
using test::LogTempDir;

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(AtomicFile, WritesTheWholeFileAndLeavesNoTemporary) {
  LogTempDir dir;
  write_file_atomically(dir.file("a.txt"), [](std::ostream& out) { out << "first\n"; });
  write_file_atomically(dir.file("a.txt"), [](std::ostream& out) { out << "second\n"; });
  EXPECT_EQ(test::read_binary_file(dir.file("a.txt")), "second\n");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, AWriterThatThrowsHalfWayLeavesTheOldFileAndNoTemporary) {
  LogTempDir dir;
  test::write_plain_file(dir.file("map.json"), "old map\n");
  EXPECT_THROW(write_file_atomically(dir.file("map.json"),
                                     [](std::ostream& out) {
                                       out << std::string(100000, 'n');
                                       throw std::runtime_error("encoder failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(test::read_binary_file(dir.file("map.json")), "old map\n");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"map.json"});
}

TEST(AtomicFile, ADiskThatFillsUpHalfWayIsAnIoErrorAndTheOldFileStays) {
  // The shared exporter check: a 16-byte RLIMIT_FSIZE over an old file, and a parent that is a
  // regular file; here with a writer of 1 MB that fails in the middle of its rows.
  test::expect_atomic_write_failures(
      [](const std::string& path) {
        write_file_atomically(path, [](std::ostream& out) {
          const std::string row(99, 'x');
          for (int i = 0; i < 10000; ++i) out << row << '\n';
        });
      },
      "vehicles.csv");
}

TEST(AtomicFile, AMissingFolderIsAnIoErrorNamingThePath) {
  LogTempDir dir;
  const std::string path = dir.file("absent/map.json");
  try {
    write_file_atomically(path, [](std::ostream& out) { out << "x"; });
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_TRUE(contains(e.what(), "cannot write " + path + ": cannot create temporary file"))
        << e.what();
    EXPECT_TRUE(contains(e.what(), "No such file or directory")) << e.what();
  }
  EXPECT_TRUE(names_in(dir.path()).empty());
}

TEST(AtomicFile, ATargetThatCannotBeReplacedFailsAtRenameAndLeavesNoTemporary) {
  // The name is taken by a non-empty folder: everything is written, then rename() refuses.
  LogTempDir dir;
  fs::create_directories(dir.path() / "out.svg");
  test::write_plain_file(dir.file("out.svg/keep"), "keep");
  try {
    write_file_atomically(dir.file("out.svg"), [](std::ostream& out) { out << "<svg/>"; });
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_TRUE(contains(e.what(), "cannot write " + dir.file("out.svg") + ": rename failed: "))
        << e.what();
  }
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"out.svg"});
  EXPECT_EQ(test::read_binary_file(dir.file("out.svg/keep")), "keep");
}

TEST(AtomicFile, AReadOnlyFolderIsAnIoErrorAndTheOldFileStays) {
  if (::geteuid() == 0) {
    // Root writes through permission bits; the read-only file system case (a remounted tmpfs
    // in a private mount namespace) is BadInputCli.ExportToAReadOnlyFolderFailsWith3...
    GTEST_SKIP() << "root ignores permission bits";
  }
  LogTempDir dir;
  test::write_plain_file(dir.file("map.png"), "old png");
  ASSERT_EQ(::chmod(dir.path().c_str(), 0555), 0);
  std::string what;
  try {
    write_file_atomically(dir.file("map.png"), [](std::ostream& out) { out << "new png"; });
  } catch (const IoError& e) {
    what = e.what();
  }
  ::chmod(dir.path().c_str(), 0755);
  EXPECT_TRUE(contains(what, "cannot write " + dir.file("map.png") + ": ")) << what;
  EXPECT_TRUE(contains(what, "Permission denied")) << what;
  EXPECT_EQ(test::read_binary_file(dir.file("map.png")), "old png");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"map.png"});
}

}  // namespace
}  // namespace parkmap
