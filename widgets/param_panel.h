#pragma once
// ParamPanel: a slider and a spin box (a check box for flags) for every parameter of Params,
// grouped by module with units, ranges and meanings, generated from ParamModel. Edits emit
// params_changed while dragging; presets load/save JSON (core/io/params_json.h) and reset to
// defaults. GUI thread only.
#include <QString>
#include <QWidget>
#include <map>
#include <string>
#include <vector>

#include "widgets/param_model.h"

class QCheckBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace parkmap {

class ParamPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ParamPanel(QWidget* parent = nullptr);

  const Params& params() const { return model_.params(); }
  const ParamModel& model() const { return model_; }
  // Shows `params` in every editor; emits params_changed once (effect kRerunLog if any SLAM
  // or map value differs, else kRedetect) when something changed.
  void set_params(const Params& params);
  // Sets one field (dotted name) as if the user had moved its slider; false if unknown.
  bool set_value(const std::string& dotted, double value);

  bool load_preset(const QString& path, QString* error);
  bool save_preset(const QString& path, QString* error) const;
  void reset_to_defaults() { set_params(Params{}); }

  // Disables the editors of the fields in `why` (dotted name -> why it has no effect, shown as
  // their tooltip) and enables every other; a group whose fields all have no effect is
  // disabled as a whole, its title saying so. The values stay (a preset keeps them).
  void set_inapplicable(const std::map<std::string, QString>& why);
  // Whether a field's editors are enabled (false for unknown names).
  bool field_enabled(const std::string& dotted) const;

  // The editors of a field, for tests (null when the field has no such editor).
  QSlider* slider(const std::string& dotted) const;
  QCheckBox* check_box(const std::string& dotted) const;

 signals:
  // `dotted`: the field that changed, or empty for a whole new set (preset, reset).
  void params_changed(const parkmap::Params& params, parkmap::ParamEffect effect,
                      const QString& dotted);

 private:
  struct Editor {
    QLabel* label = nullptr;
    QString tip;  // the field's own tooltip (meaning, name, range)
    QSlider* slider = nullptr;
    QDoubleSpinBox* dspin = nullptr;
    QSpinBox* ispin = nullptr;
    QCheckBox* check = nullptr;
  };
  void build();
  void edit(int field, double value);
  void show_value(int field);
  void on_load_clicked();
  void on_save_clicked();

  ParamModel model_;
  std::vector<Editor> editors_;
  std::map<std::string, QGroupBox*> groups_;
  bool updating_ = false;
};

}  // namespace parkmap
