#include "tests/app/serial/serial_test_helpers.h"

#include <unistd.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <cstdlib>
#include <fstream>

#include "core/io/carmen_writer.h"
#include "core/io/log_open.h"
#include "tests/widgets/gui_test_env.h"

namespace parkmap::test {

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  dir_ = std::filesystem::temp_directory_path() /
         ("parkmap_serial_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::vector<LaserScan> write_grid_log(const std::string& path, const lms::LmsVariant& v, int n) {
  {
    std::ofstream out(path);
    CarmenWriter w(out);
    for (int k = 0; k < n; ++k) {
      ScanRecord rec;
      LaserScan& s = rec.scan;
      s.t_s = 100.0 + 0.1 * k;
      s.angle_min_rad = v.angle_min_rad();
      s.angle_increment_rad = v.resolution_rad();
      s.max_range_m = 50.0;
      for (int i = 0; i < v.beam_count(); ++i) {
        s.ranges_m.push_back(static_cast<float>((150 + (i * 29 + k * 211) % 4000) * 0.01));
      }
      s.mark_valid_by_range();
      for (int i = k % 7; i < v.beam_count(); i += 37) s.valid[static_cast<size_t>(i)] = 0;
      rec.odometry = Odometry{s.t_s, Pose2(0.3 * k, 0.0, 0.0)};
      w.write(rec);
    }
    w.check(path);
  }
  auto source = open_log(path);
  std::vector<LaserScan> scans;
  while (auto rec = source->next()) scans.push_back(rec->scan);
  return scans;
}

bool same_beams(const LaserScan& a, const LaserScan& b) {
  if (a.size() != b.size()) return false;
  if (std::abs(a.angle_min_rad - b.angle_min_rad) > 1e-6) return false;
  if (std::abs(a.angle_increment_rad - b.angle_increment_rad) > 1e-6) return false;
  for (int i = 0; i < a.size(); ++i) {
    if (a.is_valid(i) != b.is_valid(i)) return false;
    if (a.is_valid(i) && std::abs(a.ranges_m[i] - b.ranges_m[i]) > 0.001) return false;
  }
  return true;
}

int find_in(const std::vector<LaserScan>& log, const LaserScan& s) {
  for (size_t i = 0; i < log.size(); ++i) {
    if (same_beams(log[i], s)) return static_cast<int>(i);
  }
  return -1;
}

SimThread::SimThread(std::vector<LaserScan> scans, const lms_sim::LmsSimOptions& options,
                     const std::string& link) {
  auto port = lms_sim::SimPort::open_pty(link);
  port_ = link.empty() ? port.host_path() : link;
  server_ = std::make_unique<lms_sim::LmsSimServer>(std::move(port), std::move(scans), options);
  thread_ = std::thread([this] { server_->run(stop_); });
}

SimThread::~SimThread() {
  stop_ = true;
  thread_.join();
}

void serial_app() {
  if (QCoreApplication::instance()) return;
  if (!have_display()) setenv("QT_QPA_PLATFORM", "offscreen", 0);
  gui_app();
}

bool wait_for(const std::function<bool()>& pred, double timeout_s) {
  QElapsedTimer t;
  t.start();
  while (!pred()) {
    if (t.elapsed() > timeout_s * 1000) return pred();
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    QThread::msleep(2);
  }
  return true;
}

}  // namespace parkmap::test
