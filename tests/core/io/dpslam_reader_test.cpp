#include "core/io/dpslam_reader.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/core/io/log_test_helpers.h"

namespace parkmap {
namespace {

std::string laser(int n, const std::string& r) {
  std::string s = "Laser " + std::to_string(n);
  for (int i = 0; i < n; ++i) s += " " + r;
  return s + "\n";
}

TEST(DpslamReader, PairsOdometryWithLaserAndSynthesisesTimes) {
  test::LogTempDir dir;
  test::write_plain_file(dir.file("a.log"), "Odometry 1.0 2.0 0.5\n" + laser(181, "3.000000") +
                                                "Odometry 1.5 2.0 0.5 \n" + laser(181, "8.191000"));
  DpslamReader r(dir.file("a.log"));
  auto a = r.next();
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->scan.t_s, 0.0);
  EXPECT_NEAR(a->scan.angle_min_rad, -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(a->scan.angle(180), std::numbers::pi / 2, 1e-9);
  EXPECT_TRUE(a->scan.is_valid(0));
  ASSERT_TRUE(a->odometry);
  EXPECT_DOUBLE_EQ(a->odometry->pose.x, 1.0);
  auto b = r.next();
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->scan.t_s, DpslamReader::kScanPeriodS);
  EXPECT_DOUBLE_EQ(b->odometry->pose.x, 1.5);
  EXPECT_FALSE(b->scan.is_valid(0));  // 8.191 m: the LMS "no return" code
  EXPECT_FALSE(r.next());
  EXPECT_EQ(r.stats().synthesized_timestamps, 2);
}

TEST(DpslamReader, MalformedLinesAreSkippedWithTheirLineNumbers) {
  test::LogTempDir dir;
  test::write_plain_file(dir.file("b.log"),
                         "Odometry 1 2\n" +                            // 1: too few numbers
                             laser(181, "1.0") +                       // 2: ok
                             laser(180, "1.0").replace(6, 3, "181") +  // 3: count
                             "Sonar 1 2 3\n" +                         // 4: unknown line
                             laser(3, "x"));                           // 5: not a number
  DpslamReader r(dir.file("b.log"));
  int n = 0;
  while (r.next()) ++n;
  EXPECT_EQ(n, 1);
  ASSERT_EQ(r.stats().skipped, 4);
  const std::vector<int64_t> lines = {1, 3, 4, 5};
  for (size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(r.stats().diagnostics[i].line, lines[i]);
  EXPECT_NE(r.stats().diagnostics[1].message.find("expected 181 ranges, found 180"),
            std::string::npos)
      << r.stats().diagnostics[1].message;
}

}  // namespace
}  // namespace parkmap
