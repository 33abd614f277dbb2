#include "core/pipeline/loop_closure_view.h"

#include <algorithm>
#include <set>

#include "core/mapping/map_refinement.h"

namespace parkmap {

int LoopClosureView::accepted_count() const {
  return static_cast<int>(
      std::count_if(links.begin(), links.end(), [](const Link& l) { return l.accepted; }));
}

std::shared_ptr<const LoopClosureView> make_loop_closure_view(const MapRefinement& r) {
  auto v = std::make_shared<LoopClosureView>();
  const auto pose = [&](int step) { return r.step_poses[static_cast<size_t>(step)]; };
  const auto valid = [&](int step) {
    return step >= 0 && static_cast<size_t>(step) < r.step_poses.size();
  };
  std::set<int> origins;
  for (const LoopClosure& c : r.closures) {
    if (!valid(c.from) || !valid(c.to)) continue;
    v->links.push_back({pose(c.from), pose(c.to), c.from_scan, c.to_scan, c.score, true, ""});
    origins.insert(c.from);
  }
  for (const LoopCandidate& c : r.loops.refused) {
    if (!valid(c.from) || !valid(c.to)) continue;
    v->links.push_back(
        {pose(c.from), pose(c.to), c.from_scan, c.to_scan, c.score, false, c.reason});
    origins.insert(c.from);
  }
  for (int step : origins) v->submap_origins.push_back(pose(step));
  return v;
}

}  // namespace parkmap
