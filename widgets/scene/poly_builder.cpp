#include "widgets/scene/poly_builder.h"

#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace parkmap {

int PolyBuilder::push(const Eigen::Vector3d& p, const QColor& c) {
  xyz_.push_back(p);
  rgba_.push_back({static_cast<uint8_t>(c.red()), static_cast<uint8_t>(c.green()),
                   static_cast<uint8_t>(c.blue()), static_cast<uint8_t>(c.alpha())});
  return static_cast<int>(xyz_.size()) - 1;
}

void PolyBuilder::add_point(const Eigen::Vector2d& p, const QColor& c, double z) {
  verts_.push_back(push({p.x(), p.y(), z}, c));
}

void PolyBuilder::add_point3(const Eigen::Vector3d& p, const QColor& c) {
  verts_.push_back(push(p, c));
}

void PolyBuilder::add_line3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const QColor& c) {
  const int ia = push(a, c);
  const int ib = push(b, c);
  lines_.push_back({ia, ib});
}

void PolyBuilder::add_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const QColor& c,
                           double z) {
  const int ia = push({a.x(), a.y(), z}, c);
  const int ib = push({b.x(), b.y(), z}, c);
  lines_.push_back({ia, ib});
}

void PolyBuilder::add_polyline(std::span<const Eigen::Vector2d> pts, const QColor& c, bool closed,
                               double z) {
  if (pts.size() < 2) return;
  std::vector<int> ids;
  ids.reserve(pts.size() + 1);
  for (const auto& p : pts) ids.push_back(push({p.x(), p.y(), z}, c));
  if (closed) ids.push_back(ids.front());
  lines_.push_back(std::move(ids));
}

void PolyBuilder::add_box(const OrientedBox& box, const QColor& c, double z) {
  const auto corners = box.corners();
  add_polyline(corners, c, true, z);
}

void PolyBuilder::add_ellipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov,
                              double n_sigma, const QColor& c, double z, int sides) {
  // Principal axes of the covariance: x(t) = mean + n * V * sqrt(L) * (cos t, sin t).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (cov + cov.transpose()));
  const Eigen::Vector2d radii = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt() * n_sigma;
  const Eigen::Matrix2d axes = eig.eigenvectors();
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(static_cast<size_t>(sides));
  for (int i = 0; i < sides; ++i) {
    const double t = 2.0 * std::numbers::pi * i / sides;
    pts.push_back(mean + axes * Eigen::Vector2d(radii.x() * std::cos(t), radii.y() * std::sin(t)));
  }
  add_polyline(pts, c, true, z);
}

void PolyBuilder::add_arrow(const Pose2& pose, double length_m, const QColor& c, double z) {
  const Eigen::Vector2d tail = pose.translation();
  const Eigen::Vector2d tip = pose.transform({length_m, 0.0});
  const Eigen::Vector2d left = pose.transform({0.65 * length_m, 0.2 * length_m});
  const Eigen::Vector2d right = pose.transform({0.65 * length_m, -0.2 * length_m});
  const std::array<Eigen::Vector2d, 3> shaft{tail, tip, left};
  const std::array<Eigen::Vector2d, 2> head{tip, right};
  add_polyline(shaft, c, false, z);
  add_polyline(head, c, false, z);
}

void PolyBuilder::clear() {
  xyz_.clear();
  rgba_.clear();
  verts_.clear();
  lines_.clear();
}

vtkSmartPointer<vtkPolyData> PolyBuilder::build() const {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz_.size()));
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("colors");
  colors->SetNumberOfComponents(4);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(xyz_.size()));
  for (size_t i = 0; i < xyz_.size(); ++i) {
    const auto id = static_cast<vtkIdType>(i);
    points->SetPoint(id, xyz_[i].x(), xyz_[i].y(), xyz_[i].z());
    for (int k = 0; k < 4; ++k) colors->SetTypedComponent(id, k, rgba_[i][static_cast<size_t>(k)]);
  }
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (const int v : verts_) {
    const vtkIdType id = v;
    verts->InsertNextCell(1, &id);
  }
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> ids;
  for (const auto& line : lines_) {
    ids.assign(line.begin(), line.end());
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->SetLines(lines);
  poly->GetPointData()->SetScalars(colors);
  return poly;
}

}  // namespace parkmap
