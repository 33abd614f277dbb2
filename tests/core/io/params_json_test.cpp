#include "core/io/params_json.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

TEST(ParamsJson, RoundTripKeepsEveryValue) {
  Params p;
  p.vehicle.length_m = 4.8;
  p.gating.support_threshold = 0.5;
  p.slam.particles = 250;
  p.histogram.prior_printed_formula = true;
  std::vector<std::string> errors;
  const Params q = params_from_json(params_to_json(p), errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(params_to_json(q), params_to_json(p));
  EXPECT_DOUBLE_EQ(q.vehicle.length_m, 4.8);
  EXPECT_EQ(q.slam.particles, 250);
}

TEST(ParamsJson, DefaultsHaveThePaperVehicleSize) {
  const auto j = params_to_json(Params{});
  EXPECT_DOUBLE_EQ(j["vehicle"]["length_m"].get<double>(), 4.5);
  EXPECT_DOUBLE_EQ(j["vehicle"]["width_m"].get<double>(), 1.8);
}

TEST(ParamsJson, ReportsProblemsByDottedName) {
  const auto j = nlohmann::json::parse(R"({
    "gating": {"inner_ratio": 3.0, "bogus": 1},
    "slam": {"particles": "many"},
    "histogram": {"prior_printed_formula": 1},
    "nonsense": {}
  })");
  std::vector<std::string> errors;
  const Params p = params_from_json(j, errors);
  auto has = [&](const std::string& needle) {
    for (const auto& e : errors) {
      if (e.find(needle) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("gating.inner_ratio: 3 is out of range"));
  EXPECT_TRUE(has("gating.bogus: unknown key"));
  EXPECT_TRUE(has("slam.particles: expected an integer, got string"));
  EXPECT_TRUE(has("histogram.prior_printed_formula: expected true or false"));
  EXPECT_TRUE(has("nonsense: unknown key"));
  EXPECT_EQ(errors.size(), 5u);
  // Bad fields keep their defaults.
  EXPECT_DOUBLE_EQ(p.gating.inner_ratio, Params{}.gating.inner_ratio);
  EXPECT_EQ(p.slam.particles, Params{}.slam.particles);
}

TEST(ParamsJson, DescribeListsEveryField) {
  const auto rows = describe_params();
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().name, "vehicle.length_m");
  EXPECT_EQ(rows.front().unit, "m");
  EXPECT_EQ(rows.front().default_value, "4.5");
}

}  // namespace
}  // namespace parkmap
