#include "core/io/log_open.h"

#include <gtest/gtest.h>

#include "core/io/carmen_reader.h"
#include "core/io/dpslam_reader.h"
#include "core/io/victoria_park_reader.h"
#include "tests/core/io/log_test_helpers.h"

namespace parkmap {
namespace {

using test::LogTempDir;

std::string flaser3() { return "FLASER 3 1 2 3 0 0 0 0 0 0 1.0 h 1.0\n"; }

TEST(OpenLog, PicksTheReaderByContentNotByName) {
  LogTempDir dir;
  test::write_plain_file(dir.file("carmen.dat"), "# CARMEN\n\nNEFF 3\n" + flaser3());
  test::write_gzip_file(dir.file("carmen.bin"), "PARAM a b nohost 0\n" + flaser3());
  test::write_plain_file(dir.file("dp.txt"), "Odometry 0 0 0\nLaser 3 1 2 3\n");
  test::write_zip_file(dir.file("vp.data"), {{"LASER.txt", ""}, {"DRS.txt", ""}});
  EXPECT_NE(dynamic_cast<CarmenReader*>(open_log(dir.file("carmen.dat")).get()), nullptr);
  EXPECT_NE(dynamic_cast<CarmenReader*>(open_log(dir.file("carmen.bin")).get()), nullptr);
  EXPECT_NE(dynamic_cast<DpslamReader*>(open_log(dir.file("dp.txt")).get()), nullptr);
  EXPECT_NE(dynamic_cast<VictoriaParkReader*>(open_log(dir.file("vp.data")).get()), nullptr);
  EXPECT_EQ(open_log(dir.file("carmen.dat"))->next()->scan.size(), 3);
}

TEST(OpenLog, UnknownContentIsAnInputErrorNamingFileAndWhatWasExpected) {
  LogTempDir dir;
  test::write_plain_file(dir.file("notes.txt"), "hello world\n");
  test::write_plain_file(dir.file("empty.log"), "");
  test::write_zip_file(dir.file("other.zip"), {{"readme.txt", "x"}});
  std::filesystem::create_directories(dir.path() / "folder");
  for (const std::string name : {"notes.txt", "empty.log", "other.zip", "folder"}) {
    try {
      open_log(dir.file(name));
      FAIL() << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(dir.file(name)), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
    }
  }
}

TEST(OpenLog, MissingFileIsAnIoError) {
  EXPECT_THROW(open_log("/nonexistent/parkmap/log.gz"), IoError);
}

}  // namespace
}  // namespace parkmap
