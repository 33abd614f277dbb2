#pragma once
// StatsView: the statistics panel: named read-outs (scan index and time, per-stage timings,
// rate, Neff, landmark and vehicle counts, scan match, scores against a truth) above plots of
// Neff, the timings, the scan-match score and (with a truth) the running scores over time.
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
  // Running precision, recall and centre error against a ground truth; hidden until shown.
  TimePlot* truth_plot() const { return truth_; }
  void set_truth_plot_visible(bool on);

 private:
  QFormLayout* form_ = nullptr;
  std::map<QString, QLabel*> labels_;
  TimePlot* neff_ = nullptr;
  TimePlot* timing_ = nullptr;
  TimePlot* match_ = nullptr;
  TimePlot* truth_ = nullptr;
};

}  // namespace parkmap
