#pragma once
// What moves the particles between two scans (slam.motion; beyond the paper, issue 17).
#include <optional>
#include <string>

namespace parkmap {

enum class MotionSource {
  kOdometry = 0,      // the paper: wheel odometry, a random walk without it (the old behaviour)
  kScanMatching = 1,  // laser only: scan matching against the local submap, odometry unused
  kFused = 2,         // wheel odometry and scan matching combined by their covariances
};

// slam.motion's codes: 0 odometry, 1 scan_matching, 2 fused, -1 automatic (the default: the
// paper's odometry on steps whose odometry links them to the previous scan, scan matching on the
// others, i.e. on a source without odometry instead of the paper's random walk). Automatic is
// not fused because fused is not yet better everywhere: on the garage presets it loses to the
// odometry once the map is refined (docs/slam.md, "Laser odometry").
constexpr int kMotionAutomatic = -1;

// The source for one step: `code` resolved with whether odometry links this scan to the last.
// Without linking odometry, fused and automatic are scan matching.
inline MotionSource motion_source(int code, bool odometry_linked) {
  if (code == static_cast<int>(MotionSource::kOdometry)) return MotionSource::kOdometry;
  if (code == static_cast<int>(MotionSource::kScanMatching) || !odometry_linked)
    return MotionSource::kScanMatching;
  if (code == kMotionAutomatic) return MotionSource::kOdometry;
  return MotionSource::kFused;
}

// "odometry", "scan_matching", "fused", "auto" (-1) and back; nullopt for an unknown name.
inline std::string motion_name(int code) {
  switch (code) {
    case 0:
      return "odometry";
    case 1:
      return "scan_matching";
    case 2:
      return "fused";
    default:
      return "auto";
  }
}
inline std::optional<int> motion_code(const std::string& name) {
  for (int c = kMotionAutomatic; c <= 2; ++c) {
    if (motion_name(c) == name) return c;
  }
  return std::nullopt;
}

}  // namespace parkmap
