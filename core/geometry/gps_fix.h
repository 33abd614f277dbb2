#pragma once
// One GPS fix in local metres: a value type shared by the reader (core/io/gps.h) and the
// trajectory evaluation (core/mapping/gps_eval.h), so that algorithms need no io header.

namespace parkmap {

struct GpsFix {
  double t_s = 0.0;
  double x_m = 0.0;  // east
  double y_m = 0.0;  // north
};

}  // namespace parkmap
