#pragma once
// Puts the scans whose scan match was rejected (Frame::rejected_links) on the playback bar's
// timeline, as they become known while the log runs.
#include "app/studio/studio_frame.h"
#include "widgets/playback_bar.h"

namespace parkmap::studio {

class FrameMarks {
 public:
  // Updates the bar's marks when `frame` knows of other rejections than the last one shown (a
  // frame without pipeline data leaves them).
  void show(PlaybackBar& bar, const StudioFrame& frame);

 private:
  const void* shown_ = nullptr;  // the list shown (identity only, never dereferenced)
};

}  // namespace parkmap::studio
