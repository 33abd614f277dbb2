#include "core/io/grid_drawing.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/io/diagnostic.h"
#include "core/io/export_style.h"
#include "core/io/text_fields.h"

namespace parkmap {

namespace {

namespace style = export_style;

cv::Mat coloured(const GridMap& grid) {
  cv::Mat out(grid.rows(), grid.cols(), CV_8UC3);
  const auto bgr = [](const style::Rgb& c) { return cv::Vec3b(c.b, c.g, c.r); };
  const cv::Vec3b free = bgr(style::kGridFree), occupied = bgr(style::kGridOccupied),
                  unknown = bgr(style::kGridUnknown);
  for (int r = 0; r < grid.rows(); ++r) {
    const uint8_t* src = grid.image.ptr<uint8_t>(r);
    cv::Vec3b* dst = out.ptr<cv::Vec3b>(r);
    for (int c = 0; c < grid.cols(); ++c) {
      dst[c] = src[c] == GridMap::kFree ? free : src[c] == GridMap::kOccupied ? occupied : unknown;
    }
  }
  return out;
}

std::string base64(const std::vector<uchar>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string s;
  s.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = static_cast<uint32_t>(bytes[i]) << 16;
    if (n > 1) v |= static_cast<uint32_t>(bytes[i + 1]) << 8;
    if (n > 2) v |= bytes[i + 2];
    s += digits[(v >> 18) & 63];
    s += digits[(v >> 12) & 63];
    s += n > 1 ? digits[(v >> 6) & 63] : '=';
    s += n > 2 ? digits[v & 63] : '=';
  }
  return s;
}

}  // namespace

MapExtent drawn_extent(const VehicleMap& map, const std::vector<Eigen::Vector2d>& scan_points,
                       const ExportOptions& options) {
  if (!options.grid) return map_extent(map, scan_points, options.margin_m);
  std::vector<Eigen::Vector2d> points = scan_points;
  points.push_back(options.grid->origin_m);
  points.push_back(options.grid->max_corner_m());
  return map_extent(map, points, options.margin_m);
}

void draw_grid(cv::Mat& image, const PixelMapping& px, const GridMap& grid) {
  if (grid.image.empty()) return;
  // Image pixel (u, v)'s centre -> grid pixel coordinates (OpenCV's integer coordinates are
  // pixel centres): col + 0.5 = (min_x + (u + 0.5) / s - origin_x) / r, and
  // row + 0.5 = (top - (max_y - (v + 0.5) / s)) / r with top = origin_y + rows * r.
  const double s = px.px_per_m, r = grid.resolution_m;
  const double top = grid.max_corner_m().y();
  cv::Mat m = (cv::Mat_<double>(2, 3) << 1.0 / (s * r), 0.0,
               (px.extent.min_x_m + 0.5 / s - grid.origin_m.x()) / r - 0.5, 0.0, 1.0 / (s * r),
               (top - px.extent.max_y_m + 0.5 / s) / r - 0.5);
  cv::warpAffine(coloured(grid), image, m, image.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                 cv::BORDER_TRANSPARENT);
}

std::string grid_svg_element(const PixelMapping& px, const GridMap& grid) {
  if (grid.image.empty()) return "";
  std::vector<uchar> png;
  if (!cv::imencode(".png", coloured(grid), png)) throw IoError("grid: PNG encoding failed");
  const Eigen::Vector2d top_left = px.to_px({grid.origin_m.x(), grid.max_corner_m().y()});
  return "<image id=\"grid\" x=\"" + fixed_decimals(top_left.x()) + "\" y=\"" +
         fixed_decimals(top_left.y()) + "\" width=\"" +
         fixed_decimals(grid.width_m() * px.px_per_m) + "\" height=\"" +
         fixed_decimals(grid.height_m() * px.px_per_m) +
         "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" "
         "xmlns:xlink=\"http://www.w3.org/1999/xlink\" xlink:href=\"data:image/png;base64," +
         base64(png) + "\"/>\n";
}

}  // namespace parkmap
