#include "core/scanmatch/distance_grid.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace parkmap {

namespace {

int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Slack added on each side when the grid grows, so a moving robot reallocates rarely.
constexpr double kGrowSlackM = 4.0;

// Longest segment stamped in one piece (see insert).
constexpr double kPieceM = 1.0;

// d[k] = the squared distance from the centre of cell column `base` + k (global index, row
// centre y = yc) to the segment from a along (abx, aby), len2 = abx^2 + aby^2: the arithmetic of
// point_segment_distance before its square root, operation for operation (the same bits), two
// cells at a time where SSE2 is there (the compiler does not vectorise the clamp by itself).
void squared_distances(double base, int n, double yc, const Eigen::Vector2d& a, double abx,
                       double aby, double len2, double res, double* d) {
  const double ay = yc - a.y();
  const auto one = [&](double cx) {
    double t = len2 > 0.0 ? ((cx - a.x()) * abx + ay * aby) / len2 : 0.0;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    const double ex = a.x() + t * abx - cx, ey = a.y() + t * aby - yc;
    return ex * ex + ey * ey;
  };
  int k = 0;
#ifdef __SSE2__
  if (len2 > 0.0) {
    const __m128d vres = _mm_set1_pd(res), half = _mm_set1_pd(0.5), ax = _mm_set1_pd(a.x());
    const __m128d vay = _mm_set1_pd(ay), ayy = _mm_set1_pd(a.y()), vyc = _mm_set1_pd(yc);
    const __m128d vabx = _mm_set1_pd(abx), vaby = _mm_set1_pd(aby), vlen2 = _mm_set1_pd(len2);
    const __m128d zero = _mm_setzero_pd(), unit = _mm_set1_pd(1.0);
    for (; k + 1 < n; k += 2) {
      const __m128d col = _mm_add_pd(_mm_set1_pd(base), _mm_set_pd(k + 1.0, k));
      const __m128d cx = _mm_mul_pd(_mm_add_pd(col, half), vres);
      __m128d t = _mm_div_pd(
          _mm_add_pd(_mm_mul_pd(_mm_sub_pd(cx, ax), vabx), _mm_mul_pd(vay, vaby)), vlen2);
      // max(0, t) is "0 > t ? 0 : t" and min(1, t) "1 < t ? 1 : t": the scalar clamp, -0 and
      // NaN included.
      t = _mm_min_pd(unit, _mm_max_pd(zero, t));
      const __m128d ex = _mm_sub_pd(_mm_add_pd(ax, _mm_mul_pd(t, vabx)), cx);
      const __m128d ey = _mm_sub_pd(_mm_add_pd(ayy, _mm_mul_pd(t, vaby)), vyc);
      _mm_storeu_pd(d + k, _mm_add_pd(_mm_mul_pd(ex, ex), _mm_mul_pd(ey, ey)));
    }
  }
#endif
  for (; k < n; ++k) d[k] = one((base + static_cast<double>(k) + 0.5) * res);
}

}  // namespace

DistanceGrid::DistanceGrid(double resolution_m, double max_distance_m, int coarse_factor,
                           int coarse_levels, double known_tolerance_m)
    : resolution_m_(resolution_m),
      max_distance_m_(max_distance_m),
      known_tolerance_m_(known_tolerance_m),
      scale_(254.0 / max_distance_m),
      coarse_(static_cast<size_t>(coarse_levels)) {
  factors_.push_back(1);
  for (int l = 0; l < coarse_levels; ++l) factors_.push_back(factors_.back() * coarse_factor);
}

DistanceGrid::DistanceGrid(const DistanceGrid& o)
    : resolution_m_(o.resolution_m_),
      max_distance_m_(o.max_distance_m_),
      known_tolerance_m_(o.known_tolerance_m_),
      scale_(o.scale_),
      factors_(o.factors_),
      ox_(o.ox_),
      oy_(o.oy_),
      width_(o.width_),
      height_(o.height_),
      fine_(o.fine_),
      coarse_(o.coarse_),
      segments_(o.segments_) {
  if (o.nearest_) {
    const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_);
    nearest_.reset(new int32_t[n]);
    nearest_cells_ = n;
    // Byte copy: the ids of far cells are uninitialised and never read (see nearest_).
    std::memcpy(nearest_.get(), o.nearest_.get(), n * sizeof(int32_t));
  }
}

DistanceGrid& DistanceGrid::operator=(const DistanceGrid& o) {
  if (this != &o) *this = DistanceGrid(o);
  return *this;
}

void DistanceGrid::keep_spare() {
  if (fine_.capacity() > spare_fine_.capacity()) spare_fine_ = std::move(fine_);
  fine_ = std::vector<uint8_t>();
  if (nearest_cells_ > spare_nearest_cells_) {
    spare_nearest_ = std::move(nearest_);
    spare_nearest_cells_ = nearest_cells_;
  }
  nearest_.reset();
  nearest_cells_ = 0;
}

void DistanceGrid::clear() {
  width_ = height_ = 0;
  keep_spare();
  for (Level& l : coarse_) l = Level{};
  segments_.clear();
}

Eigen::Vector2i DistanceGrid::cell_of(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor(p.x() / resolution_m_) - static_cast<double>(ox_)),
          static_cast<int>(std::floor(p.y() / resolution_m_) - static_cast<double>(oy_))};
}

double DistanceGrid::distance_m(int ix, int iy) const {
  const uint8_t v = value(ix, iy);
  return v == kFar ? max_distance_m_ : v / scale_;
}

void DistanceGrid::insert(const std::vector<SurfacePolyline>& outline, const Pose2& pose) {
  const PoseFrame frame(pose);
  std::vector<SurfacePolyline> world;
  world.reserve(outline.size());
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const SurfacePolyline& line : outline) {
    SurfacePolyline& w = world.emplace_back();
    for (const Eigen::Vector2d& p : line) {
      w.push_back(frame.transform(p));
      lo = lo.cwiseMin(w.back());
      hi = hi.cwiseMax(w.back());
    }
  }
  if (world.empty()) return;
  reserve(lo, hi);
  // Edges are cut into pieces of at most kPieceM so that of a long wall seen again, a little
  // farther each scan, only the new piece is stamped.
  const auto add = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int pieces = 1 + static_cast<int>((b - a).norm() / kPieceM);
    for (int k = 0; k < pieces; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / pieces);
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(k + 1) / pieces);
      if (known(p, q, known_tolerance_m_)) continue;
      segments_.push_back(Segment{p, q});
      stamp(p, q, static_cast<int>(segments_.size()) - 1);
    }
  };
  for (const SurfacePolyline& w : world) {
    if (w.size() == 1) add(w[0], w[0]);
    for (size_t i = 1; i < w.size(); ++i) add(w[i - 1], w[i]);
  }
}

void DistanceGrid::reserve(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  // The margin keeps every stamped cell inside and at least one top-level step of kFar cells
  // around them, so a bound read just outside the grid is still a true bound.
  const double margin = max_distance_m_ + resolution_m_ * (2 * factors_.back() + 1);
  cover(static_cast<int64_t>(std::floor((lo.x() - margin) / resolution_m_)),
        static_cast<int64_t>(std::floor((lo.y() - margin) / resolution_m_)),
        static_cast<int64_t>(std::floor((hi.x() + margin) / resolution_m_)),
        static_cast<int64_t>(std::floor((hi.y() + margin) / resolution_m_)));
}

bool DistanceGrid::known(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         double tolerance_m) const {
  if (tolerance_m <= 0.0) return false;
  const uint8_t qmax = static_cast<uint8_t>(std::min(254.0, tolerance_m * scale_));
  // Samples every quarter metre along the segment and both ends.
  const int n = 1 + static_cast<int>((b - a).norm() / 0.25);
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector2i c = cell_of(a + (b - a) * (static_cast<double>(k) / n));
    if (value(c.x(), c.y()) > qmax) return false;
  }
  return true;
}

void DistanceGrid::cover(int64_t gx0, int64_t gy0, int64_t gx1, int64_t gy1) {
  if (width_ > 0 && gx0 >= ox_ && gy0 >= oy_ && gx1 < ox_ + width_ && gy1 < oy_ + height_) return;
  if (width_ > 0) {
    const int64_t slack = static_cast<int64_t>(std::ceil(kGrowSlackM / resolution_m_));
    gx0 = std::min(gx0 - slack, ox_);
    gy0 = std::min(gy0 - slack, oy_);
    gx1 = std::max(gx1 + slack, ox_ + width_ - 1);
    gy1 = std::max(gy1 + slack, oy_ + height_ - 1);
  }
  // Aligning the origin to the top factor keeps every level's cells on the same lattice across
  // growth, so the old contents are copied rather than recomputed.
  const int64_t top = factors_.back();
  const int64_t nox = floor_div(gx0, top) * top, noy = floor_div(gy0, top) * top;
  const int nw = static_cast<int>((floor_div(gx1, top) + 1) * top - nox);
  const int nh = static_cast<int>((floor_div(gy1, top) + 1) * top - noy);
  const size_t cells = static_cast<size_t>(nw) * static_cast<size_t>(nh);
  std::vector<uint8_t> fine = std::move(spare_fine_);
  spare_fine_ = std::vector<uint8_t>();
  fine.assign(cells, kFar);
  std::unique_ptr<int32_t[]> nearest;
  size_t nearest_cells = cells;
  if (spare_nearest_cells_ >= cells) {
    nearest = std::move(spare_nearest_);
    nearest_cells = spare_nearest_cells_;
  } else {
    nearest.reset(new int32_t[cells]);
  }
  spare_nearest_.reset();
  spare_nearest_cells_ = 0;
  const int dx = static_cast<int>(ox_ - nox), dy = static_cast<int>(oy_ - noy);
  for (int y = 0; y < height_; ++y) {
    const size_t src = index(0, y);
    const size_t dst =
        static_cast<size_t>(y + dy) * static_cast<size_t>(nw) + static_cast<size_t>(dx);
    std::memcpy(&fine[dst], &fine_[src], static_cast<size_t>(width_));
    std::memcpy(&nearest[dst], &nearest_[src], static_cast<size_t>(width_) * sizeof(int32_t));
  }
  for (size_t l = 0; l < coarse_.size(); ++l) {
    const int f = factors_[l + 1];
    Level next;
    next.width = nw / f;
    next.height = nh / f;
    next.cells.assign(static_cast<size_t>(next.width) * static_cast<size_t>(next.height), kFar);
    const Level& old = coarse_[l];
    for (int y = 0; y < old.height; ++y)
      std::memcpy(&next.cells[static_cast<size_t>(y + dy / f) * static_cast<size_t>(next.width) +
                              static_cast<size_t>(dx / f)],
                  &old.cells[static_cast<size_t>(y) * static_cast<size_t>(old.width)],
                  static_cast<size_t>(old.width));
    coarse_[l] = std::move(next);
  }
  keep_spare();
  fine_ = std::move(fine);
  nearest_ = std::move(nearest);
  nearest_cells_ = nearest_cells;
  ox_ = nox;
  oy_ = noy;
  width_ = nw;
  height_ = nh;
}

void DistanceGrid::lower_coarse_row(int iy, int x0, int x1) {
  // Coarse cell c bounds fine cells [c f, c f + 2 f): fine block c (of f cells) feeds c and c - 1,
  // in x and in y. Values only ever decrease, so taking the min with the old bound is exact.
  const uint8_t* row = &fine_[index(0, iy)];
  for (size_t l = 0; l < coarse_.size(); ++l) {
    Level& lv = coarse_[l];
    const int f = factors_[l + 1];
    const int cy = iy / f;
    for (int cx = x0 / f; cx <= x1 / f; ++cx) {
      uint8_t m = kFar;
      for (int x = std::max(x0, cx * f); x <= std::min(x1, cx * f + f - 1); ++x)
        m = std::min(m, row[x]);
      for (int y = std::max(cy - 1, 0); y <= cy; ++y) {
        uint8_t* c = &lv.cells[static_cast<size_t>(y) * static_cast<size_t>(lv.width)];
        c[cx] = std::min(c[cx], m);
        if (cx > 0) c[cx - 1] = std::min(c[cx - 1], m);
      }
    }
  }
}

void DistanceGrid::stamp(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int id) {
  // Rasterises the capsule {p : dist(p, ab) < R} row by row: on a row the capsule is one interval,
  // the hull of the two end discs' chords and the band's chord.
  const double R = max_distance_m_, res = resolution_m_;
  const Eigen::Vector2d ab = b - a;
  const double len = ab.norm();
  const Eigen::Vector2d u = len > 1e-12 ? Eigen::Vector2d(ab / len) : Eigen::Vector2d(1.0, 0.0);
  const double abx = ab.x(), aby = ab.y(), len2 = abx * abx + aby * aby;  // as squaredNorm
  const int y0 = static_cast<int>(std::ceil((std::min(a.y(), b.y()) - R) / res - 0.5) - oy_);
  const int y1 = static_cast<int>(std::floor((std::max(a.y(), b.y()) + R) / res - 0.5) - oy_);
  for (int iy = std::max(y0, 0); iy <= std::min(y1, height_ - 1); ++iy) {
    const double yc = (static_cast<double>(oy_ + iy) + 0.5) * res;
    double lo = 1e300, hi = -1e300;
    for (const Eigen::Vector2d* e : {&a, &b}) {
      const double dy = yc - e->y();
      if (std::abs(dy) >= R) continue;
      const double s = std::sqrt(R * R - dy * dy);
      lo = std::min(lo, e->x() - s);
      hi = std::max(hi, e->x() + s);
    }
    if (len > 1e-12) {
      // Band: 0 <= u.(p - a) <= len and |n.(p - a)| <= R with p = (x, yc), both linear in x.
      const double dy = yc - a.y();
      double blo = -1e300, bhi = 1e300;
      const auto clip = [&](double alpha, double beta, double cmin, double cmax) {
        if (std::abs(alpha) < 1e-12) {
          if (beta < cmin || beta > cmax) blo = 1e300;
          return;
        }
        double t0 = (cmin - beta) / alpha, t1 = (cmax - beta) / alpha;
        if (t0 > t1) std::swap(t0, t1);
        blo = std::max(blo, a.x() + t0);
        bhi = std::min(bhi, a.x() + t1);
      };
      clip(u.x(), u.y() * dy, 0.0, len);
      clip(-u.y(), u.x() * dy, -R, R);
      if (blo <= bhi) {
        lo = std::min(lo, blo);
        hi = std::max(hi, bhi);
      }
    }
    if (lo > hi) continue;
    const int x0 = std::max(0, static_cast<int>(std::ceil(lo / res - 0.5) - ox_));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(hi / res - 0.5) - ox_));
    if (x0 > x1) continue;
    uint8_t* row = &fine_[index(0, iy)];
    int32_t* ids = &nearest_[index(0, iy)];
    // The distances of a block of cells first, in a loop without branches or stores that the
    // compiler vectorises (the square roots were most of the time), then the comparisons. The
    // arithmetic is point_segment_distance's, operation for operation: the same bits.
    constexpr int kBlock = 64;
    alignas(16) double d[kBlock];
    int lowered0 = x1 + 1, lowered1 = x0 - 1;  // the cells of the row lowered, first to last
    for (int bx = x0; bx <= x1; bx += kBlock) {
      const int nb = std::min(kBlock, x1 - bx + 1);
      squared_distances(static_cast<double>(ox_ + bx), nb, yc, a, abx, aby, len2, res, d);
      // Eigen's packet square root (correctly rounded, as std::sqrt), free of errno handling.
      Eigen::Map<Eigen::ArrayXd> dist(d, nb);
      dist = dist.sqrt();
      for (int k = 0; k < nb; ++k) {
        if (d[k] >= R) continue;
        const uint8_t q = static_cast<uint8_t>(d[k] * scale_ + 0.5);
        const int ix = bx + k;
        if (q < row[ix]) {
          row[ix] = q;
          ids[ix] = id;
          lowered0 = std::min(lowered0, ix);
          lowered1 = ix;
        }
      }
    }
    // Only the cells lowered can lower a bound: every other one is at least the bound of each
    // coarse cell whose window holds it (each bound is the minimum over its window).
    if (lowered0 <= lowered1) lower_coarse_row(iy, lowered0, lowered1);
  }
}

}  // namespace parkmap
