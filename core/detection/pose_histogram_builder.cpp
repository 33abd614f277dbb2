#include "core/detection/pose_histogram_builder.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/detection/sensor_model.h"

namespace parkmap {
namespace {

constexpr int kTile = PoseHistogram::kTile;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ceil / floor of a finite value clamped to [lo, hi], without a libm call.
inline int ceil_clamped(double v, int lo, int hi) {
  if (!(v > lo)) return lo;
  if (v > hi) return hi + 1;
  const int i = static_cast<int>(v);
  return i < v ? i + 1 : i;
}
inline int floor_clamped(double v, int lo, int hi) {
  if (v < lo) return lo - 1;
  if (!(v < hi)) return hi;
  return static_cast<int>(v);
}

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
bool term_rect(const SideTerm& t, double sigma_d, double sigma_o, double& al0, double& al1,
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
  if (!(-t.sign * w_ac > t.half_offset)) return -kInf;
  const double oa = std::max(0.0, std::abs(t.a_al - w_al) - t.half_side);
  const double ob = std::max(0.0, std::abs(t.b_al - w_al) - t.half_side);
  const double fa = t.a_ac - w_ac - t.sign * t.half_offset;
  const double fb = t.b_ac - w_ac - t.sign * t.half_offset;
  return t.c0 - ko * (oa * oa + ob * ob) - kf * (fa * fa + fb * fb);
}

// max(x, 0) without a comparison: (x + |x|) / 2 is exact in floating point.
inline float positive_part(float x) { return 0.5f * (x + std::fabs(x)); }

// The same for a run of cells along a grid row, accumulated into `out` where positive: the hot
// loop, in float and free of comparisons so that the compiler vectorises it (a comparison there
// would stop it, floating-point comparisons may trap). kLength picks the along axis.
template <bool kLength>
void add_row(const SideTerm& t, float ko, float kf, float* __restrict out, int count, double wx,
             double wy, double dwx, double dwy) {
  const float w_al0 = static_cast<float>(kLength ? wx : wy);
  const float w_ac0 = static_cast<float>(kLength ? wy : wx);
  const float d_al = static_cast<float>(kLength ? dwx : dwy);
  const float d_ac = static_cast<float>(kLength ? dwy : dwx);
  const float sign = static_cast<float>(t.sign), hs = static_cast<float>(t.half_side);
  const float ho = static_cast<float>(t.half_offset), c0 = static_cast<float>(t.c0);
  const float a_al = static_cast<float>(t.a_al), b_al = static_cast<float>(t.b_al);
  const float a_ac = static_cast<float>(t.a_ac - t.sign * t.half_offset);
  const float b_ac = static_cast<float>(t.b_ac - t.sign * t.half_offset);
  for (int j = 0; j < count; ++j) {
    const float w_al = w_al0 + static_cast<float>(j) * d_al;
    const float w_ac = w_ac0 + static_cast<float>(j) * d_ac;
    const float oa = positive_part(std::fabs(a_al - w_al) - hs);
    const float ob = positive_part(std::fabs(b_al - w_al) - hs);
    const float fa = a_ac - w_ac, fb = b_ac - w_ac;
    const float v = positive_part(c0 - ko * (oa * oa + ob * ob) - kf * (fa * fa + fb * fb));
    // Visible (-sign w_across > half_offset) as a factor 1 or 0: q / (q + 1e-30) with q the
    // positive part of the margin is 1 to float precision for any margin above 1e-22 m.
    const float q = positive_part(-sign * w_ac - ho);
    out[j] += v * (q / (q + 1e-30f));
  }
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
  terms_.resize(static_cast<size_t>(grid_.ntheta));
  const double eps = options_.negligible_probability;
  const bool printed = options_.prior_printed_formula;
  log_prior_[0] = std::log(side_prior(SideKind::kWidth, vehicle_, printed) / eps);
  log_prior_[1] = std::log(side_prior(SideKind::kLength, vehicle_, printed) / eps);
}

void PoseHistogramBuilder::bucket_terms(const std::vector<Segment>& segments) {
  // Each segment is compatible with a length side only for theta near its direction, and with a
  // width side only near its normal: list, per slice, the (segment, kind) pairs with c0 > 0.
  for (auto& t : terms_) t.clear();
  const double ka = 1.0 / (2.0 * options_.sigma_angle_rad * options_.sigma_angle_rad);
  const int n = grid_.ntheta;
  for (size_t i = 0; i < segments.size(); ++i) {
    const double alpha = segments[i].angle();
    for (int k = 0; k < 2; ++k) {
      const double max_da = std::sqrt(log_prior_[k] / ka);         // c0 > 0 needs |dtheta| below
      const double side_dir = k == 1 ? alpha : alpha - 0.5 * kPi;  // theta of the vehicle axis
      const int centre = grid_.it_of(side_dir);
      const int reach = std::min(n / 2, static_cast<int>(max_da / grid_.theta_resolution_rad) + 1);
      for (int d = -reach; d <= reach; ++d) {
        const int it = ((centre + d) % n + n) % n;
        const double theta = grid_.theta(it);
        const double da =
            side_angle_diff(segments[i], theta, k == 1 ? SideKind::kLength : SideKind::kWidth);
        const double c0 = log_prior_[k] - ka * da * da;
        if (c0 > 0.0) terms_[static_cast<size_t>(it)].push_back({static_cast<int>(i), k == 1, c0});
      }
    }
  }
}

template <class RowFn>
void PoseHistogramBuilder::rasterize(const Rect& r, double c, double s, RowFn&& row) {
  // Cell centres z with w = (z.x c + z.y s, -z.x s + z.y c) inside r: a rotated rectangle. Per
  // row (fixed y) each constraint bounds x by a line in y, stepped incrementally; cell indices
  // are in cell units relative to cell 0.
  const double inv_res = 1.0 / grid_.xy_resolution_m, x_first = grid_.x(0), y_first = grid_.y(0);
  double ymin = kInf, ymax = -kInf;
  for (double wx : {r.wx0, r.wx1}) {
    for (double wy : {r.wy0, r.wy1}) {
      const double y = wx * s + wy * c;
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
  }
  const int iy0 = ceil_clamped((ymin - y_first) * inv_res, 0, grid_.ny - 1);
  const int iy1 = floor_clamped((ymax - y_first) * inv_res, 0, grid_.ny - 1);
  if (iy0 > iy1) return;
  // x (in cells) at row iy: lo = max(l1, l2), hi = min(h1, h2), each a + k (iy - iy0).
  double l1 = -kInf, h1 = kInf, l2 = -kInf, h2 = kInf, dl1 = 0, dh1 = 0, dl2 = 0, dh2 = 0;
  const double y0 = grid_.y(iy0), dy = grid_.xy_resolution_m;
  if (std::abs(c) > 1e-9) {  // w.x = x c + y s in [wx0, wx1]
    double t0 = (r.wx0 - y0 * s) / c, t1 = (r.wx1 - y0 * s) / c;
    if (c < 0.0) std::swap(t0, t1);
    l1 = (t0 - x_first) * inv_res;
    h1 = (t1 - x_first) * inv_res;
    dl1 = dh1 = -dy * s / c * inv_res;
  }  // else the rectangle is axis-aligned and the rows' range is already exact
  if (std::abs(s) > 1e-9) {  // w.y = -x s + y c in [wy0, wy1]
    double t0 = (y0 * c - r.wy1) / s, t1 = (y0 * c - r.wy0) / s;
    if (s < 0.0) std::swap(t0, t1);
    l2 = (t0 - x_first) * inv_res;
    h2 = (t1 - x_first) * inv_res;
    dl2 = dh2 = dy * c / s * inv_res;
  }
  const double x_step_w = grid_.xy_resolution_m;
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double k = iy - iy0;
    const double lo = std::max(l1 + k * dl1, l2 + k * dl2);
    const double hi = std::min(h1 + k * dh1, h2 + k * dh2);
    const int ix0 = ceil_clamped(lo, 0, grid_.nx - 1);
    const int ix1 = floor_clamped(hi, 0, grid_.nx - 1);
    if (ix0 > ix1) continue;
    spans_.push_back({iy, ix0, ix1});
    if (keep_) {
      const int ty = iy / kTile;
      for (int tx = ix0 / kTile; tx <= ix1 / kTile; ++tx) {
        const size_t t = static_cast<size_t>(ty) * tiles_x_ + tx;
        if (!tile_marked_[t]) {
          tile_marked_[t] = 1;
          touched_.push_back(static_cast<int>(t));
        }
      }
    }
    const double x = grid_.x(ix0), y = grid_.y(iy);
    row(slice_.data() + index(ix0, iy), ix1 - ix0 + 1, x * c + y * s, -x * s + y * c, x_step_w * c,
        -x_step_w * s);
  }
}

void PoseHistogramBuilder::fill_slice(int it, const std::vector<Segment>& segments) {
  const double theta = grid_.theta(it), c = std::cos(theta), s = std::sin(theta);
  const double sd = options_.sigma_distance_m, so = options_.sigma_overhang_m;
  const double kf = 1.0 / (4.0 * sd * sd), ko = 1.0 / (4.0 * so * so);
  const double hl = 0.5 * vehicle_.length_m, hw = 0.5 * vehicle_.width_m;
  const std::vector<SliceTerm>& list = terms_[static_cast<size_t>(it)];
  SideTerm terms[4];
  Rect rects[4];
  for (size_t k = 0; k < list.size();) {
    // The slice's terms of one segment (one or both side kinds), each with both signs.
    const int si = list[k].segment;
    const Segment& seg = segments[static_cast<size_t>(si)];
    const double ax = seg.a.x() * c + seg.a.y() * s, ay = -seg.a.x() * s + seg.a.y() * c;
    const double bx = seg.b.x() * c + seg.b.y() * s, by = -seg.b.x() * s + seg.b.y() * c;
    int n = 0;
    bool kinds[2] = {false, false};
    for (; k < list.size() && list[k].segment == si; ++k) {
      const bool length = list[k].length;
      for (double sign : {-1.0, 1.0}) {
        SideTerm t{length,           sign,
                   list[k].c0,       length ? hl : hw,
                   length ? hw : hl, length ? ax : ay,
                   length ? ay : ax, length ? bx : by,
                   length ? by : bx};
        double al0, al1, ac0, ac1;
        if (!term_rect(t, sd, so, al0, al1, ac0, ac1)) continue;
        terms[n] = t;
        rects[n] = length ? Rect{al0, al1, ac0, ac1} : Rect{ac0, ac1, al0, al1};
        kinds[length ? 1 : 0] = true;
        ++n;
      }
    }
    if (n == 0) continue;
    if (!(kinds[0] && kinds[1])) {
      // One side kind: its two signs have disjoint visible regions, so each cell gets at most
      // one term and the sum over C_i is that term (the other kind's orientation is too far
      // off to matter: its c0 <= 0 here).
      for (int i = 0; i < n; ++i) {
        const SideTerm& t = terms[i];
        const float fko = static_cast<float>(ko), fkf = static_cast<float>(kf);
        rasterize(rects[i], c, s,
                  [&](float* out, int count, double wx, double wy, double dwx, double dwy) {
                    if (t.length) {
                      add_row<true>(t, fko, fkf, out, count, wx, wy, dwx, dwy);
                    } else {
                      add_row<false>(t, fko, fkf, out, count, wx, wy, dwx, dwy);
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
          p_over_eps +=
              std::exp(t.length ? term_log(t, ko, kf, wx, wy) : term_log(t, ko, kf, wy, wx));
        }
        out[j] += static_cast<float>(std::max(0.0, std::log(std::max(p_over_eps, 1e-300))));
      }
    });
  }
}

void PoseHistogramBuilder::collect_peaks(int it) {
  const float thr = static_cast<float>(std::max(0.0, options_.peak_threshold));
  const long st = static_cast<long>(stride_);
  for (const Span& sp : spans_) {
    const float* row = slice_.data() + index(0, sp.iy);
    for (int ix = sp.ix0; ix <= sp.ix1; ++ix) {
      const float* p = row + ix;
      const float v = *p;
      if (!(v > thr)) continue;
      // Plateau ties go to the first cell in row-major order. (Overlapping spans may report a
      // cell twice; build() drops the duplicates.)
      if (p[-1] >= v || p[1] > v) continue;
      if (p[-st - 1] >= v || p[-st] >= v || p[-st + 1] >= v) continue;
      if (p[st - 1] > v || p[st] > v || p[st + 1] > v) continue;
      candidates_.push_back({v, ix, sp.iy, it});
    }
  }
}

void PoseHistogramBuilder::store_tiles(int it, PoseHistogram& keep) {
  float tile[kTile * kTile];
  for (int t : touched_) {
    const int tx = t % tiles_x_, ty = t / tiles_x_;
    bool any = false;
    for (int r = 0; r < kTile; ++r) {
      const float* row = slice_.data() + index(tx * kTile, ty * kTile + r);
      for (int cc = 0; cc < kTile; ++cc) {
        tile[r * kTile + cc] = row[cc];
        any = any || row[cc] != 0.0f;
      }
    }
    if (any) keep.add_tile(it, tx, ty, tile);
    tile_marked_[static_cast<size_t>(t)] = 0;
  }
  touched_.clear();
}

void PoseHistogramBuilder::clear_slice() {
  for (const Span& sp : spans_) {
    float* row = slice_.data() + index(0, sp.iy);
    std::fill(row + sp.ix0, row + sp.ix1 + 1, 0.0f);
  }
  spans_.clear();
}

std::vector<HistogramPeak> PoseHistogramBuilder::build(const std::vector<Segment>& segments,
                                                       std::shared_ptr<const PoseHistogram>* keep) {
  candidates_.clear();
  bucket_terms(segments);
  std::shared_ptr<PoseHistogram> hist = keep ? std::make_shared<PoseHistogram>(grid_) : nullptr;
  keep_ = hist != nullptr;
  for (int it = 0; it < grid_.ntheta; ++it) {
    if (terms_[static_cast<size_t>(it)].empty()) continue;
    fill_slice(it, segments);
    collect_peaks(it);
    if (hist) store_tiles(it, *hist);
    clear_slice();
  }
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    if (a.value != b.value) return a.value > b.value;
    if (a.it != b.it) return a.it < b.it;
    return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix;
  });
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end(),
                                [](const Candidate& a, const Candidate& b) {
                                  return a.it == b.it && a.iy == b.iy && a.ix == b.ix;
                                }),
                    candidates_.end());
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
