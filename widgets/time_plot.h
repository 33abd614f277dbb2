#pragma once
// TimePlot: a small line plot of a few series over time (Neff, per-stage timings), auto-scaled,
// keeping the last `capacity` samples of each series. A sample with an x not after the last one
// restarts the plot (seek backwards). QPainter only. GUI thread only.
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
};

}  // namespace parkmap
