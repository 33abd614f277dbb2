#include "core/detection/pose_histogram_builder.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/detection/sensor_model.h"

using parkmap::histogram_fill::add_row;
using parkmap::histogram_fill::kBlock;
using parkmap::histogram_fill::SideTerm;
using parkmap::histogram_fill::term_log;
using parkmap::histogram_fill::term_rect;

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

}  // namespace

PoseHistogramBuilder::PoseHistogramBuilder(const VehicleModelOptions& vehicle,
                                           const HistogramOptions& options)
    : vehicle_(vehicle), options_(options), grid_(HistogramGrid::from(options)) {
  tiles_x_ = (grid_.nx + kTile - 1) / kTile;
  tiles_y_ = (grid_.ny + kTile - 1) / kTile;
  stride_ = static_cast<size_t>(tiles_x_) * kTile + 2 + kBlock;  // borders, add_row padding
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
        // The segment's direction alpha once per segment, not an atan2 per slice.
        const double da =
            side_angle_diff(alpha, theta, k == 1 ? SideKind::kLength : SideKind::kWidth);
        const double c0 = log_prior_[k] - ka * da * da;
        if (c0 > 0.0) terms_[static_cast<size_t>(it)].push_back({static_cast<int>(i), k == 1, c0});
      }
    }
  }
}

template <class RowFn>
void PoseHistogramBuilder::rasterize(const Rect& r, RowFn&& row) {
  // Cell centres z of the buffer (x along its rows, y across them) with w = M z inside r, M =
  // map_ orthogonal (a rotation, or a rotation after the transposition): a rotated rectangle. Per
  // row (fixed y) each constraint bounds x by a line in y, stepped incrementally; cell indices
  // are in cell units relative to cell 0 (the grid is square, so both layouts share it).
  const double m0 = map_[0], m1 = map_[1], m2 = map_[2], m3 = map_[3];
  const double inv_res = 1.0 / grid_.xy_resolution_m, x_first = grid_.x(0), y_first = grid_.y(0);
  double ymin = kInf, ymax = -kInf;
  for (double wx : {r.wx0, r.wx1}) {
    for (double wy : {r.wy0, r.wy1}) {
      const double y = wx * m1 + wy * m3;  // z = M^T w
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
  if (std::abs(m0) > 1e-9) {  // w.x = x m0 + y m1 in [wx0, wx1]
    double t0 = (r.wx0 - y0 * m1) / m0, t1 = (r.wx1 - y0 * m1) / m0;
    if (m0 < 0.0) std::swap(t0, t1);
    l1 = (t0 - x_first) * inv_res;
    h1 = (t1 - x_first) * inv_res;
    dl1 = dh1 = -dy * m1 / m0 * inv_res;
  }  // else the rectangle is axis-aligned and the rows' range is already exact
  if (std::abs(m2) > 1e-9) {  // w.y = x m2 + y m3 in [wy0, wy1]
    double t0 = (r.wy0 - y0 * m3) / m2, t1 = (r.wy1 - y0 * m3) / m2;
    if (m2 < 0.0) std::swap(t0, t1);
    l2 = (t0 - x_first) * inv_res;
    h2 = (t1 - x_first) * inv_res;
    dl2 = dh2 = -dy * m3 / m2 * inv_res;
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
    row(slice_.data() + index(ix0, iy), ix1 - ix0 + 1, x * m0 + y * m1, x * m2 + y * m3,
        x_step_w * m0, x_step_w * m2);
  }
}

void PoseHistogramBuilder::fill_slice(int it, const std::vector<Segment>& segments) {
  const double theta = grid_.theta(it), c = std::cos(theta), s = std::sin(theta);
  const double sd = options_.sigma_distance_m, so = options_.sigma_overhang_m;
  const double kf = 1.0 / (4.0 * sd * sd), ko = 1.0 / (4.0 * so * so);
  const double hl = 0.5 * vehicle_.length_m, hw = 0.5 * vehicle_.width_m;
  const std::vector<SliceTerm>& list = terms_[static_cast<size_t>(it)];
  // The slice's regions first: a vehicle's side regions are long and thin, and the cost of a
  // region is per buffer row (its cells are one vector loop per row), so the slice is laid out
  // row-major or transposed, whichever crosses the regions in fewer rows.
  jobs_.clear();
  for (size_t k = 0; k < list.size();) {
    // The slice's terms of one segment (one or both side kinds), each with both signs.
    const int si = list[k].segment;
    const Segment& seg = segments[static_cast<size_t>(si)];
    const double ax = seg.a.x() * c + seg.a.y() * s, ay = -seg.a.x() * s + seg.a.y() * c;
    const double bx = seg.b.x() * c + seg.b.y() * s, by = -seg.b.x() * s + seg.b.y() * c;
    Job job;
    bool kinds[2] = {false, false};
    Rect rects[4];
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
        rects[job.n] = length ? Rect{al0, al1, ac0, ac1} : Rect{ac0, ac1, al0, al1};
        job.terms[job.n++] = t;
        kinds[length ? 1 : 0] = true;
      }
    }
    if (job.n == 0) continue;
    if (!(kinds[0] && kinds[1])) {
      // One side kind: its two signs have disjoint visible regions, so each cell gets at most
      // one term and the sum over C_i is that term (the other kind's orientation is too far
      // off to matter: its c0 <= 0 here).
      for (int i = 0; i < job.n; ++i) {
        jobs_.push_back({{job.terms[i]}, 1, rects[i], false, job.terms[i].c0});
      }
    } else {
      // Both kinds compatible at this theta (only with a wide sigma_angle_rad): the sum over C_i
      // is evaluated exactly on the union of the regions.
      job.rect = rects[0];
      for (int i = 1; i < job.n; ++i) {
        job.rect = {std::min(job.rect.wx0, rects[i].wx0), std::max(job.rect.wx1, rects[i].wx1),
                    std::min(job.rect.wy0, rects[i].wy0), std::max(job.rect.wy1, rects[i].wy1)};
      }
      job.exact = true;
      double sum = 0.0;
      for (int i = 0; i < job.n; ++i) sum += std::exp(job.terms[i].c0);
      job.top = std::log(sum);
      jobs_.push_back(job);
    }
  }
  // The layout is chosen before the skipping, so that the studio's histogram (which skips
  // nothing) and the detection add in the same order and find bitwise the same peaks.
  double rows_x = 0.0, rows_y = 0.0;  // the regions' extents in z.x and z.y
  for (const Job& job : jobs_) {
    const double ex = job.rect.wx1 - job.rect.wx0, ey = job.rect.wy1 - job.rect.wy0;
    rows_y += std::abs(s) * ex + std::abs(c) * ey;  // z = R(theta) w
    rows_x += std::abs(c) * ex + std::abs(s) * ey;
  }
  transposed_ = rows_x < rows_y;
  if (!keep_) skip_below_threshold();
  if (transposed_) {  // buffer (x, y) = sensor (y, x): w = R(-theta) P z
    map_[0] = s, map_[1] = c, map_[2] = c, map_[3] = -s;
  } else {
    map_[0] = c, map_[1] = s, map_[2] = -s, map_[3] = c;
  }
  const float fko = static_cast<float>(ko), fkf = static_cast<float>(kf);
  for (const Job& job : jobs_) {
    if (job.skip) continue;
    if (!job.exact) {
      const SideTerm& t = job.terms[0];
      rasterize(job.rect, [&](float* out, int count, double wx, double wy, double dwx, double dwy) {
        if (t.length) {
          add_row<true>(t, fko, fkf, out, count, wx, wy, dwx, dwy);
        } else {
          add_row<false>(t, fko, fkf, out, count, wx, wy, dwx, dwy);
        }
      });
      continue;
    }
    rasterize(job.rect, [&](float* out, int count, double wx, double wy, double dwx, double dwy) {
      for (int j = 0; j < count; ++j, wx += dwx, wy += dwy) {
        double p_over_eps = 0.0;
        for (int i = 0; i < job.n; ++i) {
          const SideTerm& t = job.terms[i];
          p_over_eps +=
              std::exp(t.length ? term_log(t, ko, kf, wx, wy) : term_log(t, ko, kf, wy, wx));
        }
        out[j] += static_cast<float>(std::max(0.0, std::log(std::max(p_over_eps, 1e-300))));
      }
    });
  }
}

void PoseHistogramBuilder::store_tiles(int it, PoseHistogram& keep) {
  float tile[kTile * kTile];
  for (int t : touched_) {
    const int bx = t % tiles_x_, by = t / tiles_x_;  // the tile in the buffer
    const int tx = transposed_ ? by : bx, ty = transposed_ ? bx : by;
    bool any = false;
    for (int r = 0; r < kTile; ++r) {
      for (int cc = 0; cc < kTile; ++cc) {
        const int ix = tx * kTile + cc, iy = ty * kTile + r;
        const float v = transposed_ ? slice_[index(iy, ix)] : slice_[index(ix, iy)];
        tile[r * kTile + cc] = v;
        any = any || v != 0.0f;
      }
    }
    if (any) keep.add_tile(it, tx, ty, tile);
    tile_marked_[static_cast<size_t>(t)] = 0;
  }
  touched_.clear();
}

void PoseHistogramBuilder::clear_slice() {
  for (const Span& sp : spans_) {
    // Runs are short: whole blocks (the slice is padded for add_row) beat a memset call each.
    float* row = slice_.data() + index(sp.ix0, sp.iy);
    for (int j0 = 0; j0 <= sp.ix1 - sp.ix0; j0 += kBlock) {
      std::memset(row + j0, 0, sizeof(float) * kBlock);  // a constant size: two vector stores
    }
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
  // Best first (value, then theta, y, x cell) until max_hypotheses survive the separation: a
  // heap, because only the first few hundred of the ~1000 local maxima of a busy scan are looked
  // at. Equal candidates (a cell reported twice) come out one after the other.
  const auto worse = [](const Candidate& a, const Candidate& b) {
    if (a.value != b.value) return a.value < b.value;
    if (a.it != b.it) return a.it > b.it;
    return a.iy != b.iy ? a.iy > b.iy : a.ix > b.ix;
  };
  std::make_heap(candidates_.begin(), candidates_.end(), worse);
  std::vector<HistogramPeak> peaks;
  const double sep2 = options_.peak_separation_m * options_.peak_separation_m;
  const Candidate* previous = nullptr;
  for (auto end = candidates_.end(); end != candidates_.begin(); --end) {
    if (static_cast<int>(peaks.size()) >= options_.max_hypotheses) break;
    std::pop_heap(candidates_.begin(), end, worse);
    const Candidate& cand = *(end - 1);
    const bool repeated =
        previous && previous->it == cand.it && previous->iy == cand.iy && previous->ix == cand.ix;
    previous = &cand;
    if (repeated) continue;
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
