#pragma once
// Test helper: runs the built `parkmap` command-line tool, as the studio's tests compare the
// window with what the CLI computes.
#include <gtest/gtest.h>

#include <QProcess>
#include <QString>
#include <QStringList>

#include "tests/test_paths.h"

namespace parkmap::test {

// Runs `parkmap args...`; a failure (not finished within timeout_ms, or a non-zero exit) is a
// test failure that names the command and its standard error. Returns its standard output.
inline QString run_parkmap_cli(const QStringList& args, int timeout_ms = 180000) {
  QProcess p;
  p.start(QString::fromStdString(binary_dir() + "/app/parkmap"), args);
  EXPECT_TRUE(p.waitForFinished(timeout_ms)) << args.join(' ').toStdString();
  EXPECT_EQ(p.exitCode(), 0) << args.join(' ').toStdString() << ": "
                             << p.readAllStandardError().toStdString();
  return QString::fromUtf8(p.readAllStandardOutput());
}

}  // namespace parkmap::test
