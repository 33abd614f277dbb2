#include "core/sim/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkmap {
namespace {

constexpr double kEps = 1e-9;
constexpr int64_t kMaxCells = 4'000'000;

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

}  // namespace

RayCaster::RayCaster(const Scene& scene, double cell_m) : cell_m_(cell_m) {
  for (size_t c = 0; c < scene.cars.size(); ++c) {
    const Polygon& p = scene.cars[c].outline;
    for (size_t i = 0; i < p.size(); ++i) {
      add_segment(p[i], p[(i + 1) % p.size()], SurfaceKind::kCar, static_cast<int>(c));
    }
    dark_.push_back(scene.cars[c].dark ? 1 : 0);
  }
  for (size_t w = 0; w < scene.walls.size(); ++w) {
    const auto& pts = scene.walls[w].points;
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      add_segment(pts[i], pts[i + 1], SurfaceKind::kWall, static_cast<int>(w));
    }
  }
  for (size_t k = 0; k < scene.kerbs.size(); ++k) {
    const auto& pts = scene.kerbs[k].points;
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
      add_segment(pts[i], pts[i + 1], SurfaceKind::kKerb, static_cast<int>(k));
    }
  }
  for (size_t i = 0; i < scene.circles.size(); ++i) {
    circles_.push_back({scene.circles[i].centre, scene.circles[i].radius_m, static_cast<int>(i)});
  }
  build_grid();
}

void RayCaster::add_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, SurfaceKind kind,
                            int index) {
  if ((b - a).squaredNorm() < 1e-18) return;
  segs_.push_back({a, b - a, kind, index});
}

void RayCaster::build_grid() {
  if (segs_.empty() && circles_.empty()) return;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (const auto& s : segs_) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.a + s.e);
    hi = hi.cwiseMax(s.a).cwiseMax(s.a + s.e);
  }
  for (const auto& c : circles_) {
    lo = lo.cwiseMin(c.c - Eigen::Vector2d::Constant(c.r));
    hi = hi.cwiseMax(c.c + Eigen::Vector2d::Constant(c.r));
  }
  lo -= Eigen::Vector2d::Constant(0.5);
  hi += Eigen::Vector2d::Constant(0.5);
  // A huge scene gets bigger cells rather than unbounded memory.
  while (std::ceil((hi.x() - lo.x()) / cell_m_) * std::ceil((hi.y() - lo.y()) / cell_m_) >
         kMaxCells) {
    cell_m_ *= 2.0;
  }
  min_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_m_)));

  // Cells overlapped by each primitive, gathered twice: count, then fill (CSR).
  auto for_cells = [&](auto&& visit) {
    for (size_t i = 0; i < segs_.size(); ++i) {
      const Seg& s = segs_[i];
      const Eigen::Vector2d b = s.a + s.e;
      const int x0 = static_cast<int>((std::min(s.a.x(), b.x()) - min_.x()) / cell_m_);
      const int x1 = static_cast<int>((std::max(s.a.x(), b.x()) - min_.x()) / cell_m_);
      const int y0 = static_cast<int>((std::min(s.a.y(), b.y()) - min_.y()) / cell_m_);
      const int y1 = static_cast<int>((std::max(s.a.y(), b.y()) - min_.y()) / cell_m_);
      const Eigen::Vector2d n(-s.e.y(), s.e.x());
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          // Skip cells whose four corners all lie strictly on one side of the segment's line.
          const Eigen::Vector2d c0 = min_ + cell_m_ * Eigen::Vector2d(x, y);
          int pos = 0, neg = 0;
          for (int k = 0; k < 4; ++k) {
            const Eigen::Vector2d c = c0 + cell_m_ * Eigen::Vector2d(k & 1, k >> 1);
            const double side = n.dot(c - s.a);
            pos += side > 1e-9;
            neg += side < -1e-9;
          }
          if (pos == 4 || neg == 4) continue;
          visit(y * nx_ + x, static_cast<uint32_t>(i));
        }
      }
    }
    for (size_t i = 0; i < circles_.size(); ++i) {
      const Circle& c = circles_[i];
      const int x0 = static_cast<int>((c.c.x() - c.r - min_.x()) / cell_m_);
      const int x1 = static_cast<int>((c.c.x() + c.r - min_.x()) / cell_m_);
      const int y0 = static_cast<int>((c.c.y() - c.r - min_.y()) / cell_m_);
      const int y1 = static_cast<int>((c.c.y() + c.r - min_.y()) / cell_m_);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) visit(y * nx_ + x, static_cast<uint32_t>(i) | kCircleBit);
      }
    }
  };
  cell_start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for_cells([&](int cell, uint32_t) { ++cell_start_[static_cast<size_t>(cell) + 1]; });
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  items_.resize(cell_start_.back());
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for_cells([&](int cell, uint32_t item) { items_[fill[static_cast<size_t>(cell)]++] = item; });
}

void RayCaster::test_cell(int cell, const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                          double max_t, const std::vector<uint8_t>* kerb_visible,
                          RayHit& best) const {
  for (uint32_t k = cell_start_[static_cast<size_t>(cell)];
       k < cell_start_[static_cast<size_t>(cell) + 1]; ++k) {
    const uint32_t item = items_[k];
    if (item & kCircleBit) {
      const Circle& c = circles_[item & ~kCircleBit];
      const Eigen::Vector2d oc = o - c.c;
      const double b = d.dot(oc), disc = b * b - (oc.squaredNorm() - c.r * c.r);
      if (disc < 0.0) continue;
      const double root = std::sqrt(disc);
      double t = -b - root;
      if (t <= kEps) t = -b + root;  // origin inside the circle: the far wall
      if (t <= kEps || t > max_t || (best.hit() && t >= best.range_m)) continue;
      best = {t, SurfaceKind::kCircle, c.index, (oc + t * d) / c.r};
      continue;
    }
    const Seg& s = segs_[item];
    if (s.kind == SurfaceKind::kKerb && kerb_visible &&
        !(*kerb_visible)[static_cast<size_t>(s.index)]) {
      continue;
    }
    // o + t d = a + u e  ->  t = (a - o) x e / (d x e),  u = (a - o) x d / (d x e)
    const double denom = cross(d, s.e);
    if (std::abs(denom) < 1e-12) continue;  // parallel: grazing, no echo
    const Eigen::Vector2d ao = s.a - o;
    const double t = cross(ao, s.e) / denom, u = cross(ao, d) / denom;
    if (u < 0.0 || u > 1.0 || t <= kEps || t > max_t || (best.hit() && t >= best.range_m)) continue;
    best = {t, s.kind, s.index, Eigen::Vector2d(-s.e.y(), s.e.x()).normalized()};
  }
}

RayHit RayCaster::cast(const Eigen::Vector2d& o, const Eigen::Vector2d& d, double max_range_m,
                       const std::vector<uint8_t>* kerb_visible) const {
  RayHit best;
  if (nx_ == 0) return best;
  // Clip the ray to the grid (slabs), then walk the cells it crosses in order.
  double t0 = 0.0, t1 = max_range_m;
  const Eigen::Vector2d hi = min_ + cell_m_ * Eigen::Vector2d(nx_, ny_);
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-15) {
      if (o[axis] < min_[axis] || o[axis] > hi[axis]) return best;
      continue;
    }
    double ta = (min_[axis] - o[axis]) / d[axis], tb = (hi[axis] - o[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return best;
  const Eigen::Vector2d p = o + t0 * d;
  int ix = std::clamp(static_cast<int>((p.x() - min_.x()) / cell_m_), 0, nx_ - 1);
  int iy = std::clamp(static_cast<int>((p.y() - min_.y()) / cell_m_), 0, ny_ - 1);
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = std::abs(d.x()) > 1e-15 ? cell_m_ / std::abs(d.x()) : inf;
  const double dty = std::abs(d.y()) > 1e-15 ? cell_m_ / std::abs(d.y()) : inf;
  double tx = std::abs(d.x()) > 1e-15
                  ? (min_.x() + (ix + (sx > 0 ? 1 : 0)) * cell_m_ - o.x()) / d.x()
                  : inf;
  double ty = std::abs(d.y()) > 1e-15
                  ? (min_.y() + (iy + (sy > 0 ? 1 : 0)) * cell_m_ - o.y()) / d.y()
                  : inf;
  while (true) {
    test_cell(iy * nx_ + ix, o, d, max_range_m, kerb_visible, best);
    const double exit_t = std::min(tx, ty);
    // A hit no farther than where the ray leaves this cell cannot be beaten by later cells.
    if ((best.hit() && best.range_m <= exit_t) || exit_t > t1) break;
    if (tx < ty) {
      ix += sx;
      tx += dtx;
      if (ix < 0 || ix >= nx_) break;
    } else {
      iy += sy;
      ty += dty;
      if (iy < 0 || iy >= ny_) break;
    }
  }
  return best;
}

}  // namespace parkmap
