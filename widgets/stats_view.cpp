#include "widgets/stats_view.h"

#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "widgets/time_plot.h"

namespace parkmap {

StatsView::StatsView(QWidget* parent) : QWidget(parent) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 4, 4, 4);
  form_ = new QFormLayout;
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  column->addLayout(form_);
  neff_ = new TimePlot(tr("Neff"), this);
  timing_ = new TimePlot(tr("ms per scan"), this);
  column->addWidget(neff_, 1);
  match_ = new TimePlot(tr("scan-match score"), this);
  column->addWidget(timing_, 1);
  column->addWidget(match_, 1);
  truth_ = new TimePlot(tr("vs truth (run)"), this);
  truth_->setVisible(false);  // shown with a truth (set_truth_plot_visible)
  column->addWidget(truth_, 1);
}

void StatsView::set_truth_plot_visible(bool on) {
  // isHidden, not isVisible: the panel itself may not be shown yet.
  if (truth_->isHidden() == on) truth_->setVisible(on);
}

void StatsView::set_value(const QString& key, const QString& text) {
  auto it = labels_.find(key);
  if (it == labels_.end()) {
    auto* label = new QLabel(this);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form_->addRow(key + QStringLiteral(":"), label);
    it = labels_.emplace(key, label).first;
  }
  if (it->second->text() != text) it->second->setText(text);
}

QString StatsView::value(const QString& key) const {
  const auto it = labels_.find(key);
  return it == labels_.end() ? QString() : it->second->text();
}

}  // namespace parkmap
