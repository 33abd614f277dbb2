#include "widgets/param_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <exception>

#include "core/io/params_json.h"

namespace parkmap {

namespace {
// Spin-box decimals that show the range's resolution (about 1/1000 of it), at most 5.
int decimals_for(const FieldSpec& s) {
  const double span =
      std::max(1e-9, std::min(s.max - s.min, std::max(std::abs(s.min), 1e-3) * 100));
  return std::clamp(static_cast<int>(std::ceil(3.0 - std::log10(span))), 1, 5);
}
}  // namespace

ParamPanel::ParamPanel(QWidget* parent) : QWidget(parent) { build(); }

void ParamPanel::build() {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(2, 2, 2, 2);
  auto* buttons = new QHBoxLayout;
  auto* load = new QPushButton(tr("Load preset..."), this);
  auto* save = new QPushButton(tr("Save preset..."), this);
  auto* reset = new QPushButton(tr("Defaults"), this);
  for (auto* b : {load, save, reset}) buttons->addWidget(b);
  outer->addLayout(buttons);
  connect(load, &QPushButton::clicked, this, &ParamPanel::on_load_clicked);
  connect(save, &QPushButton::clicked, this, &ParamPanel::on_save_clicked);
  connect(reset, &QPushButton::clicked, this, &ParamPanel::reset_to_defaults);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* content = new QWidget(scroll);
  auto* groups = new QVBoxLayout(content);
  scroll->setWidget(content);
  outer->addWidget(scroll, 1);

  const auto& fields = model_.fields();
  editors_.resize(fields.size());
  QGridLayout* grid = nullptr;
  std::string current_group;
  int r = 0;  // row within the group's grid
  for (size_t i = 0; i < fields.size(); ++i, ++r) {
    const ParamField& f = fields[i];
    if (f.group != current_group) {
      current_group = f.group;
      auto* box = new QGroupBox(QString::fromStdString(f.group), content);
      groups_[f.group] = box;
      grid = new QGridLayout(box);
      grid->setColumnStretch(1, 1);
      groups->addWidget(box);
      r = 0;
    }
    const QString unit = QString::fromUtf8(f.spec.unit);
    const QString tip = QStringLiteral("%1\n%2 [%3, %4] %5")
                            .arg(QString::fromUtf8(f.spec.doc), QString::fromStdString(f.dotted()))
                            .arg(f.spec.min)
                            .arg(f.spec.max)
                            .arg(unit);
    auto* label = new QLabel(QString::fromStdString(f.name), grid->parentWidget());
    label->setToolTip(tip);
    grid->addWidget(label, r, 0);
    Editor& e = editors_[i];
    e.label = label;
    e.tip = tip;
    const int idx = static_cast<int>(i);
    if (f.type == ParamField::Type::kBool) {
      e.check = new QCheckBox(grid->parentWidget());
      e.check->setToolTip(tip);
      grid->addWidget(e.check, r, 1, 1, 3);
      connect(e.check, &QCheckBox::toggled, this,
              [this, idx](bool on) { edit(idx, on ? 1.0 : 0.0); });
      continue;
    }
    e.slider = new QSlider(Qt::Horizontal, grid->parentWidget());
    e.slider->setRange(0, slider_steps(f));
    e.slider->setToolTip(tip);
    grid->addWidget(e.slider, r, 1);
    connect(e.slider, &QSlider::valueChanged, this, [this, idx](int pos) {
      if (!updating_) edit(idx, value_from_slider(model_.fields()[static_cast<size_t>(idx)], pos));
    });
    if (f.type == ParamField::Type::kInt) {
      e.ispin = new QSpinBox(grid->parentWidget());
      e.ispin->setRange(static_cast<int>(f.spec.min), static_cast<int>(f.spec.max));
      e.ispin->setToolTip(tip);
      grid->addWidget(e.ispin, r, 2);
      connect(e.ispin, &QSpinBox::valueChanged, this, [this, idx](int v) {
        if (!updating_) edit(idx, v);
      });
    } else {
      e.dspin = new QDoubleSpinBox(grid->parentWidget());
      e.dspin->setDecimals(decimals_for(f.spec));
      e.dspin->setRange(f.spec.min, f.spec.max);
      e.dspin->setSingleStep(std::pow(10.0, -e.dspin->decimals() + 1));
      e.dspin->setToolTip(tip);
      grid->addWidget(e.dspin, r, 2);
      connect(e.dspin, &QDoubleSpinBox::valueChanged, this, [this, idx](double v) {
        if (!updating_) edit(idx, v);
      });
    }
    grid->addWidget(new QLabel(unit, grid->parentWidget()), r, 3);
  }
  groups->addStretch(1);
  for (size_t i = 0; i < fields.size(); ++i) show_value(static_cast<int>(i));
}

void ParamPanel::set_inapplicable(const std::map<std::string, QString>& why) {
  const auto& fields = model_.fields();
  std::map<std::string, std::pair<int, QString>> off_in_group;  // group -> (count, a reason)
  std::map<std::string, int> in_group;
  for (size_t i = 0; i < fields.size(); ++i) {
    const Editor& e = editors_[i];
    const auto it = why.find(fields[i].dotted());
    const bool on = it == why.end();
    const QString tip = on ? e.tip : it->second + QStringLiteral("\n\n") + e.tip;
    ++in_group[fields[i].group];
    if (!on) {
      auto& g = off_in_group[fields[i].group];
      ++g.first;
      g.second = it->second;
    }
    for (QWidget* w :
         std::initializer_list<QWidget*>{e.label, e.slider, e.dspin, e.ispin, e.check}) {
      if (!w) continue;
      w->setEnabled(on);
      w->setToolTip(tip);
    }
  }
  for (const auto& [group, box] : groups_) {
    const auto off = off_in_group.find(group);
    const bool all_off = off != off_in_group.end() && off->second.first == in_group[group];
    box->setEnabled(!all_off);
    box->setTitle(all_off ? tr("%1 (no effect on this log)").arg(QString::fromStdString(group))
                          : QString::fromStdString(group));
    box->setToolTip(all_off ? off->second.second : QString());
  }
}

bool ParamPanel::field_enabled(const std::string& dotted) const {
  const auto i = model_.find(dotted);
  if (!i) return false;
  const Editor& e = editors_[static_cast<size_t>(*i)];
  const QWidget* w = e.slider ? static_cast<QWidget*>(e.slider) : e.check;
  return w && w->isEnabledTo(this);
}

void ParamPanel::show_value(int i) {
  const Editor& e = editors_[static_cast<size_t>(i)];
  const double v = model_.value(i);
  const bool was = updating_;
  updating_ = true;
  if (e.check) e.check->setChecked(v >= 0.5);
  if (e.slider) e.slider->setValue(slider_from_value(model_.fields()[static_cast<size_t>(i)], v));
  if (e.dspin) e.dspin->setValue(v);
  if (e.ispin) e.ispin->setValue(static_cast<int>(std::lround(v)));
  updating_ = was;
}

void ParamPanel::edit(int i, double value) {
  if (updating_) return;
  if (!model_.set_value(i, value)) return;
  show_value(i);  // the other editor of the field follows
  const ParamField& f = model_.fields()[static_cast<size_t>(i)];
  emit params_changed(model_.params(), effect_of_group(f.group),
                      QString::fromStdString(f.dotted()));
}

bool ParamPanel::set_value(const std::string& dotted, double value) {
  const auto i = model_.find(dotted);
  if (!i) return false;
  edit(*i, value);
  return true;
}

void ParamPanel::set_params(const Params& params) {
  const ParamModel before = model_;
  model_.set_params(params);
  bool changed = false, rerun = false;
  for (size_t i = 0; i < model_.fields().size(); ++i) {
    const int idx = static_cast<int>(i);
    if (before.value(idx) == model_.value(idx)) continue;
    changed = true;
    rerun = rerun || effect_of_group(model_.fields()[i].group) == ParamEffect::kRerunLog;
    show_value(idx);
  }
  if (changed)
    emit params_changed(model_.params(), rerun ? ParamEffect::kRerunLog : ParamEffect::kRedetect,
                        {});
}

bool ParamPanel::load_preset(const QString& path, QString* error) {
  try {
    set_params(load_params_file(path.toStdString()));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool ParamPanel::save_preset(const QString& path, QString* error) const {
  try {
    save_params_file(path.toStdString(), model_.params());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void ParamPanel::on_load_clicked() {
  QSettings s;
  const QString path = QFileDialog::getOpenFileName(this, tr("Load parameters"),
                                                    s.value("files/last_params").toString(),
                                                    tr("Parameters (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!load_preset(path, &error)) {
    QMessageBox::warning(this, tr("Load parameters"), error);
    return;
  }
  s.setValue("files/last_params", path);
}

void ParamPanel::on_save_clicked() {
  QSettings s;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save parameters"),
                                                    s.value("files/last_params").toString(),
                                                    tr("Parameters (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!save_preset(path, &error)) {
    QMessageBox::warning(this, tr("Save parameters"), error);
    return;
  }
  s.setValue("files/last_params", path);
}

QSlider* ParamPanel::slider(const std::string& dotted) const {
  const auto i = model_.find(dotted);
  return i ? editors_[static_cast<size_t>(*i)].slider : nullptr;
}

QCheckBox* ParamPanel::check_box(const std::string& dotted) const {
  const auto i = model_.find(dotted);
  return i ? editors_[static_cast<size_t>(*i)].check : nullptr;
}

}  // namespace parkmap
