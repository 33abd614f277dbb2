#include "core/io/grid_files.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/diagnostic.h"
#include "core/io/png_export.h"
#include "core/io/text_fields.h"

namespace parkmap {

namespace {

constexpr double kOccupiedThresh = 0.65;
constexpr double kFreeThresh = 0.196;

// Micrometres are far below any cell; rounding keeps "-12.35" from printing as
// "-12.350000000000001".
void write_metres(std::ostream& out, double v) {
  const double r = std::round(v * 1e6) / 1e6;
  write_shortest(out, r == 0.0 ? 0.0 : r);
}

std::string trim(std::string s) {
  const auto not_space = [](char c) { return !is_field_space(c); };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
  s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
    s = s.substr(1, s.size() - 2);
  return s;
}

struct GridYaml {
  std::string image;
  std::optional<double> resolution_m;
  std::optional<Eigen::Vector3d> origin;
  bool negate = false;
  double occupied_thresh = kOccupiedThresh;
  double free_thresh = kFreeThresh;
};

GridYaml parse_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot open grid file " + path);
  GridYaml y;
  std::string line;
  int64_t n = 0;
  const auto fail = [&](const std::string& message) {
    throw InputError(Diagnostic{path, n, -1, message});
  };
  const auto number = [&](const std::string& key, const std::string& text) {
    double v = 0.0;
    if (!parse_double(text, v)) fail(key + ": expected a number, got '" + text + "'");
    return v;
  };
  while (std::getline(in, line)) {
    ++n;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (trim(line).empty()) continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) fail("expected 'key: value', got '" + trim(line) + "'");
    const std::string key = trim(line.substr(0, colon)), value = trim(line.substr(colon + 1));
    if (key == "image") {
      if (value.empty()) fail("image: expected a file name");
      y.image = value;
    } else if (key == "resolution") {
      y.resolution_m = number(key, value);
      if (!(*y.resolution_m > 0.0)) fail("resolution: expected a positive number of metres");
    } else if (key == "origin") {
      if (value.size() < 2 || value.front() != '[' || value.back() != ']')
        fail("origin: expected [x, y, yaw], got '" + value + "'");
      std::stringstream items(value.substr(1, value.size() - 2));
      std::vector<double> v;
      for (std::string item; std::getline(items, item, ',');) v.push_back(number(key, trim(item)));
      if (v.size() != 3)
        fail("origin: expected 3 numbers [x, y, yaw], got " + std::to_string(v.size()));
      if (v[2] != 0.0) fail("origin: a rotated grid (yaw not 0) is not supported");
      y.origin = Eigen::Vector3d(v[0], v[1], v[2]);
    } else if (key == "negate") {
      if (value != "0" && value != "1") fail("negate: expected 0 or 1, got '" + value + "'");
      y.negate = value == "1";
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      const double t = number(key, value);
      if (!(t >= 0.0 && t <= 1.0)) fail(key + ": expected a probability in [0, 1]");
      (key == "free_thresh" ? y.free_thresh : y.occupied_thresh) = t;
    } else if (key == "mode") {
      if (value == "raw") fail("mode: raw is not supported (expected trinary or scale)");
      if (value != "trinary" && value != "scale")
        fail("mode: expected trinary or scale, got '" + value + "'");
    }
  }
  n = 0;  // the missing keys are reported for the whole file
  if (y.image.empty()) fail("no 'image:' key");
  if (!y.resolution_m) fail("no 'resolution:' key");
  if (!y.origin) fail("no 'origin:' key");
  return y;
}

}  // namespace

std::vector<std::string> save_grid_files(const std::string& yaml_path, const GridMap& grid) {
  const std::filesystem::path yaml(yaml_path);
  const std::string image_name = yaml.stem().string() + ".png";
  const std::string image_path = (yaml.parent_path() / image_name).string();
  save_png_image(image_path, grid.image);
  write_file_atomically(yaml_path, [&](std::ostream& out) {
    out << "image: " << image_name << "\nresolution: ";
    write_metres(out, grid.resolution_m);
    out << "\norigin: [";
    write_metres(out, grid.origin_m.x());
    out << ", ";
    write_metres(out, grid.origin_m.y());
    out << ", 0.0]\nnegate: 0\noccupied_thresh: " << kOccupiedThresh
        << "\nfree_thresh: " << kFreeThresh << "\nmode: trinary\n";
  });
  return {image_path, yaml_path};
}

GridMap load_grid_files(const std::string& yaml_path) {
  const GridYaml y = parse_yaml(yaml_path);
  // Relative to the YAML's folder (an absolute name stays as it is).
  const std::string image_path =
      (std::filesystem::path(yaml_path).parent_path() / y.image).string();
  std::ifstream in(image_path, std::ios::binary);
  if (!in) throw IoError("cannot open grid image " + image_path + " (named by " + yaml_path + ")");
  const std::vector<uchar> bytes((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
  cv::Mat image = bytes.empty() ? cv::Mat() : cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw InputError(image_path + ": not an image OpenCV can read");
  if (image.depth() != CV_8U) throw InputError(image_path + ": expected 8 bits per channel");
  if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2GRAY);
  if (image.channels() != 1) throw InputError(image_path + ": expected a grey or colour image");
  GridMap g;
  g.resolution_m = *y.resolution_m;
  g.origin_m = y.origin->head<2>();
  g.image = cv::Mat(image.rows, image.cols, CV_8UC1);
  for (int r = 0; r < image.rows; ++r) {
    const uint8_t* src = image.ptr<uint8_t>(r);
    uint8_t* dst = g.image.ptr<uint8_t>(r);
    for (int c = 0; c < image.cols; ++c) {
      const double p = y.negate ? src[c] / 255.0 : (255.0 - src[c]) / 255.0;
      dst[c] = p > y.occupied_thresh ? GridMap::kOccupied
               : p < y.free_thresh   ? GridMap::kFree
                                     : GridMap::kUnknown;
    }
  }
  return g;
}

}  // namespace parkmap
