// The tune's search space: names that exist, ranges that hold the defaults, the unit cube.
#include "core/tune/tune_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/io/params_json.h"

namespace parkmap {
namespace {

TEST(TuneSpace, SetsParseAndNameEachOther) {
  for (TuneSet s : {TuneSet::kDetection, TuneSet::kSlam, TuneSet::kAll})
    EXPECT_EQ(parse_tune_set(to_string(s)), s);
  EXPECT_FALSE(parse_tune_set("gating").has_value());
  const auto d = tune_space(TuneSet::kDetection), s = tune_space(TuneSet::kSlam);
  EXPECT_EQ(tune_space(TuneSet::kAll).size(), d.size() + s.size());
  EXPECT_EQ(d[0].name, "histogram.peak_threshold");
}

// Every explored range lies inside the option's valid range and holds the default with room to
// move it by 30 % in at least one direction (issue 21's check moves the main six that way).
TEST(TuneSpace, RangesHoldTheDefaultsAndStayValid) {
  const Params defaults;
  std::set<std::string> names;
  std::map<std::string, ParamInfo> info;
  for (const ParamInfo& p : describe_params()) info[p.name] = p;
  for (const TunedOption& o : tune_space(TuneSet::kAll)) {
    SCOPED_TRACE(o.name);
    EXPECT_TRUE(names.insert(o.name).second) << "listed twice";
    ASSERT_TRUE(info.count(o.name)) << "not a parameter";
    EXPECT_GE(o.min, info[o.name].min);
    EXPECT_LE(o.max, info[o.name].max);
    EXPECT_LT(o.min, o.max);
    const double d = option_value(defaults, o.name);
    EXPECT_GT(d, o.min);
    EXPECT_LT(d, o.max);
    const bool up = d * 1.3 <= o.max && d * 1.3 >= o.min,
               down = d * 0.7 >= o.min && d * 0.7 <= o.max;
    EXPECT_TRUE(up || down);
  }
}

TEST(TuneSpace, UnitPointAndParamsAtAreInverse) {
  const auto space = tune_space(TuneSet::kAll);
  Params p;
  p.gating.support_threshold = 0.15;
  p.mapping.min_observations = 4;
  const std::vector<double> x = unit_point(p, space);
  ASSERT_EQ(x.size(), space.size());
  const Params q = params_at(Params{}, space, x);
  EXPECT_NEAR(q.gating.support_threshold, 0.15, 1e-12);
  EXPECT_EQ(q.mapping.min_observations, 4);
  EXPECT_DOUBLE_EQ(q.histogram.peak_threshold, p.histogram.peak_threshold);
  // Options outside the space keep the base's values.
  Params base;
  base.slam.particles = 17;
  EXPECT_EQ(params_at(base, space, x).slam.particles, 17);
}

TEST(TuneSpace, CubeEndsMapToTheRangeEndsAndIntegersRound) {
  const std::vector<TunedOption> space = {{"gating.inner_ratio", 0.5, 0.9, false},
                                          {"mapping.min_observations", 1.0, 6.0, true}};
  Params p = params_at(Params{}, space, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(p.gating.inner_ratio, 0.5);
  EXPECT_EQ(p.mapping.min_observations, 6);
  p = params_at(Params{}, space, {-3.0, 0.31});  // clamped; 1 + 0.31 x 5 = 2.55 rounds to 3
  EXPECT_DOUBLE_EQ(p.gating.inner_ratio, 0.5);
  EXPECT_EQ(p.mapping.min_observations, 3);
  // A value outside the range maps to the nearer end of the cube.
  Params wide;
  wide.gating.inner_ratio = 0.3;
  EXPECT_DOUBLE_EQ(unit_point(wide, space)[0], 0.0);
}

TEST(TuneSpace, UnknownNamesAreRefused) {
  EXPECT_THROW(option_value(Params{}, "gating.no_such"), std::invalid_argument);
  EXPECT_THROW(option_value(Params{}, "nodot"), std::invalid_argument);
  EXPECT_THROW(params_at(Params{}, {{"nosuch.x", 0, 1, false}}, {0.5}), std::invalid_argument);
  EXPECT_THROW(params_at(Params{}, tune_space(TuneSet::kSlam), {0.5}), std::invalid_argument);
}

}  // namespace
}  // namespace parkmap
