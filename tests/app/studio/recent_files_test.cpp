// File > Open recent's list: most recent first, no duplicates, at most eight, missing files
// dropped and reported, the studio's older single "last log" taken over.
#include "app/studio/recent_files.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QSettings>

#include "tests/app/studio/studio_test_helpers.h"

namespace parkmap::studio {
namespace {

class RecentFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = QString::fromStdString(
        test::temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    settings_ = std::make_unique<QSettings>(dir_ + "/settings.ini", QSettings::IniFormat);
    settings_->clear();
  }
  QString touch(const QString& name) {
    const QString path = dir_ + "/" + name;
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    return QFileInfo(path).canonicalFilePath();
  }
  QString dir_;
  std::unique_ptr<QSettings> settings_;
};

TEST_F(RecentFilesTest, MostRecentFirstWithoutDuplicates) {
  RecentFiles r(*settings_);
  EXPECT_TRUE(r.paths().isEmpty());
  const QString a = touch("a.log"), b = touch("b.log");
  r.add(a);
  r.add(b);
  r.add(dir_ + "/./a.log");  // the same file, spelled differently
  EXPECT_EQ(r.paths(), QStringList({a, b}));
}

TEST_F(RecentFilesTest, KeepsAtMostEight) {
  RecentFiles r(*settings_);
  QStringList added;
  for (int i = 0; i < 11; ++i) {
    added.prepend(touch(QStringLiteral("%1.log").arg(i)));
    r.add(added.front());
  }
  EXPECT_EQ(r.paths().size(), RecentFiles::kMax);
  EXPECT_EQ(r.paths(), added.mid(0, RecentFiles::kMax));
}

TEST_F(RecentFilesTest, DropsMissingFilesAndSaysWhich) {
  RecentFiles r(*settings_);
  const QString a = touch("a.log"), b = touch("b.log");
  r.add(a);
  r.add(b);
  ASSERT_TRUE(QFile::remove(a));
  EXPECT_EQ(r.drop_missing(), QStringList({a}));
  EXPECT_EQ(r.paths(), QStringList({b}));
  EXPECT_TRUE(r.drop_missing().isEmpty());
  // Persisted: a new reader over the same settings sees the pruned list.
  EXPECT_EQ(RecentFiles(*settings_).paths(), QStringList({b}));
}

TEST_F(RecentFilesTest, TakesOverTheOlderLastLogAndClears) {
  const QString a = touch("a.log");
  settings_->setValue("files/last_log", a);
  RecentFiles r(*settings_);
  EXPECT_EQ(r.paths(), QStringList({a}));
  r.clear();
  EXPECT_TRUE(r.paths().isEmpty());  // the old entry does not come back
}

}  // namespace
}  // namespace parkmap::studio
