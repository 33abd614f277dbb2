#include "app/studio/recent_files.h"

#include <QFileInfo>
#include <algorithm>

namespace parkmap::studio {

namespace {
constexpr const char* kKey = "files/recent";

QString canonical(const QString& path) {
  const QFileInfo info(path);
  const QString c = info.canonicalFilePath();  // empty when the file does not exist
  return c.isEmpty() ? info.absoluteFilePath() : c;
}
}  // namespace

QStringList RecentFiles::paths() const {
  QStringList list = settings_.value(kKey).toStringList();
  // Before the list existed the studio kept the last log only.
  if (!settings_.contains(kKey)) {
    const QString last = settings_.value("files/last_log").toString();
    if (!last.isEmpty()) list << last;
  }
  return list.mid(0, kMax);
}

void RecentFiles::add(const QString& path) {
  const QString p = canonical(path);
  QStringList list = paths();
  list.erase(
      std::remove_if(list.begin(), list.end(), [&](const QString& q) { return canonical(q) == p; }),
      list.end());
  list.prepend(p);
  store(list.mid(0, kMax));
}

QStringList RecentFiles::drop_missing() {
  QStringList kept, dropped;
  for (const QString& p : paths()) (QFileInfo::exists(p) ? kept : dropped) << p;
  if (!dropped.isEmpty()) store(kept);
  return dropped;
}

void RecentFiles::clear() { store({}); }

void RecentFiles::store(const QStringList& paths) { settings_.setValue(kKey, paths); }

}  // namespace parkmap::studio
