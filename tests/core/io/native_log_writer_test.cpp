#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/diagnostic.h"
#include "core/io/native_log_writer.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(NativeLogWriter, WritesTheDocumentedLines) {
  std::ostringstream out;
  NativeLogWriter w(out);
  w.comment("recorded by a test\nsecond line");
  w.session(1.5, NativeSession{{180, 50}, lms::LmsUnits::kMm, 0, 38400, "/dev/tty USB0"});
  const std::vector<uint8_t> stop = {0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08};
  w.telegram(2.25, stop);
  w.odometry(2.5, Pose2(1.0, -2.0, 0.5));
  w.close();
  EXPECT_EQ(out.str(),
            "PARKMAP_LMS 1\n"
            "# recorded by a test\n"
            "# second line\n"
            "SESSION 1.500000 variant=180x0.5 units=mm mode=0 baud=38400 port=/dev/tty_USB0\n"
            "LMS 2.250000 0200020020253508\n"
            "ODOM 2.500000 1.000000 -2.000000 0.500000\n");
  EXPECT_EQ(w.telegrams(), 1);
  EXPECT_EQ(w.odometry_lines(), 1);
}

TEST(NativeLogWriter, FileAppearsUnderItsNameOnlyWhenClosed) {
  const fs::path dir = fs::temp_directory_path() / "parkmap_native_writer_test";
  fs::create_directories(dir);
  const fs::path path = dir / "rec.lms";
  fs::remove(path);
  {
    NativeLogWriter w(path.string());
    w.telegram(0.0, std::vector<uint8_t>{0x02, 0x80, 0x01, 0x00, 0xB0, 0x00, 0x00});
    w.flush();
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::exists(path.string() + ".part"));
    EXPECT_NE(slurp(path.string() + ".part").find("LMS 0.000000 028001"), std::string::npos);
  }  // the destructor closes
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".part"));
  EXPECT_EQ(slurp(path).substr(0, 14), "PARKMAP_LMS 1\n");
  fs::remove_all(dir);
}

TEST(NativeLogWriter, UnwritablePathIsAnIoErrorNamingIt) {
  try {
    NativeLogWriter w("/nonexistent-dir/rec.lms");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/rec.lms.part"), std::string::npos);
  }
}

}  // namespace
}  // namespace parkmap
