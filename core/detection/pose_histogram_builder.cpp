#include "core/detection/pose_histogram_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/detection/sensor_model.h"

namespace parkmap {
namespace {

constexpr int kTile = PoseHistogram::kTile;
constexpr double kInf = std::numeric_limits<double>::infinity();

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

// The cells where the term can be positive. Positivity needs the mean squared endpoint distance
// d^2 < 2 sigma_d^2 c0, so each endpoint lies within r = 2 sigma_d sqrt(c0) of the side, which
// bounds the centre in both axes; the side is visible only when -sign * w_across > half_offset.
bool term_rect(const SideTerm& t, double sigma_d, double& al0, double& al1, double& ac0,
               double& ac1) {
  const double r = 2.0 * sigma_d * std::sqrt(t.c0);
  al0 = std::max(t.a_al, t.b_al) - t.half_side - r;
  al1 = std::min(t.a_al, t.b_al) + t.half_side + r;
  ac0 = std::max(t.a_ac, t.b_ac) - t.sign * t.half_offset - r;
  ac1 = std::min(t.a_ac, t.b_ac) - t.sign * t.half_offset + r;
  if (t.sign > 0.0) {
    ac1 = std::min(ac1, -t.half_offset);
  } else {
    ac0 = std::max(ac0, t.half_offset);
  }
  return al0 <= al1 && ac0 <= ac1;
}

// log G of the term at a vehicle centre w, or -inf when the side is not visible there.
inline double term_log_g(const SideTerm& t, double kd, double w_al, double w_ac) {
  if (!(-t.sign * w_ac > t.half_offset)) return -kInf;
  const double oa = std::max(0.0, std::abs(t.a_al - w_al) - t.half_side);
  const double ob = std::max(0.0, std::abs(t.b_al - w_al) - t.half_side);
  const double fa = t.a_ac - w_ac - t.sign * t.half_offset;
  const double fb = t.b_ac - w_ac - t.sign * t.half_offset;
  return t.c0 - kd * 0.5 * (oa * oa + fa * fa + ob * ob + fb * fb);
}

}  // namespace

PoseHistogramBuilder::PoseHistogramBuilder(const VehicleModelOptions& vehicle,
                                           const HistogramOptions& options)
    : vehicle_(vehicle), options_(options), grid_(HistogramGrid::from(options)) {
  tiles_x_ = (grid_.nx + kTile - 1) / kTile;
  tiles_y_ = (grid_.ny + kTile - 1) / kTile;
  stride_ = static_cast<size_t>(tiles_x_) * kTile + 2;
  slice_.assign(stride_ * (static_cast<size_t>(tiles_y_) * kTile + 2), 0.0f);
  tile_marked_.assign(static_cast<size_t>(tiles_x_) * tiles_y_, 0);
  const double eps = options_.negligible_probability;
  log_prior_[0] =
      std::log(side_prior(SideKind::kWidth, vehicle_, options_.prior_printed_formula) / eps);
  log_prior_[1] =
      std::log(side_prior(SideKind::kLength, vehicle_, options_.prior_printed_formula) / eps);
}

template <class RowFn>
void PoseHistogramBuilder::rasterize(const Rect& r, double c, double s, RowFn&& row) {
  // Cell centres z with w = (z.x c + z.y s, -z.x s + z.y c) inside r: a rotated rectangle.
  const double res = grid_.xy_resolution_m, x_first = grid_.x(0), y_first = grid_.y(0);
  double ymin = kInf, ymax = -kInf;
  for (double wx : {r.wx0, r.wx1}) {
    for (double wy : {r.wy0, r.wy1}) {
      const double y = wx * s + wy * c;
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
  }
  const int iy0 = std::max(0, static_cast<int>(std::ceil((ymin - y_first) / res)));
  const int iy1 = std::min(grid_.ny - 1, static_cast<int>(std::floor((ymax - y_first) / res)));
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double y = grid_.y(iy);
    double lo = -kInf, hi = kInf;
    if (std::abs(c) > 1e-12) {  // w.x = x c + y s in [wx0, wx1]
      double t0 = (r.wx0 - y * s) / c, t1 = (r.wx1 - y * s) / c;
      if (c < 0.0) std::swap(t0, t1);
      lo = std::max(lo, t0);
      hi = std::min(hi, t1);
    } else if (y * s < r.wx0 || y * s > r.wx1) {
      continue;
    }
    if (std::abs(s) > 1e-12) {  // w.y = -x s + y c in [wy0, wy1]
      double t0 = (y * c - r.wy1) / s, t1 = (y * c - r.wy0) / s;
      if (s < 0.0) std::swap(t0, t1);
      lo = std::max(lo, t0);
      hi = std::min(hi, t1);
    } else if (y * c < r.wy0 || y * c > r.wy1) {
      continue;
    }
    if (!(lo <= hi)) continue;
    const int ix0 = std::max(0, static_cast<int>(std::ceil((lo - x_first) / res)));
    const int ix1 = std::min(grid_.nx - 1, static_cast<int>(std::floor((hi - x_first) / res)));
    if (ix0 > ix1) continue;
    const int ty = iy / kTile;
    for (int tx = ix0 / kTile; tx <= ix1 / kTile; ++tx) {
      const size_t t = static_cast<size_t>(ty) * tiles_x_ + tx;
      if (!tile_marked_[t]) {
        tile_marked_[t] = 1;
        touched_.push_back(static_cast<int>(t));
      }
    }
    const double x = grid_.x(ix0);
    row(slice_.data() + index(ix0, iy), ix1 - ix0 + 1, x * c + y * s, -x * s + y * c, res * c,
        -res * s);
  }
}

void PoseHistogramBuilder::fill_slice(int it, const std::vector<Segment>& segments) {
  const double theta = grid_.theta(it), c = std::cos(theta), s = std::sin(theta);
  const double kd = 1.0 / (2.0 * options_.sigma_distance_m * options_.sigma_distance_m);
  const double ka = 1.0 / (2.0 * options_.sigma_angle_rad * options_.sigma_angle_rad);
  const double hl = 0.5 * vehicle_.length_m, hw = 0.5 * vehicle_.width_m;
  SideTerm terms[4];
  Rect rects[4];
  for (const Segment& seg : segments) {
    const double ax = seg.a.x() * c + seg.a.y() * s, ay = -seg.a.x() * s + seg.a.y() * c;
    const double bx = seg.b.x() * c + seg.b.y() * s, by = -seg.b.x() * s + seg.b.y() * c;
    int n = 0;
    bool kinds[2] = {false, false};
    for (int k = 0; k < 2; ++k) {
      const bool length = k == 1;
      const double da = side_angle_diff(seg, theta, length ? SideKind::kLength : SideKind::kWidth);
      const double c0 = log_prior_[k] - ka * da * da;
      if (c0 <= 0.0) continue;  // no pose at this theta makes the segment compatible
      for (double sign : {-1.0, 1.0}) {
        SideTerm t{length,
                   sign,
                   c0,
                   length ? hl : hw,
                   length ? hw : hl,
                   length ? ax : ay,
                   length ? ay : ax,
                   length ? bx : by,
                   length ? by : bx};
        double al0, al1, ac0, ac1;
        if (!term_rect(t, options_.sigma_distance_m, al0, al1, ac0, ac1)) continue;
        terms[n] = t;
        rects[n] = length ? Rect{al0, al1, ac0, ac1} : Rect{ac0, ac1, al0, al1};
        kinds[k] = true;
        ++n;
      }
    }
    if (n == 0) continue;
    if (!(kinds[0] && kinds[1])) {
      // One side kind: its two signs have disjoint visible regions, so each cell gets at most
      // one term and the sum over C_i is that term (the other kind's orientation is too far
      // off to matter, which is what c0 <= 0 established).
      for (int i = 0; i < n; ++i) {
        const SideTerm& t = terms[i];
        rasterize(rects[i], c, s,
                  [&](float* out, int count, double wx, double wy, double dwx, double dwy) {
                    for (int j = 0; j < count; ++j, wx += dwx, wy += dwy) {
                      const double lg =
                          t.length ? term_log_g(t, kd, wx, wy) : term_log_g(t, kd, wy, wx);
                      out[j] += static_cast<float>(std::max(lg, 0.0));
                    }
                  });
      }
      continue;
    }
    // Both kinds compatible at this theta (only with a wide sigma_angle_rad): evaluate the sum
    // over C_i exactly on the union of the regions.
    Rect u = rects[0];
    for (int i = 1; i < n; ++i) {
      u = {std::min(u.wx0, rects[i].wx0), std::max(u.wx1, rects[i].wx1),
           std::min(u.wy0, rects[i].wy0), std::max(u.wy1, rects[i].wy1)};
    }
    rasterize(u, c, s, [&](float* out, int count, double wx, double wy, double dwx, double dwy) {
      for (int j = 0; j < count; ++j, wx += dwx, wy += dwy) {
        double p_over_eps = 0.0;
        for (int i = 0; i < n; ++i) {
          const SideTerm& t = terms[i];
          p_over_eps += std::exp(t.length ? term_log_g(t, kd, wx, wy) : term_log_g(t, kd, wy, wx));
        }
        out[j] += static_cast<float>(std::max(0.0, std::log(std::max(p_over_eps, 1e-300))));
      }
    });
  }
}

void PoseHistogramBuilder::collect_peaks(int it) {
  const float thr = static_cast<float>(std::max(0.0, options_.peak_threshold));
  const long st = static_cast<long>(stride_);
  for (int t : touched_) {
    const int tx = t % tiles_x_, ty = t / tiles_x_;
    for (int r = 0; r < kTile; ++r) {
      const int iy = ty * kTile + r;
      if (iy >= grid_.ny) break;
      for (int cc = 0; cc < kTile; ++cc) {
        const int ix = tx * kTile + cc;
        if (ix >= grid_.nx) break;
        const float* p = slice_.data() + index(ix, iy);
        const float v = *p;
        if (!(v > thr)) continue;
        // Plateau ties go to the first cell in row-major order.
        if (p[-st - 1] >= v || p[-st] >= v || p[-st + 1] >= v || p[-1] >= v) continue;
        if (p[1] > v || p[st - 1] > v || p[st] > v || p[st + 1] > v) continue;
        candidates_.push_back({v, ix, iy, it});
      }
    }
  }
}

void PoseHistogramBuilder::flush_tiles(int it, PoseHistogram* keep) {
  float tile[kTile * kTile];
  for (int t : touched_) {
    const int tx = t % tiles_x_, ty = t / tiles_x_;
    bool any = false;
    for (int r = 0; r < kTile; ++r) {
      float* row = slice_.data() + index(tx * kTile, ty * kTile + r);
      for (int cc = 0; cc < kTile; ++cc) {
        tile[r * kTile + cc] = row[cc];
        any = any || row[cc] != 0.0f;
      }
      std::fill(row, row + kTile, 0.0f);
    }
    if (keep && any) keep->add_tile(it, tx, ty, tile);
    tile_marked_[static_cast<size_t>(t)] = 0;
  }
  touched_.clear();
}

std::vector<HistogramPeak> PoseHistogramBuilder::build(const std::vector<Segment>& segments,
                                                       std::shared_ptr<const PoseHistogram>* keep) {
  candidates_.clear();
  std::shared_ptr<PoseHistogram> hist = keep ? std::make_shared<PoseHistogram>(grid_) : nullptr;
  for (int it = 0; it < grid_.ntheta; ++it) {
    fill_slice(it, segments);
    collect_peaks(it);
    flush_tiles(it, hist.get());
  }
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    if (a.value != b.value) return a.value > b.value;
    if (a.it != b.it) return a.it < b.it;
    return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix;
  });
  std::vector<HistogramPeak> peaks;
  const double sep2 = options_.peak_separation_m * options_.peak_separation_m;
  for (const Candidate& cand : candidates_) {
    if (static_cast<int>(peaks.size()) >= options_.max_hypotheses) break;
    const double x = grid_.x(cand.ix), y = grid_.y(cand.iy);
    bool suppressed = false;
    for (const auto& p : peaks) {
      const double dx = p.pose.x - x, dy = p.pose.y - y;
      suppressed = suppressed || dx * dx + dy * dy < sep2;
    }
    if (suppressed) continue;
    peaks.push_back(
        {Pose2(x, y, normalize_axis(grid_.theta(cand.it))), cand.value, cand.ix, cand.iy, cand.it});
  }
  if (hist) {
    hist->finalize();
    *keep = std::move(hist);
  }
  return peaks;
}

}  // namespace parkmap
