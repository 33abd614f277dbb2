#pragma once
// PolyBuilder: accumulates coloured 2D primitives (points, lines, box outlines, ellipses,
// arrows) in world coordinates and turns them into one vtkPolyData with an RGBA point array
// named "colors". Every scene layer is built with it, so layer code only states geometry.
// Pure data: needs no OpenGL context. Not thread-safe (one builder per thread).
#include <vtkSmartPointer.h>
#include <Eigen/Core>
#include <QColor>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/pose2.h"

class vtkPolyData;

namespace parkmap {

class PolyBuilder {
 public:
  // All z values are heights above the ground plane in metres (layers stack slightly apart so
  // later layers draw over earlier ones in the top-down view).
  void add_point(const Eigen::Vector2d& p, const QColor& c, double z = 0.0);
  void add_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const QColor& c,
                double z = 0.0);
  void add_polyline(std::span<const Eigen::Vector2d> pts, const QColor& c, bool closed,
                    double z = 0.0);
  // The four sides of an oriented box.
  void add_box(const OrientedBox& box, const QColor& c, double z = 0.0);
  // The n-sigma ellipse of a 2x2 position covariance, as a closed polyline.
  void add_ellipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov, double n_sigma,
                   const QColor& c, double z = 0.0, int sides = 40);
  // A pose arrow: a shaft of `length_m` along the heading with a two-stroke head.
  void add_arrow(const Pose2& pose, double length_m, const QColor& c, double z = 0.0);
  // A 3D point and a 3D line (histogram volume view).
  void add_point3(const Eigen::Vector3d& p, const QColor& c);
  void add_line3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const QColor& c);

  int point_count() const { return static_cast<int>(xyz_.size()); }
  int vertex_count() const { return static_cast<int>(verts_.size()); }
  int line_count() const { return static_cast<int>(lines_.size()); }
  bool empty() const { return xyz_.empty(); }
  void clear();

  // A new polydata (points, vertex cells, polyline cells, "colors" RGBA point scalars).
  vtkSmartPointer<vtkPolyData> build() const;

 private:
  int push(const Eigen::Vector3d& p, const QColor& c);

  std::vector<Eigen::Vector3d> xyz_;
  std::vector<std::array<uint8_t, 4>> rgba_;
  std::vector<int> verts_;               // point ids drawn as vertices
  std::vector<std::vector<int>> lines_;  // polylines as point-id lists
};

}  // namespace parkmap
