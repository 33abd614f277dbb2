#include "core/io/svg_export.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "core/geometry/angle.h"
#include "core/geometry/cell_thinning.h"
#include "core/io/atomic_file.h"
#include "core/io/export_style.h"
#include "core/io/grid_drawing.h"
#include "core/io/map_extent.h"
#include "core/io/text_fields.h"

namespace parkmap {

namespace {

namespace style = export_style;

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      case '\'':
        r += "&apos;";
        break;
      default:
        // Control characters are not allowed in XML 1.0 text.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') r += c;
    }
  }
  return r;
}

// Tick label: as many decimals as the step needs.
std::string metres(double v, double step_m) {
  return fixed_decimals(
      v, step_m >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step_m) - 1e-9)));
}

void write_scan_points(std::ostream& o, const PixelMapping& px,
                       const std::vector<Eigen::Vector2d>& points) {
  if (points.empty()) return;
  const double cell_m = std::max(0.05, 1.0 / px.px_per_m);
  const double side_px = std::max(1.0, 0.05 * px.px_per_m);
  CellThinning seen(cell_m);
  o << "<path id=\"scan-points\" fill=\"" << style::kScanPoints.hex() << "\" d=\"";
  for (const auto& p : points) {
    if (!seen.insert(p)) continue;
    const Eigen::Vector2d q = px.to_px(p);
    o << 'M' << fixed_decimals(q.x() - 0.5 * side_px) << ' '
      << fixed_decimals(q.y() - 0.5 * side_px) << 'h' << fixed_decimals(side_px) << 'v'
      << fixed_decimals(side_px) << 'h' << fixed_decimals(-side_px) << 'z';
  }
  o << "\"/>\n";
}

void write_trajectory(std::ostream& o, const PixelMapping& px, const Trajectory& trajectory) {
  if (trajectory.empty()) return;
  o << "<polyline id=\"trajectory\" fill=\"none\" stroke=\"" << style::kTrajectory.hex()
    << "\" stroke-width=\"1.5\" stroke-linejoin=\"round\" points=\"";
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const Eigen::Vector2d q = px.to_px(trajectory[i].pose.translation());
    o << (i ? " " : "") << fixed_decimals(q.x()) << ',' << fixed_decimals(q.y());
  }
  o << "\"/>\n";
}

void write_vehicles(std::ostream& o, const PixelMapping& px, const VehicleMap& map, bool draw_ids) {
  o << "<g id=\"vehicles\" fill=\"" << style::kVehicleFill.hex() << "\" stroke=\""
    << style::kVehicleStroke.hex() << "\" stroke-width=\"1\">\n";
  for (const auto& v : map.vehicles) {
    const Eigen::Vector2d c = px.to_px(v.pose.translation());
    const double l = v.length_m * px.px_per_m, w = v.width_m * px.px_per_m;
    // World angles are counter-clockwise with y up; SVG's rotate() is clockwise on screen.
    o << "<g id=\"vehicle-" << v.id << "\"><rect x=\"" << fixed_decimals(-0.5 * l) << "\" y=\""
      << fixed_decimals(-0.5 * w) << "\" width=\"" << fixed_decimals(l) << "\" height=\""
      << fixed_decimals(w) << "\" transform=\"translate(" << fixed_decimals(c.x()) << ' '
      << fixed_decimals(c.y()) << ") rotate(" << fixed_decimals(-rad2deg(v.pose.theta), 3)
      << ")\"/>";
    if (draw_ids) {
      const double font_px = std::clamp(0.6 * w, 4.0, 14.0);
      o << "<text x=\"" << fixed_decimals(c.x()) << "\" y=\""
        << fixed_decimals(c.y() + 0.35 * font_px) << "\" font-size=\"" << fixed_decimals(font_px, 1)
        << "\" fill=\"" << style::kText.hex()
        << "\" stroke=\"none\" text-anchor=\"middle\" font-family=\"sans-serif\">" << v.id
        << "</text>";
    }
    o << "</g>\n";
  }
  o << "</g>\n";
}

// Trees (point landmarks, issue 10): first, when asked, the 2-sigma ellipses of the position
// covariance (outlines, behind the discs), then one disc per tree.
void write_trees(std::ostream& o, const PixelMapping& px, const VehicleMap& map,
                 bool draw_ellipses) {
  if (map.trees.empty()) return;
  if (draw_ellipses) {
    o << "<g id=\"tree-uncertainty\" fill=\"none\" stroke=\"" << style::kTreeStroke.hex()
      << "\" stroke-width=\"0.75\" stroke-dasharray=\"3 2\">\n";
    for (const auto& t : map.trees) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(t.cov);
      if (eig.info() != Eigen::Success || !(eig.eigenvalues()(1) > 0.0)) continue;
      // Eigenvalues ascending: column 1 is the major axis. 2 sigma along each principal axis.
      const double rx = 2.0 * std::sqrt(eig.eigenvalues()(1)) * px.px_per_m;
      const double ry = 2.0 * std::sqrt(std::max(0.0, eig.eigenvalues()(0))) * px.px_per_m;
      const Eigen::Vector2d major = eig.eigenvectors().col(1);
      const Eigen::Vector2d c = px.to_px(t.position);
      // World angles are counter-clockwise with y up; SVG's rotate() is clockwise on screen.
      o << "<ellipse id=\"tree-" << t.id << "-2sigma\" cx=\"0\" cy=\"0\" rx=\""
        << fixed_decimals(rx) << "\" ry=\"" << fixed_decimals(ry) << "\" transform=\"translate("
        << fixed_decimals(c.x()) << ' ' << fixed_decimals(c.y()) << ") rotate("
        << fixed_decimals(-rad2deg(normalize_axis(std::atan2(major.y(), major.x()))), 3)
        << ")\"/>\n";
    }
    o << "</g>\n";
  }
  o << "<g id=\"trees\" fill=\"" << style::kTreeFill.hex() << "\" stroke=\""
    << style::kTreeStroke.hex() << "\" stroke-width=\"1\">\n";
  for (const auto& t : map.trees) {
    const Eigen::Vector2d c = px.to_px(t.position);
    const double r = std::max(style::kTreeMinRadiusPx, 0.5 * t.diameter_m * px.px_per_m);
    o << "<circle id=\"tree-" << t.id << "\" cx=\"" << fixed_decimals(c.x()) << "\" cy=\""
      << fixed_decimals(c.y()) << "\" r=\"" << fixed_decimals(r) << "\"/>\n";
  }
  o << "</g>\n";
}

void write_axes_and_scale(std::ostream& o, const PixelMapping& px) {
  const MapExtent& e = px.extent;
  const double w = px.width_px(), h = px.height_px();
  const double step = nice_length_m(std::max(e.width_m(), e.height_m()) / 6.0);
  const std::string text = style::kText.hex();
  // World axes at the origin, one step long.
  const Eigen::Vector2d o0 = px.to_px({0.0, 0.0}), ox = px.to_px({step, 0.0}),
                        oy = px.to_px({0.0, step});
  o << "<g id=\"axes\" stroke-width=\"1.5\" font-size=\"11\" font-family=\"sans-serif\">\n"
    << "<line x1=\"" << fixed_decimals(o0.x()) << "\" y1=\"" << fixed_decimals(o0.y()) << "\" x2=\""
    << fixed_decimals(ox.x()) << "\" y2=\"" << fixed_decimals(ox.y()) << "\" stroke=\""
    << style::kAxisX.hex() << "\"/>"
    << "<text x=\"" << fixed_decimals(ox.x() + 3) << "\" y=\"" << fixed_decimals(ox.y() + 4)
    << "\" fill=\"" << style::kAxisX.hex() << "\">x</text>\n"
    << "<line x1=\"" << fixed_decimals(o0.x()) << "\" y1=\"" << fixed_decimals(o0.y()) << "\" x2=\""
    << fixed_decimals(oy.x()) << "\" y2=\"" << fixed_decimals(oy.y()) << "\" stroke=\""
    << style::kAxisY.hex() << "\"/>"
    << "<text x=\"" << fixed_decimals(oy.x() - 3) << "\" y=\"" << fixed_decimals(oy.y() - 4)
    << "\" fill=\"" << style::kAxisY.hex() << "\">y</text>\n";
  // Coordinate ticks (metres) along the bottom and left edges, none in the corners.
  o << "<g stroke=\"" << text << "\" stroke-width=\"1\" fill=\"" << text << "\">\n";
  for (double x = std::ceil(e.min_x_m / step) * step; x <= e.max_x_m; x += step) {
    const double u = px.to_px({x, 0.0}).x();
    if (u < 20.0 || u > w - 10.0) continue;  // keep the corners free for the other axis' labels
    o << "<line x1=\"" << fixed_decimals(u) << "\" y1=\"" << fixed_decimals(h) << "\" x2=\""
      << fixed_decimals(u) << "\" y2=\"" << fixed_decimals(h - 5) << "\"/><text x=\""
      << fixed_decimals(u) << "\" y=\"" << fixed_decimals(h - 7)
      << "\" stroke=\"none\" font-size=\"9\" text-anchor=\"middle\">" << metres(x, step)
      << "</text>\n";
  }
  for (double y = std::ceil(e.min_y_m / step) * step; y <= e.max_y_m; y += step) {
    const double v = px.to_px({0.0, y}).y();
    if (v < 12.0 || v > h - 20.0) continue;
    o << "<line x1=\"0\" y1=\"" << fixed_decimals(v) << "\" x2=\"5\" y2=\"" << fixed_decimals(v)
      << "\"/><text x=\"7\" y=\"" << fixed_decimals(v + 3) << "\" stroke=\"none\" font-size=\"9\">"
      << metres(y, step) << "</text>\n";
  }
  o << "</g>\n</g>\n";
  // Scale bar, bottom right, at most a quarter of the width.
  const double bar_m = nice_length_m(0.25 * e.width_m());
  const double x1 = w - 10.0, x0 = x1 - bar_m * px.px_per_m, y = h - 22.0;
  o << "<g id=\"scale-bar\" stroke=\"" << text << "\" stroke-width=\"2\" fill=\"" << text
    << "\" font-size=\"11\" font-family=\"sans-serif\"><path fill=\"none\" d=\"M"
    << fixed_decimals(x0) << ' ' << fixed_decimals(y - 4) << "V" << fixed_decimals(y) << "H"
    << fixed_decimals(x1) << "V" << fixed_decimals(y - 4) << "\"/><text x=\""
    << fixed_decimals(0.5 * (x0 + x1)) << "\" y=\"" << fixed_decimals(y - 6)
    << "\" stroke=\"none\" text-anchor=\"middle\">" << length_label(bar_m) << " m</text></g>\n";
}

// "12 vehicles", "505 trees", or both when the map holds both kinds.
std::string landmark_count(const VehicleMap& map) {
  std::string s;
  if (!map.vehicles.empty() || map.trees.empty()) {
    s = std::to_string(map.vehicles.size()) + " vehicles";
  }
  if (!map.trees.empty())
    s += (s.empty() ? "" : ", ") + std::to_string(map.trees.size()) + " trees";
  return s;
}

}  // namespace

std::string map_to_svg(const VehicleMap& map, const std::vector<Eigen::Vector2d>& scan_points,
                       const ExportOptions& options) {
  const PixelMapping px{drawn_extent(map, scan_points, options), options.svg_px_per_m};
  const std::string w = fixed_decimals(px.width_px()), h = fixed_decimals(px.height_px());
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << w << "\" height=\""
    << h << "\" viewBox=\"0 0 " << w << ' ' << h << "\">\n"
    << "<title>parkmap map" << (map.source_log.empty() ? "" : " of " + xml_escape(map.source_log))
    << ": " << landmark_count(map) << "</title>\n"
    << "<desc>World frame: origin = pose of the first scan, x right, y up; "
    << fixed_decimals(px.px_per_m) << " px per metre; visible x ["
    << fixed_decimals(px.extent.min_x_m) << ", " << fixed_decimals(px.extent.max_x_m) << "] m, y ["
    << fixed_decimals(px.extent.min_y_m) << ", " << fixed_decimals(px.extent.max_y_m)
    << "] m</desc>\n"
    << "<rect id=\"background\" x=\"0\" y=\"0\" width=\"" << w << "\" height=\"" << h
    << "\" fill=\"" << export_style::kBackground.hex() << "\"/>\n";
  if (options.grid) o << grid_svg_element(px, *options.grid);
  write_scan_points(o, px, scan_points);
  write_trajectory(o, px, map.trajectory);
  write_vehicles(o, px, map, options.draw_ids);
  write_trees(o, px, map, options.draw_tree_ellipses);
  write_axes_and_scale(o, px);
  o << "</svg>\n";
  return o.str();
}

void export_svg(const std::string& path, const VehicleMap& map,
                const std::vector<Eigen::Vector2d>& scan_points, const ExportOptions& options) {
  const std::string svg = map_to_svg(map, scan_points, options);
  write_file_atomically(path, [&](std::ostream& out) { out << svg; });
}

}  // namespace parkmap
