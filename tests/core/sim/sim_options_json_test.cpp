#include "core/sim/sim_options_json.h"

#include <gtest/gtest.h>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

using nlohmann::json;

std::string error_of(const json& j) {
  try {
    sim_options_from_json(j, "sim.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SimOptionsJson, RoundTripAndPartialOverrides) {
  SimOptions o;
  o.resolution_deg = 0.5;
  o.motion_during_scan = false;
  o.scans = 77;
  const SimOptions back = sim_options_from_json(sim_options_to_json(o), "x");
  EXPECT_EQ(back.resolution_deg, 0.5);
  EXPECT_FALSE(back.motion_during_scan);
  EXPECT_EQ(back.scans, 77);
  const SimOptions partial = sim_options_from_json(json{{"range_noise_sigma_m", 0.03}}, "x");
  EXPECT_EQ(partial.range_noise_sigma_m, 0.03);
  EXPECT_EQ(partial.max_range_m, SimOptions{}.max_range_m);
}

TEST(SimOptionsJson, ErrorsNameTheKey) {
  EXPECT_EQ(error_of(json{{"max_rnage_m", 20}}), "sim.json: max_rnage_m: unknown key");
  EXPECT_NE(error_of(json{{"max_range_m", 500}}).find("sim.json: max_range_m: 500"),
            std::string::npos);
  EXPECT_NE(
      error_of(json{{"max_range_m", "far"}}).find("max_range_m: expected a number, got string"),
      std::string::npos);
  EXPECT_NE(error_of(json{{"scans", 1.5}}).find("scans: expected an integer"), std::string::npos);
  EXPECT_NE(error_of(json{{"motion_during_scan", 1}}).find("expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of(json::array()).find("expected a JSON object"), std::string::npos);
}

}  // namespace
}  // namespace parkmap
