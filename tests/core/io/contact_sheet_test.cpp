// core/io/contact_sheet: the sheet's size is the grid of tiles under the title band; scan points
// are drawn in the vehicle frame (long axis to the right) at tile_px / (2 radius_m) px/m; the
// box outline, the id order of the tiles, the scale bar and the empty sheet.
#include "core/io/contact_sheet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "core/io/diagnostic.h"
#include "core/io/export_style.h"

namespace parkmap {
namespace {

namespace style = export_style;

bool is(const cv::Vec3b& px, const style::Rgb& c) {
  return px[0] == c.b && px[1] == c.g && px[2] == c.r;
}

MapVehicle vehicle(int id, const Pose2& pose) {
  MapVehicle v;
  v.id = id;
  v.pose = pose;
  v.length_m = 4.5;
  v.width_m = 1.8;
  v.support = 0.834;
  v.observations = 12;
  return v;
}

VehicleMap map_of(std::vector<MapVehicle> vehicles) {
  VehicleMap map;
  map.vehicles = std::move(vehicles);
  map.source_log = "unit.log";
  return map;
}

// 200 px tiles over [-5, 5] m: 20 px/m, the vehicle's centre at continuous pixel (100, 100).
ContactSheetOptions twenty_px_per_m() {
  ContactSheetOptions o;
  o.tile_px = 200;
  o.radius_m = 5.0;
  o.title_px = 32;
  return o;
}

TEST(ContactSheet, SizeIsTheGridOfTilesUnderTheTitleBand) {
  ContactSheetOptions o;
  o.tile_px = 100;
  o.title_px = 30;
  std::vector<MapVehicle> vs;
  for (int i = 0; i < 5; ++i) vs.push_back(vehicle(i, Pose2(10.0 * i, 0.0, 0.0)));
  // Five vehicles: ceil(sqrt(5)) = 3 columns, 2 rows.
  cv::Mat sheet = render_contact_sheet(map_of(vs), {}, {}, o);
  EXPECT_EQ(sheet.cols, 300);
  EXPECT_EQ(sheet.rows, 30 + 200);
  EXPECT_EQ(sheet.type(), CV_8UC3);
  o.columns = 2;  // 3 rows
  sheet = render_contact_sheet(map_of(vs), {}, {}, o);
  EXPECT_EQ(sheet.cols, 200);
  EXPECT_EQ(sheet.rows, 30 + 300);
  o.columns = 10;  // never wider than the vehicles
  EXPECT_EQ(render_contact_sheet(map_of(vs), {}, {}, o).cols, 500);
  EXPECT_EQ(contact_sheet_grid(9), cv::Size(3, 3));
  EXPECT_EQ(contact_sheet_grid(10), cv::Size(4, 3));
  EXPECT_EQ(contact_sheet_grid(1), cv::Size(1, 1));
}

TEST(ContactSheet, PointsAreDrawnInTheVehicleFrame) {
  // The long axis points along world +y; the vehicle's left (+y local) is world -x.
  const MapVehicle v = vehicle(1, Pose2(10.0, 5.0, kPi / 2));
  const std::vector<Eigen::Vector2d> points = {
      {10.0, 6.0},  // 1 m ahead on the long axis: 20 px right of the centre
      {10.0, 2.0},  // 3 m behind: 60 px left
      {8.0, 5.0},   // 2 m to the left: 40 px up
      {14.0, 9.0},  // local (4, -4): 5.66 m away, beyond radius_m = 5, not drawn
  };
  const ContactSheetOptions o = twenty_px_per_m();
  const cv::Mat sheet = render_contact_sheet(map_of({v}), points, {}, o);
  ASSERT_EQ(sheet.cols, 200);
  ASSERT_EQ(sheet.rows, 232);
  const cv::Mat tile = sheet(cv::Rect(0, o.title_px, 200, 200));
  auto at = [&](int u, int v) { return tile.at<cv::Vec3b>(v, u); };
  EXPECT_TRUE(is(at(120, 100), kContactSheetPoint));
  EXPECT_TRUE(is(at(40, 100), kContactSheetPoint));
  EXPECT_TRUE(is(at(100, 60), kContactSheetPoint));
  // A dot is 3 x 3 px around its pixel (dot_radius_px = 1), no larger.
  EXPECT_TRUE(is(at(121, 101), kContactSheetPoint));
  EXPECT_FALSE(is(at(122, 100), kContactSheetPoint));
  // Not mirrored: 1 m behind the centre is the box's fill; the far point is not drawn.
  EXPECT_TRUE(is(at(80, 100), style::kVehicleFill));
  EXPECT_TRUE(is(at(100, 140), style::kBackground));
  EXPECT_TRUE(is(at(180, 180), style::kBackground));
}

TEST(ContactSheet, TheBoxIsOutlinedAtItsSides) {
  const ContactSheetOptions o = twenty_px_per_m();
  const cv::Mat sheet =
      render_contact_sheet(map_of({vehicle(3, Pose2(-2.0, 7.0, 0.4))}), {}, {}, o);
  const cv::Mat tile = sheet(cv::Rect(0, o.title_px, 200, 200));
  // A 4.5 x 1.8 m box at 20 px/m: long sides at rows 100 -+ 18, short sides at columns
  // 100 -+ 45, whatever the vehicle's heading in the world.
  auto stroke_near = [&](int u, int v, bool along_rows) {
    for (int d = -1; d <= 1; ++d) {
      const cv::Vec3b px = along_rows ? tile.at<cv::Vec3b>(v + d, u) : tile.at<cv::Vec3b>(v, u + d);
      if (is(px, style::kVehicleStroke)) return true;
    }
    return false;
  };
  EXPECT_TRUE(stroke_near(100, 82, true));
  EXPECT_TRUE(stroke_near(100, 118, true));
  EXPECT_TRUE(stroke_near(55, 100, false));
  EXPECT_TRUE(stroke_near(145, 100, false));
  EXPECT_TRUE(is(tile.at<cv::Vec3b>(100, 100), style::kVehicleFill));
  EXPECT_TRUE(is(tile.at<cv::Vec3b>(70, 100), style::kBackground));
  EXPECT_TRUE(is(tile.at<cv::Vec3b>(100, 160), style::kBackground));
}

TEST(ContactSheet, TilesAreInIdOrder) {
  // Vehicle 1 comes second in the map but gets the first tile; only it has a point.
  const auto map = map_of({vehicle(2, Pose2(100.0, 0.0, 0.0)), vehicle(1, Pose2())});
  const ContactSheetOptions o = twenty_px_per_m();
  const cv::Mat sheet = render_contact_sheet(map, {{1.0, 0.0}}, {"van", "car"}, o);
  ASSERT_EQ(sheet.cols, 400);
  EXPECT_TRUE(is(sheet.at<cv::Vec3b>(o.title_px + 100, 120), kContactSheetPoint));
  EXPECT_TRUE(is(sheet.at<cv::Vec3b>(o.title_px + 100, 200 + 120), style::kVehicleFill));
}

int dark_pixels(const cv::Mat& img) {
  int n = 0;
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const cv::Vec3b px = img.at<cv::Vec3b>(r, c);
      if (px[0] < 100 && px[1] < 100 && px[2] < 100) ++n;
    }
  }
  return n;
}

TEST(ContactSheet, ScaleBarCaptionAndTitle) {
  ContactSheetOptions o = twenty_px_per_m();
  const auto map = map_of({vehicle(1, Pose2())});
  const cv::Mat with = render_contact_sheet(map, {}, {}, o);
  // 2 m (40 px) is at most a quarter of the 200 px tile: the bar runs from column 6 to 46, 8 px
  // above the tile's bottom.
  const cv::Mat tile = with(cv::Rect(0, o.title_px, 200, 200));
  EXPECT_EQ(dark_pixels(tile(cv::Rect(6, 191, 41, 2))), 41 * 2);
  o.scale_bar = false;
  const cv::Mat without = render_contact_sheet(map, {}, {}, o);
  EXPECT_EQ(dark_pixels(without(cv::Rect(0, o.title_px + 180, 60, 20))), 0);
  // The caption (top of the tile) and the title band have text.
  EXPECT_GT(dark_pixels(without(cv::Rect(0, o.title_px, 200, 28))), 50);
  EXPECT_GT(dark_pixels(without(cv::Rect(0, 0, 200, o.title_px - 1))), 50);
  // A 1 m bar where 2 m would be more than a quarter of the tile (radius 3 m: 33 px/m).
  o.scale_bar = true;
  o.radius_m = 3.0;
  const cv::Mat near = render_contact_sheet(map, {}, {}, o);
  EXPECT_EQ(dark_pixels(near(cv::Rect(6, o.title_px + 191, 33, 2))), 33 * 2);
  EXPECT_EQ(dark_pixels(near(cv::Rect(41, o.title_px + 191, 1, 2))), 0);
}

TEST(ContactSheet, ZeroVehiclesGiveTheTitleAndOneTileSayingSo) {
  ContactSheetOptions o;
  o.tile_px = 160;
  o.title_px = 24;
  const cv::Mat sheet = render_contact_sheet(map_of({}), {{1.0, 2.0}}, {}, o);
  EXPECT_EQ(sheet.cols, 160);
  EXPECT_EQ(sheet.rows, 24 + 160);
  EXPECT_GT(dark_pixels(sheet(cv::Rect(0, 24, 160, 160))), 30);  // "no vehicles"
  EXPECT_GT(dark_pixels(sheet(cv::Rect(0, 0, 160, 23))), 30);    // "unit.log: 0 vehicles"
}

TEST(ContactSheet, OptionsOutOfRangeAreRefused) {
  const auto map = map_of({vehicle(1, Pose2())});
  for (auto change : std::vector<void (*)(ContactSheetOptions&)>{
           [](ContactSheetOptions& o) { o.tile_px = 10; },
           [](ContactSheetOptions& o) { o.radius_m = 0.0; },
           [](ContactSheetOptions& o) { o.radius_m = std::nan(""); },
           [](ContactSheetOptions& o) { o.columns = -1; },
           [](ContactSheetOptions& o) { o.title_px = 2; },
           [](ContactSheetOptions& o) { o.dot_radius_px = -1; }}) {
    ContactSheetOptions o;
    change(o);
    EXPECT_THROW(render_contact_sheet(map, {}, {}, o), InputError);
  }
}

// The tile alone is the vehicle's tile of the sheet, pixel for pixel, with the class taken from
// the vehicle; it refuses what the sheet refuses.
TEST(ContactTile, IsTheSheetsTileWithTheVehiclesClass) {
  MapVehicle v = vehicle(4, Pose2(3.0, -2.0, 0.4));
  v.length_m = 5.9;
  v.width_m = 2.1;
  v.size_class = SizeClass::kVan;
  const std::vector<Eigen::Vector2d> points = {{3.5, -1.0}, {0.5, -3.0}, {6.0, 0.0}, {30.0, 0.0}};
  const ContactSheetOptions o = twenty_px_per_m();
  const cv::Mat tile = render_contact_tile(v, points, o);
  ASSERT_EQ(tile.cols, 200);
  ASSERT_EQ(tile.rows, 200);
  ASSERT_EQ(tile.type(), CV_8UC3);
  const cv::Mat sheet = render_contact_sheet(map_of({v}), points, {"van"}, o);
  const cv::Mat in_sheet = sheet(cv::Rect(0, o.title_px, 200, 200));
  EXPECT_EQ(cv::norm(tile, in_sheet, cv::NORM_INF), 0.0);
  // Another class is another caption: the pixels differ.
  const cv::Mat as_car = render_contact_sheet(map_of({v}), points, {"car"}, o);
  EXPECT_GT(cv::norm(tile, as_car(cv::Rect(0, o.title_px, 200, 200)), cv::NORM_INF), 0.0);
  ContactSheetOptions bad = o;
  bad.radius_m = -1.0;
  EXPECT_THROW(render_contact_tile(v, points, bad), InputError);
}

}  // namespace
}  // namespace parkmap
