#pragma once
// Loop closure by scan matching against older steps' scans (issue 18, beyond the paper).
// Metres and radians.
#include "core/geometry/field_spec.h"

namespace parkmap {

struct LoopClosureOptions {
  bool enabled = true;
  // Candidates: an older step whose estimated position is within candidate_radius_m of this
  // one's, after at least min_travel_m of travel between them (nearer in travel is the scan
  // links' job), tried from a step every every_m of travel, the nearest candidate only.
  double candidate_radius_m = 3.0;
  double min_travel_m = 15.0;
  double every_m = 1.0;
  // ... and after a closure is found, the next try comes after this much travel: a revisit
  // held by one closure every few metres needs no more, and each search costs ~10-15 ms.
  double after_closure_m = 2.0;
  // Matched against the scans of submap_steps steps around the candidate, placed at their
  // estimated poses, by the scan matcher (scanmatch.*) over a wider window.
  int submap_steps = 9;
  double search_window_m = 2.0;  // +- in x and y around the estimate
  // The estimate drifts with the travel since the older step: the candidate radius and the
  // search window grow by this share of the travel between the two steps, up to max_window_m.
  double window_growth = 0.05;
  double max_window_m = 5.0;
  double search_window_rad = 0.35;  // +- in heading (20 deg)
  // Acceptance: the refined match explains this share of the points ...
  double min_score = 0.6;
  // The search skips poses whose lattice score is at most this (the refinement rarely adds 0.1
  // to a lattice pose's score, so these would be refused below min_score anyway). On the big
  // garage (seed 1) the search took 8.0 s instead of 15-24 s, with the same 957 closures, and
  // the 16 laps' trajectories byte for byte the same (the closures too but for ambiguity).
  double search_floor_score = 0.5;
  // ... and is unique: the best match at least ambiguity_distance_m away from it, within
  // +-ambiguity_window_m of it, scores below max_ambiguity times its search score. A row of cars
  // repeating every 2.5 m scores about the same one bay off, so a closure there is refused
  // whatever its score and wherever the estimate put it: the window around the match reaches
  // the neighbouring bays. Structure repeating with a longer period than the window is left to
  // the graph's consistency check (max_chi2).
  double ambiguity_distance_m = 1.0;
  double ambiguity_window_m = 4.0;
  double max_ambiguity = 0.85;
  // In the graph: a Huber loss, and a closure whose whitened squared residual is above
  // max_chi2 after the solve is dropped as inconsistent with the rest (and the graph re-solved).
  double max_chi2 = 25.0;
  int rounds = 2;  // detection rounds, each from the path corrected by the closures before
  // Confirmation: a closure is kept only when another one between steps at most
  // confirm_travel_m (of travel) from its two steps implies the same correction of the estimate
  // (the rigid motions of the estimate they imply move the first's pose to within confirm_m). A
  // wrong match of a look-alike place is seldom repeated from the next steps with the same error; a
  // true revisit closes step after step.
  double confirm_travel_m = 8.0;
  double confirm_m = 0.3;
  // Long links (long_links.h): a step every long_link_every_m matched against the scans of the
  // step long_link_travel_m back (0: off), searched within +-long_link_window_m and
  // +-long_link_window_rad of the motion factors' path; accepted and confirmed as closures are.
  double long_link_travel_m = 6.0;
  double long_link_every_m = 0.5;
  double long_link_window_m = 0.5;
  double long_link_window_rad = 0.05;
  // ... only where the path turned less than long_link_max_turn_rad between the two steps
  // (around a corner the two scans see different walls), with the match's covariance scaled
  // by long_link_covariance_scale.
  double long_link_max_turn_rad = 0.35;
  double long_link_covariance_scale = 1.0;
  // Online (OnlineRefiner, core/pipeline/online_refiner.h): the studio solves the whole graph
  // again on a background thread every online_every_steps new update steps (0: only at the end
  // of a log), so its live map, trajectory and closures show the corrected state.
  int online_every_steps = 40;

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, FieldSpec{0, 1, "", "close loops by matching against older scans"});
    v("candidate_radius_m", candidate_radius_m,
      FieldSpec{0.1, 50.0, "m", "older steps within this of the estimate are candidates"});
    v("min_travel_m", min_travel_m,
      FieldSpec{0.0, 10000.0, "m", "travel between the two steps of a closure at least"});
    v("after_closure_m", after_closure_m,
      FieldSpec{0.0, 1000.0, "m", "after a closure, the next try comes after this much travel"});
    v("every_m", every_m,
      FieldSpec{0.0, 1000.0, "m", "try a closure from a step every this much travel"});
    v("submap_steps", submap_steps,
      FieldSpec{1, 100, "", "steps around the candidate whose scans form its submap"});
    v("search_window_m", search_window_m,
      FieldSpec{0.1, 20.0, "m", "closure search window +- in x and y"});
    v("window_growth", window_growth,
      FieldSpec{0.0, 1.0, "", "radius and window grow by this share of the travel between"});
    v("max_window_m", max_window_m,
      FieldSpec{0.1, 50.0, "m", "the grown candidate radius and search window at most"});
    v("search_window_rad", search_window_rad,
      FieldSpec{0.0, 3.1416, "rad", "closure search window +- in heading"});
    v("min_score", min_score, FieldSpec{0.0, 1.0, "", "closure matches scoring less are refused"});
    v("search_floor_score", search_floor_score,
      FieldSpec{0.0, 1.0, "", "closure search: lattice poses scoring at most this are skipped"});
    v("ambiguity_distance_m", ambiguity_distance_m,
      FieldSpec{0.05, 20.0, "m", "the second-best match is sought at least this far away"});
    v("ambiguity_window_m", ambiguity_window_m,
      FieldSpec{0.1, 20.0, "m", "the second-best match is sought within this of the best"});
    v("max_ambiguity", max_ambiguity,
      FieldSpec{0.0, 1.0, "", "second-best / best score above this: ambiguous, refused"});
    v("max_chi2", max_chi2,
      FieldSpec{1.0, 10000.0, "", "closures whose residual exceeds this after the solve drop"});
    v("rounds", rounds, FieldSpec{1, 10, "", "loop detection rounds"});
    v("confirm_travel_m", confirm_travel_m,
      FieldSpec{0.0, 1000.0, "m", "a closure needs a confirming one this near in travel (0: off)"});
    v("confirm_m", confirm_m,
      FieldSpec{0.01, 10.0, "m", "confirming closures imply corrections within this"});
    v("long_link_travel_m", long_link_travel_m,
      FieldSpec{0.0, 1000.0, "m", "long links: match against the scans this far back (0: off)"});
    v("long_link_every_m", long_link_every_m,
      FieldSpec{0.1, 1000.0, "m", "long links: try one every this much travel"});
    v("long_link_window_m", long_link_window_m,
      FieldSpec{0.05, 5.0, "m", "long links: search window +- in x and y"});
    v("long_link_window_rad", long_link_window_rad,
      FieldSpec{0.0, 1.0, "rad", "long links: search window +- in heading"});
    v("long_link_max_turn_rad", long_link_max_turn_rad,
      FieldSpec{0.0, 3.1416, "rad", "long links: only where the path turned less than this"});
    v("long_link_covariance_scale", long_link_covariance_scale,
      FieldSpec{0.01, 1000.0, "", "long links: scale of the match covariance"});
    v("online_every_steps", online_every_steps,
      FieldSpec{0, 100000, "steps",
                "studio: solve the graph in the background every this many update steps (0: at the "
                "end)"});
  }
};

}  // namespace parkmap
