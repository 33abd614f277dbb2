#pragma once
// Scene-layer builders for scan matching and loop closure (issues 17 and 18; beyond the paper):
// an update step's scan link (the submap faint, the matched scan over it; a rejected match in
// red with a ring around the robot) and the refinement's loop closures (accepted and refused
// constraints as lines between their poses, the submaps' origins as small squares). World frame.
#include "core/pipeline/loop_closure_view.h"
#include "core/pipeline/scan_link_view.h"
#include "widgets/scene/poly_builder.h"

namespace parkmap {

// The submap's points (palette::submap_points) and the matched scan's (palette::matched_scan,
// or palette::rejected_match with a ring of `ring_m` around the link's robot pose when the
// match was rejected).
void add_scan_link(PolyBuilder& out, const ScanLinkView& link, double z, double ring_m = 1.5);
// Accepted closures in palette::loop_accepted, refused ones in palette::loop_refused (under
// the accepted), origins as squares of `origin_m` in palette::submap_origin.
void add_loop_closures(PolyBuilder& out, const LoopClosureView& loops, double z,
                       double origin_m = 0.8);

}  // namespace parkmap
