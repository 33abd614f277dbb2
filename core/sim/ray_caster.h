#pragma once
// Nearest-hit ray casting against a Scene's segments (car outlines, walls, square pillars,
// kerbs) and circles (trees, round pillars), accelerated by a uniform grid walked cell by cell
// along the ray (Amanatides & Woo), so a beam costs O(cells crossed), not O(scene size).
// Immutable after construction: cast() is thread-safe.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/sim/scene.h"

namespace parkmap {

enum class SurfaceKind : uint8_t { kNone, kCar, kWall, kCircle, kKerb };

struct RayHit {
  double range_m = 0.0;  // distance from the origin; meaningful when kind != kNone
  SurfaceKind kind = SurfaceKind::kNone;
  int index = -1;                // car index (kCar), kerb index (kKerb), else element index
  Eigen::Vector2d normal{0, 0};  // unit surface normal at the hit (either orientation)
  bool hit() const { return kind != SurfaceKind::kNone; }
};

class RayCaster {
 public:
  explicit RayCaster(const Scene& scene, double cell_m = 1.5);

  // Nearest surface along origin + t dir (dir of unit length), 0 < t <= max_range_m.
  // `kerb_visible[k]` says whether kerb k is in the scan plane (nullptr: all kerbs are).
  RayHit cast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range_m,
              const std::vector<uint8_t>* kerb_visible = nullptr) const;

  bool is_dark_car(int car) const { return dark_[static_cast<size_t>(car)] != 0; }

 private:
  struct Seg {
    Eigen::Vector2d a, e;  // start and a -> b
    SurfaceKind kind;
    int index;
  };
  struct Circle {
    Eigen::Vector2d c;
    double r;
    int index;
  };
  void add_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, SurfaceKind kind, int index);
  void build_grid();
  void test_cell(int cell, const Eigen::Vector2d& o, const Eigen::Vector2d& d, double max_t,
                 const std::vector<uint8_t>* kerb_visible, RayHit& best) const;

  std::vector<Seg> segs_;
  std::vector<Circle> circles_;
  std::vector<uint8_t> dark_;
  double cell_m_;
  Eigen::Vector2d min_{0, 0};
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> cell_start_;  // CSR: items of cell c are items_[cell_start_[c] ..)
  std::vector<uint32_t> items_;       // segment index, or circle index | kCircleBit
  static constexpr uint32_t kCircleBit = 0x80000000u;
};

}  // namespace parkmap
