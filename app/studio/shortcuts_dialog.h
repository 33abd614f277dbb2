#pragma once
// Help > Keyboard shortcuts: a dialog listing every shortcut of a window, read from the window
// itself (its menu actions with a shortcut and its QShortcuts with a "description" property),
// so the list cannot drift from what the keys do. GUI thread only.
#include <QDialog>
#include <QKeySequence>
#include <QString>
#include <vector>

class QTableWidget;

namespace parkmap::studio {

struct ShortcutEntry {
  QKeySequence keys;
  QString what;  // the action's text without mnemonics, e.g. "Open log..."
};

// Property name of a QShortcut's description (set it for the shortcut to be listed).
inline constexpr const char* kShortcutDescription = "description";

// The shortcuts of `window` and its children, sorted by description.
std::vector<ShortcutEntry> window_shortcuts(const QWidget& window);

class ShortcutsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ShortcutsDialog(const std::vector<ShortcutEntry>& entries, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }

 private:
  QTableWidget* table_ = nullptr;
};

}  // namespace parkmap::studio
