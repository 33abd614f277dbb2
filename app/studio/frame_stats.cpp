#include "app/studio/frame_stats.h"

#include "app/studio/truth_score.h"

#include "widgets/palette.h"
#include "widgets/time_plot.h"

namespace parkmap::studio {

namespace {
// Samples drawn per series at most (TimePlot's default capacity).
constexpr int64_t kPlotSamples = 2000;
}  // namespace

void RateMeter::add(int index) {
  const double now = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  if (!recent_.empty() && index < recent_.back().second) recent_.clear();  // seek backwards
  recent_.emplace_back(now, index);
  while (recent_.size() > 2 && now - recent_.front().first > 1.0) recent_.pop_front();
  const double dt = recent_.back().first - recent_.front().first;
  rate_ = dt > 0.05 ? (recent_.back().second - recent_.front().second) / dt : 0.0;
}

void FrameStats::show(StatsView& view, const StudioFrame& frame) {
  rate_.add(frame.index);
  view.set_value(QObject::tr("scan"),
                 QObject::tr("%1 of %2").arg(frame.index).arg(frame.scan_count));
  view.set_value(QObject::tr("time"), QObject::tr("%1 s").arg(frame.t_s - frame.t0_s, 0, 'f', 3));
  view.set_value(QObject::tr("rate"),
                 QObject::tr("%1 scans/s").arg(rate_.scans_per_s(), 0, 'f', 1));
  const Frame* pf = frame.pipeline.get();
  if (pf && pf->landmarks && pf->landmarks->kind == LandmarkKind::kTrees) {
    view.set_value(QObject::tr("detection"), QObject::tr("%1 ms: %2 tree trunks")
                                                 .arg(frame.detect_ms, 0, 'f', 2)
                                                 .arg(pf->landmarks->trees.size()));
  } else if (const Detection* d = frame.detection.get()) {
    view.set_value(QObject::tr("detection"),
                   QObject::tr("%1 ms: %2 clusters, %3 segments, %4 hypotheses, %5 accepted")
                       .arg(frame.detect_ms, 0, 'f', 2)
                       .arg(d->clusters.size())
                       .arg(d->segments.size())
                       .arg(d->hypotheses.size())
                       .arg(d->accepted_count()));
  }
  plot_history(view, frame);
  show_truth(view, frame);
  const Frame* f = frame.pipeline.get();
  if (!f) return;
  show_matching(view, *f);
  view.set_value(QObject::tr("timings"), QObject::tr("detect %1, slam %2, map %3, total %4 ms")
                                             .arg(f->timings.detect_ms, 0, 'f', 2)
                                             .arg(f->timings.slam_ms, 0, 'f', 2)
                                             .arg(f->timings.map_ms, 0, 'f', 2)
                                             .arg(f->timings.total_ms, 0, 'f', 2));
  view.set_value(QObject::tr("particles"),
                 QObject::tr("%1, Neff %2%3")
                     .arg(f->particles.size())
                     .arg(f->neff, 0, 'f', 1)
                     .arg(f->resampled ? QObject::tr(" (resampled)") : QString()));
  view.set_value(QObject::tr("landmarks"),
                 QObject::tr("%1 in the best particle (+%2 new, %3 matched, %4 removed)")
                     .arg(f->best_landmarks.size())
                     .arg(f->slam.created)
                     .arg(f->slam.associated)
                     .arg(f->slam.removed));
  if (!f->map) {
    view.set_value(QObject::tr("map"), QObject::tr("not merged yet"));
  } else if (!f->map->trees.empty()) {
    view.set_value(
        QObject::tr("map"),
        QObject::tr("%1 trees (merged at scan %2)").arg(f->map->trees.size()).arg(f->map_index));
  } else if (frame.online) {
    view.set_value(QObject::tr("map"),
                   QObject::tr("%1 vehicles (pose graph of scans 0-%2: solve %3, %4 ms)")
                       .arg(f->map->vehicles.size())
                       .arg(frame.online->scans - 1)
                       .arg(frame.online->number)
                       .arg(frame.online->elapsed_ms, 0, 'f', 0));
  } else if (frame.map_trajectory) {
    view.set_value(
        QObject::tr("map"),
        QObject::tr("%1 vehicles (pose graph of the whole log)").arg(f->map->vehicles.size()));
  } else {
    view.set_value(QObject::tr("map"), QObject::tr("%1 vehicles (merged at scan %2)")
                                           .arg(f->map->vehicles.size())
                                           .arg(f->map_index));
  }
  if (!frame.detection_is_current) {
    view.set_value(QObject::tr("note"),
                   QObject::tr("new detection options: re-running the log..."));
  } else {
    view.set_value(QObject::tr("note"), QString());
  }
}

void FrameStats::plot_history(StatsView& view, const StudioFrame& frame) {
  TimePlot* timing = view.timing_plot();
  TimePlot* neff = view.neff_plot();
  TimePlot* match = view.match_plot();
  TimePlot* truth = view.truth_plot();
  if (detect_series_ < 0) {
    detect_series_ = timing->add_series(QObject::tr("detect"), palette::accepted_box());
    slam_series_ = timing->add_series(QObject::tr("slam"), palette::particles());
    map_series_ = timing->add_series(QObject::tr("map"), palette::map_vehicle());
    neff_series_ = neff->add_series(QObject::tr("Neff"), palette::particles());
    match_series_ = match->add_series(QObject::tr("score"), palette::matched_scan());
    // Short names: the legend line is as wide as the dock.
    precision_series_ = truth->add_series(QObject::tr("P"), palette::truth_matched());
    recall_series_ = truth->add_series(QObject::tr("R"), palette::truth_false());
    centre_series_ = truth->add_series(QObject::tr("centre m"), palette::robot());
    path_series_ = truth->add_series(QObject::tr("path m"), palette::mean_trajectory());
    for (TimePlot* p : {timing, neff, match, truth})
      p->set_empty_text(QObject::tr("no samples up to this scan"));
  }
  const RunHistory* h = frame.history.get();
  const uint64_t generation = h ? h->generation() : 0;
  if (h != plotted_history_ || generation != plotted_generation_ || frame.index < plotted_to_) {
    for (TimePlot* p : {timing, neff, match, truth}) p->clear();
    run1_ = run2_ = StageStats{};
    run_scans_ = 0;
    path_sq_sum_ = 0.0;
    path_count_ = 0;
    path_last_m_ = -1.0;
    plotted_history_ = h;
    plotted_generation_ = generation;
    plotted_to_ = -1;
    plotted_link_ = -1;
  }
  if (!h || frame.index <= plotted_to_) return;
  // Only the tail the plots keep is worth drawing (a long log after a seek to its end); the
  // running scores need every scan.
  const int64_t first_plotted = frame.index + 1 - kPlotSamples;
  // A jump past what the plots keep: the old samples would be joined to the new by a line.
  if (first_plotted > plotted_to_ + 1) {
    for (TimePlot* p : {timing, neff, match, truth}) p->clear();
  }
  int64_t i = plotted_to_ + 1;
  for (const RunSample& s : h->samples(plotted_to_ + 1, frame.index)) {
    const bool plot = i++ >= first_plotted;
    if (s.valid && s.path_error_m >= 0.0) {
      path_sq_sum_ += s.path_error_m * s.path_error_m;
      ++path_count_;
      path_last_m_ = s.path_error_m;
      if (plot) truth->add_sample(path_series_, s.t_s, s.path_error_m);
    }
    if (s.scored) {
      run1_ += s.stage1;
      run2_ += s.stage2;
      ++run_scans_;
      if (plot) {
        truth->add_sample(precision_series_, s.t_s, run2_.precision());
        truth->add_sample(recall_series_, s.t_s, run2_.recall());
        truth->add_sample(centre_series_, s.t_s, run2_.mean_centre_err_m());
      }
    }
    if (!s.valid || !plot) continue;
    timing->add_sample(detect_series_, s.t_s, s.detect_ms);
    timing->add_sample(slam_series_, s.t_s, s.slam_ms);
    timing->add_sample(map_series_, s.t_s, s.map_ms);
    neff->add_sample(neff_series_, s.t_s, s.neff);
    // One point per update step: the scan link changes only there.
    if (s.link_scan >= 0 && s.link_scan != plotted_link_) {
      plotted_link_ = s.link_scan;
      match->add_sample(match_series_, s.t_s, s.link_score);
    }
  }
  plotted_to_ = frame.index;
}

double graph_path_error_m(const StudioFrame& frame) {
  if (!frame.truth) return -1.0;
  if (frame.online) return position_error_m(*frame.truth, {frame.t_s, frame.robot_world});
  if (frame.map_trajectory && !frame.map_trajectory->empty())
    return position_error_m(*frame.truth, frame.map_trajectory->back());
  return -1.0;
}

void FrameStats::show_truth(StatsView& view, const StudioFrame& frame) {
  view.set_truth_plot_visible(frame.truth != nullptr);
  if (!frame.truth) {
    view.set_value(QObject::tr("truth"), QObject::tr("none (File > Open truth...)"));
    return;
  }
  view.set_value(QObject::tr("truth"),
                 QObject::tr("%1 vehicles, matched within 0.4 m and 8 deg (as eval-detect)")
                     .arg(frame.truth->vehicles.size()));
  auto scores = [](const StageStats& s) {
    return QObject::tr("P %1 R %2 centre %3 m")
        .arg(s.precision(), 0, 'f', 3)
        .arg(s.recall(), 0, 'f', 3)
        .arg(s.mean_centre_err_m(), 0, 'f', 3);
  };
  if (const ScanScore* s = frame.score.get()) {
    view.set_value(QObject::tr("this scan"), QObject::tr("%1: %2 matched, %3 missed, %4 false")
                                                 .arg(scores(s->eval.stage2))
                                                 .arg(s->errors.matched.size())
                                                 .arg(s->errors.missed.size())
                                                 .arg(s->errors.false_accepted.size()));
  } else {
    view.set_value(QObject::tr("this scan"), QObject::tr("not scored (no truth pose or no "
                                                         "vehicle detection)"));
  }
  QString path = path_count_ ? QObject::tr("%1 m from the truth now, rms %2 m so far")
                                   .arg(path_last_m_, 0, 'f', 3)
                                   .arg(path_rms_m(), 0, 'f', 3)
                             : QObject::tr("no truth pose yet");
  // The line above scores the filter's mean path (the run's history); the robot is drawn where
  // the pose graph puts it once a solve is shown, so that distance is the one on screen.
  const double graph_m = graph_path_error_m(frame);
  if (graph_m >= 0.0)
    path += QObject::tr("; the pose graph's path %1 m now").arg(graph_m, 0, 'f', 3);
  view.set_value(QObject::tr("trajectory"), path);
  view.set_value(QObject::tr("run so far"),
                 frame.detection_is_current
                     ? QObject::tr("%1 over %2 scans").arg(scores(run2_)).arg(run_scans_)
                     : QObject::tr("re-running with the new options..."));
}

void FrameStats::show_matching(StatsView& view, const Frame& f) {
  const ScanLinkView* link = f.scan_link.get();
  const size_t rejected = f.rejected_links ? f.rejected_links->size() : 0;
  if (!link) {
    view.set_value(QObject::tr("scan match"), QObject::tr("none"));
  } else {
    const QString outcome =
        link->rejected()
            ? QObject::tr("rejected (%1)").arg(QString::fromUtf8(to_string(link->match.status)))
            : QString::fromUtf8(to_string(link->match.status));
    // Short: a wider read-out would widen the dock and the window.
    view.set_value(QObject::tr("scan match"), QObject::tr("score %1 %2, scan %3; %4 rejected")
                                                  .arg(link->match.score, 0, 'f', 3)
                                                  .arg(outcome)
                                                  .arg(link->scan)
                                                  .arg(rejected));
  }
  if (const LoopClosureView* loops = f.loop_closures.get()) {
    const int accepted = loops->accepted_count();
    view.set_value(QObject::tr("closures"),
                   QObject::tr("%1 accepted, %2 refused; submap origins: %3")
                       .arg(accepted)
                       .arg(static_cast<int>(loops->links.size()) - accepted)
                       .arg(loops->submap_origins.size()));
  } else {
    view.set_value(QObject::tr("closures"), QObject::tr("none yet (the pose graph's solves)"));
  }
}

}  // namespace parkmap::studio
