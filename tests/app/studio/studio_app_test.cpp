// run_studio() start-up: --params is checked first (a bad preset names the file and the key and
// exits 2 in headless mode, an unreadable one 3); a good preset lets the run go on; a bad
// --reference-map exits 2 naming the file.
#include "app/studio/studio_app.h"

#include <gtest/gtest.h>

#include <QImage>
#include <fstream>

#include "core/io/params_json.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/widgets/gui_test_env.h"

namespace parkmap::studio {
namespace {

class StudioStartup : public ::testing::Test {
 protected:
  void SetUp() override {
    PARKMAP_REQUIRE_DISPLAY();
    dir_ = test::temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    test::write_room_log(dir_ + "/room.log", 12);
    options_.log = dir_ + "/room.log";
    options_.screenshot = dir_ + "/shot.png";
    options_.size = QSize(1400, 900);
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name) << text;
  }
  std::string dir_;
  StudioOptions options_;
};

TEST_F(StudioStartup, BadParamsFileExitsTwoNamingFileAndKey) {
  write("bad.json", R"({"vehicle": {"lenght_m": 4.0}})");
  options_.params = dir_ + "/bad.json";
  testing::internal::CaptureStderr();
  const int code = run_studio(options_, dir_);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_NE(err.find(dir_ + "/bad.json"), std::string::npos) << err;
  EXPECT_NE(err.find("vehicle.lenght_m: unknown key"), std::string::npos) << err;
  EXPECT_FALSE(QImage(QString::fromStdString(options_.screenshot)).width() > 0);
}

TEST_F(StudioStartup, MissingParamsFileExitsThree) {
  options_.params = dir_ + "/none.json";
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_studio(options_, dir_), kExitIo);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("none.json"), std::string::npos);
}

TEST_F(StudioStartup, GoodParamsFileStartsTheScreenshotRun) {
  Params p;
  p.vehicle.length_m = 5.5;
  save_params_file(dir_ + "/good.json", p);
  options_.params = dir_ + "/good.json";
  EXPECT_EQ(run_studio(options_, dir_), kExitOk);
  const QImage shot(QString::fromStdString(options_.screenshot));
  EXPECT_EQ(shot.size(), QSize(1400, 900));
}

TEST_F(StudioStartup, BadReferenceMapExitsTwoNamingTheFile) {
  write("map.json", "{\"format\": \"parkmap.map/1\", \"vehicles\": [");
  options_.reference_map = dir_ + "/map.json";
  testing::internal::CaptureStderr();
  const int code = run_studio(options_, dir_);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_NE(err.find("--reference-map: "), std::string::npos) << err;
  EXPECT_NE(err.find(dir_ + "/map.json"), std::string::npos) << err;
  EXPECT_FALSE(QImage(QString::fromStdString(options_.screenshot)).width() > 0);
}

}  // namespace
}  // namespace parkmap::studio
