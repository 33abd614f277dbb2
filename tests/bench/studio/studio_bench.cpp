// Studio performance (issue 8), run under Xvfb by scripts/bench; not part of ctest (it measures
// and reports, it asserts nothing about speed). Two measurements on the real main window:
//  1. replay: a log replayed at 1x (75 Hz for a 1-degree LMS log) with every scene layer on;
//     per displayed frame, the UI thread's busy time from the redraw that picked up the frame to
//     the next one (layer rebuild, the scene view's render, the window's flush and
//     every other event in between), measured around each top-level event in
//     QApplication::notify; also the interval between displayed frames and the lateness of a
//     5 ms probe timer (how long the event loop was blocked);
//  2. points: N accumulated scan points (default 1 million) in the history layer; after each
//     camera change (pan, zoom in, zoom out), the time of a synchronous render of the scene
//     view (grabFramebuffer: the VTK render plus the read-back of its pixels): these renders are
//     interactive and draw the layer's level of detail (point_lod.h); then the full-detail
//     render once the camera has stopped (settled), and the interactive renders without the
//     points (the fixed cost of a render).
// Usage: parkmap_studio_bench --log LOG --out RESULT.json [--seconds S] [--points N]
//        [--no-lod] [--size WxH]   (--seconds 0 / --points 0 skip a measurement)
#include <vtkPolyData.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QImage>
#include <QOpenGLWidget>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/screenshot.h"
#include "widgets/histogram_volume_view.h"
#include "widgets/playback_bar.h"
#include "widgets/scene/layer_id.h"
#include "widgets/scene/poly_builder.h"
#include "widgets/scene_view.h"

namespace {

using parkmap::LayerId;
using parkmap::studio::MainWindow;

double now_ms(const QElapsedTimer& c) { return static_cast<double>(c.nsecsElapsed()) * 1e-6; }

nlohmann::json summary(std::vector<double> v) {
  if (v.empty()) return {{"n", 0}};
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  return {{"n", v.size()},
          {"mean", sum / static_cast<double>(v.size())},
          {"median", v[v.size() / 2]},
          {"p95", v[std::min(v.size() - 1, v.size() * 95 / 100)]},
          {"max", v.back()}};
}

// Times every top-level event delivered on the GUI thread (nested deliveries are part of their
// parent's time). Also splits each top-level event's time by kind (the per-frame breakdown):
// "build" = timers and queued calls (the redraw timer builds the layers), "paint" = window
// update requests (widget painting and the window's composition), within them "gl:<name>" =
// the paint of each OpenGL view (the VTK render and the read-back) and "raster" = the
// paint of every other widget; the rest of "paint" is the composition and the buffer swap.
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;
  bool notify(QObject* receiver, QEvent* event) override {
    if (depth_ > 0) {
      if (event->type() != QEvent::Paint || depth_ > 1)
        return QApplication::notify(receiver, event);
      ++depth_;
      const double t0 = now_ms(clock_);
      const bool r = QApplication::notify(receiver, event);
      const double dt = now_ms(clock_) - t0;
      --depth_;
      // The VTK views (parkmap::VtkView, a QOpenGLWidget before issue 8's change).
      QWidget* gl = qobject_cast<parkmap::VtkView*>(receiver);
      if (!gl) gl = qobject_cast<QOpenGLWidget*>(receiver);
      if (gl) {
        parts_["gl:" + gl->objectName().toStdString()] += dt;
        ++counts_["gl:" + gl->objectName().toStdString()];
      } else {
        parts_["raster"] += dt;
      }
      return r;
    }
    ++depth_;
    const double t0 = now_ms(clock_);
    const bool r = QApplication::notify(receiver, event);
    const double dt = now_ms(clock_) - t0;
    busy_ms_ += dt;
    --depth_;
    switch (event->type()) {
      case QEvent::UpdateRequest:
        parts_["paint"] += dt;
        ++counts_["paint"];
        break;
      case QEvent::Timer:
      case QEvent::MetaCall:
        parts_["build"] += dt;
        break;
      default:
        parts_["other"] += dt;
        break;
    }
    return r;
  }
  double busy_ms() const { return busy_ms_; }
  const QElapsedTimer& clock() const { return clock_; }
  void start_clock() { clock_.start(); }
  // The breakdown since the last call (ms by kind, and the number of paints by kind).
  std::map<std::string, double> take_parts() { return std::exchange(parts_, {}); }
  std::map<std::string, int> take_counts() { return std::exchange(counts_, {}); }

 private:
  int depth_ = 0;
  double busy_ms_ = 0.0;
  QElapsedTimer clock_;
  std::map<std::string, double> parts_;
  std::map<std::string, int> counts_;
};

void run_events_for(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

// Mean breakdown (ms by kind, paints by kind per frame) of all frames and of the slowest 10 %
// (frame_ms[i] is the frame ending at the (i + 1)-th breakdown: the build of frame i + 1 runs
// before its own frame_shown, so the breakdown of the events completed after frame i's signal
// is frame i + 1's paint and frame i + 1's build).
nlohmann::json breakdown(const std::vector<double>& frame_ms,
                         const std::vector<std::map<std::string, double>>& parts,
                         const std::vector<std::map<std::string, int>>& counts) {
  const size_t n = std::min(frame_ms.size(), parts.size());
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return frame_ms[a] < frame_ms[b]; });
  auto mean_of = [&](size_t from) {
    std::map<std::string, double> ms, paints;
    double frame = 0.0;
    for (size_t k = from; k < n; ++k) {
      const size_t i = order[k];
      frame += frame_ms[i];
      for (const auto& [key, v] : parts[i]) ms[key] += v;
      for (const auto& [key, v] : counts[i]) paints[key] += v;
    }
    const double m = std::max<size_t>(1, n - from);
    for (auto& [key, v] : ms) v /= m;
    for (auto& [key, v] : paints) v /= m;
    return nlohmann::json{
        {"frames", n - from}, {"frame_ms", frame / m}, {"ms", ms}, {"paints", paints}};
  };
  return {{"all", mean_of(0)}, {"slowest_10pct", mean_of(n - n / 10)}};
}

nlohmann::json measure_replay(TimedApplication& app, MainWindow& w, int seconds) {
  std::vector<LayerId> all;
  for (const auto& info : parkmap::layer_infos()) all.push_back(info.id);
  w.apply_layers(all);
  w.playback_bar()->set_speed_index(2);  // 1x
  w.playback_bar()->set_loop(true);
  w.play();
  run_events_for(1500);  // warm-up: shader compilation under llvmpipe

  std::vector<double> frame_busy_ms, frame_interval_ms, late_ms;
  // Per frame: the breakdown of the top-level events completed since the previous frame.
  std::vector<std::map<std::string, double>> frame_parts;
  std::vector<std::map<std::string, int>> frame_counts;
  double last_busy = app.busy_ms(), last_t = now_ms(app.clock());
  app.take_parts();
  app.take_counts();
  const int scans_before = w.worker()->scans_stepped();
  const auto c = QObject::connect(&w, &MainWindow::frame_shown, &w, [&](int) {
    const double busy = app.busy_ms(), t = now_ms(app.clock());
    frame_busy_ms.push_back(busy - last_busy);
    frame_interval_ms.push_back(t - last_t);
    frame_parts.push_back(app.take_parts());
    frame_counts.push_back(app.take_counts());
    last_busy = busy;
    last_t = t;
  });
  constexpr int kProbeMs = 5;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(kProbeMs);
  double probe_last = now_ms(app.clock());
  QObject::connect(&probe, &QTimer::timeout, &probe, [&] {
    const double t = now_ms(app.clock());
    late_ms.push_back(std::max(0.0, t - probe_last - kProbeMs));
    probe_last = t;
  });
  probe.start();
  const double t0 = now_ms(app.clock());
  run_events_for(seconds * 1000);
  const double elapsed_s = (now_ms(app.clock()) - t0) * 1e-3;
  probe.stop();
  QObject::disconnect(c);
  const int scans = w.worker()->scans_stepped() - scans_before;
  w.pause();
  // The first sample spans the warm-up boundary.
  if (!frame_busy_ms.empty()) frame_busy_ms.erase(frame_busy_ms.begin());
  if (!frame_interval_ms.empty()) frame_interval_ms.erase(frame_interval_ms.begin());
  if (!frame_parts.empty()) frame_parts.erase(frame_parts.begin());
  if (!frame_counts.empty()) frame_counts.erase(frame_counts.begin());
  return {{"seconds", elapsed_s},
          {"frames_shown", frame_busy_ms.size()},
          {"frames_per_s", static_cast<double>(frame_busy_ms.size()) / elapsed_s},
          {"scans_stepped", scans},
          {"scans_per_s", scans / elapsed_s},
          {"frame_ms", summary(frame_busy_ms)},
          {"frame_interval_ms", summary(frame_interval_ms)},
          {"event_loop_late_ms", summary(late_ms)},
          {"breakdown", breakdown(frame_busy_ms, frame_parts, frame_counts)}};
}

// Synchronous renders of the scene view after `n` camera changes (pan, zoom in, zoom out).
std::vector<double> renders_after_camera_changes(parkmap::SceneView& view, int n) {
  std::vector<double> ms;
  const QPointF centre(view.width() / 2.0, view.height() / 2.0);
  QElapsedTimer c;
  for (int k = 0; k < n; ++k) {
    switch (k % 3) {
      case 0:
        view.pan_pixels({37.0, -23.0});
        break;
      case 1:
        view.zoom_at(centre, 1.25);
        break;
      default:
        view.zoom_at(centre, 1.0 / 1.25);
        break;
    }
    c.start();
    const QImage img = view.grabFramebuffer();
    ms.push_back(now_ms(c));
    if (img.isNull()) std::cerr << "studio_bench: empty grab\n";
  }
  return ms;
}

nlohmann::json measure_points(MainWindow& w, int points, bool lod) {
  parkmap::SceneView& view = *w.scene_view();
  // Without the level of detail (--no-lod) every render is at full detail, as before issue 8's
  // change: the comparison.
  if (!lod) view.set_interaction_settle_ms(0);
  // The same renders with the last replayed frame's layers only: the fixed cost of a render.
  const auto baseline = renders_after_camera_changes(view, 12);
  // Points spread uniformly over a 100 m x 60 m car park (the history layer's geometry: one
  // vertex per point).
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  parkmap::PolyBuilder b;
  const QColor colour(90, 90, 90);
  for (int i = 0; i < points; ++i) {
    const double cx = 100.0 * u(rng), cy = 60.0 * u(rng);
    b.add_point({cx, cy}, colour, 0.0);
  }
  QElapsedTimer c;
  c.start();
  view.set_layer_data(LayerId::kHistory, b.build());
  view.set_layer_visible(LayerId::kHistory, true);
  view.fit_world_rect({0.0, 0.0}, {100.0, 60.0});
  const QImage first = view.grabFramebuffer();
  const double first_ms = now_ms(c);
  const auto render_ms = renders_after_camera_changes(view, 30);
  // The full-detail render once the camera has stopped (the view redraws by itself after
  // interaction_settle_ms; grabbed here synchronously after that time).
  std::vector<double> settled_ms;
  for (int k = 0; k < 5; ++k) {
    view.pan_pixels({11.0, 7.0});
    run_events_for(view.interaction_settle_ms() + 50);
    if (view.interacting()) std::cerr << "studio_bench: view still interacting\n";
    c.start();
    const QImage img = view.grabFramebuffer();
    settled_ms.push_back(now_ms(c));
  }
  const auto& layer_lod = view.layer(LayerId::kHistory).lod();
  return {{"points", points},
          {"lod", lod},
          {"first_render_ms", first_ms},
          {"render_ms", summary(render_ms)},
          {"settled_render_ms", summary(settled_ms)},
          {"lod_points", layer_lod.poly ? layer_lod.poly->GetNumberOfPoints() : points},
          {"lod_cell_m", layer_lod.cell_m},
          {"baseline_render_ms", summary(baseline)},
          {"view_px", {view.width(), view.height()}}};
}

}  // namespace

int main(int argc, char** argv) {
  std::string log, out;
  int seconds = 10, points = 1'000'000, width = 1400, height = 900;
  bool lod = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "studio_bench: " << a << " needs a value\n";
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--log")
      log = value();
    else if (a == "--out")
      out = value();
    else if (a == "--seconds")
      seconds = std::stoi(value());
    else if (a == "--points")
      points = std::stoi(value());
    else if (a == "--no-lod")
      lod = false;
    else if (a == "--size") {
      const std::string s = value();
      width = std::stoi(s.substr(0, s.find('x')));
      height = std::stoi(s.substr(s.find('x') + 1));
    } else {
      std::cerr << "usage: parkmap_studio_bench --log LOG --out RESULT.json [--seconds S] "
                   "[--points N] [--no-lod] [--size WxH]\n";
      return 1;
    }
  }
  if (log.empty() || out.empty()) {
    std::cerr << "usage: parkmap_studio_bench --log LOG --out RESULT.json [--seconds S] "
                 "[--points N] [--no-lod] [--size WxH]\n";
    return 1;
  }
  parkmap::VtkView::install_default_surface_format();
  TimedApplication app(argc, argv);
  app.start_clock();
  MainWindow w(/*persist_settings=*/false);
  if (w.histogram_volume_view()->objectName().isEmpty())
    w.histogram_volume_view()->setObjectName("volume");
  w.resize(width, height);
  w.show();
  w.open_log(QString::fromStdString(log));
  QString error;
  if (!parkmap::studio::wait_for_frame(w, 0, 120000, &error)) {
    std::cerr << "studio_bench: " << error.toStdString() << "\n";
    return 2;
  }
  nlohmann::json result;
  result["log"] = log;
  result["window_px"] = {width, height};
  if (seconds > 0) result["replay"] = measure_replay(app, w, seconds);
  run_events_for(500);  // frames still in the mailbox are drawn before the points replace them
  if (points > 0) result["points"] = measure_points(w, points, lod);
  std::ofstream(out) << result.dump(1) << "\n";
  std::cout << result.dump(1) << "\n";
  return 0;
}
