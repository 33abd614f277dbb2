#include "app/studio/studio_options.h"

#include <gtest/gtest.h>

namespace parkmap::studio {
namespace {

TEST(StudioOptions, PositionalLogAndScreenshotOptions) {
  const auto p = parse_studio_options(
      {"demo.log.gz", "--frame", "12", "--screenshot=out.png", "--size", "800x600"});
  ASSERT_EQ(p.error, "");
  EXPECT_EQ(p.options.log, "demo.log.gz");
  ASSERT_TRUE(p.options.frame.has_value());
  EXPECT_EQ(*p.options.frame, 12);
  EXPECT_EQ(p.options.screenshot, "out.png");
  EXPECT_EQ(p.options.size, QSize(800, 600));
  EXPECT_TRUE(p.options.headless());
  EXPECT_FALSE(p.options.layers.has_value());
}

TEST(StudioOptions, FitMapAndTheTreeLayers) {
  const auto p = parse_studio_options({"vp.zip", "--frame", "last", "--screenshot", "vp.png",
                                       "--fit-map", "--layers", "trunks,gps"});
  ASSERT_EQ(p.error, "");
  EXPECT_TRUE(p.options.fit_map);
  ASSERT_TRUE(p.options.layers.has_value());
  ASSERT_EQ(p.options.layers->size(), 2u);
  EXPECT_EQ((*p.options.layers)[0], LayerId::kTrunks);
  EXPECT_EQ((*p.options.layers)[1], LayerId::kGps);
  EXPECT_FALSE(parse_studio_options({"x.log"}).options.fit_map);
}

TEST(StudioOptions, NoArgumentsMeansDemoInteractive) {
  const auto p = parse_studio_options({});
  ASSERT_EQ(p.error, "");
  EXPECT_TRUE(p.options.log.empty());
  EXPECT_TRUE(p.options.port.empty());
  EXPECT_FALSE(p.options.headless());
}

TEST(StudioOptions, LayersByName) {
  const auto p = parse_studio_options({"--log", "x.log", "--layers", "scan,accepted,map"});
  ASSERT_EQ(p.error, "");
  ASSERT_TRUE(p.options.layers.has_value());
  ASSERT_EQ(p.options.layers->size(), 3u);
  EXPECT_EQ((*p.options.layers)[0], LayerId::kScan);
  EXPECT_EQ((*p.options.layers)[1], LayerId::kAccepted);
  EXPECT_EQ((*p.options.layers)[2], LayerId::kMap);
}

TEST(StudioOptions, UsageErrorsNameTheProblem) {
  EXPECT_NE(parse_studio_options({"--frame", "-3"}).error.find("--frame"), std::string::npos);
  EXPECT_NE(parse_studio_options({"--frame"}).error.find("expected a value"), std::string::npos);
  EXPECT_NE(parse_studio_options({"--size", "10x10"}).error.find("--size"), std::string::npos);
  EXPECT_NE(parse_studio_options({"--layers", "scan,bogus"}).error.find("bogus"),
            std::string::npos);
  EXPECT_NE(parse_studio_options({"--wat"}).error.find("--wat"), std::string::npos);
  EXPECT_NE(parse_studio_options({"a.log", "b.log"}).error.find("b.log"), std::string::npos);
  EXPECT_NE(parse_studio_options({"a.log", "--port", "/dev/ttyUSB0"}).error, "");
}

}  // namespace
}  // namespace parkmap::studio

namespace parkmap::studio {
namespace {

TEST(StudioOptions, FrameLastAndPlay) {
  const auto p = parse_studio_options({"--log", "x.log", "--frame", "last", "--play"});
  ASSERT_EQ(p.error, "");
  ASSERT_TRUE(p.options.frame.has_value());
  EXPECT_EQ(*p.options.frame, kLastFrame);
  EXPECT_TRUE(p.options.play);
  EXPECT_FALSE(p.options.headless());
}

}  // namespace
}  // namespace parkmap::studio

namespace parkmap::studio {
namespace {

TEST(StudioOptions, ReferenceMap) {
  const auto p = parse_studio_options({"v2.log", "--reference-map", "v1/map.json"});
  ASSERT_EQ(p.error, "");
  EXPECT_EQ(p.options.reference_map, "v1/map.json");
  EXPECT_TRUE(parse_studio_options({"v2.log"}).options.reference_map.empty());
  EXPECT_NE(parse_studio_options({"v2.log", "--reference-map"}).error, "");
  EXPECT_NE(studio_usage().find("--reference-map"), std::string::npos);
}

TEST(StudioOptions, PortWithBaudAndOdometry) {
  const auto p = parse_studio_options(
      {"--port", "/dev/pts/7", "--baud", "500000", "--odom-udp=40123", "--params", "p.json"});
  ASSERT_EQ(p.error, "");
  EXPECT_EQ(p.options.port, "/dev/pts/7");
  EXPECT_EQ(p.options.baud, 500000);
  EXPECT_EQ(p.options.odom_udp_port, 40123);
  EXPECT_EQ(p.options.params, "p.json");
  EXPECT_TRUE(p.options.log.empty());
  // Defaults: 38400 baud, laser-only.
  const auto d = parse_studio_options({"--port", "/dev/ttyUSB0"});
  ASSERT_EQ(d.error, "");
  EXPECT_EQ(d.options.baud, 38400);
  EXPECT_EQ(d.options.odom_udp_port, 0);
}

TEST(StudioOptions, BaudErrorsNameTheOption) {
  EXPECT_NE(parse_studio_options({"--port", "p", "--baud", "12345"}).error.find("--baud"),
            std::string::npos);
  EXPECT_NE(parse_studio_options({"--port", "p", "--odom-udp", "0"}).error.find("--odom-udp"),
            std::string::npos);
  EXPECT_NE(parse_studio_options({"--baud", "9600"}).error.find("need --port"), std::string::npos);
}

}  // namespace
}  // namespace parkmap::studio
