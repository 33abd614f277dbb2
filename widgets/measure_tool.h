#pragma once
// MeasureTool: distance and bearing between two clicked world points. The first click sets A,
// the second B (and completes a measurement), a third starts again. Bearing: the direction of
// A -> B in the world frame in degrees, counter-clockwise from +x, in (-180, 180]. Pure state.
#include <Eigen/Core>
#include <QString>
#include <optional>

#include "widgets/scene/poly_builder.h"

namespace parkmap {

class MeasureTool {
 public:
  // Returns true when this click completed a measurement.
  bool click(const Eigen::Vector2d& world);
  void clear();

  const std::optional<Eigen::Vector2d>& a() const { return a_; }
  const std::optional<Eigen::Vector2d>& b() const { return b_; }
  bool complete() const { return a_ && b_; }
  double distance_m() const;
  double bearing_deg() const;
  // "12.34 m, bearing 37.2 deg" (or a prompt while incomplete).
  QString describe() const;
  // The markers and the line, for the scene's overlay.
  void build(PolyBuilder& out, double z) const;

 private:
  std::optional<Eigen::Vector2d> a_, b_;
};

}  // namespace parkmap
