#include "widgets/playback_bar.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/marked_slider.h"

namespace parkmap {

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  // The scrub slider on a row of its own, the whole width: beside the controls it was squeezed
  // to a few pixels in a narrow window, too short to scrub or to show its marks.
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 2, 4, 2);
  column->setSpacing(0);
  auto* row = new QHBoxLayout;
  auto button = [&](QStyle::StandardPixmap icon, const QString& tip) {
    auto* b = new QToolButton(this);
    b->setIcon(style()->standardIcon(icon));
    b->setToolTip(tip);
    b->setAutoRaise(true);
    row->addWidget(b);
    return b;
  };
  back_ = button(QStyle::SP_MediaSeekBackward, tr("Step back (Left; Shift+Left: 10 scans)"));
  play_ = button(QStyle::SP_MediaPlay, tr("Play / pause (Space)"));
  forward_ = button(QStyle::SP_MediaSeekForward, tr("Step forward (Right; Shift+Right: 10 scans)"));
  play_->setObjectName("play");
  back_->setObjectName("step_back");
  forward_->setObjectName("step_forward");

  speed_ = new QComboBox(this);
  speed_->setObjectName("speed");
  for (const double s : kSpeeds) {
    speed_->addItem(s > 0.0 ? QStringLiteral("%1x").arg(s) : tr("as fast as possible"));
  }
  speed_->setCurrentIndex(2);
  // As wide as "0.25x", not as "as fast as possible" (the list shows it whole): the row must
  // fit the time label in a narrow window.
  speed_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  speed_->setMinimumContentsLength(6);
  speed_->setToolTip(tr("Playback speed"));
  row->addWidget(speed_);

  slider_ = new MarkedSlider(this);
  slider_->setObjectName("scrub");
  slider_->setRange(0, 0);
  slider_->setTracking(true);
  slider_->setToolTip(tr("Scrub; red marks: scans whose scan match was rejected"));
  column->addWidget(slider_);
  column->addLayout(row);

  time_ = new QLabel(this);
  time_->setObjectName("time");
  time_->setMinimumWidth(190);
  row->addWidget(time_, 1);

  loop_ = new QCheckBox(tr("Loop"), this);
  loop_->setObjectName("loop");
  row->addWidget(loop_);

  connect(play_, &QToolButton::clicked, this, [this] {
    if (playing_) {
      emit pause_requested();
    } else {
      emit play_requested();
    }
  });
  connect(back_, &QToolButton::clicked, this, [this] { emit step_requested(-1); });
  connect(forward_, &QToolButton::clicked, this, [this] { emit step_requested(1); });
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] { emit speed_changed(speed()); });
  connect(loop_, &QCheckBox::toggled, this, &PlaybackBar::loop_changed);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (!updating_) emit seek_requested(v);
  });
  update_time_label(0, 0.0);
}

void PlaybackBar::set_range(int scans, double t0_s, double t1_s) {
  scans_ = scans;
  t0_s_ = t0_s;
  t1_s_ = t1_s;
  updating_ = true;
  slider_->setRange(0, std::max(0, scans - 1));
  updating_ = false;
  update_time_label(position(), t0_s);
}

void PlaybackBar::set_position(int index, double t_s) {
  updating_ = true;
  // While the user drags, the slider follows the mouse, not the worker.
  if (!slider_->isSliderDown()) slider_->setValue(index);
  updating_ = false;
  update_time_label(index, t_s);
}

void PlaybackBar::set_playing(bool playing) {
  playing_ = playing;
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

double PlaybackBar::speed() const {
  return kSpeeds[static_cast<size_t>(std::max(0, speed_->currentIndex()))];
}
void PlaybackBar::set_speed_index(int i) {
  speed_->setCurrentIndex(std::clamp(i, 0, static_cast<int>(kSpeeds.size()) - 1));
}
int PlaybackBar::speed_index() const { return speed_->currentIndex(); }
bool PlaybackBar::loop() const { return loop_->isChecked(); }
void PlaybackBar::set_loop(bool loop) { loop_->setChecked(loop); }
int PlaybackBar::position() const { return slider_->value(); }
void PlaybackBar::set_marks(std::vector<int> scans) { slider_->set_marks(std::move(scans)); }
const std::vector<int>& PlaybackBar::marks() const { return slider_->marks(); }

void PlaybackBar::update_time_label(int index, double t_s) {
  time_->setText(tr("scan %1 / %2   %3 / %4 s")
                     .arg(index)
                     .arg(std::max(0, scans_ - 1))
                     .arg(t_s - t0_s_, 0, 'f', 2)
                     .arg(t1_s_ - t0_s_, 0, 'f', 1));
}

}  // namespace parkmap
