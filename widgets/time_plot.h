#pragma once
// TimePlot: a small line plot of a few series over time (Neff, per-stage timings), auto-scaled
// (robust to a few outliers: top_of), keeping the last `capacity` samples of each series. A sample
// with an x not after the last one restarts the plot (seek backwards). QPainter only. GUI thread
// only.
#include <QColor>
#include <QString>
#include <QWidget>
#include <deque>
#include <vector>

namespace parkmap {

class TimePlot : public QWidget {
  Q_OBJECT

 public:
  explicit TimePlot(const QString& title, QWidget* parent = nullptr);

  // Returns the series index.
  int add_series(const QString& name, const QColor& color);
  void add_sample(int series, double x, double y);
  void clear();
  void set_capacity(int samples) { capacity_ = samples; }
  int sample_count(int series) const;
  double last_value(int series) const;
  // Drawn in the plot area while no series has two samples (e.g. "no samples up to this scan").
  void set_empty_text(const QString& text) {
    empty_text_ = text;
    update();
  }
  const QString& empty_text() const { return empty_text_; }

  // The top of the y scale for samples `ys`: 1.1 x their maximum, or 1.1 x twice their 99th
  // percentile when that is lower (outliers are clipped at the top instead of flattening the
  // rest); 0 for no samples.
  static double top_of(std::vector<double> ys);

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Series {
    QString name;
    QColor color;
    std::deque<QPointF> samples;
  };
  QString title_;
  std::vector<Series> series_;
  int capacity_ = 2000;
  QString empty_text_ = tr("no samples yet");
};

}  // namespace parkmap
