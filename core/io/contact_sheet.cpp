#include "core/io/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "core/io/diagnostic.h"
#include "core/io/export_style.h"

namespace parkmap {

namespace {

namespace style = export_style;

cv::Scalar bgr(const style::Rgb& c) { return {double(c.b), double(c.g), double(c.r)}; }

// OpenCV draws sub-pixel positions as fixed point with `kShift` fractional bits.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// A continuous pixel position (pixel (u, v) is the square [u, u + 1)) as OpenCV fixed point,
// whose integer coordinates are pixel centres.
cv::Point fixed_point(const Eigen::Vector2d& px) {
  return {static_cast<int>(std::lround((px.x() - 0.5) * kScale)),
          static_cast<int>(std::lround((px.y() - 0.5) * kScale))};
}

// Vehicle frame (metres, +x along the long axis, +y left) -> continuous tile pixels.
struct TileMapping {
  double centre_px;
  double px_per_m;
  Eigen::Vector2d to_px(const Eigen::Vector2d& local) const {
    return {centre_px + local.x() * px_per_m, centre_px - local.y() * px_per_m};
  }
};

// The largest font scale not above `scale` at which `text` is at most `max_width_px` wide.
double fitting_scale(const std::string& text, double scale, int max_width_px) {
  int baseline = 0;
  const int w = cv::getTextSize(text, kFont, scale, 1, &baseline).width;
  return w > max_width_px && w > 0 ? scale * max_width_px / w : scale;
}

// Draws `text` with its baseline at `origin`, shrunk to fit `max_width_px`.
void put_text(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
              int max_width_px) {
  cv::putText(img, text, origin, kFont, fitting_scale(text, scale, max_width_px), bgr(style::kText),
              1, cv::LINE_AA);
}

void draw_box(cv::Mat& tile, const TileMapping& m, const MapVehicle& v) {
  const OrientedBox local{Pose2(), v.length_m, v.width_m};
  std::vector<cv::Point> corners;
  for (const auto& c : local.corners()) corners.push_back(fixed_point(m.to_px(c)));
  cv::fillConvexPoly(tile, corners, bgr(style::kVehicleFill), cv::LINE_8, kShift);
  cv::polylines(tile, corners, true, bgr(style::kVehicleStroke), 1, cv::LINE_8, kShift);
}

void draw_points(cv::Mat& tile, const TileMapping& m, const MapVehicle& v,
                 const std::vector<Eigen::Vector2d>& points, double radius_m, int dot_radius_px) {
  const cv::Vec3b colour(kContactSheetPoint.b, kContactSheetPoint.g, kContactSheetPoint.r);
  const double r2 = radius_m * radius_m;
  const Eigen::Vector2d centre = v.pose.translation();
  for (const auto& p : points) {
    if ((p - centre).squaredNorm() > r2) continue;
    const Eigen::Vector2d px = m.to_px(v.pose.inverse_transform(p));
    const int u0 = static_cast<int>(std::floor(px.x()));
    const int v0 = static_cast<int>(std::floor(px.y()));
    for (int row = v0 - dot_radius_px; row <= v0 + dot_radius_px; ++row) {
      for (int col = u0 - dot_radius_px; col <= u0 + dot_radius_px; ++col) {
        if (col >= 0 && row >= 0 && col < tile.cols && row < tile.rows) {
          tile.at<cv::Vec3b>(row, col) = colour;
        }
      }
    }
  }
}

std::string caption_line1(const MapVehicle& v, const std::string& cls) {
  return "#" + std::to_string(v.id) + " " + (cls.empty() ? "unknown" : cls) + "  obs " +
         std::to_string(v.observations);
}

std::string caption_line2(const MapVehicle& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "sup %.2f  %.2f x %.2f m", v.support, v.length_m, v.width_m);
  return buf;
}

// Font scale of the captions: 0.4 on a 200 px tile, proportional, at least 0.3.
double caption_scale(int tile_px) { return std::max(0.3, 0.4 * tile_px / 200.0); }

void draw_caption(cv::Mat& tile, const MapVehicle& v, const std::string& cls) {
  const double scale = caption_scale(tile.cols);
  int baseline = 0;
  const int line_px = cv::getTextSize("#0", kFont, scale, 1, &baseline).height + 4;
  cv::rectangle(tile, cv::Rect(0, 0, tile.cols, 2 * line_px + 3), bgr(style::kBackground),
                cv::FILLED);
  put_text(tile, caption_line1(v, cls), {3, line_px}, scale, tile.cols - 6);
  put_text(tile, caption_line2(v), {3, 2 * line_px}, scale, tile.cols - 6);
}

void draw_scale_bar(cv::Mat& tile, const TileMapping& m) {
  const double bar_m = 2.0 * m.px_per_m <= 0.25 * tile.cols ? 2.0 : 1.0;
  const int x0 = 6, y = tile.rows - 8;
  const int x1 = x0 + static_cast<int>(std::lround(bar_m * m.px_per_m));
  const std::string label = bar_m == 2.0 ? "2 m" : "1 m";
  const double scale = caption_scale(tile.cols);
  int baseline = 0;
  const cv::Size text = cv::getTextSize(label, kFont, scale, 1, &baseline);
  // On a background patch, so that scan points under it do not hide it.
  cv::rectangle(tile, cv::Point(x0 - 3, y - std::max(5, text.height) - 3),
                cv::Point(x1 + 4 + text.width + 2, y + 3), bgr(style::kBackground), cv::FILLED);
  const cv::Scalar ink = bgr(style::kText);
  cv::line(tile, {x0, y}, {x1, y}, ink, 2);
  cv::line(tile, {x0, y}, {x0, y - 4}, ink, 1);
  cv::line(tile, {x1, y}, {x1, y - 4}, ink, 1);
  cv::putText(tile, label, {x1 + 4, y}, kFont, scale, ink, 1, cv::LINE_AA);
}

// The tile's right and bottom edges in a light grey, so neighbouring tiles stay apart.
void draw_frame(cv::Mat& tile) {
  const cv::Scalar grey(200, 200, 200);
  cv::line(tile, {tile.cols - 1, 0}, {tile.cols - 1, tile.rows - 1}, grey, 1);
  cv::line(tile, {0, tile.rows - 1}, {tile.cols - 1, tile.rows - 1}, grey, 1);
}

// One vehicle's tile (tile_px square, already cut from the sheet or standalone).
void draw_tile(cv::Mat& tile, const MapVehicle& v, const std::vector<Eigen::Vector2d>& points,
               const std::string& cls, const ContactSheetOptions& options) {
  const TileMapping mapping{0.5 * options.tile_px, options.tile_px / (2.0 * options.radius_m)};
  draw_box(tile, mapping, v);
  draw_points(tile, mapping, v, points, options.radius_m, options.dot_radius_px);
  draw_caption(tile, v, cls);
  if (options.scale_bar) draw_scale_bar(tile, mapping);
  draw_frame(tile);
}

void check(const ContactSheetOptions& o) {
  auto fail = [](const std::string& what) { throw InputError("contact sheet: " + what); };
  if (o.tile_px < 64 || o.tile_px > 4096) fail("tile_px must be in [64, 4096]");
  if (o.columns < 0) fail("columns must be >= 0");
  if (!(o.radius_m > 0.0 && o.radius_m <= 1000.0)) fail("radius_m must be in (0, 1000]");
  if (o.title_px < 16 || o.title_px > 1024) fail("title_px must be in [16, 1024]");
  if (o.dot_radius_px < 0 || o.dot_radius_px > 16) fail("dot_radius_px must be in [0, 16]");
}

}  // namespace

cv::Size contact_sheet_grid(size_t vehicles, const ContactSheetOptions& options) {
  const size_t n = std::max<size_t>(1, vehicles);
  size_t columns = options.columns > 0
                       ? static_cast<size_t>(options.columns)
                       : static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  columns = std::clamp<size_t>(columns, 1, n);
  const size_t rows = (n + columns - 1) / columns;
  return {static_cast<int>(columns), static_cast<int>(rows)};
}

cv::Mat render_contact_sheet(const VehicleMap& map, const std::vector<Eigen::Vector2d>& points,
                             const std::vector<std::string>& classes,
                             const ContactSheetOptions& options) {
  check(options);
  const int tile_px = options.tile_px;
  const cv::Size grid = contact_sheet_grid(map.vehicles.size(), options);
  cv::Mat sheet(options.title_px + grid.height * tile_px, grid.width * tile_px, CV_8UC3,
                bgr(style::kBackground));

  const std::string log = options.log_name.empty() ? map.source_log : options.log_name;
  const size_t n = map.vehicles.size();
  const std::string title =
      (log.empty() ? "map" : log) + ": " + std::to_string(n) + (n == 1 ? " vehicle" : " vehicles");
  const double title_scale = std::min(0.6, 0.025 * options.title_px);
  put_text(sheet, title, {6, options.title_px * 2 / 3}, title_scale, sheet.cols - 12);
  cv::line(sheet, {0, options.title_px - 1}, {sheet.cols - 1, options.title_px - 1},
           bgr(style::kText), 1);

  if (n == 0) {
    cv::Mat tile = sheet(cv::Rect(0, options.title_px, tile_px, tile_px));
    const std::string text = "no vehicles";
    const double scale = fitting_scale(text, 0.6, tile_px - 12);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
    put_text(tile, text, {(tile_px - size.width) / 2, (tile_px + size.height) / 2}, scale,
             tile_px - 12);
    return sheet;
  }

  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return map.vehicles[a].id < map.vehicles[b].id; });
  for (size_t k = 0; k < n; ++k) {
    const size_t i = order[k];
    const MapVehicle& v = map.vehicles[i];
    const int c = static_cast<int>(k % static_cast<size_t>(grid.width));
    const int r = static_cast<int>(k / static_cast<size_t>(grid.width));
    cv::Mat tile = sheet(cv::Rect(c * tile_px, options.title_px + r * tile_px, tile_px, tile_px));
    draw_tile(tile, v, points, i < classes.size() ? classes[i] : std::string(), options);
  }
  return sheet;
}

cv::Mat render_contact_tile(const MapVehicle& vehicle, const std::vector<Eigen::Vector2d>& points,
                            const ContactSheetOptions& options) {
  check(options);
  cv::Mat tile(options.tile_px, options.tile_px, CV_8UC3, bgr(style::kBackground));
  draw_tile(tile, vehicle, points, to_string(vehicle.size_class), options);
  return tile;
}

}  // namespace parkmap
