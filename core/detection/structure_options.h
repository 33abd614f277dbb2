#pragma once
// Structure rejection (issue 19, beyond the paper): hypotheses explained by static structure
// (building walls and corners, hedges, thin objects seen from both sides) are not vehicles.
#include "core/geometry/field_spec.h"

namespace parkmap {

struct StructureOptions {
  // A seen side whose line the scan continues, beam after beam (across occlusions by nearer
  // objects and across free gaps up to max_gap_m), this far beyond the outer gating box is a
  // wall, not a vehicle's side (0 disables the check).
  double side_continuation_m = 1.0;
  double line_tolerance_m = 0.1;  // a return this close to a side's line lies on it
  double max_gap_m = 0.3;         // free gaps in the line up to this length are crossed: a door is
                                  // wider, but the gap between two parked cars is >= 0.5 m
  int look_beams = 180;           // the walk along a side's line stops after this many beams
  // ... in the accumulated points (registration error). 0.08 m since the recent scans are
  // placed by their own scan matching (context_scan_match): 0.15 m, for the odometry's
  // placement, joined neighbouring cars' aligned ends and sides into one line (surface-lot
  // per-scan recall with the recent scans 0.953 / 0.921 / 0.859 -> 0.965 / 0.948 / 0.908, every
  // preset's precision within -0.003 / +0.001).
  double context_line_tolerance_m = 0.08;

  // A hypothesis whose segments run on, without a gap (attach_gap_m, within 2 beams), into a
  // segment at least attach_min_length_m long that is not its own is built onto structure: a
  // porch, an annex (0 disables). The gap between two parked cars, or a car and a wall, is wider.
  // 2.0 m: the campus preset's annex, seen round a corner, shows 2.2 m of the facade before the
  // field of view ends (2.5 m kept it in the map on seeds 2 and 3). Stage-2 recall of the other
  // presets within 0.009 of 2.5 m's (0.003 after the checks on recent scans).
  double attach_min_length_m = 2.0;
  // ... or this long when it runs along the box's far long side from the seen short end's far
  // corner (0: attach_min_length_m): a vehicle's far side is never seen, so a surface there
  // backs the box. Campus seed 2: the annex, seen round the corner, shows 1.6 m of the facade
  // before the field of view ends, in 17 scans. A kerb 0.1-0.2 m behind a parallel-parked car
  // looks the same where the segmentation joins its first return to the car's end: between
  // parked cars it shows up to a metre. Per-scan with the recent scans, 0.5 m -> 1.2 m: campus
  // precision 0.994 / 0.979 / 0.991 -> 0.993 / 0.977 / 0.990 (0.986 / 0.969 / 0.983 without),
  // street recall 0.934 / 0.939 / 0.924 -> 0.960 / 0.957 / 0.950 (0.967 / 0.963 / 0.953).
  double attach_behind_min_length_m = 1.2;
  double attach_gap_m = 0.15;
  // ... plus this many times the beams' spacing on the wider-spaced of the two segments: at a
  // concave corner the last return before it and the first after it are each up to one spacing
  // from the corner (campus: the annex's 0.22 m and the porch's 0.16 m at 11 m range, 1 deg).
  double attach_spacing_ratio = 1.0;

  // A seen side whose box edge goes on more than hidden_min_m past the side's end, where the
  // scan turns onto a surface within hidden_gap_m of that end in front of the box, is hidden by
  // structure touching it (hidden_end.h): a facade's door recess (0 disables). Between a car
  // and what hides part of it (another car, a post) there is a gap, >= 0.5 m between parked
  // cars; the beams there are up to 0.3 m apart at grazing incidence 10 m away.
  double hidden_gap_m = 0.35;
  double hidden_min_m = 0.4;  // shorter or narrower cars than the model's box end this early

  // Accumulated points (recent scans placed by the motion estimate, issue 19) in the box's
  // inside, from other viewpoints: a thin object (a bench, a planter, a fence) seen from both
  // sides, or a hedge. More than this many reject (-1 disables). The inside ends this far before
  // the far sides, for registration errors and for vehicles shorter or narrower than the box
  // (the length is the model's where the scan does not show the far end: 3.8 m cars in a 4.5 m
  // box).
  // Defaults from the lap study (scripts/study-slam, 16 laps): 2 points with margins of 1.0 and
  // 0.4 m cost 0.03 of map recall (registration errors put cars' own far sides inside);
  // 8 points with 1.3 and 0.6 m keep it (0.915 against 0.927 with the check off).
  int max_points_inside = 8;
  double inside_margin_length_m = 1.3;
  double inside_margin_width_m = 0.6;
  // A length not measured up to a true far end is taken from the accumulated points along the
  // seen long side (context_length.h), chained across gaps up to this (0 = off): between two
  // vehicles parked in line the gap is wider.
  double context_length_gap_m = 0.3;
  // A length not measured up to a true far end takes the median of those measured in recent
  // scans (recent_sizes.h) for a box with the seen end within recent_size_end_m and the seen long
  // side within recent_size_side_m of this one's (0 = off); before the accumulated points.
  double recent_size_end_m = 0.4;
  double recent_size_side_m = 0.3;
  int context_scans = 30;  // recent scans kept for the accumulated checks
  // ... placed by a laser odometry of their own (1), each kept scan matched against the kept
  // ones before it and the motion between them from the odometry; 0: by the odometry alone.
  int context_scan_match = 1;
  double context_spacing_m = 0.3;  // ... one kept per this much travel (or 10 degrees of turn)
  double context_radius_m = 30.0;  // ... their points within this of the scanner

  // The map-level audit after the refinement (core/mapping/map_audit.h): every scan of the run,
  // placed by the refined path, against each map vehicle's core (its box scaled by these
  // ratios). More rays crossing the core, or more returns in it, than these drop the vehicle and
  // the refinement runs again without it (-1 turns a test off; both off: no audit).
  int map_max_rays_through = 5;
  int map_max_points_inside = 5;
  double map_core_length_ratio = 0.6;
  double map_core_width_ratio = 0.5;
  double map_audit_range_m = 20.0;  // rays and returns farther from their sensor are not used
  // ... and scans this long before or after the vehicle was seen (< 0: the whole run). A car
  // that leaves or arrives during a long run is crossed too, and dropped with the whole run; but
  // structure is often crossed only on a revisit: on freiburg-campus with its own poses as
  // odometry a 120 s window kept 6 such walls (ATE 0.35 m against 0.20 m with the whole run),
  // and dropped 1 car fewer.
  double map_audit_window_s = -1.0;
  // ... and a vehicle is a compact object with free space beside it (core/mapping/map_audit.h):
  // of the four flanks just outside its box (beyond each end, beside each long side:
  // map_flank_gap_m out from the box, map_flank_depth_m deep), fewer than map_min_free_flanks
  // free drop it. A flank is free when at least map_flank_min_rays rays cross it over at least
  // map_flank_min_ray_m each, and at least map_flank_min_fraction as many as cross its most
  // crossed flank: the rays through a window or an open door behind a wall are a few percent
  // of those before it. A wall's face taken for a car's side puts the box behind the wall, where
  // only the flank facing the robot was ever seen (freiburg-079 with its own poses as odometry:
  // all 6 map vehicles, each behind the outer wall, the second flank crossed by 0.6-46 % of the
  // first's rays; 630 cars of the simulated presets: 7.1 % and more). 0 = off.
  int map_min_free_flanks = 2;
  double map_flank_gap_m = 0.15;
  double map_flank_depth_m = 0.6;
  int map_flank_min_rays = 3;
  double map_flank_min_ray_m = 0.25;
  double map_flank_min_fraction = 0.04;

  template <class V>
  void visit(V& v) {
    v("side_continuation_m", side_continuation_m,
      FieldSpec{0.0, 20.0, "m",
                "reject a side whose line the scan continues this far beyond the outer box (0 = "
                "off)"});
    v("line_tolerance_m", line_tolerance_m,
      FieldSpec{0.0, 1.0, "m", "side continuation: distance from the line of a return on it"});
    v("max_gap_m", max_gap_m,
      FieldSpec{0.0, 5.0, "m", "side continuation: longest free gap in the line that is crossed"});
    v("look_beams", look_beams,
      FieldSpec{1, 2000, "", "side continuation: beams walked along the line at most"});
    v("context_line_tolerance_m", context_line_tolerance_m,
      FieldSpec{0.0, 1.0, "m",
                "side continuation in the accumulated points: distance from the line on it"});
    v("attach_min_length_m", attach_min_length_m,
      FieldSpec{
          0.0, 50.0, "m",
          "reject a box whose side runs on without a gap into a segment this long (0 = off)"});
    v("attach_behind_min_length_m", attach_behind_min_length_m,
      FieldSpec{0.0, 50.0, "m",
                "attached structure: the length for a surface along the box's far long side (0 = "
                "attach_min_length_m)"});
    v("attach_gap_m", attach_gap_m,
      FieldSpec{0.0, 2.0, "m", "attached structure: largest gap between the two segments"});
    v("attach_spacing_ratio", attach_spacing_ratio,
      FieldSpec{0.0, 5.0, "",
                "attached structure: the gap may exceed attach_gap_m by this x the beam spacing"});
    v("hidden_gap_m", hidden_gap_m,
      FieldSpec{0.0, 2.0, "m",
                "reject a side whose unseen rest is hidden by a surface this close to its end "
                "(0 = off)"});
    v("hidden_min_m", hidden_min_m,
      FieldSpec{0.0, 5.0, "m", "hidden end: the box edge goes on this far past the seen side"});
    v("max_points_inside", max_points_inside,
      FieldSpec{-1, 10000, "",
                "accumulated points from recent scans allowed inside the shrunk box (-1 = off)"});
    v("inside_margin_length_m", inside_margin_length_m,
      FieldSpec{0.0, 5.0, "m", "accumulated check: the inside ends this far before the far end"});
    v("inside_margin_width_m", inside_margin_width_m,
      FieldSpec{0.0, 2.0, "m",
                "accumulated check: the inside ends this far before the far long side"});
    v("context_length_gap_m", context_length_gap_m,
      FieldSpec{0.0, 2.0, "m",
                "an unmeasured length from the recent scans along the seen side, across gaps up "
                "to this (0 = off)"});
    v("recent_size_end_m", recent_size_end_m,
      FieldSpec{0.0, 5.0, "m",
                "an unmeasured length from recent scans' measured ones with the seen end this "
                "close (0 = off)"});
    v("recent_size_side_m", recent_size_side_m,
      FieldSpec{0.0, 2.0, "m", "recent lengths: the seen long side this close"});
    v("context_scans", context_scans,
      FieldSpec{0, 1000, "", "recent scans kept as accumulated context (0 = none)"});
    v("context_scan_match", context_scan_match,
      FieldSpec{0, 1, "",
                "accumulated context: 1 = the kept scans placed by scan matching, 0 = by the "
                "odometry"});
    v("context_spacing_m", context_spacing_m,
      FieldSpec{0.0, 10.0, "m", "accumulated context: one scan kept per this much travel"});
    v("context_radius_m", context_radius_m,
      FieldSpec{1.0, 200.0, "m", "accumulated context: points kept within this of the scanner"});
    v("map_max_rays_through", map_max_rays_through,
      FieldSpec{-1, 100000, "",
                "map audit: rays of the whole run allowed across a vehicle's core (-1 = off)"});
    v("map_max_points_inside", map_max_points_inside,
      FieldSpec{-1, 100000, "",
                "map audit: returns of the whole run allowed in a vehicle's core (-1 = off)"});
    v("map_core_length_ratio", map_core_length_ratio,
      FieldSpec{0.05, 1.0, "", "map audit: core length = the vehicle's length x this"});
    v("map_core_width_ratio", map_core_width_ratio,
      FieldSpec{0.05, 1.0, "", "map audit: core width = the vehicle's width x this"});
    v("map_audit_range_m", map_audit_range_m,
      FieldSpec{1.0, 200.0, "m", "map audit: rays and returns farther from the sensor are unused"});
    v("map_audit_window_s", map_audit_window_s,
      FieldSpec{-1.0, 1e6, "s",
                "map audit: scans this long before or after the vehicle was seen (-1 = all)"});
    v("map_min_free_flanks", map_min_free_flanks,
      FieldSpec{
          0, 4, "",
          "map audit: flanks of a vehicle (ends, long sides) that rays must cross (0 = off)"});
    v("map_flank_gap_m", map_flank_gap_m,
      FieldSpec{0.0, 2.0, "m", "map audit: a flank starts this far outside the vehicle's box"});
    v("map_flank_depth_m", map_flank_depth_m,
      FieldSpec{0.05, 5.0, "m", "map audit: a flank reaches this far beyond its start"});
    v("map_flank_min_rays", map_flank_min_rays,
      FieldSpec{1, 10000, "", "map audit: rays across a flank for it to be free"});
    v("map_flank_min_ray_m", map_flank_min_ray_m,
      FieldSpec{0.0, 5.0, "m", "map audit: a ray crosses a flank over at least this length"});
    v("map_flank_min_fraction", map_flank_min_fraction,
      FieldSpec{0.0, 1.0, "",
                "map audit: a free flank has this fraction of the most crossed flank's rays"});
  }
};

}  // namespace parkmap
