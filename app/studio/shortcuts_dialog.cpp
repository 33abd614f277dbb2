#include "app/studio/shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QShortcut>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

namespace parkmap::studio {

namespace {
QString without_mnemonics(QString text) {
  text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
  text.remove(QLatin1Char('&'));
  text.replace(QStringLiteral("\x01"), QStringLiteral("&"));
  return text;
}
}  // namespace

std::vector<ShortcutEntry> window_shortcuts(const QWidget& window) {
  std::vector<ShortcutEntry> out;
  for (const QAction* a : window.findChildren<QAction*>()) {
    if (a->shortcut().isEmpty() || a->text().isEmpty()) continue;
    out.push_back({a->shortcut(), without_mnemonics(a->text())});
  }
  for (const QShortcut* s : window.findChildren<QShortcut*>()) {
    const QString what = s->property(kShortcutDescription).toString();
    if (s->key().isEmpty() || what.isEmpty()) continue;
    out.push_back({s->key(), what});
  }
  std::sort(out.begin(), out.end(), [](const ShortcutEntry& a, const ShortcutEntry& b) {
    return a.what.localeAwareCompare(b.what) < 0;
  });
  // A dock's toggle action and a menu may share one QAction: list it once.
  out.erase(std::unique(out.begin(), out.end(),
                        [](const ShortcutEntry& a, const ShortcutEntry& b) {
                          return a.keys == b.keys && a.what == b.what;
                        }),
            out.end());
  return out;
}

ShortcutsDialog::ShortcutsDialog(const std::vector<ShortcutEntry>& entries, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Keyboard shortcuts"));
  auto* column = new QVBoxLayout(this);
  table_ = new QTableWidget(static_cast<int>(entries.size()), 2, this);
  table_->setHorizontalHeaderLabels({tr("Keys"), tr("Action")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  for (size_t i = 0; i < entries.size(); ++i) {
    const int r = static_cast<int>(i);
    table_->setItem(r, 0, new QTableWidgetItem(entries[i].keys.toString(QKeySequence::NativeText)));
    table_->setItem(r, 1, new QTableWidgetItem(entries[i].what));
  }
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  column->addWidget(table_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  column->addWidget(buttons);
  resize(460, 420);
}

}  // namespace parkmap::studio
