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
// paper's odometry on every scan that has odometry, scan matching on the scans that have none,
// i.e. instead of the paper's random walk; a log with odometry runs exactly as before). Automatic
// is not fused because fused is not yet better everywhere: on the garage presets it loses to the
// odometry once the map is refined (docs/slam.md, "Scan matching in the motion model").
constexpr int kMotionAutomatic = -1;

// The source for one scan: `code` resolved with whether the scan has odometry and whether that
// odometry links it to the previous scan. Fused without a link is scan matching.
inline MotionSource motion_source(int code, bool has_odometry, bool odometry_linked) {
  if (code == static_cast<int>(MotionSource::kOdometry)) return MotionSource::kOdometry;
  if (code == kMotionAutomatic)
    return has_odometry ? MotionSource::kOdometry : MotionSource::kScanMatching;
  if (code == static_cast<int>(MotionSource::kScanMatching) || !odometry_linked)
    return MotionSource::kScanMatching;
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
