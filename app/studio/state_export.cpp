#include "app/studio/state_export.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <exception>
#include <optional>

#include "core/io/csv_export.h"
#include "core/io/geojson_export.h"
#include "core/io/map_json.h"
#include "core/io/png_export.h"
#include "core/io/scan_points_export.h"
#include "core/io/svg_export.h"

namespace parkmap::studio {

QString StateExportResult::summary() const {
  QString dir = written.isEmpty() ? QString() : QFileInfo(written.front()).absolutePath();
  QString s = trees > 0 && vehicles == 0
                  ? QStringLiteral("exported %1 trees, %2 poses").arg(trees).arg(poses)
                  : QStringLiteral("exported %1 vehicles, %2 poses").arg(vehicles).arg(poses);
  if (points > 0) s += QStringLiteral(", %1 scan points").arg(points);
  s += QStringLiteral(" to %1 (%2 files)").arg(dir).arg(written.size());
  if (!errors.isEmpty()) s += QStringLiteral("; %1 failed").arg(errors.size());
  return s;
}

const std::vector<std::pair<QString, QString>>& state_export_formats() {
  static const std::vector<std::pair<QString, QString>> kFormats = {{"json", "map.json"},
                                                                    {"csv", "vehicles.csv"},
                                                                    {"svg", "map.svg"},
                                                                    {"png", "map.png"},
                                                                    {"geojson", "map.geojson"}};
  return kFormats;
}

std::vector<Eigen::Vector2d> state_scan_points(const LoadedLog& log, int last_index,
                                               const Trajectory& trajectory) {
  if (log.records.empty() || trajectory.empty()) return {};
  LoadedLogSource source(log, std::clamp(last_index, 0, log.size() - 1));
  return world_scan_points(source, trajectory).points;
}

StateExportResult export_state(const VehicleMap& map, const std::vector<Eigen::Vector2d>& points,
                               const StateExportRequest& request) {
  StateExportResult result;
  result.vehicles = static_cast<int>(map.vehicles.size());
  result.trees = static_cast<int>(map.trees.size());
  result.poses = static_cast<int>(map.trajectory.size());
  result.points = static_cast<int>(points.size());
  for (const QString& f : request.formats) {
    const auto& known = state_export_formats();
    if (std::none_of(known.begin(), known.end(), [&](const auto& k) { return k.first == f; })) {
      result.errors << QStringLiteral("unknown export format '%1'").arg(f);
    }
  }
  if (!QDir().mkpath(request.dir)) {
    result.errors << QStringLiteral("%1: cannot create the folder").arg(request.dir);
    return result;
  }
  const QDir dir(request.dir);
  for (const auto& [format, name] : state_export_formats()) {
    if (!request.formats.contains(format)) continue;
    const QString path = dir.filePath(name);
    const std::string p = path.toStdString();
    try {
      if (format == "csv") {
        // vehicles.csv, and trees.csv on a tree map: every file written is listed.
        for (const std::string& w : export_map_csv(p, map))
          result.written << QString::fromStdString(w);
        continue;
      }
      if (format == "json") save_map_file(p, map);
      if (format == "svg") export_svg(p, map, points, request.options);
      if (format == "png") export_png(p, map, points, request.options);
      if (format == "geojson") export_geojson(p, map, request.options.origin);
      result.written << path;
    } catch (const std::exception& e) {
      // Keep going: the other formats may still be writable.
      result.errors << QString::fromStdString(e.what());
    }
  }
  return result;
}

}  // namespace parkmap::studio
