#pragma once
// PlaybackBar: a scrub slider the whole width with marks at chosen scans (rejected scan
// matches), and below it play/pause, step back/forward, speed (0.25x..16x and "as fast as
// possible"), the scan time and loop.
// It only emits requests and shows the state it is told; the worker owns playback. GUI thread
// only.
#include <QWidget>
#include <array>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QToolButton;

namespace parkmap {

class MarkedSlider;

class PlaybackBar : public QWidget {
  Q_OBJECT

 public:
  // The speed choices, as multiples of real time; 0 = as fast as possible.
  static constexpr std::array<double, 8> kSpeeds = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 0.0};

  explicit PlaybackBar(QWidget* parent = nullptr);

  // The log's extent: scans and the time of the first and last scan.
  void set_range(int scans, double t0_s, double t1_s);
  // The scan shown (does not emit seek_requested).
  void set_position(int index, double t_s);
  void set_playing(bool playing);
  bool playing() const { return playing_; }
  double speed() const;
  void set_speed_index(int i);
  int speed_index() const;
  bool loop() const;
  void set_loop(bool loop);  // emits loop_changed
  int position() const;
  // Marks on the scrub slider at these scan indices (replacing the previous ones).
  void set_marks(std::vector<int> scans);
  const std::vector<int>& marks() const;
  MarkedSlider* slider() const { return slider_; }

 signals:
  void play_requested();
  void pause_requested();
  void step_requested(int delta);
  void seek_requested(int index);
  void speed_changed(double speed);
  void loop_changed(bool loop);

 private:
  void update_time_label(int index, double t_s);

  QToolButton* play_ = nullptr;
  QToolButton* back_ = nullptr;
  QToolButton* forward_ = nullptr;
  QComboBox* speed_ = nullptr;
  MarkedSlider* slider_ = nullptr;
  QLabel* time_ = nullptr;
  QCheckBox* loop_ = nullptr;
  bool playing_ = false;
  bool updating_ = false;
  int scans_ = 0;
  double t0_s_ = 0.0, t1_s_ = 0.0;
};

}  // namespace parkmap
