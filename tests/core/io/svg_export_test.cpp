#include "core/io/svg_export.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <sstream>

#include "tests/core/io/map_export_helpers.h"

namespace parkmap {
namespace {

// A deliberately small XML reader for the test: elements, attributes, text, the prolog and
// comments. It rejects what an XML parser rejects in our output: unbalanced or mismatched tags,
// unquoted or duplicate attributes, bare '&' or '<' in text, more than one root.
struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;
  std::vector<std::unique_ptr<Element>> children;
  const Element* parent = nullptr;

  std::string attr(const std::string& k) const {
    auto it = attrs.find(k);
    return it == attrs.end() ? "" : it->second;
  }
  // Depth-first search by id.
  const Element* find_id(const std::string& id) const {
    if (attr("id") == id) return this;
    for (const auto& c : children) {
      if (const Element* e = c->find_id(id)) return e;
    }
    return nullptr;
  }
  void collect(const std::string& tag, std::vector<const Element*>& out) const {
    if (name == tag) out.push_back(this);
    for (const auto& c : children) c->collect(tag, out);
  }
};

class XmlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string unescape(const std::string& s) {
  static const std::map<std::string, std::string> entities = {
      {"amp", "&"}, {"lt", "<"}, {"gt", ">"}, {"quot", "\""}, {"apos", "'"}};
  std::string r;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<') throw XmlError("bare '<' in text");
    if (s[i] != '&') {
      r += s[i];
      continue;
    }
    const size_t end = s.find(';', i);
    if (end == std::string::npos) throw XmlError("bare '&'");
    const auto it = entities.find(s.substr(i + 1, end - i - 1));
    if (it == entities.end()) throw XmlError("unknown entity " + s.substr(i, end - i + 1));
    r += it->second;
    i = end;
  }
  return r;
}

std::unique_ptr<Element> parse_xml(const std::string& doc) {
  size_t i = 0;
  if (doc.rfind("<?xml", 0) == 0) i = doc.find("?>") + 2;
  std::unique_ptr<Element> root;
  Element* cur = nullptr;
  auto skip_ws = [&] {
    while (i < doc.size() && std::isspace(static_cast<unsigned char>(doc[i]))) ++i;
  };
  while (true) {
    const size_t lt = doc.find('<', i);
    const std::string text = doc.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    if (cur) {
      cur->text += unescape(text);
    } else if (text.find_first_not_of(" \t\r\n") != std::string::npos) {
      throw XmlError("text outside the root element");
    }
    if (lt == std::string::npos) break;
    i = lt + 1;
    if (doc.compare(i, 3, "!--") == 0) {
      i = doc.find("-->", i) + 3;
      continue;
    }
    if (doc[i] == '/') {
      const size_t gt = doc.find('>', i);
      const std::string name = doc.substr(i + 1, gt - i - 1);
      if (!cur || cur->name != name) throw XmlError("mismatched </" + name + ">");
      cur = const_cast<Element*>(cur->parent);
      i = gt + 1;
      continue;
    }
    auto e = std::make_unique<Element>();
    while (i < doc.size() &&
           (std::isalnum(static_cast<unsigned char>(doc[i])) || doc[i] == '-' || doc[i] == ':')) {
      e->name += doc[i++];
    }
    if (e->name.empty()) throw XmlError("empty tag name at " + std::to_string(i));
    bool self_closing = false;
    while (true) {
      skip_ws();
      if (doc.compare(i, 2, "/>") == 0) {
        self_closing = true;
        i += 2;
        break;
      }
      if (doc[i] == '>') {
        ++i;
        break;
      }
      const size_t eq = doc.find('=', i);
      const std::string key = doc.substr(i, eq - i);
      if (key.empty() || key.find_first_of(" <>\"") != std::string::npos) {
        throw XmlError("bad attribute in <" + e->name + ">");
      }
      if (doc[eq + 1] != '"') throw XmlError("unquoted attribute " + key);
      const size_t close = doc.find('"', eq + 2);
      if (!e->attrs.emplace(key, unescape(doc.substr(eq + 2, close - eq - 2))).second) {
        throw XmlError("duplicate attribute " + key);
      }
      i = close + 1;
    }
    Element* raw = e.get();
    e->parent = cur;
    if (cur) {
      cur->children.push_back(std::move(e));
    } else if (!root) {
      root = std::move(e);
    } else {
      throw XmlError("second root element <" + raw->name + ">");
    }
    if (!self_closing) cur = raw;
  }
  if (cur) throw XmlError("unclosed <" + cur->name + ">");
  if (!root) throw XmlError("no root element");
  return root;
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> r;
  std::string t = s;
  for (char& c : t) {
    if (c == ',' || c == '(' || c == ')') c = ' ';
  }
  std::istringstream in(t);
  std::string w;
  while (in >> w) {
    try {
      r.push_back(std::stod(w));
    } catch (const std::exception&) {
      // words such as "translate" and "rotate"
    }
  }
  return r;
}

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
