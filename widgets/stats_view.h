#pragma once
// StatsView: the statistics panel: named read-outs (scan index and time, per-stage timings,
// rate, Neff, landmark and vehicle counts, scan match) above plots of Neff, the timings and the
// scan-match score over time.
// GUI thread only.
#include <QString>
#include <QWidget>
#include <map>

class QFormLayout;
class QLabel;

namespace parkmap {

class TimePlot;

class StatsView : public QWidget {
  Q_OBJECT

 public:
  explicit StatsView(QWidget* parent = nullptr);

  // Shows `text` for read-out `key` (created on first use, in order of first use).
  void set_value(const QString& key, const QString& text);
  QString value(const QString& key) const;
  TimePlot* neff_plot() const { return neff_; }
  TimePlot* timing_plot() const { return timing_; }
  TimePlot* match_plot() const { return match_; }

 private:
  QFormLayout* form_ = nullptr;
  std::map<QString, QLabel*> labels_;
  TimePlot* neff_ = nullptr;
  TimePlot* timing_ = nullptr;
  TimePlot* match_ = nullptr;
};

}  // namespace parkmap
