#pragma once
// The car park simulator: a Layout and a seed -> ray-cast SICK LMS scans, noisy odometry and
// the ground truth, all in the world frame = the true robot pose at the first scan (DESIGN.md,
// paper section 1). Deterministic: the same layout, options and seed give the same records.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/timed_pose.h"
#include "core/io/scan_record.h"
#include "core/io/scan_source.h"
#include "core/sim/layout.h"
#include "core/sim/scene.h"
#include "core/sim/sim_options.h"
#include "core/sim/truth.h"

namespace parkmap {

// One simulated scan: the record as a log carries it (scan + noisy odometry, no reference
// pose) and the true robot pose at scan.t_s.
struct SimulatedScan {
  ScanRecord record;
  TimedPose truth_pose;
};

struct SimulatedRun {
  std::vector<ScanRecord> records;
  Truth truth;  // vehicles + one true pose per record
};

// Pull-style simulator: scans one at a time, so arbitrarily long logs need no memory.
// Not thread-safe; independent instances are.
class Simulator {
 public:
  // Throws InputError when the options or the layout's path are unusable (names the field).
  // `scene_in_layout` (layout frame) replaces the scene drawn from the layout for `seed`
  // (a revisit, revisit.h); the seed then drives the scanner and odometry only.
  Simulator(const Layout& layout, const SimOptions& options, uint64_t seed,
            const Scene* scene_in_layout = nullptr);
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  // The next scan, or nullopt once total_scans() were produced.
  std::optional<SimulatedScan> next();

  int64_t total_scans() const;
  double scan_period_s() const;
  // The scene in the world frame (what truth vehicles, walls and pillars are).
  const Scene& scene() const;
  // Truth vehicles and bays (world frame) and no trajectory.
  Truth truth_vehicles() const;

  // Where the world frame (the true robot pose at the first scan) sits in the layout frame:
  // the drive's pose at the first scan's mean beam time. It depends on the layout's path and
  // the scanner timing of `options` only, not on a seed: two visits simulated with the same
  // layout and options share their world frame.
  static Pose2 world_in_layout(const Layout& layout, const SimOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Whole run in memory (short logs, tests).
SimulatedRun simulate(const Layout& layout, const SimOptions& options, uint64_t seed);

// Streams every scan to `sink` and returns the truth (vehicles and the trajectory, one pose
// per scan: 32 bytes each, so even 10^6 scans are fine).
Truth simulate_stream(const Layout& layout, const SimOptions& options, uint64_t seed,
                      const std::function<void(const SimulatedScan&)>& sink);

// A ScanSource over a Simulator (studio, device simulator). name() is "sim:<layout name>".
std::unique_ptr<ScanSource> make_simulator_source(const Layout& layout, const SimOptions& options,
                                                  uint64_t seed);

}  // namespace parkmap
