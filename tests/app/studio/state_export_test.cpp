// File > Export: the state of a loaded demo run written through the core/io exporters and
// read back; the map equals the one the pipeline builds on the same scans; a failure is
// reported (result and a message box) and leaves the other formats written.
#include "app/studio/state_export.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QMessageBox>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/studio/demo_log.h"
#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/screenshot.h"
#include "core/io/log_open.h"
#include "core/io/map_json.h"
#include "core/pipeline/pipeline.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"

namespace parkmap::studio {
namespace {

constexpr int kLastScan = 600;

std::string demo_log() { return test::source_dir() + "/resources/demo.log.gz"; }

int count_lines(const QString& path) {
  std::ifstream in(path.toStdString());
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

TEST(StateExport, DemoRunExportsTheMapThePipelineBuildsAndReadsItBack) {
  PARKMAP_REQUIRE_DISPLAY();  // the worker needs the application's event loop objects
  const QString dir = QString::fromStdString(test::temp_dir("state_export_demo"));
  PipelineWorker worker(std::make_shared<FrameMailbox>());
  worker.open_log(QString::fromStdString(demo_log()));
  ASSERT_GT(worker.scan_count(), kLastScan);
  worker.seek(kLastScan);
  ASSERT_EQ(worker.current_index(), kLastScan);

  StateExportRequest request;
  request.dir = dir;
  request.scan_points = true;
  const StateExportResult result = worker.export_state(request);
  ASSERT_TRUE(result.ok()) << result.errors.join("; ").toStdString();
  ASSERT_EQ(result.written.size(), 5);
  EXPECT_GT(result.points, 1000);

  // The known answer: the pipeline run on the same scans with the same (default) parameters.
  Pipeline pipeline{Params{}};
  auto source = open_log(demo_log());
  for (int i = 0; i <= kLastScan; ++i) {
    const auto r = source->next();
    ASSERT_TRUE(r);
    pipeline.step(r->scan, r->odometry);
  }
  const VehicleMap expected = pipeline.build_map("demo.log.gz");
  ASSERT_GT(expected.vehicles.size(), 3u);

  const VehicleMap back = load_map_file((dir + "/map.json").toStdString());
  EXPECT_EQ(back.source_log, "demo.log.gz");
  EXPECT_EQ(back.source_scans, kLastScan + 1);
  ASSERT_EQ(back.vehicles.size(), expected.vehicles.size());
  EXPECT_EQ(result.vehicles, static_cast<int>(expected.vehicles.size()));
  for (size_t i = 0; i < back.vehicles.size(); ++i) {
    EXPECT_EQ(back.vehicles[i].id, expected.vehicles[i].id);
    EXPECT_NEAR(back.vehicles[i].pose.x, expected.vehicles[i].pose.x, 1e-9);
    EXPECT_NEAR(back.vehicles[i].pose.y, expected.vehicles[i].pose.y, 1e-9);
    EXPECT_NEAR(back.vehicles[i].pose.theta, expected.vehicles[i].pose.theta, 1e-9);
  }
  EXPECT_EQ(result.poses, static_cast<int>(expected.trajectory.size()));

  // The other files: one CSV row per vehicle, every vehicle in the SVG and the GeoJSON (plus
  // the trajectory), a decodable PNG.
  EXPECT_EQ(count_lines(dir + "/vehicles.csv"), static_cast<int>(expected.vehicles.size()) + 1);
  QFile svg(dir + "/map.svg");
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  const QByteArray svg_text = svg.readAll();
  for (const auto& v : expected.vehicles) {
    EXPECT_TRUE(svg_text.contains(QByteArray("id=\"vehicle-") + QByteArray::number(v.id) + '"'))
        << v.id;
  }
  std::ifstream geo((dir + "/map.geojson").toStdString());
  const auto g = nlohmann::json::parse(geo);
  EXPECT_EQ(g["features"].size(), expected.vehicles.size() + 1);
  const QImage png(dir + "/map.png");
  ASSERT_FALSE(png.isNull());
  EXPECT_GT(png.width(), 100);
}

// A tree map (pipeline.landmarks = trees): csv writes trees.csv beside vehicles.csv, and the
// result lists both and counts the trees.
TEST(StateExport, ATreeMapListsTreesCsvAndCountsTheTrees) {
  const QString dir = QString::fromStdString(test::temp_dir("state_export_trees"));
  VehicleMap map;
  for (int i = 0; i < 3; ++i) {
    MapTree t;
    t.id = i + 1;
    t.position = Eigen::Vector2d(2.0 * i, 1.0);
    t.diameter_m = 0.3;
    t.cov = 0.01 * Eigen::Matrix2d::Identity();
    t.observations = 4;
    map.trees.push_back(t);
  }
  map.trajectory.push_back({0.0, Pose2()});
  StateExportRequest request;
  request.dir = dir;
  request.formats = {"json", "csv"};
  const StateExportResult result = export_state(map, {}, request);
  ASSERT_TRUE(result.ok()) << result.errors.join("; ").toStdString();
  EXPECT_EQ(result.written,
            QStringList({QDir(dir).filePath("map.json"), QDir(dir).filePath("vehicles.csv"),
                         QDir(dir).filePath("trees.csv")}));
  EXPECT_EQ(count_lines(dir + "/trees.csv"), 4);  // header + 3 trees
  EXPECT_EQ(result.trees, 3);
  EXPECT_TRUE(result.summary().startsWith("exported 3 trees, 1 poses to "))
      << result.summary().toStdString();
  EXPECT_TRUE(result.summary().endsWith("(3 files)")) << result.summary().toStdString();
}

TEST(StateExport, WindowReportsAFailureAndStillWritesTheOtherFormats) {
  PARKMAP_REQUIRE_DISPLAY();
  const std::string tmp = test::temp_dir("state_export_window");
  const std::string log = tmp + "/room.log";
  test::write_room_log(log, 30);
  MainWindow window(/*persist_settings=*/false);
  window.resize(900, 600);
  window.show();
  window.open_log(QString::fromStdString(log));
  QString error;
  ASSERT_TRUE(wait_for_frame(window, 0, 20000, &error)) << error.toStdString();
  window.seek(29);
  ASSERT_TRUE(wait_for_frame(window, 29, 20000, &error)) << error.toStdString();

  // map.svg is in the way as a folder: that one format fails, the others are written.
  const QString dir = QString::fromStdString(tmp + "/out");
  ASSERT_TRUE(QDir().mkpath(dir + "/map.svg"));
  std::optional<StateExportResult> result;
  QObject::connect(&window, &MainWindow::exported, [&](const StateExportResult& r) { result = r; });
  StateExportRequest request;
  request.dir = dir;
  window.export_state(request);
  QElapsedTimer t;
  t.start();
  while (!result && t.elapsed() < 20000) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  ASSERT_TRUE(result);
  EXPECT_FALSE(result->ok());
  ASSERT_EQ(result->errors.size(), 1);
  EXPECT_TRUE(result->errors.front().contains("map.svg")) << result->errors.front().toStdString();
  EXPECT_EQ(result->written.size(), 4);
  EXPECT_TRUE(QFile::exists(dir + "/map.json"));
  EXPECT_EQ(result->poses, 30);
  // The failure is shown in a (non-modal) box naming the file.
  const auto boxes = window.findChildren<QMessageBox*>();
  ASSERT_EQ(boxes.size(), 1);
  EXPECT_TRUE(boxes.front()->isVisible());
  EXPECT_TRUE(boxes.front()->text().contains("map.svg"));
  boxes.front()->close();
}

}  // namespace
}  // namespace parkmap::studio
