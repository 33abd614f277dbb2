#pragma once
// One term of the pose histogram's sum (paper section 3.1, figs. 2-3) in one theta slice, and the
// vectorised row fill of PoseHistogramBuilder. Internal to core/detection; sensor_model.h is the
// reference these must agree with (tests/core/detection/pose_histogram_test.cpp checks it).
#include <algorithm>
#include <cmath>
#include <limits>

namespace parkmap::histogram_fill {

constexpr int kBlock = 8;  // cells per vector block of a row (add_row)
// kLaneMask + kBlock - n: n ones then zeros, the lanes of a block that lie on the run.
constexpr float kLaneMask[2 * kBlock] = {1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0};

// One side hypothesis of one segment in one theta slice: the segment lies on the side of kind
// `length ? kLength : kWidth` at `sign` (the side faces the sensor; sign = sign of the sensor's
// across coordinate in the vehicle frame). Coordinates are in the slice's vehicle axes
// w = R(-theta) z: "along" is w.x for a length side and w.y for a width side.
struct SideTerm {
  bool length = true;
  double sign = 1.0;
  double c0 = 0.0;  // log(P(C) / eps) - dtheta^2 / (2 sigma_theta^2)
  double half_side = 0.0, half_offset = 0.0;
  double a_al = 0.0, a_ac = 0.0, b_al = 0.0, b_ac = 0.0;  // endpoints, along / across
};

// The centres where the term can be positive (sensor_model.h): with the means over the two
// endpoints, mean(overhang^2) < 2 sigma_o^2 c0 bounds each endpoint's overhang by
// 2 sigma_o sqrt(c0), and the midpoint's offset is at most sqrt(mean(offset^2)) <
// sigma_d sqrt(2 c0). The side is visible only when -sign * w_across > half_offset.
inline bool term_rect(const SideTerm& t, double sigma_d, double sigma_o, double& al0, double& al1,
                      double& ac0, double& ac1) {
  const double r_al = 2.0 * sigma_o * std::sqrt(t.c0);
  const double r_ac = sigma_d * std::sqrt(2.0 * t.c0);
  al0 = std::max(t.a_al, t.b_al) - t.half_side - r_al;
  al1 = std::min(t.a_al, t.b_al) + t.half_side + r_al;
  const double mid_ac = 0.5 * (t.a_ac + t.b_ac) - t.sign * t.half_offset;
  ac0 = mid_ac - r_ac;
  ac1 = mid_ac + r_ac;
  if (t.sign > 0.0) {
    ac1 = std::min(ac1, -t.half_offset);
  } else {
    ac0 = std::max(ac0, t.half_offset);
  }
  return al0 <= al1 && ac0 <= ac1;
}

// log(P(C) G / eps) of the term at vehicle centre w, or -inf when the side is not visible.
// ko = 1 / (4 sigma_o^2), kf = 1 / (4 sigma_d^2): the 1/2 of the endpoint means folded in.
inline double term_log(const SideTerm& t, double ko, double kf, double w_al, double w_ac) {
  if (!(-t.sign * w_ac > t.half_offset)) return -std::numeric_limits<double>::infinity();
  const double oa = std::max(0.0, std::abs(t.a_al - w_al) - t.half_side);
  const double ob = std::max(0.0, std::abs(t.b_al - w_al) - t.half_side);
  const double fa = t.a_ac - w_ac - t.sign * t.half_offset;
  const double fb = t.b_ac - w_ac - t.sign * t.half_offset;
  return t.c0 - ko * (oa * oa + ob * ob) - kf * (fa * fa + fb * fb);
}

// max(x, 0) without a comparison: (x + |x|) / 2 is exact in floating point.
inline float positive_part(float x) { return 0.5f * (x + std::fabs(x)); }

// The same for a run of cells along a grid row of r (rasterize), accumulated into `out`: the hot
// loop, in float and free of comparisons so that the compiler vectorises it (a comparison there
// would stop it, floating-point comparisons may trap). kLength picks the along axis.
// Two rewrites of term_log that hold on r: the visibility test is left out because r's across
// bound is the visibility bound (term_rect), so every cell of a row is visible (cells exactly on
// the line differ by float rounding only); and the distances of the two endpoints to the side,
// fa^2 + fb^2, are 2 (w_ac - m)^2 + (a_ac - b_ac)^2 / 2 with m their mean.
template <bool kLength>
inline void add_row(const SideTerm& t, float ko, float kf, float* __restrict out, int count,
                    double wx, double wy, double dwx, double dwy) {
  const double w_al0 = kLength ? wx : wy, w_ac0 = kLength ? wy : wx;
  const float d_al = static_cast<float>(kLength ? dwx : dwy);
  const float d_ac = static_cast<float>(kLength ? dwy : dwx);
  const float hs = static_cast<float>(t.half_side);
  const float pa = static_cast<float>(t.a_al - w_al0), pb = static_cast<float>(t.b_al - w_al0);
  const double m = 0.5 * (t.a_ac + t.b_ac) - t.sign * t.half_offset, h = t.a_ac - t.b_ac;
  const float e0 = static_cast<float>(w_ac0 - m), kf2 = 2.0f * kf;
  const float c1 = static_cast<float>(t.c0 - 0.5 * kf * h * h);
  // Whole blocks of kBlock cells, the lanes past the run's end multiplied by 0 (kLaneMask): a
  // fixed trip count that compiles to straight vector code, where runs of ~7 cells would spend
  // most of their time in a scalar remainder loop. The slice has kBlock columns of padding.
  for (int j0 = 0; j0 < count; j0 += kBlock) {
    const float* mask = kLaneMask + kBlock - std::min(count - j0, kBlock);
    float* __restrict block = out + j0;
    for (int l = 0; l < kBlock; ++l) {
      const float fj = static_cast<float>(j0 + l);
      const float oa = positive_part(std::fabs(pa - fj * d_al) - hs);
      const float ob = positive_part(std::fabs(pb - fj * d_al) - hs);
      const float e = e0 + fj * d_ac;
      block[l] += mask[l] * positive_part(c1 - ko * (oa * oa + ob * ob) - kf2 * (e * e));
    }
  }
}

}  // namespace parkmap::histogram_fill
