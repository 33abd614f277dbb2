#include "core/sim/simulator.h"

#include <cmath>

#include "core/io/diagnostic.h"
#include "core/sim/drive.h"
#include "core/sim/lms_scanner.h"
#include "core/sim/odometry_model.h"
#include "core/sim/ray_caster.h"

namespace parkmap {

struct Simulator::Impl {
  Impl(const Layout& layout, const SimOptions& options, uint64_t seed, const Scene* given)
      : opts(options),
        drive(layout.path),
        scanner(options),
        scanner_rng(SimRandom::stream(seed, 2)),
        odometry(options, SimRandom::stream(seed, 3)),
        name(layout.name) {
    // World frame = true robot pose at the first scan's timestamp (DESIGN.md conventions).
    world_in_layout = drive.pose_at_time(scanner.mean_offset_s());
    scene = in_frame(given ? *given : build_scene(layout, seed), world_in_layout);
    caster = std::make_unique<RayCaster>(scene);
    kerb_visible.assign(scene.kerbs.size(), 1);
    const double period = scanner.scan_period_s();
    if (opts.scans < 0) throw InputError("simulator option scans: expected >= 0");
    if (opts.scans > 0) {
      total = opts.scans;
    } else if (opts.duration_s > 0.0) {
      total = std::max<int64_t>(1, static_cast<int64_t>(std::floor(opts.duration_s / period)));
    } else {
      total =
          std::max<int64_t>(1, static_cast<int64_t>(std::ceil(drive.lap_duration_s() / period)));
    }
  }

  // True robot pose in the world frame, `tau` seconds after the first scan started.
  Pose2 robot_at(double tau) const { return world_in_layout.between(drive.pose_at_time(tau)); }

  SimulatedScan make(int64_t k) {
    const double period = scanner.scan_period_s();
    const double tau0 = static_cast<double>(k) * period;
    const double tau = tau0 + scanner.mean_offset_s();
    const Pose2 robot = robot_at(tau);
    const Pose2 mount = scanner.sensor_in_robot();
    for (auto& v : kerb_visible) v = scanner_rng.bernoulli(opts.kerb_hit_prob) ? 1 : 0;
    const Pose2 start = opts.motion_during_scan ? robot_at(tau0) * mount : robot * mount;
    const Pose2 end = opts.motion_during_scan ? robot_at(tau0 + period) * mount : start;
    const double t_s = opts.start_time_s + tau;
    SimulatedScan out;
    out.record.scan = scanner.scan(*caster, start, end, t_s, &kerb_visible, scanner_rng);
    const Pose2 odom = k == 0 ? odometry.pose() : odometry.step(previous_truth, robot);
    out.record.odometry = Odometry{t_s, odom};
    out.truth_pose = {t_s, robot};
    previous_truth = robot;
    return out;
  }

  SimOptions opts;
  Drive drive;
  LmsScanner scanner;
  SimRandom scanner_rng;
  OdometryModel odometry;
  std::string name;
  Pose2 world_in_layout;
  Scene scene;
  std::unique_ptr<RayCaster> caster;
  std::vector<uint8_t> kerb_visible;
  int64_t total = 0;
  int64_t produced = 0;
  Pose2 previous_truth;
};

Simulator::Simulator(const Layout& layout, const SimOptions& options, uint64_t seed,
                     const Scene* scene_in_layout)
    : impl_(std::make_unique<Impl>(layout, options, seed, scene_in_layout)) {}
Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

std::optional<SimulatedScan> Simulator::next() {
  if (impl_->produced >= impl_->total) return std::nullopt;
  return impl_->make(impl_->produced++);
}

int64_t Simulator::total_scans() const { return impl_->total; }
double Simulator::scan_period_s() const { return impl_->scanner.scan_period_s(); }
const Scene& Simulator::scene() const { return impl_->scene; }

Truth Simulator::truth_vehicles() const {
  Truth t;
  for (const auto& c : impl_->scene.cars) {
    t.vehicles.push_back(c.box);
    t.classes.push_back(c.vehicle_class);
    t.dark.push_back(c.dark ? 1 : 0);
  }
  for (const auto& b : impl_->scene.bays) t.bays.push_back({b.box, b.row, b.index, b.car});
  return t;
}

Pose2 Simulator::world_in_layout(const Layout& layout, const SimOptions& options) {
  return Drive(layout.path).pose_at_time(LmsScanner(options).mean_offset_s());
}

SimulatedRun simulate(const Layout& layout, const SimOptions& options, uint64_t seed) {
  SimulatedRun run;
  run.truth = simulate_stream(layout, options, seed,
                              [&](const SimulatedScan& s) { run.records.push_back(s.record); });
  return run;
}

Truth simulate_stream(const Layout& layout, const SimOptions& options, uint64_t seed,
                      const std::function<void(const SimulatedScan&)>& sink) {
  Simulator sim(layout, options, seed);
  Truth truth = sim.truth_vehicles();
  truth.trajectory.reserve(static_cast<size_t>(sim.total_scans()));
  while (auto s = sim.next()) {
    truth.trajectory.push_back(s->truth_pose);
    sink(*s);
  }
  return truth;
}

namespace {

class SimulatorSource : public ScanSource {
 public:
  SimulatorSource(const Layout& layout, const SimOptions& options, uint64_t seed)
      : sim_(layout, options, seed),
        name_("sim:" + (layout.name.empty() ? "layout" : layout.name)) {}
  std::optional<ScanRecord> next() override {
    auto s = sim_.next();
    if (!s) return std::nullopt;
    ++stats_.records;
    return std::move(s->record);
  }
  const ReadStats& stats() const override { return stats_; }
  std::string name() const override { return name_; }

 private:
  Simulator sim_;
  ReadStats stats_;
  std::string name_;
};

}  // namespace

std::unique_ptr<ScanSource> make_simulator_source(const Layout& layout, const SimOptions& options,
                                                  uint64_t seed) {
  return std::make_unique<SimulatorSource>(layout, options, seed);
}

}  // namespace parkmap
