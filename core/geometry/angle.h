#pragma once
// Angle helpers. Radians throughout.
#include <cmath>
#include <numbers>

namespace parkmap {

inline constexpr double kPi = std::numbers::pi;

// Wraps an angle to (-pi, pi].
inline double normalize_angle(double a_rad) {
  // Fast path: most angles are already in range, and std::remainder is a libm call (10 % of a
  // whole run in the profile, tests/bench/profile.md). For |a| <= pi remainder returns a itself
  // (the quotient rounds to 0, ties to even at a = pi), so the result is bit for bit the same.
  if (a_rad > -kPi && a_rad <= kPi) return a_rad;
  double r = std::remainder(a_rad, 2.0 * kPi);  // in [-pi, pi]
  return r <= -kPi ? r + 2.0 * kPi : r;
}

// Wraps an axis direction (an angle defined modulo pi, e.g. a vehicle's long axis) to
// (-pi/2, pi/2] (DESIGN.md conventions).
inline double normalize_axis(double a_rad) {
  // Fast path, as in normalize_angle.
  if (a_rad > -kPi / 2.0 && a_rad <= kPi / 2.0) return a_rad;
  double r = std::remainder(a_rad, kPi);  // in [-pi/2, pi/2]
  return r <= -kPi / 2.0 ? r + kPi : r;
}

// Signed smallest difference a - b modulo 2 pi, in (-pi, pi].
inline double angle_diff(double a_rad, double b_rad) { return normalize_angle(a_rad - b_rad); }

// Signed smallest difference a - b modulo pi, in (-pi/2, pi/2].
inline double axis_diff(double a_rad, double b_rad) { return normalize_axis(a_rad - b_rad); }

inline double deg2rad(double deg) { return deg * kPi / 180.0; }
inline double rad2deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace parkmap
