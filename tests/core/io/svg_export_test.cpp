#include "core/io/svg_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "core/io/export_style.h"
#include "tests/core/io/map_export_helpers.h"
#include "tests/core/io/svg_export_helpers.h"

namespace parkmap {
namespace {

using test::Element;
using test::numbers;
using test::parse_xml;
using test::XmlError;

TEST(SvgExport, TinyXmlReaderRejectsBrokenDocuments) {
  EXPECT_NO_THROW(parse_xml("<a x=\"1\"><b/>t &amp; u</a>"));
  EXPECT_THROW(parse_xml("<a><b></a>"), XmlError);
  EXPECT_THROW(parse_xml("<a x=1/>"), XmlError);
  EXPECT_THROW(parse_xml("<a>x & y</a>"), XmlError);
  EXPECT_THROW(parse_xml("<a/><b/>"), XmlError);
  EXPECT_THROW(parse_xml("<a x=\"1\" x=\"2\"/>"), XmlError);
}

TEST(SvgExport, DocumentIsWellFormedWithTheExpectedSize) {
  const auto root = parse_xml(map_to_svg(test::sample_map(), {}));
  EXPECT_EQ(root->name, "svg");
  EXPECT_EQ(root->attr("xmlns"), "http://www.w3.org/2000/svg");
  // Extent x [-8.9, 18] (26.9 m), y [-13.25, 11] (24.25 m) at 10 px/m (map_export_helpers.h).
  EXPECT_DOUBLE_EQ(std::stod(root->attr("width")), 269.0);
  EXPECT_DOUBLE_EQ(std::stod(root->attr("height")), 242.5);
  EXPECT_EQ(root->attr("viewBox"), "0 0 269.00 242.50");
  std::vector<const Element*> titles;
  root->collect("title", titles);
  ASSERT_EQ(titles.size(), 1u);
  EXPECT_EQ(titles[0]->text, "parkmap map of sample & <test>.log: 3 vehicles");
}

TEST(SvgExport, VehiclesAreRotatedRectanglesAtTheirPixelsWithYUp) {
  const auto root = parse_xml(map_to_svg(test::sample_map(), {}));
  struct Expect {
    int id;
    double cx, cy, rot, w, h;
  };
  // px = ((x + 8.9) * 10, (11 - y) * 10); rotate() is clockwise on screen: -theta in degrees.
  for (const Expect& ex :
       {Expect{3, 189.0, 60.0, 0.0, 45.0, 18.0}, Expect{8, 39.0, 190.0, -90.0, 45.0, 18.0},
        Expect{12, 129.0, 140.0, -45.0, 40.0, 20.0}}) {
    SCOPED_TRACE(ex.id);
    const Element* g = root->find_id("vehicle-" + std::to_string(ex.id));
    ASSERT_NE(g, nullptr);
    std::vector<const Element*> rects, texts;
    g->collect("rect", rects);
    g->collect("text", texts);
    ASSERT_EQ(rects.size(), 1u);
    const auto t = numbers(rects[0]->attr("transform"));
    ASSERT_EQ(t.size(), 3u) << rects[0]->attr("transform");
    EXPECT_NEAR(t[0], ex.cx, 0.01);
    EXPECT_NEAR(t[1], ex.cy, 0.01);
    EXPECT_NEAR(t[2], ex.rot, 0.001);
    EXPECT_NEAR(std::stod(rects[0]->attr("width")), ex.w, 0.01);
    EXPECT_NEAR(std::stod(rects[0]->attr("height")), ex.h, 0.01);
    EXPECT_NEAR(std::stod(rects[0]->attr("x")), -ex.w / 2, 0.01);
    EXPECT_NEAR(std::stod(rects[0]->attr("y")), -ex.h / 2, 0.01);
    ASSERT_EQ(texts.size(), 1u);
    EXPECT_EQ(texts[0]->text, std::to_string(ex.id));
  }
}

TEST(SvgExport, TrajectoryAxesAndScaleBar) {
  const VehicleMap map = test::sample_map();
  const auto root = parse_xml(map_to_svg(map, {}));
  const Element* traj = root->find_id("trajectory");
  ASSERT_NE(traj, nullptr);
  EXPECT_EQ(traj->name, "polyline");
  const auto pts = numbers(traj->attr("points"));
  ASSERT_EQ(pts.size(), 2 * map.trajectory.size());
  EXPECT_NEAR(pts[0], 89.0, 0.01);  // (0, 0)
  EXPECT_NEAR(pts[1], 110.0, 0.01);
  EXPECT_NEAR(pts[pts.size() - 2], 239.0, 0.01);  // (15, 8)
  EXPECT_NEAR(pts[pts.size() - 1], 30.0, 0.01);
  const Element* axes = root->find_id("axes");
  ASSERT_NE(axes, nullptr);
  std::vector<const Element*> lines;
  axes->collect("line", lines);
  // Two axis arrows one 2 m step long (max(26.9, 24.25) / 6 -> 2 m), then ticks every 2 m
  // except near the corners: x -6..16 (x = -8 is at 9 px, 18 at 269 px), y -10..8 (y = 10 is
  // at 10 px from the top, -12 at 12.5 px from the bottom).
  ASSERT_EQ(lines.size(), 2u + 12u + 10u);
  EXPECT_EQ(numbers(lines[0]->attr("x2"))[0] - numbers(lines[0]->attr("x1"))[0], 20.0);
  EXPECT_EQ(numbers(lines[1]->attr("y1"))[0] - numbers(lines[1]->attr("y2"))[0], 20.0);  // y up
  const Element* bar = root->find_id("scale-bar");
  ASSERT_NE(bar, nullptr);
  std::vector<const Element*> texts, paths;
  bar->collect("text", texts);
  bar->collect("path", paths);
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_EQ(texts[0]->text, "5 m");  // largest 1/2/5 length <= a quarter of 26.9 m
  std::string d_text = paths[0]->attr("d");
  for (char& c : d_text) {
    if (std::isalpha(static_cast<unsigned char>(c))) c = ' ';
  }
  const auto d = numbers(d_text);  // M x0 y0 V y H x1 V y0
  ASSERT_GE(d.size(), 4u);
  EXPECT_NEAR(d[3] - d[0], 50.0, 0.01);  // 5 m at 10 px/m
}

TEST(SvgExport, ScanPointsAreOptionalAndThinnedPerCell) {
  const VehicleMap map = test::sample_map();
  EXPECT_EQ(parse_xml(map_to_svg(map, {}))->find_id("scan-points"), nullptr);
  // Two points in the same 5 cm cell draw once; the third is elsewhere.
  const std::vector<Eigen::Vector2d> pts = {{1.01, 2.01}, {1.02, 2.02}, {-3.0, 4.0}};
  const auto root = parse_xml(map_to_svg(map, pts));
  const Element* path = root->find_id("scan-points");
  ASSERT_NE(path, nullptr);
  const std::string d = path->attr("d");
  EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 2);
  // The first square is centred on (1.01, 2.01): pixel (99.1, 89.9), side 1 px.
  const auto n = numbers(d.substr(1, d.find('h') - 1));
  ASSERT_EQ(n.size(), 2u);
  EXPECT_NEAR(n[0], 98.6, 0.01);
  EXPECT_NEAR(n[1], 89.4, 0.01);
}

TEST(SvgExport, EmptyMapStillDrawsAFrame) {
  const auto root = parse_xml(map_to_svg(VehicleMap{}, {}));
  // 20 m square around the origin plus the 3 m margin on each side.
  EXPECT_DOUBLE_EQ(std::stod(root->attr("width")), 260.0);
  EXPECT_NE(root->find_id("vehicles"), nullptr);
  EXPECT_EQ(root->find_id("trajectory"), nullptr);
}

TEST(SvgExport, ResolutionScalesTheDocument) {
  ExportOptions o;
  o.svg_px_per_m = 4.0;
  const auto root = parse_xml(map_to_svg(test::sample_map(), {}, o));
  EXPECT_DOUBLE_EQ(std::stod(root->attr("width")), 107.6);
}

TEST(SvgExport, TreesAreCirclesOfTheirDiameterAtTheirPixels) {
  const auto root = parse_xml(map_to_svg(test::sample_tree_map(), {}));
  // Extent x [-9.05, 16.1] (25.15 m), y [-5.05, 10.6] (15.65 m) at 10 px/m.
  EXPECT_NEAR(std::stod(root->attr("width")), 251.5, 0.01);
  EXPECT_NEAR(std::stod(root->attr("height")), 156.5, 0.01);
  std::vector<const Element*> titles;
  root->collect("title", titles);
  ASSERT_EQ(titles.size(), 1u);
  EXPECT_EQ(titles[0]->text, "parkmap map of park.log: 3 trees");
  const Element* group = root->find_id("trees");
  ASSERT_NE(group, nullptr);
  EXPECT_EQ(group->attr("fill"), export_style::kTreeFill.hex());
  EXPECT_EQ(group->attr("stroke"), export_style::kTreeStroke.hex());
  std::vector<const Element*> circles;
  group->collect("circle", circles);
  ASSERT_EQ(circles.size(), 3u);
  struct Expect {
    int id;
    double cx, cy, r;
  };
  // px = ((x + 9.05) * 10, (10.6 - y) * 10); r = diameter / 2 * 10, at least 2 px (tree 4's
  // 0.1 m trunk would be 0.5 px).
  const Expect expected[] = {{1, 110.5, 76.0, 3.0}, {4, 30.5, 126.0, 2.0}, {7, 215.5, 36.0, 6.0}};
  for (size_t k = 0; k < 3; ++k) {
    const Expect& ex = expected[k];
    SCOPED_TRACE(ex.id);
    EXPECT_EQ(circles[k]->attr("id"), "tree-" + std::to_string(ex.id));
    EXPECT_NEAR(std::stod(circles[k]->attr("cx")), ex.cx, 0.01);
    EXPECT_NEAR(std::stod(circles[k]->attr("cy")), ex.cy, 0.01);
    EXPECT_NEAR(std::stod(circles[k]->attr("r")), ex.r, 0.01);
  }
  // A vehicle map has no tree elements, a tree map's vehicle group is empty.
  EXPECT_EQ(parse_xml(map_to_svg(test::sample_map(), {}))->find_id("trees"), nullptr);
  std::vector<const Element*> rects;
  root->find_id("vehicles")->collect("rect", rects);
  EXPECT_TRUE(rects.empty());
}

TEST(SvgExport, TreeEllipsesAreTwoSigmaAlongThePrincipalAxes) {
  const VehicleMap map = test::sample_tree_map();
  const auto root = parse_xml(map_to_svg(map, {}));
  const Element* group = root->find_id("tree-uncertainty");
  ASSERT_NE(group, nullptr);
  std::vector<const Element*> ellipses;
  group->collect("ellipse", ellipses);
  ASSERT_EQ(ellipses.size(), 3u);
  struct Expect {
    int id;
    double cx, cy, rx, ry, rot;
  };
  // Tree 1: sigma 0.2 m along x, 0.1 m along y -> 4 x 2 px, unrotated. Tree 4: eigenvalues
  // 0.07 +- sqrt(0.0013) m^2 -> 2 sqrt(0.1060555) * 10 = 6.513 and 2 sqrt(0.0339445) * 10 =
  // 3.685 px, major axis at atan(2 * 0.03 / (0.09 - 0.05)) / 2 = 28.155 deg counter-clockwise,
  // i.e. rotate(-28.155) on screen. Tree 7: a 1 px circle (sigma 5 cm), any rotation.
  const Expect expected[] = {{1, 110.5, 76.0, 4.0, 2.0, 0.0},
                             {4, 30.5, 126.0, 6.513, 3.685, -28.155},
                             {7, 215.5, 36.0, 1.0, 1.0, 0.0}};
  for (size_t k = 0; k < 3; ++k) {
    const Expect& ex = expected[k];
    SCOPED_TRACE(ex.id);
    EXPECT_EQ(ellipses[k]->attr("id"), "tree-" + std::to_string(ex.id) + "-2sigma");
    const auto t = numbers(ellipses[k]->attr("transform"));
    ASSERT_EQ(t.size(), 3u) << ellipses[k]->attr("transform");
    EXPECT_NEAR(t[0], ex.cx, 0.01);
    EXPECT_NEAR(t[1], ex.cy, 0.01);
    if (ex.id != 7) {
      EXPECT_NEAR(t[2], ex.rot, 0.002);
    }
    EXPECT_NEAR(std::stod(ellipses[k]->attr("rx")), ex.rx, 0.01);
    EXPECT_NEAR(std::stod(ellipses[k]->attr("ry")), ex.ry, 0.01);
  }
  // The ellipses are optional; the discs stay.
  ExportOptions o;
  o.draw_tree_ellipses = false;
  const auto plain = parse_xml(map_to_svg(map, {}, o));
  EXPECT_EQ(plain->find_id("tree-uncertainty"), nullptr);
  EXPECT_NE(plain->find_id("tree-7"), nullptr);
}

TEST(SvgExport, FileRoundTripAndAtomicity) {
  const VehicleMap map = test::sample_map();
  test::ScratchDir dir;
  export_svg(dir.file("map.svg"), map, {});
  EXPECT_EQ(test::read_file(dir.file("map.svg")), map_to_svg(map, {}));
  test::expect_atomic_write_failures([&](const std::string& path) { export_svg(path, map, {}); },
                                     "map.svg");
}

}  // namespace
}  // namespace parkmap
