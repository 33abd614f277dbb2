#pragma once
// HistogramVolumeView: a 3D VTK view of the pose histogram volume (x, y, theta): every cell
// above a fraction of the maximum is a point coloured by value; theta runs upwards. Rebuilt at
// most a few times a second and only while visible (building it walks every theta slice).
// GUI thread only.
#include <QElapsedTimer>
#include <memory>

#include "core/detection/pose_histogram.h"
#include "widgets/scene/poly_builder.h"
#include "widgets/scene/scene_layer.h"
#include "widgets/vtk_view.h"

namespace parkmap {

// Vertical scale of the volume: metres of height per radian of theta.
inline constexpr double kThetaHeightMPerRad = 2.0;

// The cells of `h` with value >= `fraction` * max as coloured 3D points (x, y, theta scaled by
// kThetaHeightMPerRad), plus the volume's outline. Returns the number of cells added.
int add_histogram_volume(PolyBuilder& out, const PoseHistogram& h, double fraction = 0.35);

class HistogramVolumeView : public VtkView {
  Q_OBJECT

 public:
  explicit HistogramVolumeView(QWidget* parent = nullptr);
  ~HistogramVolumeView() override;

  void set_histogram(std::shared_ptr<const PoseHistogram> histogram);
  int shown_cells() const { return shown_cells_; }

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void rebuild();

  std::shared_ptr<const PoseHistogram> histogram_;
  std::unique_ptr<SceneLayer> layer_;
  QElapsedTimer since_build_;
  bool dirty_ = false;
  bool framed_ = false;
  int shown_cells_ = 0;
};

}  // namespace parkmap
