#pragma once
// Scene-layer builders for a comparison with a reference map (issue 20 item 4; the studio's
// app/studio/reference_map.h): the changes of a map diff (core/revisit/map_diff.h) and the bays
// (core/revisit/bays.h). World frame.
#include "core/revisit/bays.h"
#include "core/revisit/map_diff.h"
#include "widgets/scene/poly_builder.h"

namespace parkmap {

// The colour of a change: left palette::change_left (red), arrived change_arrived (green),
// moved change_moved (amber), unobserved change_unobserved (grey), unchanged change_unchanged
// (faint).
QColor change_color(Change c);
// Each change's vehicle box in its colour; a left vehicle also crossed (its place now empty),
// an arrived one with an inner box (new), so the two read apart without colour.
void add_changes(PolyBuilder& out, const MapDiff& diff, double z);

// The colour of a bay state: free palette::bay_free, occupied bay_occupied, unknown
// bay_unknown.
QColor bay_color(BayState s);
// Each bay's box in its state's colour; a free bay also with its diagonal.
void add_bays(PolyBuilder& out, const BayLayout& bays, double z);

}  // namespace parkmap
