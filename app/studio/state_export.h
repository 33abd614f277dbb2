#pragma once
// File > Export: the studio's current state (the merged map of the log up to the scan on
// screen, its smoothed mean trajectory and, optionally, the scan points placed along it) written
// through the same core/io exporters as `parkmap export` (map.json, vehicles.csv, map.svg,
// map.png, map.geojson), each file atomically (core/io/atomic_file.h), so a failure leaves an
// old file intact. Pure functions over value types; no Qt widgets, callable on any thread.
#include <Eigen/Core>
#include <QString>
#include <QStringList>
#include <utility>
#include <vector>

#include "app/studio/loaded_log.h"
#include "core/io/export_options.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap::studio {

struct StateExportRequest {
  QString dir;  // output folder (created when missing)
  // Formats to write: a subset of json, csv, svg, png, geojson (state_export_formats()).
  QStringList formats = {"json", "csv", "svg", "png", "geojson"};
  bool scan_points = false;  // draw the scans (up to the one on screen) under the map
  ExportOptions options;     // resolutions, WGS84 origin for GeoJSON
};

struct StateExportResult {
  QStringList written;  // paths written, in format order
  QStringList errors;   // one message per format that failed (file and reason)
  int vehicles = 0;
  int trees = 0;  // a tree map's (pipeline.landmarks = trees; then vehicles is 0)
  int poses = 0;
  int points = 0;

  bool ok() const { return errors.isEmpty(); }
  // One line for the status bar, e.g. "exported 12 vehicles, 300 poses to /tmp/x (5 files)"
  // ("... 40 trees ..." for a tree map).
  QString summary() const;
};

// (format, file name) in the order the files are written; the CLI's names.
const std::vector<std::pair<QString, QString>>& state_export_formats();

// World-frame scan endpoints of log records [0, last_index], each scan placed by the
// trajectory pose at its time (core/io/scan_points_export.h: pose_at, thinned to 5 cm cells).
std::vector<Eigen::Vector2d> state_scan_points(const LoadedLog& log, int last_index,
                                               const Trajectory& trajectory);

// Writes the requested formats of `map` into request.dir. Unknown formats and unwritable files
// are reported in the result's errors; the other formats are still written.
StateExportResult export_state(const VehicleMap& map, const std::vector<Eigen::Vector2d>& points,
                               const StateExportRequest& request);

}  // namespace parkmap::studio
