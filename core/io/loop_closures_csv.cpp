#include "core/io/loop_closures_csv.h"

#include <ostream>

#include "core/io/atomic_file.h"
#include "core/io/text_fields.h"

namespace parkmap {

void write_loop_closures_csv(std::ostream& out, const std::vector<LoopClosure>& closures,
                             const Trajectory& trajectory) {
  const auto time = [&](int64_t scan) {
    return scan >= 0 && static_cast<size_t>(scan) < trajectory.size()
               ? trajectory[static_cast<size_t>(scan)].t_s
               : 0.0;
  };
  out << kLoopClosuresCsvHeader << "\n";
  for (const LoopClosure& c : closures) {
    out << c.from_scan << ',' << c.to_scan;
    for (const double v : {time(c.from_scan), time(c.to_scan), c.measured.x, c.measured.y,
                           c.measured.theta, c.score, c.ambiguity}) {
      out << ',';
      write_shortest(out, v);
    }
    out << "\n";
  }
}

void save_loop_closures_csv(const std::string& path, const std::vector<LoopClosure>& closures,
                            const Trajectory& trajectory) {
  write_file_atomically(
      path, [&](std::ostream& out) { write_loop_closures_csv(out, closures, trajectory); });
}

}  // namespace parkmap
