#pragma once
// Built-in car park layouts. Each preset's drive passes along its rows and around their ends so
// that most cars are seen from two sides, and one lap lasts 30-60 s; a closed loop, so longer
// runs repeat it. Three exceptions: campus's loop is 300-600 m (about 2 min) so that it passes
// every building from several sides, straight-street is an open path driven once (the robot
// then stands still at its end), and multi-storey's lap is about 614 m (about 4 min) and
// returns to its start twice.
#include <string>
#include <vector>

#include "core/sim/layout.h"

namespace parkmap {

// "surface-lot", "garage", "street", "angled", "campus", "herringbone-vans", "straight-street",
// "multi-storey" (in this order).
std::vector<std::string> preset_names();

// Throws InputError listing the valid names when `name` is unknown.
Layout preset_layout(const std::string& name);

}  // namespace parkmap
