#pragma once
// Shared by the map.json and exporter tests: a small known map, scratch folders and ways to
// make a file write fail even when the tests run as root (CI).
#include <filesystem>
#include <functional>
#include <string>

#include "core/mapping/vehicle_map.h"

namespace parkmap::test {

// Three vehicles and an L-shaped trajectory with hand-computable geometry:
//  id 3 at (10, 5), theta 0, 4.5 x 1.8: corners x [7.75, 12.25], y [4.1, 5.9]
//  id 8 at (-5, -8), theta pi/2, 4.5 x 1.8: corners x [-5.9, -4.1], y [-10.25, -5.75]
//  id 12 at (4, -3), theta pi/4, 4.0 x 2.0
//  trajectory (0, 0) -> (15, 0) -> (15, 8), 24 poses at 1 m (plus the corner), t = index * 0.5 s
// With a 3 m margin the drawn extent is x [-8.9, 18], y [-13.25, 11].
VehicleMap sample_map();

// A tree map (pipeline.landmarks = trees, issue 10): no vehicles, three trees and a straight
// trajectory (0, 0) -> (10, 0), 11 poses at 1 m, t = index s:
//  id 1 at (2, 3), diameter 0.6, cov diag(0.04, 0.01) (sigma 0.2, 0.1 m), 9 observations
//  id 4 at (-6, -2), diameter 0.1 (drawn at the minimum radius), cov [0.09 0.03; 0.03 0.05]
//  id 7 at (12.5, 7), diameter 1.2, cov 0.0025 I (sigma 0.05 m)
// With a 3 m margin the drawn extent is x [-9.05, 16.1], y [-5.05, 10.6] (the discs' edges).
VehicleMap sample_tree_map();

// A fresh empty folder, removed with its content on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
  // Names of the entries in the folder, sorted.
  std::vector<std::string> entries() const;

 private:
  std::filesystem::path path_;
};

std::string read_file(const std::string& path);
void write_text_file(const std::string& path, const std::string& text);

// Checks the atomic-write contract of an exporter (`export_to(path)` writes one file):
// 1. into a folder that cannot exist (its parent is a regular file): IoError naming the path;
// 2. over an existing file while the process may not write more than a few bytes
//    (RLIMIT_FSIZE, which also binds root): IoError, the old file is untouched and no temporary
//    file is left behind.
void expect_atomic_write_failures(const std::function<void(const std::string&)>& export_to,
                                  const std::string& file_name);

}  // namespace parkmap::test
