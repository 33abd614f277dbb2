#pragma once
// Shared by the serial end-to-end tests: a CARMEN log of known scans, parkmap-lms-sim's server
// running on a pty in a thread, and waiting with the Qt event loop running.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/lms_sim/lms_sim_server.h"
#include "core/scan/laser_scan.h"

namespace parkmap::test {

// A temporary folder removed at the end of the test.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

// Writes `n` scans of the variant's geometry with ranges on the 1 cm grid (some invalid) to a
// CARMEN log at `path` and returns the log's scans as open_log reads them back.
std::vector<LaserScan> write_grid_log(const std::string& path, const lms::LmsVariant& v, int n);

// Whether two scans carry the same beams (geometry, validity, ranges within 1 mm).
bool same_beams(const LaserScan& a, const LaserScan& b);
// Index of the log scan with the same beams as `s`, or -1.
int find_in(const std::vector<LaserScan>& log, const LaserScan& s);

// parkmap-lms-sim's server on a new pty, serving in a background thread until destroyed.
class SimThread {
 public:
  SimThread(std::vector<LaserScan> scans, const lms_sim::LmsSimOptions& options,
            const std::string& link = "");
  ~SimThread();
  // The path the host opens (the link when one was given).
  std::string port() const { return port_; }
  lms_sim::LmsSimStats stats() const { return server_->stats(); }

 private:
  std::unique_ptr<lms_sim::LmsSimServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::string port_;
};

// The test executable's QApplication (offscreen when there is no display: these tests need
// no X server except the studio screenshot).
void serial_app();

// Runs the Qt event loop until `pred` holds or `timeout_s` passes; returns pred().
bool wait_for(const std::function<bool()>& pred, double timeout_s);

}  // namespace parkmap::test
