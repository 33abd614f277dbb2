// The playback bar's marks (widgets/marked_slider.h): drawn at the handle's position of their
// value, clear of the handle, and replaced by set_marks.
#include "widgets/marked_slider.h"

#include <gtest/gtest.h>

#include <QImage>

#include "tests/widgets/gui_test_env.h"
#include "widgets/palette.h"
#include "widgets/playback_bar.h"

namespace parkmap {
namespace {

int red_in_column(const QImage& img, int x) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y) {
    if (test::color_distance(img.pixelColor(x, y), palette::rejected_match()) < 60.0) ++n;
  }
  return n;
}

TEST(MarkedSlider, MarksAreDrawnAtTheirValuesPositions) {
  PARKMAP_REQUIRE_DISPLAY();
  MarkedSlider s;
  s.setRange(0, 99);
  s.setValue(90);
  s.resize(400, 24);
  s.set_marks({10, 50, 500});  // 500 is out of range: not drawn
  EXPECT_EQ(s.marks(), (std::vector<int>{10, 50, 500}));
  EXPECT_LT(s.mark_x(0), s.mark_x(10));
  EXPECT_LT(s.mark_x(10), s.mark_x(50));
  EXPECT_LT(s.mark_x(50), s.mark_x(99));
  EXPECT_GE(s.mark_x(0), 0);
  EXPECT_LT(s.mark_x(99), s.width());
  const QImage img = s.grab().toImage().convertToFormat(QImage::Format_RGB32);
  EXPECT_GT(red_in_column(img, s.mark_x(10)), 2);
  EXPECT_GT(red_in_column(img, s.mark_x(50)), 2);
  EXPECT_EQ(red_in_column(img, s.mark_x(30)), 0);
  s.set_marks({});
  const QImage cleared = s.grab().toImage().convertToFormat(QImage::Format_RGB32);
  EXPECT_EQ(red_in_column(cleared, s.mark_x(10)), 0);
}

TEST(PlaybackBar, CarriesTheTimelineMarks) {
  PARKMAP_REQUIRE_DISPLAY();
  PlaybackBar bar;
  bar.set_range(100, 0.0, 10.0);
  bar.set_marks({3, 40});
  EXPECT_EQ(bar.marks(), (std::vector<int>{3, 40}));
  EXPECT_EQ(bar.slider()->marks(), bar.marks());
}

}  // namespace
}  // namespace parkmap
