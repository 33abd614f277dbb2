#pragma once
// Describes one tunable parameter for the generic visitors (JSON, studio panel, README table).
namespace parkmap {

struct FieldSpec {
  double min = 0.0;  // inclusive valid range
  double max = 0.0;
  const char* unit = "";  // "m", "rad", "", ...
  const char* doc = "";   // one-line meaning
};

// Each options struct has `template <class V> void visit(V& v)` calling, per field,
//   v("name", field, FieldSpec{min, max, unit, doc});
// with field of type double, int or bool (for bool, min/max are ignored).

}  // namespace parkmap
