#pragma once
// A later visit of a simulated car park (issue 20 part 5): the first visit's cars, each still
// parked exactly where it was with probability 1 - churn or gone with probability churn, and
// each bay the first visit found empty filled with probability churn by a new car drawn from
// its row's population. Everything else (walls, pillars, the drive) is the layout's, so the
// same layout and sim options give the same world frame as the first visit.
#include <cstdint>
#include <string>

#include "core/geometry/pose2.h"
#include "core/sim/layout.h"
#include "core/sim/scene.h"
#include "core/sim/truth.h"

namespace parkmap {

struct RevisitOptions {
  double churn = 0.3;       // probability that a car leaves, and that an empty bay fills, [0, 1]
  uint64_t churn_seed = 1;  // the draws of who leaves, who arrives and the new cars
};

struct RevisitScene {
  Scene scene;          // the revisit's car park, layout frame; bays[k].car indexes scene.cars
  TruthRevisit record;  // stayed / left / arrived; `of` left to the caller
};

// The revisit of `first` (the first visit's truth, world frame) for `layout`, whose world
// frame sits at `world_in_layout` in the layout frame (Simulator::world_in_layout). Cars are
// listed as the first visit's that stayed, in their order, then the arrivals in bay order.
// Throws InputError naming `what` when first has no bays (written before revisits existed) or
// its bays are not this layout's bays in this frame (another layout, another drive or other
// scanner timing: the two visits would not share a frame), or when churn is outside [0, 1].
RevisitScene make_revisit(const Layout& layout, const Pose2& world_in_layout, const Truth& first,
                          const RevisitOptions& options, const std::string& what);

}  // namespace parkmap
