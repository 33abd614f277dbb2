#include "core/io/png_export.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>

#include "core/io/atomic_file.h"
#include "core/io/diagnostic.h"
#include "core/io/export_style.h"
#include "core/io/grid_drawing.h"
#include "core/io/map_extent.h"

namespace parkmap {

namespace {

namespace style = export_style;

cv::Scalar bgr(const style::Rgb& c) { return {double(c.b), double(c.g), double(c.r)}; }

// OpenCV draws sub-pixel positions as fixed point with `kShift` fractional bits.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point fixed_point(const Eigen::Vector2d& px) {
  // Pixel (u, v) is the square [u, u + 1); OpenCV's integer coordinates are pixel centres.
  return {static_cast<int>(std::lround((px.x() - 0.5) * kScale)),
          static_cast<int>(std::lround((px.y() - 0.5) * kScale))};
}

cv::Point pixel(const Eigen::Vector2d& px) {
  return {static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y()))};
}

void draw_scan_points(cv::Mat& img, const PixelMapping& px,
                      const std::vector<Eigen::Vector2d>& points) {
  const int half = std::max(0, static_cast<int>(std::lround(0.025 * px.px_per_m)) - 1);
  const cv::Vec3b colour(style::kScanPoints.b, style::kScanPoints.g, style::kScanPoints.r);
  for (const auto& p : points) {
    const cv::Point c = pixel(px.to_px(p));
    for (int v = c.y - half; v <= c.y + half; ++v) {
      for (int u = c.x - half; u <= c.x + half; ++u) {
        if (u >= 0 && v >= 0 && u < img.cols && v < img.rows) img.at<cv::Vec3b>(v, u) = colour;
      }
    }
  }
}

void draw_trajectory(cv::Mat& img, const PixelMapping& px, const Trajectory& trajectory) {
  if (trajectory.size() < 2) return;
  std::vector<cv::Point> pts;
  pts.reserve(trajectory.size());
  for (const auto& tp : trajectory) pts.push_back(fixed_point(px.to_px(tp.pose.translation())));
  const int thickness = std::max(1, static_cast<int>(std::lround(0.1 * px.px_per_m)));
  cv::polylines(img, pts, false, bgr(style::kTrajectory), thickness, cv::LINE_AA, kShift);
}

void draw_vehicles(cv::Mat& img, const PixelMapping& px, const VehicleMap& map, bool ids) {
  for (const auto& v : map.vehicles) {
    std::vector<cv::Point> corners;
    for (const auto& c : v.box().corners()) corners.push_back(fixed_point(px.to_px(c)));
    cv::fillConvexPoly(img, corners, bgr(style::kVehicleFill), cv::LINE_AA, kShift);
    cv::polylines(img, corners, true, bgr(style::kVehicleStroke), 1, cv::LINE_AA, kShift);
    const double width_px = v.width_m * px.px_per_m;
    if (!ids || width_px < 12.0) continue;
    const std::string label = std::to_string(v.id);
    const double font = std::min(1.0, width_px / 40.0);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
    const cv::Point c = pixel(px.to_px(v.pose.translation()));
    cv::putText(img, label, {c.x - size.width / 2, c.y + size.height / 2}, cv::FONT_HERSHEY_SIMPLEX,
                font, bgr(style::kText), 1, cv::LINE_AA);
  }
}

// Trees (issue 10): a filled, outlined disc of the fitted diameter, at least
// kTreeMinRadiusPx, as in map.svg.
void draw_trees(cv::Mat& img, const PixelMapping& px, const VehicleMap& map) {
  for (const auto& t : map.trees) {
    const cv::Point c = fixed_point(px.to_px(t.position));
    const double r_px = std::max(style::kTreeMinRadiusPx, 0.5 * t.diameter_m * px.px_per_m);
    const int r = static_cast<int>(std::lround(r_px * kScale));
    cv::circle(img, c, r, bgr(style::kTreeFill), cv::FILLED, cv::LINE_AA, kShift);
    cv::circle(img, c, r, bgr(style::kTreeStroke), 1, cv::LINE_AA, kShift);
  }
}

void draw_axes_and_scale(cv::Mat& img, const PixelMapping& px) {
  const MapExtent& e = px.extent;
  const double step = nice_length_m(std::max(e.width_m(), e.height_m()) / 6.0);
  const cv::Point o = pixel(px.to_px({0.0, 0.0}));
  cv::arrowedLine(img, o, pixel(px.to_px({step, 0.0})), bgr(style::kAxisX), 2, cv::LINE_AA);
  cv::arrowedLine(img, o, pixel(px.to_px({0.0, step})), bgr(style::kAxisY), 2, cv::LINE_AA);
  const double bar_m = nice_length_m(0.25 * e.width_m());
  const int x1 = img.cols - 10, y = img.rows - 12;
  const int x0 = x1 - static_cast<int>(std::lround(bar_m * px.px_per_m));
  const cv::Scalar ink = bgr(style::kText);
  cv::line(img, {x0, y}, {x1, y}, ink, 2);
  cv::line(img, {x0, y}, {x0, y - 5}, ink, 2);
  cv::line(img, {x1, y}, {x1, y - 5}, ink, 2);
  const std::string label = length_label(bar_m) + " m";
  int baseline = 0;
  const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline);
  cv::putText(img, label, {(x0 + x1 - size.width) / 2, y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.4, ink,
              1, cv::LINE_AA);
}

}  // namespace

cv::Mat render_map_image(const VehicleMap& map, const std::vector<Eigen::Vector2d>& scan_points,
                         const ExportOptions& options) {
  if (!(options.png_px_per_m > 0.0)) {
    throw InputError("PNG resolution must be positive, got " +
                     std::to_string(options.png_px_per_m) + " px/m");
  }
  const PixelMapping px{drawn_extent(map, scan_points, options), options.png_px_per_m};
  const double w = std::ceil(px.width_px()), h = std::ceil(px.height_px());
  if (w > options.png_max_side_px || h > options.png_max_side_px) {
    throw InputError("PNG would be " + std::to_string(std::lround(w)) + " x " +
                     std::to_string(std::lround(h)) + " px (at most " +
                     std::to_string(options.png_max_side_px) +
                     " per side): lower the resolution (px per metre)");
  }
  cv::Mat img(static_cast<int>(h), static_cast<int>(w), CV_8UC3, bgr(style::kBackground));
  if (options.grid) draw_grid(img, px, *options.grid);
  draw_scan_points(img, px, scan_points);
  draw_trajectory(img, px, map.trajectory);
  draw_vehicles(img, px, map, options.draw_ids);
  draw_trees(img, px, map);
  draw_axes_and_scale(img, px);
  return img;
}

void save_png_image(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    throw IoError("cannot write " + path + ": PNG encoding failed");
  }
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

void export_png(const std::string& path, const VehicleMap& map,
                const std::vector<Eigen::Vector2d>& scan_points, const ExportOptions& options) {
  save_png_image(path, render_map_image(map, scan_points, options));
}

}  // namespace parkmap
