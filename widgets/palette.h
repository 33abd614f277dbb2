#pragma once
// The one colour table of the studio: every view and legend takes its colours from here so a
// layer looks the same everywhere.
#include <QColor>

namespace parkmap::palette {

inline QColor scan_points() { return QColor(40, 40, 40); }
inline QColor history_points() { return QColor(165, 165, 165); }
inline QColor segments() { return QColor(30, 110, 230); }
inline QColor hypothesis_stage1() { return QColor(240, 170, 0); }
inline QColor accepted_box() { return QColor(0, 190, 60); }
inline QColor rejected_box() { return QColor(220, 40, 40); }
inline QColor particles() { return QColor(150, 60, 200); }
inline QColor mean_trajectory() { return QColor(0, 150, 200); }
inline QColor best_trajectory() { return QColor(255, 100, 0); }
// The pose graph's corrected trajectory (issue 18).
inline QColor graph_trajectory() { return QColor(0, 110, 110); }
inline QColor landmarks() { return QColor(200, 0, 150); }
inline QColor map_vehicle() { return QColor(0, 120, 60); }
// A map vehicle of class van (issue 19): drawn with a double outline too.
inline QColor map_van() { return QColor(40, 60, 170); }
inline QColor robot() { return QColor(0, 0, 0); }
inline QColor trunk() { return QColor(160, 82, 45); }
inline QColor gps() { return QColor(0, 60, 140); }
// Scan match (issue 17): the submap faint, the matched scan in a contrasting colour, a
// rejected match in red.
inline QColor submap_points() { return QColor(90, 130, 200, 110); }
inline QColor matched_scan() { return QColor(245, 120, 0); }
inline QColor rejected_match() { return QColor(220, 30, 30); }
// Loop closures (issue 18): accepted and refused constraints, the submaps' origins.
inline QColor loop_accepted() { return QColor(0, 170, 90); }
inline QColor loop_refused() { return QColor(225, 60, 60, 150); }
inline QColor submap_origin() { return QColor(40, 50, 150); }
// The occupancy grid's occupied cells (the static structure, under everything).
inline QColor grid_occupied() { return QColor(120, 110, 100); }
inline QColor background() { return QColor(250, 250, 247); }
inline QColor measure() { return QColor(230, 0, 230); }
// Against a ground truth: accepted boxes that match a truth vehicle, accepted boxes that match
// none (false), and seen truth vehicles no accepted box matches (missed, dashed).
inline QColor truth_matched() { return QColor(0, 110, 255); }
inline QColor truth_false() { return QColor(235, 0, 120); }
inline QColor truth_missed() { return QColor(235, 0, 120); }
// Against a reference map (issue 20: what changed since an earlier visit): left red, arrived
// green, moved amber, unobserved grey, unchanged faint; bays free (teal), occupied (slate),
// unknown (faint).
inline QColor change_left() { return QColor(225, 30, 30); }
inline QColor change_arrived() { return QColor(0, 175, 40); }
inline QColor change_moved() { return QColor(245, 165, 0); }
inline QColor change_unobserved() { return QColor(140, 140, 140); }
inline QColor change_unchanged() { return QColor(120, 120, 120, 70); }
inline QColor bay_free() { return QColor(0, 160, 170); }
inline QColor bay_occupied() { return QColor(80, 80, 130, 150); }
inline QColor bay_unknown() { return QColor(150, 150, 150, 80); }

// Distinct colours for clusters, cycling.
QColor cluster(int index);

// The heat-map ramp of the pose histogram: u in [0, 1] from dark purple through red and orange
// to pale yellow (perceptually ordered, readable on the light background).
QColor heat(double u);

}  // namespace parkmap::palette
