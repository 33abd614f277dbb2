#pragma once
// What the studio shows of the refinement's loop closures (issue 18): each closure searched,
// accepted or refused, as a line between its two steps' refined poses, and the origins of the
// submaps the candidates were matched against. World frame. Immutable once built.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"

namespace parkmap {

struct MapRefinement;

struct LoopClosureView {
  struct Link {
    Pose2 from, to;                        // the older and the newer step's refined robot pose
    int64_t from_scan = -1, to_scan = -1;  // their scans in the log
    double score = 0.0;
    bool accepted = false;  // a factor of the kept solution
    std::string reason;     // why refused (LoopCandidate::reason); empty when accepted
  };
  std::vector<Link> links;  // the accepted ones first
  // The older step of every candidate: the centre of the submap it was matched against. Each
  // step once, in step order.
  std::vector<Pose2> submap_origins;

  int accepted_count() const;
};

// The view of a refinement's closures (MapRefinement::closures, the kept ones) and refused
// candidates (MapRefinement::loops.refused), placed at MapRefinement::step_poses.
std::shared_ptr<const LoopClosureView> make_loop_closure_view(const MapRefinement& refinement);

}  // namespace parkmap
