#pragma once
// TrialPlot: a tune's objective by trial (Tools > Tune): a dot per trial and the best so far as
// a line, the y axis spanning the values seen (an objective below the precision floor can be
// negative), the x axis the trials 1..budget. QPainter only. GUI thread only.
#include <QWidget>
#include <vector>

namespace parkmap::studio {

class TrialPlot : public QWidget {
  Q_OBJECT

 public:
  explicit TrialPlot(QWidget* parent = nullptr);

  // Forgets the trials; the x axis will span 1..budget.
  void reset(int budget);
  // The next trial's objective.
  void add_trial(double objective);
  int trials() const { return static_cast<int>(values_.size()); }
  double best() const { return best_.empty() ? 0.0 : best_.back(); }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  int budget_ = 1;
  std::vector<double> values_;
  std::vector<double> best_;  // best_[i] = max(values_[0..i])
};

}  // namespace parkmap::studio
