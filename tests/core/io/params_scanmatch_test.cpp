// The issue-17 options in params JSON: scanmatch.* and slam.motion load, save and are checked
// by dotted name like every other group (core/io/params_json.h).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/io/params_json.h"

namespace parkmap {
namespace {

bool has(const std::vector<std::string>& errors, const std::string& text) {
  return std::any_of(errors.begin(), errors.end(),
                     [&](const std::string& e) { return e.find(text) != std::string::npos; });
}

TEST(ParamsScanMatch, RoundTripsAndDefaultsToAutomaticMotion) {
  Params p;
  EXPECT_EQ(p.slam.motion, -1);
  p.slam.motion = 1;
  p.scanmatch.min_score = 0.6;
  p.scanmatch.covariance_scale = 7.0;
  std::vector<std::string> errors;
  const Params q = params_from_json(params_to_json(p), errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(q.slam.motion, 1);
  EXPECT_DOUBLE_EQ(q.scanmatch.min_score, 0.6);
  EXPECT_DOUBLE_EQ(q.scanmatch.covariance_scale, 7.0);
}

TEST(ParamsScanMatch, OutOfRangeAndUnknownKeysAreNamed) {
  std::vector<std::string> errors;
  const Params q =
      params_from_json({{"scanmatch", {{"min_score", 2.0}, {"resolution_m", 0.05}, {"bogus", 1}}},
                        {"slam", {{"motion", 5}}}},
                       errors);
  EXPECT_TRUE(has(errors, "scanmatch.min_score")) << errors.size();
  EXPECT_TRUE(has(errors, "scanmatch.bogus"));
  EXPECT_TRUE(has(errors, "slam.motion"));
  EXPECT_DOUBLE_EQ(q.scanmatch.min_score, ScanMatchOptions{}.min_score);
  EXPECT_EQ(q.slam.motion, -1);
}

TEST(ParamsScanMatch, EveryOptionIsDescribedWithARange) {
  int n = 0;
  for (const ParamInfo& i : describe_params()) {
    if (i.name.rfind("scanmatch.", 0) != 0) continue;
    ++n;
    EXPECT_LT(i.min, i.max) << i.name;
    EXPECT_FALSE(i.doc.empty()) << i.name;
  }
  EXPECT_EQ(n, 31);
}

}  // namespace
}  // namespace parkmap
