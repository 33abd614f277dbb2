#pragma once
// HistogramView: the current scan's pose histogram as a heat map (max over theta, or one theta
// slice chosen with the slider) with the stage-1 peaks marked (accepted / rejected colours).
// Sensor frame: x forward (right on screen), y left (up on screen). GUI thread only.
#include <Eigen/Core>
#include <QImage>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "core/detection/pose_histogram.h"

class QCheckBox;
class QLabel;
class QSlider;

namespace parkmap {

struct PeakMarker {
  Eigen::Vector2d xy{0.0, 0.0};  // sensor frame, metres
  bool accepted = false;
};

class HistogramCanvas;

class HistogramView : public QWidget {
  Q_OBJECT

 public:
  explicit HistogramView(QWidget* parent = nullptr);

  void set_histogram(std::shared_ptr<const PoseHistogram> histogram, std::vector<PeakMarker> peaks);
  // nullopt: the maximum over theta; otherwise the slice containing theta (radians, mod pi).
  void set_theta(std::optional<double> theta_rad);
  std::optional<double> theta() const { return theta_; }

  // The heat map shown (cells of the current slice; null before a histogram is set).
  const QImage& heat_image() const;
  // Where a sensor-frame point is drawn, in this widget's coordinates (nullopt: no image).
  std::optional<QPointF> widget_pos_of(const Eigen::Vector2d& sensor_xy) const;

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void rebuild();

  std::shared_ptr<const PoseHistogram> histogram_;
  std::vector<PeakMarker> peaks_cache_;
  std::optional<double> theta_;
  bool dirty_ = false;
  QCheckBox* max_box_ = nullptr;
  QSlider* theta_slider_ = nullptr;
  QLabel* label_ = nullptr;
  HistogramCanvas* canvas_ = nullptr;
};

}  // namespace parkmap
