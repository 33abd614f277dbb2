#pragma once
// RecentFiles: the File > Open recent list, most recent first, at most kMax entries, without
// duplicates (one file under two spellings of its path is one entry), kept in a QSettings under
// "files/recent". GUI thread only (QSettings).
#include <QSettings>
#include <QStringList>

namespace parkmap::studio {

class RecentFiles {
 public:
  static constexpr int kMax = 8;

  // `settings` must outlive this object.
  explicit RecentFiles(QSettings& settings) : settings_(settings) {}

  QStringList paths() const;
  // Puts `path` (made absolute) first.
  void add(const QString& path);
  // Drops the entries whose file no longer exists and returns them (for a message).
  QStringList drop_missing();
  void clear();

 private:
  void store(const QStringList& paths);
  QSettings& settings_;
};

}  // namespace parkmap::studio
