#pragma once
// MarkedSlider: a horizontal QSlider with thin marks at chosen values, drawn above and below the
// groove so the handle never hides them (the playback bar's rejected scan matches). GUI thread
// only.
#include <QSlider>
#include <vector>

namespace parkmap {

class MarkedSlider : public QSlider {
  Q_OBJECT

 public:
  explicit MarkedSlider(QWidget* parent = nullptr);

  // Replaces the marks (slider values; any order, out-of-range ones are not drawn).
  void set_marks(std::vector<int> values);
  const std::vector<int>& marks() const { return marks_; }
  // The widget x of the centre of the handle at `value` (where its mark is drawn).
  int mark_x(int value) const;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<int> marks_;
};

}  // namespace parkmap
